//! Docking navigation (seed 9.10.1): exact recovery, accuracy against range with sensor
//! noise, identification of unordered (and spurious) sightings, three-source solution,
//! rates by differencing, bad-frame rejection.

use gnc::io::{DockingSensorFrame, DockingSensorMount, SensorStatus, SourceSighting};
use gnc::nav::RejectReason;
use gnc::nav::docking::layout::source_positions_target;
use gnc::nav::docking::{DockingNav, DockingNavConfig, PosePrior};
use gnc::nav::iru::frames::{r1, r2, r3};
use gnc::rng::SplitMix64;
use nalgebra::{Matrix3, UnitQuaternion, Vector3};

fn mount() -> DockingSensorMount {
    DockingSensorMount {
        q_body_to_sensor: UnitQuaternion::from_euler_angles(0.01, -0.02, 0.015),
        position_body_m: Vector3::new(0.3, 0.1, -0.2),
    }
}

fn config() -> DockingNavConfig {
    DockingNavConfig {
        hatch_body_m: Vector3::new(0.5, 0.0, -0.4),
        z_t_m: Vector3::new(-0.2, 0.6, -0.5),
        ..DockingNavConfig::default()
    }
}

/// A random pose: gamma within +-12 deg per axis (inside the 30 deg cone), source 1 at
/// `range` ahead with a lateral offset of up to 10 % of range.
fn pose(g: &mut SplitMix64, range: f64) -> (Vector3<f64>, Matrix3<f64>) {
    let gam = Vector3::new(
        g.uniform_in(-0.2, 0.2),
        g.uniform_in(-0.2, 0.2),
        g.uniform_in(-0.2, 0.2),
    );
    let m = r3(gam.z) * r2(gam.y) * r1(gam.x);
    let t = Vector3::new(
        range,
        g.uniform_in(-0.1, 0.1) * range,
        g.uniform_in(-0.1, 0.1) * range,
    );
    (t, m)
}

/// Sightings of the sources (source 1 at `t` in body axes, relative to the body origin).
fn frame(
    t_s: f64,
    t: &Vector3<f64>,
    m: &Matrix3<f64>,
    mnt: &DockingSensorMount,
    sigma: f64,
    g: &mut SplitMix64,
    which: &[usize],
) -> (DockingSensorFrame, Vec<usize>) {
    let p = source_positions_target(1.0);
    let mut s: Vec<(usize, SourceSighting)> = which
        .iter()
        .map(|&k| {
            let body = t + m.transpose() * p[k] - mnt.position_body_m;
            let mut sg = SourceSighting::from_los(&(mnt.q_body_to_sensor * body));
            sg.azimuth_rad += sigma * g.normal() / sg.elevation_rad.cos();
            sg.elevation_rad += sigma * g.normal();
            (k, sg)
        })
        .collect();
    // shuffle
    for i in (1..s.len()).rev() {
        let j = (g.next_u64() % (i as u64 + 1)) as usize;
        s.swap(i, j);
    }
    let truth = s.iter().map(|x| x.0).collect();
    (
        DockingSensorFrame {
            t_s,
            sightings: s.into_iter().map(|x| x.1).collect(),
            status: SensorStatus::Valid,
        },
        truth,
    )
}

fn hatch_truth(cfg: &DockingNavConfig, t: &Vector3<f64>, m: &Matrix3<f64>) -> Vector3<f64> {
    t - cfg.hatch_body_m + m.transpose() * cfg.z_t_m
}

fn att_err(m_est: &Matrix3<f64>, m: &Matrix3<f64>) -> Vector3<f64> {
    let d = m.transpose() * m_est; // body->body
    let r = nalgebra::Rotation3::from_matrix_unchecked(d);
    r.scaled_axis()
}

#[test]
fn val_nav_docking_exact_recovery() {
    let mnt = mount();
    for refine in [false, true] {
        let cfg = DockingNavConfig { refine, ..config() };
        let mut g = SplitMix64::new(3);
        let mut worst: (f64, f64) = (0.0, 0.0);
        for k in 0..200 {
            let range = g.uniform_in(2.0, 60.0);
            let (t, m) = pose(&mut g, range);
            let mut nav = DockingNav::new(cfg);
            let (f, truth) = frame(k as f64, &t, &m, &mnt, 0.0, &mut g, &[0, 1, 2, 3]);
            let sol = nav.update(&f, &mnt).unwrap();
            let id_ok = (0..4).all(|s| truth[sol.identification[s]] == s);
            assert!(
                id_ok,
                "identification {:?} truth {truth:?}",
                sol.identification
            );
            let e = (sol.r_hatch_body_m - hatch_truth(&cfg, &t, &m)).norm();
            let a = att_err(&sol.m_body_to_target, &m).norm();
            worst = (worst.0.max(e), worst.1.max(a));
        }
        println!(
            "docking nav, noise-free, refine = {refine}: worst hatch error {:.2e} m, attitude {:.2e} rad",
            worst.0, worst.1
        );
        assert!(worst.0 < 1e-5 && worst.1 < 1e-6);
    }
}

#[test]
fn val_nav_docking_accuracy_vs_range() {
    let mnt = mount();
    let cfg = config();
    let sigma = cfg.sigma_angle_rad;
    println!(
        "docking nav accuracy, sigma = {:.1e} rad per angle, rho = {} m, 4 sources, 300 draws/range:",
        sigma, cfg.rho_m
    );
    println!(
        "  range [m]  hatch pos RMS [m] (axial, lateral)  predicted   attitude RMS [deg]  predicted"
    );
    let mut g = SplitMix64::new(17);
    for range in [50.0, 30.0, 10.0, 5.0, 2.0] {
        let n = 300;
        let (mut ax, mut lat, mut att, mut pp, mut pa) = (0.0, 0.0, 0.0, 0.0, 0.0);
        let mut nav = DockingNav::new(cfg);
        for k in 0..n {
            let (t, m) = pose(&mut g, range);
            nav.reset_rates();
            let (f, _) = frame(k as f64, &t, &m, &mnt, sigma, &mut g, &[0, 1, 2, 3]);
            let sol = nav.update(&f, &mnt).unwrap();
            let e = sol.r_hatch_body_m - hatch_truth(&cfg, &t, &m);
            ax += e.x * e.x;
            lat += e.y * e.y + e.z * e.z;
            att += att_err(&sol.m_body_to_target, &m).norm_squared();
            let c = sol.covariance_pose.unwrap();
            // predicted hatch variance ~ position variance of source 1 + lever-arm term
            let cp = c.fixed_view::<3, 3>(0, 0);
            let ca = c.fixed_view::<3, 3>(3, 3);
            let cx = c.fixed_view::<3, 3>(0, 3);
            // r_hatch = t + M^T z_T; d(M^T z_T) = -[M^T z_T x] dphi... (body axes)
            let jz = -gnc::nav::linalg::skew(&(m.transpose() * cfg.z_t_m));
            let ch = cp + jz * cx.transpose() + cx * jz.transpose() + jz * ca * jz.transpose();
            pp += ch.trace();
            pa += ca.trace();
        }
        let nf = n as f64;
        let (pos, pred_pos) = (((ax + lat) / nf).sqrt(), (pp / nf).sqrt());
        let (a, pred_a) = ((att / nf).sqrt(), (pa / nf).sqrt());
        println!(
            "  {range:>7.1}   {pos:>8.4} ({:.4}, {:.4})            {pred_pos:>8.4}    {:>8.4}            {:>8.4}",
            (ax / nf).sqrt(),
            (lat / nf).sqrt(),
            a.to_degrees(),
            pred_a.to_degrees()
        );
        assert!(
            pos / pred_pos < 1.3 && pos / pred_pos > 0.7,
            "{range}: {pos} vs {pred_pos}"
        );
        assert!(
            a / pred_a < 1.3 && a / pred_a > 0.7,
            "{range}: {a} vs {pred_a}"
        );
    }
}

#[test]
fn val_nav_docking_identifies_with_a_spurious_detection() {
    let mnt = mount();
    let cfg = config();
    let mut g = SplitMix64::new(23);
    let n = 200;
    let mut correct = 0;
    for k in 0..n {
        let range = g.uniform_in(3.0, 40.0);
        let (t, m) = pose(&mut g, range);
        let mut nav = DockingNav::new(cfg);
        let (mut f, mut truth) = frame(
            k as f64,
            &t,
            &m,
            &mnt,
            cfg.sigma_angle_rad,
            &mut g,
            &[0, 1, 2, 3],
        );
        // a reflection somewhere in a 20-deg field around source 1
        let s1 = SourceSighting::from_los(&(mnt.q_body_to_sensor * (t - mnt.position_body_m)));
        f.sightings.push(SourceSighting {
            azimuth_rad: s1.azimuth_rad + g.uniform_in(-0.17, 0.17),
            elevation_rad: s1.elevation_rad + g.uniform_in(-0.17, 0.17),
        });
        truth.push(usize::MAX);
        if let Ok(sol) = nav.update(&f, &mnt)
            && (0..4).all(|s| truth[sol.identification[s]] == s)
        {
            correct += 1;
        }
    }
    println!("docking identification with one spurious detection: {correct}/{n} correct");
    assert!(correct as f64 >= 0.97 * n as f64);
}

#[test]
fn val_nav_docking_three_sources() {
    // Source 4 out of the field of view: the (1, 2, 3) triangle with p = 2 (the seed's
    // indicator). Unlabelled images of three sources can have several admissible P3P
    // solutions. Cold start (no prior): an ambiguous frame is rejected, and a frame that is
    // solved is solved correctly. With a prior (what the docking filter predicts after
    // four-source frames: 5 cm, 0.5 deg off the truth), every frame is resolved correctly.
    let mnt = mount();
    let cfg = DockingNavConfig {
        source_set: gnc::nav::docking::SourceSet::P2,
        ..config()
    };
    let mut g = SplitMix64::new(31);
    let (mut ok_cold, mut wrong_cold, mut amb, mut ok_track) = (0, 0, 0, 0);
    let n = 200;
    for k in 0..n {
        let range = g.uniform_in(2.0, 10.0);
        let (t, m) = pose(&mut g, range);
        let mut nav = DockingNav::new(cfg);
        let (f, _) = frame(k as f64, &t, &m, &mnt, 0.0, &mut g, &[0, 1, 2]);
        match nav.update(&f, &mnt) {
            Ok(sol) => {
                if (sol.r_hatch_body_m - hatch_truth(&cfg, &t, &m)).norm() < 1e-5 {
                    ok_cold += 1;
                } else {
                    wrong_cold += 1;
                }
            }
            Err(RejectReason::Geometry) => amb += usize::from(nav.ambiguous_rejected == 1),
            Err(r) => panic!("{r:?}"),
        }
        // tracking: a prior near the truth, then the three-source frame
        let mut nav = DockingNav::new(DockingNavConfig {
            source_set: gnc::nav::docking::SourceSet::Auto,
            ..cfg
        });
        let off = r3(0.005) * r1(-0.005);
        let prior = PosePrior {
            r_hatch_body_m: hatch_truth(&cfg, &t, &m) + Vector3::new(0.03, -0.03, 0.03),
            m_body_to_target: m * off,
            sigma_position_m: 0.05,
            sigma_attitude_rad: 0.5f64.to_radians(),
        };
        let (f3, _) = frame(0.5, &t, &m, &mnt, 0.0, &mut g, &[0, 1, 2]);
        if let Ok(sol) = nav.update_with_prior(&f3, &mnt, Some(&prior))
            && (sol.r_hatch_body_m - hatch_truth(&cfg, &t, &m)).norm() < 1e-5
        {
            ok_track += 1;
        }
    }
    println!(
        "docking nav with sources 1, 2, 3 only: cold start {ok_cold}/{n} correct, {amb} rejected as ambiguous, {wrong_cold} wrong; with a prior {ok_track}/{n}"
    );
    assert_eq!(wrong_cold, 0);
    assert_eq!(ok_track, n);
    assert_eq!(ok_cold + amb, n);
    assert!(amb > 0, "the sample has ambiguous frames");
}

#[test]
fn val_nav_docking_rates_by_differencing() {
    let mnt = mount();
    let cfg = config();
    let mut g = SplitMix64::new(41);
    let mut nav = DockingNav::new(cfg);
    let v = Vector3::new(-0.1, 0.01, -0.02); // closing 0.1 m/s
    let w = Vector3::new(0.0, 0.002, -0.001); // rad/s
    let dt = 0.5;
    let mut last = None;
    for k in 0..40 {
        let tk = k as f64 * dt;
        let t = Vector3::new(10.0, 0.5, -0.3) + v * tk;
        let gam = Vector3::new(0.05, -0.03, 0.02) + w * tk;
        let m = r3(gam.z) * r2(gam.y) * r1(gam.x);
        let (f, _) = frame(tk, &t, &m, &mnt, cfg.sigma_angle_rad, &mut g, &[0, 1, 2, 3]);
        let sol = nav.update(&f, &mnt).unwrap();
        if k == 0 {
            assert!(sol.v_hatch_body_mps.is_none());
        }
        last = Some(sol);
    }
    let sol = last.unwrap();
    // truth hatch rate: v + d/dt (M^T z_T) (small); compare the gamma rates directly
    let gdot = sol.gamma_dot_radps.unwrap();
    let vh = sol.v_hatch_body_mps.unwrap();
    println!(
        "docking rates (f = {}, dt = {dt} s) at 10 m: hatch rate {:.4?} m/s (truth ~{:.4?}), gamma rate {:.5?} rad/s (truth {:.5?})",
        cfg.rate_cycles,
        vh.as_slice(),
        v.as_slice(),
        gdot.as_slice(),
        w.as_slice()
    );
    assert!((vh - v).norm() < 0.05 && (gdot - w).norm() < 0.01);
}

#[test]
fn regress_nav_docking_rejects_bad_frames() {
    let mnt = mount();
    let cfg = config();
    let mut nav = DockingNav::new(cfg);
    let mut g = SplitMix64::new(5);
    let (t, m) = pose(&mut g, 10.0);
    let (good, _) = frame(1.0, &t, &m, &mnt, 0.0, &mut g, &[0, 1, 2, 3]);
    let mut nan = good.clone();
    nan.sightings[2].azimuth_rad = f64::NAN;
    assert_eq!(nav.update(&nan, &mnt).unwrap_err(), RejectReason::NonFinite);
    let empty = DockingSensorFrame {
        sightings: vec![],
        ..good.clone()
    };
    assert_eq!(nav.update(&empty, &mnt).unwrap_err(), RejectReason::Missing);
    let nodata = DockingSensorFrame {
        status: SensorStatus::NoData,
        ..good.clone()
    };
    assert_eq!(
        nav.update(&nodata, &mnt).unwrap_err(),
        RejectReason::SensorInvalid
    );
    let mut wild = good.clone();
    wild.sightings[0].elevation_rad = 7.0;
    assert_eq!(
        nav.update(&wild, &mnt).unwrap_err(),
        RejectReason::OutOfRange
    );
    assert!(nav.update(&good, &mnt).is_ok());
    assert_eq!(
        nav.update(&good, &mnt).unwrap_err(),
        RejectReason::BadTimeTag
    );
    assert_eq!(nav.counters.rejected(), 5);
    assert_eq!(nav.counters.accepted, 1);
}

/// The orbiter's geometry: docking port and sensor boresight on body -z
/// (`vehicles/orbiter.toml`: `[docking] axis` = body -z, `[sensors.docking_sensor]`
/// orientation: sensor X = body -z, Y = body y, Z = body x).
fn mount_minus_z() -> DockingSensorMount {
    let r = Matrix3::new(0.0, 0.0, -1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0);
    DockingSensorMount {
        q_body_to_sensor: UnitQuaternion::from_rotation_matrix(
            &nalgebra::Rotation3::from_matrix_unchecked(r),
        ),
        position_body_m: Vector3::new(0.4, 1.0, -0.3),
    }
}

/// The target aligned with a -z port, then its X_T tilted by `tilt` (rad) about the body
/// axis `about`; source 1 at `range` along -z with a small lateral offset.
fn pose_minus_z(range: f64, tilt: f64, about: Vector3<f64>) -> (Vector3<f64>, Matrix3<f64>) {
    // m0 maps body -z to target x (aligned): rows are X_T, Y_T, Z_T in body axes.
    let m0 = Matrix3::new(0.0, 0.0, -1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0);
    let r = nalgebra::Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(about), tilt);
    let m = m0 * r.into_inner();
    (Vector3::new(0.3, -0.2, -range), m)
}

#[test]
fn regress_nav_docking_cone_about_a_minus_z_port_axis() {
    let mnt = mount_minus_z();
    let port = DockingNavConfig {
        docking_axis_body: -Vector3::z(),
        ..config()
    };
    let mut g = SplitMix64::new(7);
    let cases = [
        (Vector3::x(), 10f64),
        (Vector3::y(), -20.0),
        (Vector3::new(1.0, 1.0, 0.0), 25.0),
    ];
    for (k, (about, deg)) in cases.into_iter().enumerate() {
        let (t, m) = pose_minus_z(12.0, deg.to_radians(), about);
        let (f, _) = frame(k as f64, &t, &m, &mnt, 0.0, &mut g, &[0, 1, 2, 3]);
        // Seed default (+X): the -z approach is 90 deg off the cone and never solves.
        let mut seed = DockingNav::new(config());
        assert_eq!(seed.update(&f, &mnt).unwrap_err(), RejectReason::Geometry);
        let mut nav = DockingNav::try_new(port).unwrap();
        let sol = nav.update(&f, &mnt).unwrap();
        let e = (sol.r_hatch_body_m - hatch_truth(&port, &t, &m)).norm();
        // (att_err's axis-angle is NaN for an error this small: compare the matrices)
        let a = (sol.m_body_to_target - m).abs().max();
        println!(
            "docking nav, -z port, target tilted {deg} deg: cone {:.6} deg, hatch error {e:.1e} m, attitude matrix error {a:.1e}",
            sol.cone_angle_rad.to_degrees()
        );
        assert!((sol.cone_angle_rad - deg.abs().to_radians()).abs() < 1e-7);
        assert!(e < 1e-6 && a < 1e-7);
    }
    // 35 deg off the -z axis: outside the 30 deg cone, rejected; the same frame solves with
    // a 40 deg cone, so the rejection is the cone's.
    for about in [Vector3::x(), Vector3::y()] {
        let (t, m) = pose_minus_z(12.0, 35f64.to_radians(), about);
        let (f, _) = frame(10.0, &t, &m, &mnt, 0.0, &mut g, &[0, 1, 2, 3]);
        let mut nav = DockingNav::try_new(port).unwrap();
        assert_eq!(nav.update(&f, &mnt).unwrap_err(), RejectReason::Geometry);
        assert_eq!(nav.counters.rejected(), 1);
        let mut wide = DockingNav::try_new(DockingNavConfig {
            max_cone_rad: 40f64.to_radians(),
            ..port
        })
        .unwrap();
        let sol = wide.update(&f, &mnt).unwrap();
        assert!((sol.cone_angle_rad - 35f64.to_radians()).abs() < 1e-7);
    }
}

#[test]
fn regress_nav_docking_off_cone_sweep_about_a_minus_z_port_axis() {
    // The target 35 deg off the -z port axis, tilted about 24 directions normal to it. A
    // four-source solution that fits but lies off the cone rejects the frame. Off the cone
    // the identification's guarantee (ident.rs) no longer holds: where it fails, the
    // three-source fallback can still return a false in-cone solution from three of the four
    // sightings (a known limit, counted here).
    let mnt = mount_minus_z();
    let port = DockingNavConfig {
        docking_axis_body: -Vector3::z(),
        ..config()
    };
    let mut g = SplitMix64::new(11);
    let mut rejected = 0;
    for k in 0..24 {
        let phi = (k as f64 * 15.0).to_radians();
        let (t, m) = pose_minus_z(
            12.0,
            35f64.to_radians(),
            Vector3::new(phi.cos(), phi.sin(), 0.0),
        );
        let (f, _) = frame(k as f64, &t, &m, &mnt, 0.0, &mut g, &[0, 1, 2, 3]);
        let mut nav = DockingNav::try_new(port).unwrap();
        match nav.update(&f, &mnt) {
            Err(r) => {
                assert_eq!(r, RejectReason::Geometry);
                rejected += 1;
            }
            Ok(sol) => assert!(sol.identification.contains(&usize::MAX), "{sol:?}"),
        }
    }
    println!(
        "docking nav, -z port, target 35 deg off the cone axis: {rejected}/24 tilt directions rejected"
    );
    assert!(rejected >= 20, "{rejected}/24");
}

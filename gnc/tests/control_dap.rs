//! Pure-law tests of the coast DAP, the translation law, jet selection on the orbiter's jet
//! table and the three-axis fixed-engine TVC autopilot, on a rigid-body model integrated
//! here (no simulator).

#[path = "control_fixture.rs"]
mod fixture;

use fixture::{RigidBody, orbiter_jets, orbiter_mass_properties, orbiter_selector};
use gnc::attitude::memo::{AxisCost, Ordering, PointingKind, plan_pointing};
use gnc::attitude::quat::{attitude_error_body, q_eci_to_lvlh};
use gnc::control::coast_dap::{CoastDap, CoastDapConfig, DapInput, DapMode};
use gnc::control::jet_select::{AxisFiring, JetGroup, JetSelectConfig, JetSelector, JetTable};
use gnc::control::phase_plane::{FixedTvcAutopilot, PhasePlaneConstants};
use gnc::control::translation::{AcpsDeltaV, TranslationConfig, translation_command_for};
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};

fn input(t: f64, b: &RigidBody) -> DapInput {
    DapInput {
        t_s: t,
        q_eci_to_body: b.q_eci_to_body,
        omega_body: b.omega_body,
        r_eci: Vector3::new(6_778_137.0, 0.0, 0.0),
        v_eci: Vector3::new(0.0, 7668.6, 0.0),
        translation: [AxisFiring::OFF; 3],
    }
}

/// A vector in degrees, printed on one line.
fn deg(v: &Vector3<f64>) -> String {
    format!(
        "[{:.4}, {:.4}, {:.4}]",
        v.x.to_degrees(),
        v.y.to_degrees(),
        v.z.to_degrees()
    )
}

fn line(v: &Vector3<f64>) -> String {
    format!("[{:.3e}, {:.3e}, {:.3e}]", v.x, v.y, v.z)
}

#[test]
fn control_orbiter_jet_selection_covers_primary_axes() {
    let sel = orbiter_selector();
    let missing = sel.missing(JetGroup::Primary);
    println!("primary: missing {missing:?}");
    for k in 0..3 {
        for u in [-1i8, 1] {
            let set = sel.rotation_set(JetGroup::Primary, k, u);
            let names: Vec<_> = set
                .jets
                .iter()
                .map(|&j| orbiter_jets().jets[j].name.clone())
                .collect();
            println!(
                "rot axis {k} {u:+}: {names:?} alpha {:.2e} rad/s^2 (coupling {:.2})",
                set.angular_accel[k],
                {
                    let mut o = set.angular_accel;
                    o[k] = 0.0;
                    o.norm() / set.angular_accel[k].abs().max(1e-30)
                }
            );
        }
    }
    for k in 0..3 {
        for u in [-1i8, 1] {
            let set = sel.translation_set(JetGroup::Primary, k, u);
            let names: Vec<_> = set
                .jets
                .iter()
                .map(|&j| orbiter_jets().jets[j].name.clone())
                .collect();
            println!(
                "trans axis {k} {u:+}: {names:?} a {:.2e} m/s^2, alpha {:.1e}",
                set.linear_accel[k],
                set.angular_accel.norm()
            );
        }
    }
    assert!(missing.is_empty());
    println!("vernier: missing {:?}", sel.missing(JetGroup::Vernier));
}

/// Fly the DAP on the rigid body for `t_end` s, calling `each` every cycle; with `orbit` the
/// navigated r, v follow a circular orbit (for LVLH hold).
fn fly(
    dap: &mut CoastDap,
    table: &JetTable,
    body: &mut RigidBody,
    t_end: f64,
    mut each: impl FnMut(f64, &RigidBody, &gnc::control::coast_dap::DapOutput),
    orbit: bool,
) {
    let dt = dap.config().cycle_s;
    let n = (t_end / dt).round() as usize;
    let mu: f64 = 3.986_004_418e14;
    let r0 = 6_778_137.0;
    let n_orb = (mu / (r0 * r0 * r0)).sqrt();
    for k in 0..n {
        let t = k as f64 * dt;
        let mut inp = input(t, body);
        if orbit {
            let (s, c) = (n_orb * t).sin_cos();
            inp.r_eci = Vector3::new(c, s, 0.0) * r0;
            inp.v_eci = Vector3::new(-s, c, 0.0) * (r0 * n_orb);
        }
        let out = dap.update(&inp);
        each(t, body, &out);
        body.fly(table, &out.jets, dt, &Vector3::zeros());
    }
}

/// Fly a `Maneuver` from `q0` (at rest) to `target` for 400 s: the body at the end, the
/// largest body rate and the time the DAP first reports the slew done (after 10 s).
fn fly_slew(
    dap: &mut CoastDap,
    table: &JetTable,
    q0: UnitQuaternion<f64>,
    target: UnitQuaternion<f64>,
) -> (RigidBody, f64, Option<f64>) {
    let mut body = RigidBody::orbiter(q0, Vector3::zeros());
    dap.set_mode(DapMode::Maneuver {
        waypoints: vec![target],
    });
    let mut max_w: f64 = 0.0;
    let mut done_at = None;
    fly(
        dap,
        table,
        &mut body,
        400.0,
        |t, b, out| {
            max_w = max_w.max(b.omega_body.norm());
            if done_at.is_none() && t > 10.0 && !out.maneuvering {
                done_at = Some(t);
            }
        },
        false,
    );
    (body, max_w, done_at)
}

#[test]
fn control_dap_attitude_hold_within_deadband() {
    let table = orbiter_jets();
    let mut dap = CoastDap::new(CoastDapConfig::primary(), orbiter_selector()).unwrap();
    let target = UnitQuaternion::from_euler_angles(0.2, -0.4, 1.1);
    let offset =
        UnitQuaternion::from_scaled_axis(Vector3::new(0.5, -0.3, 0.4).map(f64::to_radians));
    let mut body = RigidBody::orbiter(
        offset.inverse() * target,
        Vector3::new(0.02, -0.03, 0.01).map(f64::to_radians),
    );
    dap.set_mode(DapMode::AttitudeHold {
        q_eci_to_target: target,
    });
    let db = dap.config().attitude_deadband_rad;
    let mut max_e = Vector3::<f64>::zeros();
    let mut firings = 0usize;
    fly(
        &mut dap,
        &table,
        &mut body,
        1200.0,
        |t, b, out| {
            if t > 60.0 {
                let e = attitude_error_body(&b.q_eci_to_body, &target);
                max_e = max_e.zip_map(&e, |m, x| m.max(x.abs()));
            }
            firings += usize::from(!out.jets.is_empty());
        },
        false,
    );
    let fuel_s: f64 = body.jet_time.iter().sum();
    println!(
        "attitude hold: max |e| after 60 s = {} deg (deadband {:.2}); {firings} firing cycles, {fuel_s:.1} jet-s in 1200 s",
        deg(&max_e),
        db.x.to_degrees()
    );
    for k in 0..3 {
        assert!(max_e[k] <= db[k], "axis {k}: {} > {}", max_e[k], db[k]);
    }
}

#[test]
fn control_dap_maneuver_90_deg_within_rate_limit() {
    let table = orbiter_jets();
    let cfg = CoastDapConfig::primary();
    let mut dap = CoastDap::new(cfg, orbiter_selector()).unwrap();
    let q0 = UnitQuaternion::from_euler_angles(0.1, 0.2, -0.3);
    let axis = Vector3::new(1.0, -2.0, 1.5).normalize();
    let turn = UnitQuaternion::from_scaled_axis(axis * 90f64.to_radians());
    let target = turn.inverse() * q0;
    let (body, max_w, done_at) = fly_slew(&mut dap, &table, q0, target);
    let e = attitude_error_body(&body.q_eci_to_body, &target);
    let limit = cfg.maneuver_rate_rad_s + cfg.rate_deadband_rad_s.max();
    println!(
        "90 deg maneuver: done at {:?} s (profile 180 s + ramps), max |omega| {} deg/s (maneuver rate {:.2} + rate limit {:.2}), final error {} deg",
        done_at,
        max_w.to_degrees(),
        cfg.maneuver_rate_rad_s.to_degrees(),
        cfg.rate_deadband_rad_s.max().to_degrees(),
        deg(&e)
    );
    let done = done_at.expect("maneuver completes");
    assert!(done < 90.0 / 0.5 + 60.0, "{done}");
    assert!(
        max_w <= limit,
        "{} > {}",
        max_w.to_degrees(),
        limit.to_degrees()
    );
    for k in 0..3 {
        assert!(e[k].abs() <= cfg.attitude_deadband_rad[k]);
    }
}

#[test]
fn control_dap_lvlh_hold_tracks_orbital_rate() {
    let table = orbiter_jets();
    let mut dap = CoastDap::new(CoastDapConfig::primary(), orbiter_selector()).unwrap();
    // Body x along the velocity (LVLH y), body z to nadir (-LVLH x): rows = body axes in LVLH.
    let m = Matrix3::new(0.0, 1.0, 0.0, 0.0, 0.0, -1.0, -1.0, 0.0, 0.0);
    let q_lvlh_to_body = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(m));
    let r0 = Vector3::new(6_778_137.0, 0.0, 0.0);
    let v0 = Vector3::new(0.0, 7668.6, 0.0);
    let q_start = q_lvlh_to_body * q_eci_to_lvlh(&r0, &v0);
    let mut body = RigidBody::orbiter(q_start, Vector3::zeros());
    dap.set_mode(DapMode::LvlhHold { q_lvlh_to_body });
    let db = dap.config().attitude_deadband_rad;
    let mut max_e = Vector3::<f64>::zeros();
    let mut mean_pitch_rate = (0.0, 0usize);
    fly(
        &mut dap,
        &table,
        &mut body,
        6000.0,
        |t, b, out| {
            if t > 300.0 {
                max_e = max_e.zip_map(&out.att_err_body, |m, x| m.max(x.abs()));
                mean_pitch_rate.0 += b.omega_body.y;
                mean_pitch_rate.1 += 1;
            }
        },
        true,
    );
    let n_orb = (3.986_004_418e14f64 / 6_778_137.0f64.powi(3)).sqrt();
    let w = mean_pitch_rate.0 / mean_pitch_rate.1 as f64;
    println!(
        "LVLH hold: max |e| {} deg, mean pitch rate {:.5} deg/s (orbital rate {:.5})",
        deg(&max_e),
        w.to_degrees(),
        n_orb.to_degrees()
    );
    for k in 0..3 {
        assert!(max_e[k] <= db[k]);
    }
    // Body y = -orbit normal: the body pitches at -n about y... i.e. |w| = n.
    assert!((w.abs() - n_orb).abs() < 0.02 * n_orb, "{w} {n_orb}");
}

#[test]
fn control_dap_vernier_hold() {
    // The reduced vernier set of orbiter.toml has no positive-pitch authority (all verniers
    // idealised to +-y and aft +z); the real forward verniers are canted. Here F5L/F5R are
    // canted 20 deg so that they also push the nose up (a test assumption, reported).
    let mut table = orbiter_jets();
    for j in &mut table.jets {
        if j.name == "F5L" || j.name == "F5R" {
            let y = j.direction_body.y.signum();
            j.direction_body =
                Vector3::new(0.0, y * 20f64.to_radians().cos(), -20f64.to_radians().sin());
        }
    }
    let (m, cg, i) = orbiter_mass_properties();
    let sel_plain = orbiter_selector();
    println!(
        "vernier commands missing in orbiter.toml's set: {:?}",
        sel_plain.missing(JetGroup::Vernier)
    );
    let sel = JetSelector::new(&table, m, &cg, &i, &JetSelectConfig::default()).unwrap();
    println!(
        "with canted forward verniers: missing {:?}",
        sel.missing(JetGroup::Vernier)
    );
    let cfg = CoastDapConfig::vernier();
    let mut dap = CoastDap::new(cfg, sel).unwrap();
    let target = UnitQuaternion::from_euler_angles(-0.3, 0.1, 2.0);
    let offset =
        UnitQuaternion::from_scaled_axis(Vector3::new(0.2, 0.3, -0.25).map(f64::to_radians));
    let mut body = RigidBody::orbiter(
        offset.inverse() * target,
        Vector3::new(0.003, -0.002, 0.004).map(f64::to_radians),
    );
    dap.set_mode(DapMode::AttitudeHold {
        q_eci_to_target: target,
    });
    let mut max_e = Vector3::<f64>::zeros();
    fly(
        &mut dap,
        &table,
        &mut body,
        2400.0,
        |t, b, _| {
            if t > 600.0 {
                let e = attitude_error_body(&b.q_eci_to_body, &target);
                max_e = max_e.zip_map(&e, |m, x| m.max(x.abs()));
            }
        },
        false,
    );
    let primary: f64 = body.jet_time[..14].iter().sum();
    let vernier: f64 = body.jet_time[14..].iter().sum();
    println!(
        "vernier hold: max |e| after 600 s {} deg (deadband 0.5); jet-s primary {primary}, vernier {vernier:.1}",
        deg(&max_e)
    );
    assert_eq!(primary, 0.0);
    for k in 0..3 {
        assert!(max_e[k] <= cfg.attitude_deadband_rad[k]);
    }
}

#[test]
fn control_translation_delta_v_with_attitude_hold() {
    let table = orbiter_jets();
    let sel = orbiter_selector();
    let cfg = CoastDapConfig::primary();
    let mut dap = CoastDap::new(cfg, sel.clone()).unwrap();
    let target = UnitQuaternion::from_euler_angles(0.0, 0.3, 0.5);
    let mut body = RigidBody::orbiter(target, Vector3::zeros());
    dap.set_mode(DapMode::AttitudeHold {
        q_eci_to_target: target,
    });
    let tcfg = TranslationConfig::default();
    let dv_body = Vector3::new(0.5, -0.2, 0.15);
    let mut burn = AcpsDeltaV::new(target.inverse() * dv_body);
    let mut max_e = Vector3::<f64>::zeros();
    let dt = cfg.cycle_s;
    let mut t = 0.0;
    let mut done_at = None;
    while t < 900.0 {
        let mut inp = input(t, &body);
        inp.translation = translation_command_for(
            &sel,
            JetGroup::Primary,
            &burn.remaining_body(&body.q_eci_to_body),
            0.08,
            dt,
            &tcfg,
        );
        let out = dap.update(&inp);
        let v_before = body.v_eci;
        body.fly(&table, &out.jets, dt, &Vector3::zeros());
        burn.add_sensed(&(body.v_eci - v_before));
        max_e = max_e.zip_map(
            &attitude_error_body(&body.q_eci_to_body, &target),
            |m, x| m.max(x.abs()),
        );
        t += dt;
        if burn.done(&body.q_eci_to_body, &tcfg) && inp.translation.iter().all(|f| f.u == 0) {
            done_at = Some(t);
            break;
        }
    }
    let rem = burn.remaining_body(&body.q_eci_to_body);
    println!(
        "ACPS delta-v {} m/s: done at {done_at:?} s, remaining {} m/s, max |e| {} deg",
        line(&dv_body),
        line(&rem),
        deg(&max_e)
    );
    assert!(done_at.is_some());
    assert!(rem.amax() <= tcfg.deadband_m_s);
    for k in 0..3 {
        assert!(max_e[k] <= cfg.attitude_deadband_rad[k]);
    }
}

#[test]
fn control_dap_memo_sensor_pointing() {
    // Point the body -z axis (out of the payload bay, the docking axis) at a target with
    // the memo's roll-pitch where it is cheaper than the eigenaxis slew: the orbiter's roll is
    // cheap (I_xx is 1/8 of I_yy).
    let table = orbiter_jets();
    let sel = orbiter_selector();
    let g = JetGroup::Primary;
    // Cost per rad ~ jets used / on-axis acceleration (propellant for a rate change).
    let cost = AxisCost {
        per_rad: [0usize, 1, 2]
            .map(|k| sel.rotation_set(g, k, 1).jets.len() as f64 / sel.control_accel(g, k, 1)),
    };
    let q0 = UnitQuaternion::from_euler_angles(0.3, -0.1, 0.7);
    let sensor = -Vector3::z();
    // A target mostly reached by rolling (the roll jets are the strongest).
    let target_eci = q0.inverse() * Vector3::new(0.15, -0.97, 0.2).normalize();
    let plan = plan_pointing(
        &q0,
        &sensor,
        &target_eci,
        &cost,
        &[Ordering::RollPitch, Ordering::PitchRoll],
    );
    println!(
        "pointing plan: {:?}, cost {:.1} vs eigenaxis {:.1}",
        plan.kind, plan.cost, plan.eigenaxis_cost
    );
    assert!(matches!(plan.kind, PointingKind::TwoStage(_)));
    let cfg = CoastDapConfig::primary();
    let mut dap = CoastDap::new(cfg, sel).unwrap();
    let mut body = RigidBody::orbiter(q0, Vector3::zeros());
    dap.set_mode(DapMode::Maneuver {
        waypoints: plan.waypoints.clone(),
    });
    let mut done_at = None;
    fly(
        &mut dap,
        &table,
        &mut body,
        900.0,
        |t, _, out| {
            if done_at.is_none() && t > 10.0 && !out.maneuvering {
                done_at = Some(t);
            }
        },
        false,
    );
    let pointing = (body.q_eci_to_body.inverse() * sensor).angle(&target_eci);
    println!(
        "memo pointing: done at {done_at:?} s, final sensor error {:.3} deg",
        pointing.to_degrees()
    );
    assert!(done_at.is_some());
    assert!(pointing <= 3f64.sqrt() * cfg.attitude_deadband_rad.max());
    assert_eq!(dap.waypoint(), plan.waypoints.len() - 1);
}

#[test]
fn control_fixed_tvc_three_axis_against_oms_offset() {
    // 9.7.4.1 on all three axes of the orbiter, primary ACPS jets, against a constant OMS
    // thrust-offset torque (about 0.15 V in pitch), from a 0.5 deg initial error.
    let table = orbiter_jets();
    let sel = orbiter_selector();
    let v = sel.control_accel_min(JetGroup::Primary);
    let c = PhasePlaneConstants {
        min_impulse_s: 0.08, // the Shuttle primaries' minimum on-time exceeds Table I's 0.05 s
        ..Default::default()
    };
    let mut ap = FixedTvcAutopilot::new(c, v);
    let (_, _, inertia) = orbiter_mass_properties();
    let dist_accel = Vector3::new(0.05 * v.x, 0.15 * v.y, -0.08 * v.z);
    let disturbance = inertia * dist_accel;
    let target = UnitQuaternion::identity();
    let mut body = RigidBody::orbiter(
        UnitQuaternion::from_scaled_axis(Vector3::new(0.5, -0.5, 0.5).map(f64::to_radians)),
        Vector3::zeros(),
    );
    let ts = c.sample_period_s;
    let mut integral = Vector3::<f64>::zeros();
    let mut max_e = Vector3::<f64>::zeros();
    let mut time = 0.0;
    for k in 0..12_000 {
        let e = attitude_error_body(&body.q_eci_to_body, &target);
        let f = ap.update(&e, &body.omega_body);
        let cmds = sel.combine(JetGroup::Primary, &f, &[AxisFiring::OFF; 3], ts);
        body.fly(&table, &cmds, ts, &disturbance);
        if k > 1200 {
            integral += e * ts;
            time += ts;
            max_e = max_e.zip_map(&e, |m, x| m.max(x.abs()));
        }
    }
    let mean = integral / time;
    println!(
        "fixed TVC 3-axis: V = {} rad/s^2; max |e| {} deg; mean e {} deg; R2 V = {} deg; D est {} (true {})",
        line(&v),
        deg(&max_e),
        deg(&mean),
        deg(&(v * 0.3)),
        line(&ap.disturbance_accel().component_div(&v)),
        line(&dist_accel.component_div(&v))
    );
    for k in 0..3 {
        assert!(max_e[k] <= 0.35 * v[k], "axis {k}");
        assert!(mean[k].abs() <= 0.03 * v[k], "axis {k}: mean {}", mean[k]);
    }
}

#[test]
fn control_dap_inertial_rate_hold() {
    // Rate hold: spin up to 0.3 deg/s in pitch from rest and hold it within the rate limit
    // (0.1 deg/s), attitude ignored.
    let table = orbiter_jets();
    let cfg = CoastDapConfig::primary();
    let mut dap = CoastDap::new(cfg, orbiter_selector()).unwrap();
    let cmd = Vector3::new(0.0, 0.3f64.to_radians(), 0.0);
    dap.set_mode(DapMode::InertialRateHold { omega_body: cmd });
    let mut body = RigidBody::orbiter(UnitQuaternion::identity(), Vector3::zeros());
    let mut max_dev = Vector3::<f64>::zeros();
    fly(
        &mut dap,
        &table,
        &mut body,
        300.0,
        |t, b, _| {
            if t > 30.0 {
                max_dev = max_dev.zip_map(&(b.omega_body - cmd), |m, x| m.max(x.abs()));
            }
        },
        false,
    );
    println!(
        "rate hold: max |omega - cmd| after 30 s {} deg/s (rate limit 0.1)",
        deg(&max_dev)
    );
    for k in 0..3 {
        assert!(max_dev[k] <= cfg.rate_deadband_rad_s[k]);
    }
}

/// `set_deadbands` replaces the attitude and rate deadbands of every axis law (the docking
/// coast's tight rate hold) and keeps the rest; a negative deadband is rejected and leaves the
/// DAP as it was.
#[test]
fn regress_dap_set_deadbands_rebuilds_the_axis_laws() {
    let mut dap = CoastDap::new(CoastDapConfig::primary(), orbiter_selector()).unwrap();
    let before = dap.axis_laws()[0];
    let rate = 0.02f64.to_radians();
    dap.set_deadbands(Vector3::repeat(0.02), Vector3::repeat(rate))
        .unwrap();
    for law in dap.axis_laws() {
        assert_eq!((law.deadband_rad, law.rate_limit_rad_s), (0.02, rate));
        assert!((law.drift_rate_rad_s - dap.config().drift_rate_fraction * rate).abs() < 1e-15);
    }
    assert_eq!(dap.axis_laws()[0].accel_pos, before.accel_pos);
    assert_eq!(dap.config().cycle_s, CoastDapConfig::primary().cycle_s);
    let cfg = *dap.config();
    assert!(
        dap.set_deadbands(Vector3::repeat(0.02), Vector3::new(rate, -1.0, rate))
            .is_err()
    );
    assert_eq!(*dap.config(), cfg);
}

/// `set_maneuver_rate` (the radar pointing's slower re-pointing): the next slew keeps under
/// the new rate plus the rate deadband and takes correspondingly longer; a rate that is not
/// positive is refused and leaves the configuration as it was.
#[test]
fn control_dap_set_maneuver_rate_slows_the_next_slew() {
    let table = orbiter_jets();
    let cfg = CoastDapConfig::primary();
    let mut dap = CoastDap::new(cfg, orbiter_selector()).unwrap();
    assert!(dap.set_maneuver_rate(0.0).is_err());
    assert!(dap.set_maneuver_rate(f64::NAN).is_err());
    assert_eq!(dap.config().maneuver_rate_rad_s, cfg.maneuver_rate_rad_s);
    let slow = 0.2f64.to_radians();
    dap.set_maneuver_rate(slow).unwrap();
    let q0 = UnitQuaternion::from_euler_angles(0.1, 0.2, -0.3);
    let turn = UnitQuaternion::from_scaled_axis(Vector3::new(0.0, 0.0, 1.0) * 30f64.to_radians());
    let target = turn.inverse() * q0;
    let (_, max_w, done_at) = fly_slew(&mut dap, &table, q0, target);
    let limit = slow + cfg.rate_deadband_rad_s.max();
    println!(
        "30 deg slew at 0.2 deg/s: done at {done_at:?} s, max |omega| {:.3} deg/s",
        max_w.to_degrees()
    );
    assert!(
        max_w <= limit,
        "{} > {}",
        max_w.to_degrees(),
        limit.to_degrees()
    );
    // 30 deg at 0.2 deg/s: 150 s of profile, more than the 60 s at the primary 0.5 deg/s.
    assert!(done_at.expect("slew completes") > 140.0);
}

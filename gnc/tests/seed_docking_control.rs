//! Seed figures of 9.10.2 Automatic Docking Control Law (part3 digest 7.7-7.10, 11 item 5-6)
//! reproduced, and closed-loop runs of the law on a rigid-body double integrator (orbital
//! mechanics neglected, as the seed does, 7.5).

use gnc::GncError;
use gnc::control::jet_select::AxisFiring;
use gnc::docking_control::frames::PortFrame;
use gnc::docking_control::phase_plane::{
    Region, TimeFuelAxis, braking_distance, coast_boundary_distance, coast_boundary_speed,
    coast_fraction, dv_of_firing, firing_for_dv, k_for_closure_time,
};
use gnc::docking_control::phase2::{ContactLimits, contact_report, range_decision};
use gnc::docking_control::{
    DockingCommand, DockingControlConfig, DockingLaw, DockingLawInput, DockingPhase, JetAuthority,
    RelativeGeometry,
};
use nalgebra::{Matrix3, UnitQuaternion, Vector3};

const FT: f64 = 0.3048;

// ---------------------------------------------------------------------------------------
// Design equations (7.6, 7.7, 7.8; digest 11 item 5)
// ---------------------------------------------------------------------------------------

#[test]
fn seed_k_values_of_the_design_equation() {
    let a = 0.2 * FT;
    // (case, X0, |X0'| away, a, T, printed K, printed K/(K+4))
    let cases = [
        ("phase 1 range", 1500.0, 0.0, a, 300.0, 1.0, Some(0.2)),
        ("phase 1 lateral", 150.0, 3.0, a, 300.0, 0.594, Some(0.129)),
        ("phase 2 range", 150.0, 0.25, a, 180.0, 0.2734, Some(0.0640)),
        ("Z_cg", 10.0, 0.25, a, 75.0, 0.2265, None),
        ("Z_p", 11.0, 1.2, 1.0 * FT, 180.0, 0.0575, Some(0.0142)),
    ];
    for (name, x0, v0, acc, t, k_printed, frac_printed) in cases {
        let k = k_for_closure_time(x0 * FT, v0 * FT, acc, t).unwrap();
        // Printed to 3-4 significant figures.
        assert!(
            (k - k_printed).abs() < 5e-4 * k_printed.max(1.0),
            "{name}: K = {k}, printed {k_printed}"
        );
        if let Some(f) = frac_printed {
            assert!(
                (coast_fraction(k) - f).abs() < 6e-4,
                "{name}: K/(K+4) = {}",
                coast_fraction(k)
            );
        }
    }
    // The digest's fix: K/(K+4) of the Phase 1 range law is 0.2 (printed "0.02").
    assert!((coast_fraction(1.0) - 0.2).abs() < 1e-15);
    // Z_cg deadband l sin(gamma) = 2.5 ft at gamma = 2 deg with l = 71.6 ft (7.8).
    let mut cfg = DockingControlConfig::seed(PortFrame::seed_body_x(71.6 * FT));
    let db_default = cfg.phase2.cg_axis(71.6 * FT).unwrap().deadband_m / FT;
    cfg.phase2.cg_deadband_reserve_m = 0.0;
    let db = cfg.phase2.cg_axis(71.6 * FT).unwrap().deadband_m / FT;
    assert!((db - 2.5).abs() < 0.005, "Z_cg deadband {db} ft");
    // The default keeps the 1 ft probe deadband out of the misalignment budget [RECON].
    assert!((db_default - 1.5).abs() < 0.005, "{db_default}");
    // The configuration carries the seed's K values.
    assert_eq!(cfg.phase1.range.k, 1.0);
    assert_eq!(cfg.phase1.lateral.k, 0.594);
    assert_eq!(cfg.phase2.range_k, 0.2734);
    assert_eq!(cfg.phase2.cg_k, 0.594);
    assert_eq!(cfg.phase2.probe.k, 0.0575);
}

#[test]
fn seed_phase2_maximum_closing_rate_is_1_96_ft_s() {
    // sqrt(2 * 0.2 * 0.064 * 150) = 1.96 ft/s: "maximum closing rate < 2 ft/s" (7.8).
    let v = coast_boundary_speed(150.0 * FT, 0.2 * FT, 0.2734) / FT;
    assert!((v - 1.96).abs() < 0.005, "{v}");
    assert!(v < 2.0);
}

#[test]
fn seed_switch_curve_properties() {
    let a = 0.2 * FT;
    for v in [0.05, 0.3, 2.0, 10.0] {
        let v = v * FT;
        // f2 = ((K+4)/K) f1, always outside f1, and f2 -> f1 as K -> infinity (7.6).
        let f1 = braking_distance(v, a);
        for k in [0.0575, 0.2734, 0.594, 1.0] {
            let f2 = coast_boundary_distance(v, a, k);
            assert!((f2 / f1 - (k + 4.0) / k).abs() < 1e-12);
            assert!(f2 > f1);
        }
        let f_inf = coast_boundary_distance(v, a, 1e12);
        assert!((f_inf - f1).abs() < 1e-9 * f1);
        // Larger K: a narrower coast zone (less time, more fuel).
        assert!(coast_boundary_distance(v, a, 2.0) < coast_boundary_distance(v, a, 1.0));
    }
    // Symmetry: the law is odd in (x, x').
    let ax = DockingControlConfig::seed(PortFrame::seed_body_x(71.6 * FT))
        .phase1
        .range;
    for (x, v) in [(400.0, -3.0), (30.0, 1.0), (300.0, -9.0)] {
        let (r1, d1, _) = ax.decide(x * FT, v * FT, a, false);
        let (r2, d2, _) = ax.decide(-x * FT, -v * FT, a, false);
        assert_eq!(r1, r2);
        assert_eq!(d1, -d2);
    }
}

// ---------------------------------------------------------------------------------------
// One-axis runs of the phase-plane laws (7.7, 7.8; digest 11 item 6)
// ---------------------------------------------------------------------------------------

/// Fly one axis of the time-fuel law on an exact double integrator; returns the time at which
/// the state first stays inside the deadband with a rate within `rate_tol` and the peak speed.
fn fly_axis(ax: &TimeFuelAxis, a: f64, x0: f64, v0: f64, rate_tol: f64, t_max: f64) -> (f64, f64) {
    let dt = 1.0;
    let (mut x, mut v, mut t) = (x0, v0, 0.0);
    let mut inside = false;
    let mut vmax: f64 = 0.0;
    let mut settled: Option<f64> = None;
    while t < t_max {
        let (_, dv, ins) = ax.decide(x, v, a, inside);
        inside = ins;
        let f = firing_for_dv(dv, a, 0.04, dt);
        let u = f64::from(f.u) * a;
        // thrust for on_time, then coast
        x += v * f.on_time_s + 0.5 * u * f.on_time_s.powi(2);
        v += u * f.on_time_s;
        x += v * (dt - f.on_time_s);
        t += dt;
        vmax = vmax.max(v.abs());
        let ok = x.abs() <= ax.deadband_m && v.abs() <= rate_tol;
        match (ok, settled) {
            (true, None) => settled = Some(t),
            (false, Some(_)) if x.abs() > 2.0 * ax.deadband_m => settled = None,
            _ => {}
        }
    }
    (settled.unwrap_or(f64::INFINITY), vmax)
}

#[test]
fn seed_phase1_range_from_1500_ft_at_rest_within_300_s() {
    let cfg = DockingControlConfig::seed(PortFrame::seed_body_x(71.6 * FT));
    let a = 0.2 * FT;
    // Worst case of 7.7: X0 = 1500 ft from the station point, at rest.
    let (t, vmax) = fly_axis(&cfg.phase1.range, a, 1500.0 * FT, 0.0, 0.5 * FT, 600.0);
    // Derived profile (digest 7.7): about 10 ft/s peak, about 200 s in all, <= 300 s.
    assert!(t <= 300.0, "settled at {t} s");
    assert!((vmax / FT - 10.0).abs() < 0.5, "peak {} ft/s", vmax / FT);
    assert!(t > 150.0 && t < 260.0, "{t}");
}

#[test]
fn seed_phase1_lateral_150_ft_3_ft_s_outward_within_300_s() {
    let cfg = DockingControlConfig::seed(PortFrame::seed_body_x(71.6 * FT));
    let (t, _) = fly_axis(
        &cfg.phase1.lateral,
        0.2 * FT,
        150.0 * FT,
        3.0 * FT,
        0.5 * FT,
        600.0,
    );
    assert!(t <= 300.0, "settled at {t} s");
}

#[test]
fn seed_phase2_range_reaches_the_zone_in_3_min_and_coasts_in() {
    let cfg = DockingControlConfig::seed(PortFrame::seed_body_x(71.6 * FT)).phase2;
    let a = 0.2 * FT;
    let dt = 1.0;
    // Worst case: X0 = 150 ft, 0.25 ft/s away from the target.
    let (mut x, mut v, mut t) = (150.0 * FT, 0.25 * FT, 0.0);
    let mut t_zone = None;
    let mut vmax: f64 = 0.0;
    while x > 0.0 && t < 1000.0 {
        let (_, dv) = range_decision(x, v, v, a, &cfg);
        let f = firing_for_dv(dv, a, 0.04, dt);
        let u = f64::from(f.u) * a;
        let t_on = f.on_time_s;
        x += v * t_on + 0.5 * u * t_on * t_on;
        v += u * t_on;
        x += v * (dt - t_on);
        t += dt;
        vmax = vmax.max(-v);
        if t_zone.is_none() && x <= cfg.coast_distance_m + cfg.zone_margin_m {
            t_zone = Some(t);
        }
        if let Some(tz) = t_zone
            && t > tz + 1.0
        {
            // In the zone: closing rate held in the band (after the first cycle).
            assert!(
                -v >= 0.05 * FT - 1e-9 && -v <= 0.1 * FT + 1e-9,
                "{} ft/s",
                -v / FT
            );
        }
    }
    let tz = t_zone.unwrap();
    assert!(tz <= 180.0, "zone reached at {tz} s");
    assert!(vmax < 2.0 * FT, "max closing {} ft/s", vmax / FT);
    // The last 5 ft take at most 100 s.
    assert!(t - tz <= 100.0 + 2.0 * dt, "coast {} s", t - tz);
}

// ---------------------------------------------------------------------------------------
// Closed loop: rigid body, TCS inertial (7.5), perfect docking navigation
// ---------------------------------------------------------------------------------------

struct Vehicle {
    port: PortFrame,
    r_cg_body_m: Vector3<f64>,
    authority: JetAuthority,
}

struct Truth {
    r_cg_t: Vector3<f64>,
    v_cg_t: Vector3<f64>,
    q_body_to_t: UnitQuaternion<f64>,
    w_body: Vector3<f64>,
}

impl Truth {
    /// Docking navigation's outputs without error (9.10.1: r_S, d r_S/dt in body axes, M).
    fn nav(&self, veh: &Vehicle) -> (Vector3<f64>, Vector3<f64>, Matrix3<f64>) {
        let m = *self.q_body_to_t.to_rotation_matrix().matrix();
        let lever_b = veh.port.r_port_body_m - veh.r_cg_body_m;
        let p_t = self.r_cg_t + m * lever_b;
        let v_p_t = self.v_cg_t + m * self.w_body.cross(&lever_b);
        let r_s = -(m.transpose() * p_t);
        let v_s = -self.w_body.cross(&r_s) - m.transpose() * v_p_t;
        (r_s, v_s, m)
    }

    fn geometry(&self, veh: &Vehicle) -> RelativeGeometry {
        let (r_s, v_s, m) = self.nav(veh);
        RelativeGeometry::new(&veh.port, &r_s, &v_s, &m, &self.w_body, &veh.r_cg_body_m).unwrap()
    }

    /// Integrate one cycle with the firings (from cycle start), sub-steps of <= 5 ms.
    fn fly(&mut self, veh: &Vehicle, cmd: &DockingCommand, dt: f64) {
        let r_pb = veh.port.r_port_to_body();
        let n = (dt / 0.005).ceil() as usize;
        let h = dt / n as f64;
        for i in 0..n {
            let (t0, t1) = (i as f64 * h, (i + 1) as f64 * h);
            let frac = |f: &AxisFiring| ((f.on_time_s.min(t1) - t0).max(0.0)) / h;
            let a_port = Vector3::from_fn(|k, _| {
                frac(&cmd.translation_port[k])
                    * dv_of_firing(
                        &AxisFiring {
                            u: cmd.translation_port[k].u,
                            on_time_s: 1.0,
                        },
                        veh.authority.translation_mps2[k],
                    )
            });
            let al_port = Vector3::from_fn(|k, _| {
                frac(&cmd.rotation_port[k])
                    * dv_of_firing(
                        &AxisFiring {
                            u: cmd.rotation_port[k].u,
                            on_time_s: 1.0,
                        },
                        veh.authority.rotation_radps2[k],
                    )
            });
            let m = self.q_body_to_t.to_rotation_matrix();
            let acc_t = m * (r_pb * a_port);
            self.r_cg_t += self.v_cg_t * h + 0.5 * acc_t * h * h;
            self.v_cg_t += acc_t * h;
            let w0 = self.w_body;
            self.w_body += r_pb * al_port * h;
            let w_mid = 0.5 * (w0 + self.w_body);
            self.q_body_to_t *= UnitQuaternion::from_scaled_axis(w_mid * h);
        }
    }
}

#[derive(Debug)]
struct RunResult {
    t_station_s: f64,
    station_lateral_m: f64,
    station_rate_mps: f64,
    t_final_s: f64,
    t_zone_s: Option<f64>,
    max_closing_phase2_mps: f64,
    settled_before_zone_s: Option<f64>,
    t_contact_s: f64,
    contact: gnc::docking_control::phase2::ContactReport,
    dv_total_mps: f64,
}

fn run(
    veh: &Vehicle,
    cfg: DockingControlConfig,
    mut truth: Truth,
    cycle_s: f64,
    t_end: f64,
) -> RunResult {
    let mut law = DockingLaw::new(cfg).unwrap();
    let mut t = 0.0;
    let mut res = RunResult {
        t_station_s: f64::NAN,
        station_lateral_m: f64::NAN,
        station_rate_mps: f64::NAN,
        t_final_s: f64::NAN,
        t_zone_s: None,
        max_closing_phase2_mps: 0.0,
        settled_before_zone_s: None,
        t_contact_s: f64::NAN,
        contact: contact_report(&truth.geometry(veh), &ContactLimits::default()).unwrap(),
        dv_total_mps: 0.0,
    };
    let mut settled_since: Option<f64> = None;
    let zone = cfg.phase2.coast_distance_m + cfg.phase2.zone_margin_m;
    while t < t_end {
        let (r_s, v_s, m) = truth.nav(veh);
        let input = DockingLawInput {
            t_s: t,
            cycle_s,
            r_hatch_body_m: r_s,
            v_hatch_body_mps: v_s,
            m_body_to_target: m,
            omega_body_radps: truth.w_body,
            r_cg_body_m: veh.r_cg_body_m,
            authority: veh.authority,
            proceed_to_contact: true,
            omega_target_body_radps: Vector3::zeros(),
            tidal_accel_body_mps2: Vector3::zeros(),
        };
        let cmd = law.update(&input).unwrap();
        let tel = cmd.telemetry;
        match cmd.phase {
            DockingPhase::StationKeep if res.t_station_s.is_nan() => {
                res.t_station_s = t;
                res.station_lateral_m = tel.phase1.e_lcs_m.y.abs().max(tel.phase1.e_lcs_m.z.abs());
                res.station_rate_mps = tel.phase1.v_lcs_mps.abs().max();
            }
            DockingPhase::Final => {
                if res.t_final_s.is_nan() {
                    res.t_final_s = t;
                }
                let st = tel.phase2;
                res.max_closing_phase2_mps = res.max_closing_phase2_mps.max(-st.range_rate_mps);
                let cg_db = cfg.phase2.cg_axis(st.lever_axial_m).unwrap().deadband_m;
                let settled = (0..2).all(|j| {
                    st.cg_m[j].abs() <= cg_db && st.probe_m[j].abs() <= cfg.phase2.probe.deadband_m
                });
                if res.t_zone_s.is_none() {
                    settled_since = match (settled, settled_since) {
                        (true, None) => Some(t),
                        (true, s) => s,
                        (false, _) => None,
                    };
                    if st.range_m <= zone {
                        res.t_zone_s = Some(t);
                        res.settled_before_zone_s = settled_since.map(|s| t - s);
                    }
                }
            }
            DockingPhase::Contact => {
                res.t_contact_s = t;
                res.contact =
                    contact_report(&truth.geometry(veh), &ContactLimits::default()).unwrap();
                return res;
            }
            _ => {}
        }
        res.dv_total_mps += cmd.dv_body_mps.abs().sum();
        truth.fly(veh, &cmd, cycle_s);
        t += cycle_s;
    }
    res
}

fn assert_seed_contact(r: &RunResult) {
    let c = &r.contact;
    eprintln!("{r:#?}");
    // Phase 1: the 150 ft station within 300 s, lateral <= 10 ft, rates <= 0.5 ft/s (7.1).
    assert!(r.t_station_s <= 300.0, "station at {} s", r.t_station_s);
    assert!(r.station_lateral_m <= 10.0 * FT);
    assert!(r.station_rate_mps <= 0.5 * FT);
    // Phase 2: the rate-limiting zone within 3 min, max closing < 2 ft/s (7.8).
    let tz = r.t_zone_s.expect("zone reached");
    assert!(
        tz - r.t_final_s <= 180.0,
        "zone {} s after Phase 2 start",
        tz - r.t_final_s
    );
    assert!(r.max_closing_phase2_mps < 2.0 * FT);
    // Contact (7.9): 0.05-0.1 ft/s, probe lateral <= 1 ft, pitch/yaw <= 2 deg, roll <= 2 deg.
    assert!(r.t_contact_s.is_finite(), "no contact");
    assert!(
        c.closing_mps >= 0.05 * FT && c.closing_mps <= 0.1 * FT,
        "closing {} ft/s",
        c.closing_mps / FT
    );
    assert!(
        c.lateral_m.iter().all(|l| l.abs() <= FT),
        "lateral {:?} m",
        c.lateral_m
    );
    assert!(
        c.misalignment_rad
            .iter()
            .all(|a| a.abs() <= 2f64.to_radians()),
        "{:?}",
        c.misalignment_rad
    );
    assert!(c.within_limits);
}

/// A start 1500 ft from the target port, 500 ft off the approach axis, at rest, the port
/// axis 8 deg off the line of sight and rolled 10 deg.
fn start(veh: &Vehicle) -> Truth {
    let r_cg_t = Vector3::new(-(1500.0f64.powi(2) - 500.0f64.powi(2)).sqrt(), 0.0, -500.0) * FT;
    // Port axes pointing at the target, then perturbed.
    let los = (-r_cg_t).normalize();
    let z = (Vector3::z() - los * los.z).normalize();
    let c = Matrix3::from_columns(&[los, z.cross(&los), z]);
    let q_port_to_t =
        UnitQuaternion::from_rotation_matrix(&nalgebra::Rotation3::from_matrix_unchecked(c))
            * UnitQuaternion::from_euler_angles(
                10f64.to_radians(),
                6f64.to_radians(),
                -5f64.to_radians(),
            );
    let q_body_to_port = UnitQuaternion::from_rotation_matrix(
        &nalgebra::Rotation3::from_matrix_unchecked(veh.port.r_body_to_port),
    );
    Truth {
        r_cg_t,
        v_cg_t: Vector3::zeros(),
        q_body_to_t: q_port_to_t * q_body_to_port,
        w_body: Vector3::zeros(),
    }
}

#[test]
fn seed_closed_loop_seed_geometry_1500_ft_to_contact() {
    // The seed's vehicle: probe 71.6 ft ahead of the c.g. on body +X; a = 0.2 ft/s^2 on every
    // axis, l u_theta = 1 ft/s^2 (7.9), roll 0.5 deg/s^2 [test estimate].
    let l = 71.6 * FT;
    let veh = Vehicle {
        port: PortFrame::seed_body_x(l),
        r_cg_body_m: Vector3::zeros(),
        authority: JetAuthority {
            translation_mps2: Vector3::repeat(0.2 * FT),
            rotation_radps2: Vector3::new(0.5f64.to_radians(), FT / l, FT / l),
            min_on_time_s: 0.04,
        },
    };
    let r = run(
        &veh,
        DockingControlConfig::seed(veh.port),
        start(&veh),
        0.2,
        1500.0,
    );
    assert_seed_contact(&r);
    // Z_cg and Z_p settle inside their deadbands before the zone, within the 75 s the
    // fastest closure (150 ft at 2 ft/s) leaves them (7.8).
    let before = r.settled_before_zone_s.expect("settled before the zone");
    let settle = r.t_zone_s.unwrap() - before - r.t_final_s;
    assert!(
        settle <= 75.0,
        "lateral settled {settle} s after Phase 2 start"
    );
}

#[test]
fn seed_closed_loop_orbiter_port_on_body_minus_z() {
    // The orbiter (vehicles/orbiter.toml): port axis body -z, up body +x, port at structural
    // (1561, 0, 530) in, c.g. (1710.8, 0.2, 376.7) in: l = 12.8 ft along the port axis and
    // 12.5 ft off it. Authority [test estimate]: 0.2 ft/s^2, 1 deg/s^2 about every axis.
    let inch = 0.0254;
    let body = |x: f64, y: f64, z: f64| Vector3::new(-x, y, -z) * inch;
    let port = PortFrame::new(body(1561.0, 0.0, 530.0), -Vector3::z(), Vector3::x()).unwrap();
    let veh = Vehicle {
        port,
        r_cg_body_m: body(1710.8, 0.2, 376.7),
        authority: JetAuthority {
            translation_mps2: Vector3::repeat(0.2 * FT),
            rotation_radps2: Vector3::repeat(1f64.to_radians()),
            min_on_time_s: 0.04,
        },
    };
    // The 12.8 ft lever arm gives l sin(2 deg) = 0.45 ft: the seed's 1 ft probe deadband
    // would allow 4.5 deg of misalignment on its own, so this vehicle needs a smaller one
    // [test configuration]: probe 0.2 ft (inner 0.05 ft), reserve 0.2 ft (c.g. 0.25 ft),
    // rate deadbands 0.02 ft/s. The probe sits 12.5 ft off the roll axis through the c.g.,
    // so a roll error phi moves it sideways by 12.5 ft * phi, which the yaw law then turns
    // into misalignment: the roll deadband is cut from 2 deg to 0.5 deg.
    let mut cfg = DockingControlConfig::seed(veh.port);
    cfg.phase2.roll.deadband_rad = 0.5f64.to_radians();
    cfg.phase2.probe.deadband_m = 0.2 * FT;
    cfg.phase2.probe.inner_deadband_m = 0.05 * FT;
    cfg.phase2.probe.rate_deadband_mps = 0.02 * FT;
    cfg.phase2.cg_deadband_reserve_m = 0.2 * FT;
    cfg.phase2.cg_rate_deadband_mps = 0.02 * FT;
    let r = run(&veh, cfg, start(&veh), 0.2, 1500.0);
    assert_seed_contact(&r);
}

#[test]
fn seed_translation_waits_for_attitude_alignment() {
    let l = 71.6 * FT;
    let veh = Vehicle {
        port: PortFrame::seed_body_x(l),
        r_cg_body_m: Vector3::zeros(),
        authority: JetAuthority {
            translation_mps2: Vector3::repeat(0.2 * FT),
            rotation_radps2: Vector3::new(0.5f64.to_radians(), FT / l, FT / l),
            min_on_time_s: 0.04,
        },
    };
    let mut truth = start(&veh);
    let mut law = DockingLaw::new(DockingControlConfig::seed(veh.port)).unwrap();
    let mut t = 0.0;
    let mut aligned_at = None;
    while t < 120.0 {
        let (r_s, v_s, m) = truth.nav(&veh);
        let cmd = law
            .update(&DockingLawInput {
                t_s: t,
                cycle_s: 0.2,
                r_hatch_body_m: r_s,
                v_hatch_body_mps: v_s,
                m_body_to_target: m,
                omega_body_radps: truth.w_body,
                r_cg_body_m: veh.r_cg_body_m,
                authority: veh.authority,
                proceed_to_contact: false,
                omega_target_body_radps: Vector3::zeros(),
                tidal_accel_body_mps2: Vector3::zeros(),
            })
            .unwrap();
        let worst = cmd.telemetry.phase1.att_err_port_rad.abs().max();
        if cmd.phase == DockingPhase::Align {
            assert!(cmd.translation_port.iter().all(|f| *f == AxisFiring::OFF));
            assert!(aligned_at.is_none(), "back to Align at {t}");
        } else if aligned_at.is_none() {
            aligned_at = Some(t);
            assert!(worst <= 5f64.to_radians() + 1e-3, "{worst}");
        }
        truth.fly(&veh, &cmd, 0.2);
        t += 0.2;
    }
    assert!(aligned_at.is_some_and(|t| t > 0.0), "{aligned_at:?}");
    // The translation law starts in region II on the range axis.
    let _ = Region::II;
}

// ---------------------------------------------------------------------------------------
// Typed errors
// ---------------------------------------------------------------------------------------

fn good_input() -> DockingLawInput {
    DockingLawInput {
        t_s: 0.0,
        cycle_s: 0.2,
        r_hatch_body_m: Vector3::new(300.0, 5.0, -3.0),
        v_hatch_body_mps: Vector3::new(-0.5, 0.0, 0.0),
        m_body_to_target: Matrix3::identity(),
        omega_body_radps: Vector3::zeros(),
        r_cg_body_m: Vector3::new(-20.0, 0.0, 0.0),
        authority: JetAuthority {
            translation_mps2: Vector3::repeat(0.06),
            rotation_radps2: Vector3::repeat(0.01),
            min_on_time_s: 0.04,
        },
        proceed_to_contact: false,
        omega_target_body_radps: Vector3::zeros(),
        tidal_accel_body_mps2: Vector3::zeros(),
    }
}

#[test]
fn seed_bad_configuration_is_a_typed_error() {
    let base = DockingControlConfig::seed(PortFrame::seed_body_x(0.0));
    let mut c = base;
    c.phase1.range.k = -1.0;
    assert!(matches!(
        DockingLaw::new(c),
        Err(GncError::InvalidConfig { field: "k", .. })
    ));
    let mut c = base;
    c.phase1.lateral.inner_deadband_m = 2.0 * c.phase1.lateral.deadband_m;
    assert!(matches!(
        DockingLaw::new(c),
        Err(GncError::InvalidConfig {
            field: "inner_deadband_m",
            ..
        })
    ));
    let mut c = base;
    c.phase2.rate_aim_mps = 0.2;
    assert!(matches!(
        DockingLaw::new(c),
        Err(GncError::InvalidConfig {
            field: "rate_aim_mps",
            ..
        })
    ));
    let mut c = base;
    c.phase2.misalignment_rad = f64::NAN;
    assert!(matches!(
        DockingLaw::new(c),
        Err(GncError::InvalidConfig { .. })
    ));
    let mut c = base;
    c.port.r_body_to_port = Matrix3::identity() * 2.0;
    assert!(matches!(
        DockingLaw::new(c),
        Err(GncError::InvalidConfig { .. })
    ));
    assert!(k_for_closure_time(1500.0, 0.0, 0.06, -1.0).is_err());
}

#[test]
fn seed_nan_and_bad_inputs_are_typed_errors() {
    let mut law = DockingLaw::new(DockingControlConfig::seed(PortFrame::seed_body_x(0.0))).unwrap();
    assert!(law.update(&good_input()).is_ok());
    let mut i = good_input();
    i.r_hatch_body_m.y = f64::NAN;
    assert!(matches!(
        law.update(&i),
        Err(GncError::NonFiniteInput {
            name: "r_hatch_body_m",
            ..
        })
    ));
    let mut i = good_input();
    i.omega_body_radps.z = f64::INFINITY;
    assert!(matches!(
        law.update(&i),
        Err(GncError::NonFiniteInput { .. })
    ));
    let mut i = good_input();
    i.m_body_to_target[(0, 1)] = f64::NAN;
    assert!(matches!(
        law.update(&i),
        Err(GncError::NonFiniteInput {
            name: "m_body_to_target",
            ..
        })
    ));
    let mut i = good_input();
    i.m_body_to_target = Matrix3::identity() * 1.1;
    assert!(matches!(
        law.update(&i),
        Err(GncError::InvalidInput {
            name: "m_body_to_target",
            ..
        })
    ));
    let mut i = good_input();
    i.cycle_s = 0.0;
    assert!(matches!(
        law.update(&i),
        Err(GncError::InvalidInput {
            name: "cycle_s",
            ..
        })
    ));
    let mut i = good_input();
    i.authority.translation_mps2.x = 0.0;
    assert!(matches!(law.update(&i), Err(GncError::InvalidInput { .. })));
    let mut i = good_input();
    i.r_hatch_body_m = Vector3::zeros();
    assert!(matches!(law.update(&i), Err(GncError::InvalidInput { .. })));
    // Probe behind the c.g.: no probe law.
    let mut i = good_input();
    i.r_cg_body_m = Vector3::new(5.0, 0.0, 0.0);
    assert!(matches!(
        law.update(&i),
        Err(GncError::InvalidInput {
            name: "lever_port_m.x",
            ..
        })
    ));
    // Time going backwards.
    let mut i = good_input();
    i.t_s = 10.0;
    law.update(&i).unwrap();
    i.t_s = 5.0;
    assert!(matches!(
        law.update(&i),
        Err(GncError::InvalidInput { name: "t_s", .. })
    ));
    // A rejected input leaves the law usable; every output is finite.
    i.t_s = 11.0;
    let c = law.update(&i).unwrap();
    assert!(
        c.dv_body_mps
            .iter()
            .chain(c.dw_body_radps.iter())
            .all(|v| v.is_finite())
    );
}

#[test]
fn seed_orbiter_firings_map_to_body_axes() {
    // Port x = body -z: a +x port translation is a -z body translation.
    let port = PortFrame::new(Vector3::zeros(), -Vector3::z(), Vector3::x()).unwrap();
    let f = AxisFiring {
        u: 1,
        on_time_s: 0.1,
    };
    let cmd = DockingCommand {
        phase: DockingPhase::Final,
        translation_port: [f, AxisFiring::OFF, AxisFiring::OFF],
        rotation_port: [AxisFiring::OFF, f, AxisFiring::OFF],
        dv_body_mps: Vector3::zeros(),
        dw_body_radps: Vector3::zeros(),
        attitude_reference: gnc::docking_control::AttitudeReference {
            q_body_to_ref: UnitQuaternion::identity(),
            omega_ref_body_radps: Vector3::zeros(),
            deadband_rad: 0.0,
        },
        telemetry: {
            let mut law =
                DockingLaw::new(DockingControlConfig::seed(PortFrame::seed_body_x(0.0))).unwrap();
            law.update(&good_input()).unwrap().telemetry
        },
    };
    let (rot, tr) = cmd.firings_body(&port).unwrap();
    assert_eq!(
        tr[2],
        AxisFiring {
            u: -1,
            on_time_s: 0.1
        }
    );
    assert_eq!(
        rot[1],
        AxisFiring {
            u: -1,
            on_time_s: 0.1
        }
    );
    let auth = JetAuthority::from_body_axes(
        &port,
        &[[0.1, 0.2], [0.3, 0.3], [0.05, 0.07]],
        &[[0.01, 0.01], [0.02, 0.03], [0.04, 0.04]],
        0.04,
    )
    .unwrap();
    assert_eq!(auth.translation_mps2, Vector3::new(0.05, 0.3, 0.1));
    assert_eq!(auth.rotation_radps2, Vector3::new(0.04, 0.02, 0.01));
}

//! Scenario tests of the docking mechanism: an orbiter-like probe vehicle (148.5 t, probe
//! 4-5 m from its centre of mass) docking with a Skylab-like drogue vehicle (77.1 t), the
//! interfaces as in `vehicles/orbiter.toml` and `vehicles/skylab.toml`, the contact
//! conditions of the seed (MSC-04217 9.10.2, digest part3 section 7.9).

use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector2, Vector3};

use super::super::RelState;
use super::*;
use crate::body::MassProperties;

const FT: f64 = 0.3048;

fn drogue_vehicle() -> DockingVehicle {
    let com = Vector3::new(14.31, 0.0, 0.54);
    DockingVehicle {
        name: "skylab".to_string(),
        mass: MassProperties {
            mass_kg: 77_088.0,
            com_body_m: com,
            inertia_body_kg_m2: Matrix3::new(
                5.84e5, 0.0, 3.68e5, 0.0, 4.57e6, 0.0, 3.68e5, 0.0, 4.44e6,
            ),
        },
        interface: InterfaceSpec {
            kind: InterfaceKind::Drogue,
            position_body_m: Vector3::new(25.9, 0.0, 0.0),
            axis_body: Vector3::x(),
            up_body: Vector3::z(),
            radius_m: 0.41,
            length_m: 0.3,
            load_limit_n: 20e3,
        },
        // Body origin at the frame origin, body axes = frame axes.
        state: RelState::at_rest(com),
    }
}

fn probe_interface() -> InterfaceSpec {
    InterfaceSpec {
        kind: InterfaceKind::Probe,
        position_body_m: Vector3::new(-3.8, 0.0, -3.9),
        axis_body: -Vector3::z(),
        up_body: Vector3::x(),
        radius_m: 0.1,
        length_m: 0.8,
        load_limit_n: 20e3,
    }
}

fn probe_mass() -> MassProperties {
    MassProperties {
        mass_kg: 148_486.0,
        com_body_m: Vector3::zeros(),
        inertia_body_kg_m2: Matrix3::from_diagonal(&Vector3::new(3.5e6, 2.68e7, 2.89e7)),
    }
}

/// The approach set-up, in drogue axes (up, side, axis).
#[derive(Debug, Clone, Copy)]
struct Setup {
    /// Probe tip relative to the apex (m).
    tip_drogue_m: Vector3<f64>,
    /// Probe tip velocity (m/s).
    v_tip_drogue_m_s: Vector3<f64>,
    /// Misalignment rotation vector (rad).
    misalignment_drogue_rad: Vector3<f64>,
    /// Relative angular rate (rad/s).
    rate_drogue_rad_s: Vector3<f64>,
}

impl Setup {
    fn head_on(closing_m_s: f64) -> Self {
        Self {
            tip_drogue_m: Vector3::new(0.0, 0.0, 0.35),
            v_tip_drogue_m_s: Vector3::new(0.0, 0.0, -closing_m_s),
            misalignment_drogue_rad: Vector3::zeros(),
            rate_drogue_rad_s: Vector3::zeros(),
        }
    }
}

/// The probe vehicle's state for a set-up (the drogue vehicle at rest, unrotated).
fn probe_vehicle(s: &Setup) -> DockingVehicle {
    let dv = drogue_vehicle();
    let d = dv.interface.frame_to_body(); // drogue vehicle body = frame
    let apex = dv.interface.position_body_m;
    let p = probe_interface();
    let ideal = d * Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, -1.0));
    let err = Rotation3::from_scaled_axis(d * s.misalignment_drogue_rad).into_inner();
    // R_b2f * frame_to_body(probe) = err * ideal.
    let r_b2f = err * ideal * p.frame_to_body().transpose();
    let q_frame_to_body =
        UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r_b2f.transpose()));
    let m = probe_mass();
    let tip = apex + d * s.tip_drogue_m;
    let com = tip - r_b2f * (p.position_body_m - m.com_body_m);
    let omega_frame = d * s.rate_drogue_rad_s;
    let v_com = d * s.v_tip_drogue_m_s - omega_frame.cross(&(tip - com));
    DockingVehicle {
        name: "orbiter".to_string(),
        mass: m,
        interface: p,
        state: RelState {
            r_frame_m: com,
            v_frame_m_s: v_com,
            q_frame_to_body,
            omega_body_rad_s: r_b2f.transpose() * omega_frame,
        },
    }
}

/// Runs to the end (or `t_max_s`) in steps of `dt_s` with constant loads.
fn run(
    mech: &mut DockingMechanism,
    dt_s: f64,
    t_max_s: f64,
    loads: &DockingLoads,
) -> Vec<DockingStepReport> {
    let mut out = Vec::new();
    while mech.outcome().is_none() && mech.time_s() < t_max_s {
        let r = mech.step(dt_s, loads).expect("step");
        assert!(r.peak_load_n.is_finite() && r.probe_extension_m.is_finite());
        out.push(r);
    }
    out
}

fn mechanism(s: &Setup) -> DockingMechanism {
    DockingMechanism::new(
        &probe_vehicle(s),
        &drogue_vehicle(),
        DockingParams::default(),
    )
    .expect("mechanism")
}

fn print_figures(label: &str, m: &DockingMechanism) {
    eprintln!(
        "{label}: outcome {:?}\n  first contact {:?}\n  figures {:?}",
        m.outcome(),
        m.first_contact(),
        m.figures()
    );
}

/// The seed's contact conditions at their limits, or near (part3 section 7.9): closing
/// 0.1 ft/s, lateral offset inside the socket, misalignment 1 and -1.5 deg, roll 2 deg.
fn seed_setup() -> Setup {
    Setup {
        tip_drogue_m: Vector3::new(0.015, -0.01, 0.35),
        v_tip_drogue_m_s: Vector3::new(0.0, 0.0, -0.1 * FT),
        misalignment_drogue_rad: Vector3::new(1.0, -1.5, 2.0) * 1f64.to_radians(),
        rate_drogue_rad_s: Vector3::zeros(),
    }
}

#[test]
fn seed_docking_contact_conditions_soft_capture_then_hard_dock() {
    let s = seed_setup();
    let mut m = mechanism(&s);
    let reports = run(&mut m, 0.1, 200.0, &DockingLoads::default());
    print_figures("seed", &m);
    let Some(DockingOutcome::Docked { t_s }) = m.outcome() else {
        panic!("not docked: {:?}", m.outcome())
    };
    let seen: Vec<DockingPhase> = reports
        .iter()
        .flat_map(|r| r.changes.iter().map(|c| c.to))
        .collect();
    assert_eq!(
        seen,
        [
            DockingPhase::SoftCapture,
            DockingPhase::Retraction,
            DockingPhase::HardDocked
        ],
        "the head seats without touching the cone, so capture is the first contact"
    );
    let fc = m.first_contact().expect("first contact");
    assert!((fc.closing_speed_m_s - 0.1 * FT).abs() < 1e-12, "{fc:?}");
    assert!((fc.lateral_miss_m - Vector2::new(0.015, -0.01)).norm() < 1e-12);
    assert!((fc.misalignment_rad - s.misalignment_drogue_rad).norm() < 1e-12);
    assert!((fc.roll_rad() - 2f64.to_radians()).abs() < 1e-12);
    assert!(fc.relative_rate_rad_s.norm() < 1e-15 && fc.lateral_rate_m_s.norm() < 1e-15);
    let f = m.figures();
    assert!(f.peak_load_n < m.load_limit_n(), "{f:?}");
    assert!(
        f.hard_dock_axis_angle_rad.expect("hd")
            <= DockingParams::default().hard_dock_misalignment_rad
    );
    assert!(t_s < 150.0);
    // The stack: masses add up, the merged centre of mass and inertia are those of the two
    // vehicles in their docked relative pose (head displacement: 5 kg moved < 0.5 m).
    let stack = m.stack().expect("stack").expect("docked");
    let (pv, dv) = m.vehicle_states().expect("states");
    let mp = probe_mass();
    let dm = drogue_vehicle().mass;
    assert!((stack.mass.mass_kg - (mp.mass_kg + dm.mass_kg)).abs() < 1e-9);
    let to_d = dv.q_frame_to_body.to_rotation_matrix().into_inner();
    let r_b2f_p = pv
        .q_frame_to_body
        .inverse()
        .to_rotation_matrix()
        .into_inner();
    let d_origin = dv.r_frame_m - to_d.transpose() * dm.com_body_m;
    let probe_in_d = MassProperties {
        mass_kg: mp.mass_kg,
        com_body_m: to_d * (pv.r_frame_m - d_origin),
        inertia_body_kg_m2: to_d
            * r_b2f_p
            * mp.inertia_body_kg_m2
            * r_b2f_p.transpose()
            * to_d.transpose(),
    };
    let expect = MassProperties::combine(&[probe_in_d, dm]);
    assert!(
        (stack.mass.com_body_m - expect.com_body_m).norm() < 1e-4,
        "{stack:?}"
    );
    let di = (stack.mass.inertia_body_kg_m2 - expect.inertia_body_kg_m2)
        .abs()
        .max();
    assert!(di < 1e-5 * expect.inertia_body_kg_m2.abs().max(), "{di}");
    // Momentum: no external force, so the stack keeps the initial momentum.
    let p0 = probe_vehicle(&s).state.v_frame_m_s * mp.mass_kg;
    let p1 = stack.state.v_frame_m_s * stack.mass.mass_kg;
    assert!((p1 - p0).norm() < 1e-6 * p0.norm(), "{p0} {p1}");
    assert!(stack.state.omega_body_rad_s.iter().all(|w| w.is_finite()));
}

#[test]
fn regress_docking_head_on_nominal_docks() {
    let s = Setup::head_on(0.1 * FT);
    let mut m = mechanism(&s);
    let reports = run(&mut m, 0.1, 200.0, &DockingLoads::default());
    print_figures("nominal", &m);
    let Some(DockingOutcome::Docked { t_s }) = m.outcome() else {
        panic!("not docked: {:?}", m.outcome())
    };
    // Phases in order.
    let seen: Vec<DockingPhase> = reports
        .iter()
        .flat_map(|r| r.changes.iter().map(|c| c.to))
        .collect();
    assert!(seen.contains(&DockingPhase::SoftCapture), "{seen:?}");
    let i_cap = seen.iter().position(|p| *p == DockingPhase::SoftCapture);
    let i_ret = seen.iter().position(|p| *p == DockingPhase::Retraction);
    let i_hd = seen.iter().position(|p| *p == DockingPhase::HardDocked);
    assert!(i_cap < i_ret && i_ret < i_hd, "{seen:?}");
    let fc = m.first_contact().expect("first contact");
    assert!((fc.closing_speed_m_s - 0.1 * FT).abs() < 1e-9, "{fc:?}");
    assert!(fc.lateral_miss_norm_m() < 1e-9 && fc.misalignment_rad.norm() < 1e-9);
    let f = m.figures();
    assert!(f.peak_load_n < m.load_limit_n());
    assert!(t_s < 120.0);
    let stack = m.stack().expect("stack").expect("docked");
    assert_eq!(stack.mass.mass_kg, probe_mass().mass_kg + 77_088.0);
}

#[test]
fn regress_docking_off_centre_probe_guided_in_by_the_cone() {
    // 0.2 m off the axis (about 8 in), closing 0.1 ft/s, with a 200 N push along the probe
    // axis after contact as an Apollo-type crew would hold +X thrust.
    let s = Setup {
        tip_drogue_m: Vector3::new(0.2, 0.0, 0.4),
        ..Setup::head_on(0.1 * FT)
    };
    let mut m = mechanism(&s);
    let pv = probe_vehicle(&s);
    let push = pv.state.q_frame_to_body.inverse() * (probe_interface().axis_body * 200.0);
    let loads = DockingLoads {
        probe_force_frame_n: push,
        ..DockingLoads::default()
    };
    run(&mut m, 0.1, 250.0, &loads);
    print_figures("off-centre", &m);
    let fc = *m.first_contact().expect("contact");
    assert!((fc.lateral_miss_m.x - 0.2).abs() < 1e-3, "{fc:?}");
    assert!(
        fc.peak_contact_force_n > 0.0,
        "the head must have touched the cone"
    );
    let f = m.figures();
    let cap = f.capture_t_s.expect("captured");
    assert!(cap > fc.t_s, "capture after the cone contact");
    assert!(
        matches!(m.outcome(), Some(DockingOutcome::Docked { .. })),
        "{:?}",
        m.outcome()
    );
}

#[test]
fn regress_docking_too_fast_exceeds_the_load_limit() {
    // 1 m/s head-on: captured, the attenuator (5 kN) cannot stop 50 t of reduced mass in
    // the 0.5 m stroke, the faces strike.
    let mut m = mechanism(&Setup::head_on(1.0));
    run(&mut m, 0.1, 20.0, &DockingLoads::default());
    print_figures("1 m/s", &m);
    let Some(DockingOutcome::StructuralLimit {
        load_n, limit_n, ..
    }) = m.outcome()
    else {
        panic!("{:?}", m.outcome())
    };
    assert!(load_n > limit_n && limit_n == 20e3);
    let fc = m.first_contact().expect("contact");
    assert!((fc.closing_speed_m_s - 1.0).abs() < 1e-9);
}

#[test]
fn regress_docking_misaligned_probe_bounces_off() {
    // 8 deg misalignment: the head seats but the capture latches do not engage (5 deg
    // envelope); the attenuator pushes the vehicles apart. A springy attenuator (zeta ~
    // 0.1) makes the rebound quick.
    let s = Setup {
        misalignment_drogue_rad: Vector3::new(8f64.to_radians(), 0.0, 0.0),
        ..Setup::head_on(0.05)
    };
    let params = DockingParams {
        attenuator_damping_n_s_m: 3.0e3,
        ..DockingParams::default()
    };
    let mut m = DockingMechanism::new(&probe_vehicle(&s), &drogue_vehicle(), params).expect("m");
    run(&mut m, 0.1, 100.0, &DockingLoads::default());
    print_figures("misaligned", &m);
    let Some(DockingOutcome::BouncedOff {
        opening_speed_m_s, ..
    }) = m.outcome()
    else {
        panic!("{:?}", m.outcome())
    };
    assert!(opening_speed_m_s > 0.0);
    assert!(m.figures().capture_t_s.is_none());
    assert!(m.first_contact().expect("contact").peak_contact_force_n > 0.0);
}

#[test]
fn regress_docking_probe_missing_the_drogue_is_missed_capture() {
    let s = Setup {
        tip_drogue_m: Vector3::new(0.0, 0.8, 0.4),
        ..Setup::head_on(0.1 * FT)
    };
    let mut m = mechanism(&s);
    run(&mut m, 0.1, 60.0, &DockingLoads::default());
    let Some(DockingOutcome::MissedCapture {
        head_radius_from_axis_m,
        ..
    }) = m.outcome()
    else {
        panic!("{:?}", m.outcome())
    };
    assert!((head_radius_from_axis_m - 0.8).abs() < 1e-6);
    assert!(m.first_contact().is_none());
}

#[test]
fn regress_docking_no_progress_is_a_timeout() {
    let params = DockingParams {
        timeout_s: 5.0,
        ..DockingParams::default()
    };
    let s = Setup::head_on(0.0);
    let mut m = DockingMechanism::new(&probe_vehicle(&s), &drogue_vehicle(), params).expect("m");
    let reports = run(&mut m, 0.5, 60.0, &DockingLoads::default());
    let Some(DockingOutcome::Timeout { t_s, phase }) = m.outcome() else {
        panic!("{:?}", m.outcome())
    };
    // The first sub-step ending at or after 5 s (sub-steps of 5 ms).
    assert!(
        (5.0..5.0051).contains(&t_s) && phase == DockingPhase::Approach,
        "{t_s}"
    );
    assert!((10..=11).contains(&reports.len()));
    // Stepping after the end changes nothing.
    let again = m.step(1.0, &DockingLoads::default()).expect("step");
    assert_eq!(again.t_end_s, m.time_s());
    assert_eq!(again.outcome, m.outcome());
}

#[test]
fn regress_docking_repeat_is_bit_identical() {
    let s = Setup {
        tip_drogue_m: Vector3::new(0.12, -0.05, 0.4),
        rate_drogue_rad_s: Vector3::new(0.0, 1e-3, 0.0),
        ..Setup::head_on(0.1 * FT)
    };
    let go = || {
        let mut m = mechanism(&s);
        let r = run(&mut m, 0.1, 30.0, &DockingLoads::default());
        (r, m.vehicle_states().expect("states"), *m.figures())
    };
    let (a, b) = (go(), go());
    assert_eq!(a.0, b.0);
    assert_eq!(a.1, b.1);
    assert_eq!(a.2, b.2);
}

#[test]
fn regress_docking_bad_inputs_are_errors_not_nan() {
    let s = Setup::head_on(0.1 * FT);
    let mut pv = probe_vehicle(&s);
    pv.state.v_frame_m_s.x = f64::NAN;
    assert!(DockingMechanism::new(&pv, &drogue_vehicle(), DockingParams::default()).is_err());
    let mut pv = probe_vehicle(&s);
    pv.interface.kind = InterfaceKind::Androgynous;
    assert!(DockingMechanism::new(&pv, &drogue_vehicle(), DockingParams::default()).is_err());
    let mut pv = probe_vehicle(&s);
    pv.interface.length_m = 0.2;
    assert!(DockingMechanism::new(&pv, &drogue_vehicle(), DockingParams::default()).is_err());
    let mut m = mechanism(&s);
    let nan = DockingLoads {
        drogue_force_frame_n: Vector3::new(0.0, f64::NAN, 0.0),
        ..DockingLoads::default()
    };
    assert!(m.step(0.1, &nan).is_err());
    let mut m = mechanism(&s);
    assert!(m.step(0.0, &DockingLoads::default()).is_err());
    assert!(m.step(f64::NAN, &DockingLoads::default()).is_err());
}

#[test]
fn regress_docking_misaligned_retraction_creeps_to_the_faces() {
    // The first contact of missions/docking_approach.toml seed 7 before the docking-law
    // fixes: 0.28 m off the axis, lateral 1.5 mm/s, closing 7.5 mm/s, misaligned -3.5 and
    // 2.6 deg. The cone guides the head in and the latches capture (5 deg envelope), but the
    // alignment springs have not straightened the axes within the 0.5 deg of the ring
    // latches when an under-damped retraction (the attenuator's own damping, ratio 0.6 for
    // this pair) brings the faces together at 25-30 mm/s, and the faces' rigid stop takes
    // the closing momentum in one sub-step (about 230 kN; seeds 6, 7, 11 of the sweep). The
    // metered retraction (critical damping, DockingParams::retract_damping_ratio) creeps in
    // after the axes aligned.
    let s = Setup {
        tip_drogue_m: Vector3::new(0.28, 0.0, 0.36),
        v_tip_drogue_m_s: Vector3::new(-0.0015, 0.0, -0.0075),
        misalignment_drogue_rad: Vector3::new(-3.5, 2.6, 0.0) * 1f64.to_radians(),
        rate_drogue_rad_s: Vector3::zeros(),
    };
    let fly = |ratio: f64| {
        let params = DockingParams {
            retract_damping_ratio: ratio,
            ..DockingParams::default()
        };
        let mut m = DockingMechanism::new(&probe_vehicle(&s), &drogue_vehicle(), params)
            .expect("mechanism");
        run(&mut m, 0.1, 300.0, &DockingLoads::default());
        print_figures(&format!("retract damping ratio {ratio}"), &m);
        m
    };
    let m = fly(DockingParams::default().retract_damping_ratio);
    assert!(
        matches!(m.outcome(), Some(DockingOutcome::Docked { .. })),
        "{:?}",
        m.outcome()
    );
    let f = m.figures();
    assert!(f.peak_load_n < m.load_limit_n(), "{f:?}");
    assert!(m.retract_damping_n_s_m() > DockingParams::default().attenuator_damping_n_s_m);
    // The attenuator's damping alone: the faces strike the stop.
    let old = fly(0.0);
    assert!(
        matches!(
            old.outcome(),
            Some(DockingOutcome::StructuralLimit {
                phase: DockingPhase::Retraction,
                ..
            })
        ),
        "{:?}",
        old.outcome()
    );
}

/// The approach's single free-flight sub-steps (`DockingMechanism::free_flight`) change
/// nothing that matters: the same off-centre approach from 1.2 m out, stepped by the
/// executive in 0.1 s steps (one sub-step each while the head is clear of the cone) and in
/// 5 ms steps (every step one fine sub-step), makes first contact at the same time and
/// conditions.
#[test]
fn regress_docking_free_flight_steps_keep_the_first_contact() {
    let s = Setup {
        tip_drogue_m: Vector3::new(0.2, -0.05, 1.2),
        rate_drogue_rad_s: Vector3::new(2e-4, -1e-4, 0.0),
        ..Setup::head_on(0.1 * FT)
    };
    let first = |dt_s: f64| {
        let mut m = mechanism(&s);
        while m.first_contact().is_none() && m.time_s() < 200.0 {
            m.step(dt_s, &DockingLoads::default()).expect("step");
        }
        *m.first_contact().expect("contact")
    };
    let (coarse, fine) = (first(0.1), first(0.005));
    assert!((coarse.t_s - fine.t_s).abs() < 1e-6, "{coarse:?} {fine:?}");
    assert!(
        coarse.t_s > 30.0,
        "most of the approach is free flight: {coarse:?}"
    );
    assert!((coarse.closing_speed_m_s - fine.closing_speed_m_s).abs() < 1e-9);
    assert!((coarse.lateral_miss_m - fine.lateral_miss_m).norm() < 1e-6);
    assert!((coarse.misalignment_rad - fine.misalignment_rad).norm() < 1e-8);
}

/// Once latched, 20 ms sub-steps (`DockingParams::latched_substep_dt_s`) fly soft capture
/// and retraction as 5 ms ones do: hard dock within 0.1 s, the same attenuator stroke to
/// 1 mm and the peak load to 2 %.
#[test]
fn regress_docking_latched_substeps_keep_the_attenuation() {
    let s = Setup {
        tip_drogue_m: Vector3::new(0.2, 0.0, 0.4),
        ..Setup::head_on(0.1 * FT)
    };
    let dock = |latched_substep_dt_s: f64| {
        let params = DockingParams {
            latched_substep_dt_s,
            ..DockingParams::default()
        };
        let mut m = DockingMechanism::new(&probe_vehicle(&s), &drogue_vehicle(), params)
            .expect("mechanism");
        run(&mut m, 0.1, 250.0, &DockingLoads::default());
        let Some(DockingOutcome::Docked { t_s }) = m.outcome() else {
            panic!("not docked: {:?}", m.outcome())
        };
        (t_s, *m.figures())
    };
    let ((t_c, f_c), (t_f, f_f)) = (dock(0.02), dock(0.005));
    assert!((t_c - t_f).abs() < 0.1, "{t_c} {t_f}");
    assert!(
        (f_c.attenuator_stroke_m - f_f.attenuator_stroke_m).abs() < 1e-3,
        "{f_c:?} {f_f:?}"
    );
    assert!(
        (f_c.peak_load_n - f_f.peak_load_n).abs() < 0.02 * f_f.peak_load_n,
        "{f_c:?} {f_f:?}"
    );
}

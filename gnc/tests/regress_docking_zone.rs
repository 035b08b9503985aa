//! Regression tests of the 9.10.2 law's rate-limiting zone (part3 section 7.8: the last d
//! feet are coasted), from the docking_approach seed sweep: the zone judged the closing
//! speed by the probe's own rate, which carries the relative rotation the coast does not
//! keep, and left the c.g. lateral rate anywhere in its deadband for the minute-long coast.

use gnc::control::jet_select::AxisFiring;
use gnc::docking_control::frames::PortFrame;
use gnc::docking_control::{
    DockingCommand, DockingControlConfig, DockingLaw, DockingLawInput, DockingPhase, JetAuthority,
    Region,
};
use nalgebra::{Matrix3, Vector3};

const FT: f64 = 0.3048;
const L_M: f64 = 71.6 * FT;

/// A law whose station is 1 m out (Phase 1's range error is c.g.-based: a 30 m deadband
/// takes the probe 1 m out as on station) with no hold, so that Phase 2 starts inside the
/// zone.
fn law() -> DockingLaw {
    let mut cfg = DockingControlConfig::seed(PortFrame::seed_body_x(L_M));
    cfg.phase1.standoff_m = 1.0;
    cfg.phase1.range.deadband_m = 30.0;
    cfg.phase1.range.inner_deadband_m = 27.0;
    cfg.station_hold_s = 0.0;
    DockingLaw::new(cfg).unwrap()
}

/// The input for a chaser aligned with the TCS (M = I), the target port 1 m ahead, c.g. at
/// `r_cg_body_m`, body rate `w`, c.g. velocity `v_cg_t` (TCS), target frame rate `w_t`.
fn input(
    t_s: f64,
    r_cg: Vector3<f64>,
    w: Vector3<f64>,
    v_cg_t: Vector3<f64>,
    w_t: Vector3<f64>,
) -> DockingLawInput {
    let r_s = Vector3::new(1.0, 0.0, 0.0);
    let lever = Vector3::new(L_M, 0.0, 0.0) - r_cg;
    // v_cg = -(w x (r_S + l) + r_S')  (RelativeGeometry::new with M = I).
    let v_s = -v_cg_t - w.cross(&(r_s + lever));
    DockingLawInput {
        t_s,
        cycle_s: 0.2,
        r_hatch_body_m: r_s,
        v_hatch_body_mps: v_s,
        m_body_to_target: Matrix3::identity(),
        omega_body_radps: w,
        r_cg_body_m: r_cg,
        authority: JetAuthority {
            translation_mps2: Vector3::repeat(0.2 * FT),
            rotation_radps2: Vector3::repeat(0.014),
            min_on_time_s: 0.04,
        },
        proceed_to_contact: true,
        omega_target_body_radps: w_t,
        tidal_accel_body_mps2: Vector3::zeros(),
    }
}

/// The first Phase 2 command for a constant input.
fn final_cmd(mk: impl Fn(f64) -> DockingLawInput) -> DockingCommand {
    let mut law = law();
    for k in 0..10 {
        let cmd = law.update(&mk(0.2 * f64::from(k))).unwrap();
        if cmd.phase == DockingPhase::Final {
            return cmd;
        }
    }
    panic!("no Phase 2");
}

#[test]
fn regress_docking_zone_closing_is_the_cg_rate() {
    // The probe 2.5 m off the axis through the c.g. (the orbiter's is 12.5 ft off); the c.g.
    // closes at 5 mm/s (below the 0.05 ft/s zone), a pitch rate adds 20 mm/s at the probe:
    // its own rate (25 mm/s) is inside the band, but the coast holds the relative rate at
    // zero and would close at the c.g.'s 5 mm/s. The zone must speed up (region III).
    let r_cg = Vector3::new(0.0, 0.0, 2.5);
    let wy = -0.02 / 2.5;
    let cmd = final_cmd(|t| {
        input(
            t,
            r_cg,
            Vector3::new(0.0, wy, 0.0),
            Vector3::new(0.005, 0.0, 0.0),
            Vector3::zeros(),
        )
    });
    let st = cmd.telemetry.phase2;
    assert!((-st.probe_distance_rate_mps - 0.025).abs() < 1e-9, "{st:?}");
    assert!((-st.range_rate_mps - 0.005).abs() < 1e-9, "{st:?}");
    assert_eq!(cmd.telemetry.translation_regions[0], Region::III, "{cmd:?}");
    assert_eq!(
        cmd.translation_port[0].u, 1,
        "speed up toward the port: {cmd:?}"
    );
}

#[test]
fn regress_docking_zone_holds_the_target_frame_rate() {
    // In the zone pitch and yaw hold the target frame's rate (the coast's rate hold), not
    // the probe logic's rotation: with the body turning with the target (0.065 deg/s, an
    // orbit-fixed target) nothing fires; the same body rate against an inertial target is a
    // relative rate above the 0.02 deg/s deadband and is opposed.
    let w = Vector3::new(0.0, 0.065f64.to_radians(), 0.0);
    let v = Vector3::new(0.075 * FT, 0.0, 0.0);
    let with_target = final_cmd(|t| input(t, Vector3::zeros(), w, v, w));
    assert_eq!(with_target.telemetry.probe_regions, [Region::Coast; 2]);
    assert_eq!(
        with_target.rotation_port[1],
        AxisFiring::OFF,
        "{with_target:?}"
    );
    assert_eq!(
        with_target.rotation_port[2],
        AxisFiring::OFF,
        "{with_target:?}"
    );
    let inertial = final_cmd(|t| input(t, Vector3::zeros(), w, v, Vector3::zeros()));
    assert_eq!(inertial.rotation_port[1].u, -1, "{inertial:?}");
    assert_eq!(inertial.rotation_port[2], AxisFiring::OFF, "{inertial:?}");
}

#[test]
fn regress_docking_zone_aims_the_coast_at_the_axis() {
    // On the axis with a c.g. lateral rate of 0.03 ft/s (inside the seed's assumed 0.05 ft/s
    // c.g. rate deadband: outside the zone nothing fires) the coast from 1 m at 0.075 ft/s
    // (44 s) would miss by 0.4 m, beyond the 1 ft probe deadband; the zone gives the c.g.
    // the change that puts it on the axis.
    let vz = 0.03 * FT;
    let cmd = final_cmd(|t| {
        input(
            t,
            Vector3::zeros(),
            Vector3::zeros(),
            Vector3::new(0.075 * FT, 0.0, vz),
            Vector3::zeros(),
        )
    });
    assert_eq!(cmd.telemetry.translation_regions[2], Region::III, "{cmd:?}");
    assert_eq!(cmd.translation_port[2].u, -1, "{cmd:?}");
    assert_eq!(cmd.translation_port[1], AxisFiring::OFF, "{cmd:?}");
}

//! End-to-end: guidance and control closed loop in the simulator (issue "guidance and
//! control"): ACPS and OMPS burns to a commanded delta-v, a Lambert-targeted burn, a 90 deg
//! attitude maneuver and an attitude hold for an orbit under gravity-gradient torque, each
//! flown from a shipped mission file by the flight software from its navigated state and
//! IMU, against truth. Mode "truth" is the ideal IMU (and ideal navigation).

use missions::load::load_mission;
use missions::model::{Mission, NavigationMode};
use missions::runner::fsw::BurnReport;
use missions::runner::run_mission_headless;
use missions::summary::{Outcome, Summary};
use std::path::Path;

fn fly(file: &str, mode: NavigationMode) -> Summary {
    let mut m: Mission = load_mission(Path::new(file)).expect("shipped mission loads");
    m.navigation.mode = mode;
    let s = run_mission_headless(&m, &mut |_, _| {}, &mut |_| {}).expect("run");
    assert_eq!(s.outcome, Outcome::Completed, "{file}: {:?}", s.outcome);
    s
}

fn only_burn(s: &Summary) -> BurnReport {
    let c = s.control.as_ref().expect("a flight plan ran");
    assert_eq!(c.burns.len(), 1, "{:?}", c.burns);
    c.burns[0].clone()
}

/// 0.01 ft/s, the seed's burn accuracy (9.7.4.2) and the 0.003 m/s.
const ACCURACY_M_S: f64 = 0.003;

#[test]
fn e2e_control_acps_burn_reaches_commanded_delta_v() {
    let ideal = only_burn(&fly("missions/acps_burn.toml", NavigationMode::Truth));
    let err = ideal.true_dv_error_m_s.unwrap();
    println!("ACPS 1 m/s, ideal IMU: true delta-v error {err:.5} m/s");
    assert!(err <= ACCURACY_M_S, "{ideal:?}");
    assert!(!ideal.timed_out);
    assert!(
        (ideal
            .vg_ignition_eci_m_s
            .iter()
            .map(|x| x * x)
            .sum::<f64>()
            .sqrt()
            - 1.0)
            .abs()
            < 1e-9
    );
    // Modelled IMU errors (accelerometer bias 50 ug over the ~20 s burn: ~0.01 m/s).
    let nav = only_burn(&fly("missions/acps_burn.toml", NavigationMode::Navigated));
    let err = nav.true_dv_error_m_s.unwrap();
    println!("ACPS 1 m/s, modelled IMU: true delta-v error {err:.5} m/s");
    assert!(err < 0.02, "{nav:?}");
    assert!(nav.residual_final_m_s <= ACCURACY_M_S, "{nav:?}");
}

/// 0.001 ft/s, the seed's guidance residual v_g at cut-off (9.7.3, Higgins' STS equations).
const SEED_RESIDUAL_M_S: f64 = 0.001 * 0.3048;

#[test]
fn e2e_control_omps_burn_cuts_off_and_reaches_commanded_delta_v() {
    let s = fly("missions/oms_burn.toml", NavigationMode::Truth);
    let b = only_burn(&s);
    let err = b.true_dv_error_m_s.unwrap();
    println!(
        "OMPS 30 m/s, ideal IMU: |v_g| at cut-off command {:.4} m/s, after tail-off {:.2e} m/s, \
         final {:.2e} m/s, true error {err:.2e} m/s",
        b.vg_at_cutoff_m_s.unwrap(),
        b.residual_after_tail_off_m_s.unwrap(),
        b.residual_final_m_s
    );
    assert!(b.t_cutoff_s.is_some());
    // The cut-off is commanded inside the last 0.1 s TVC pass: |v_g| then is at most a
    // pass of thrust (about 0.06 m/s).
    assert!(b.vg_at_cutoff_m_s.unwrap() < 0.07, "{b:?}");
    // 9.7.3 cross-product steering through the 9.7.4.2 rate loop, t_go on the part of v_g
    // along the thrust: the guidance residual after the tail-off (before any ACPS nulling)
    // is the seed's 0.001 ft/s.
    assert!(
        b.residual_after_tail_off_m_s.unwrap() < SEED_RESIDUAL_M_S,
        "{b:?}"
    );
    assert!(b.residual_final_m_s <= ACCURACY_M_S, "{b:?}");
    assert!(err <= ACCURACY_M_S, "{b:?}");
    let nav = only_burn(&fly("missions/oms_burn.toml", NavigationMode::Navigated));
    let err = nav.true_dv_error_m_s.unwrap();
    println!(
        "OMPS 30 m/s, modelled IMU: |v_g| after tail-off {:.2e} m/s, true delta-v error \
         {err:.5} m/s",
        nav.residual_after_tail_off_m_s.unwrap()
    );
    // With the modelled IMU (gyro and accelerometer quanta, 50 ug bias) the navigated
    // residual is 1e-4 to 4e-4 m/s over seeds: within the 9.7.4.2 burn accuracy.
    assert!(
        nav.residual_after_tail_off_m_s.unwrap() < ACCURACY_M_S,
        "{nav:?}"
    );
    assert!(err < 0.05, "{nav:?}");
}

#[test]
fn e2e_control_lambert_burn_lands_near_its_aim_point() {
    let b = only_burn(&fly("missions/lambert_burn.toml", NavigationMode::Truth));
    let miss = b.aim_miss_m.expect("aim point checked");
    println!(
        "Lambert burn, ideal navigation: miss at the aim point {miss:.1} m ({:?})",
        b.aim_miss_lvlh_m
    );
    assert_eq!(b.mode, "lambert");
    // 40 min coast in J2-J4 truth, the offset target converged to 1000 ft (9.7.1.2).
    assert!(miss < 1000.0, "{b:?}");
    let nav = only_burn(&fly(
        "missions/lambert_burn.toml",
        NavigationMode::Navigated,
    ));
    println!(
        "Lambert burn, navigated: miss at the aim point {:.1} m",
        nav.aim_miss_m.unwrap()
    );
    assert!(nav.aim_miss_m.unwrap().is_finite());
}

#[test]
fn e2e_control_maneuver_and_attitude_hold_for_an_orbit() {
    let s = fly("missions/attitude_hold.toml", NavigationMode::Navigated);
    let m = load_mission(Path::new("missions/attitude_hold.toml")).unwrap();
    let dap = s.control.as_ref().unwrap().dap;
    let cfg = m.control.primary;
    // The 90 deg maneuver: body rate within the maneuver rate plus the rate deadband.
    let limit = (cfg.maneuver_rate_rad_s + cfg.rate_deadband_rad_s.x).to_degrees();
    println!(
        "maneuver: {:.1} s, peak rate {:.4} deg/s (limit {limit:.3}); hold {:.0} s, max error \
         {:?} deg, propellant {:.2} kg",
        dap.maneuver_time_s,
        dap.maneuver_max_rate_deg_s,
        dap.hold_time_s,
        dap.hold_max_attitude_error_deg,
        dap.hold_propellant_kg
    );
    assert!(dap.maneuver_time_s > 90.0 / cfg.maneuver_rate_rad_s.to_degrees());
    assert!(dap.maneuver_max_rate_deg_s <= limit, "{dap:?}");
    // The hold: an orbit (5,570 s at 435 km) inside the deadband (the limit cycle touches
    // it: 0.1 % margin for the one-cycle overshoot).
    assert!(dap.hold_time_s >= 5570.0, "{dap:?}");
    for k in 0..3 {
        assert!(
            dap.hold_max_attitude_error_deg[k] <= 1.001 * cfg.attitude_deadband_rad[k].to_degrees(),
            "{dap:?}"
        );
    }
    assert!(dap.hold_propellant_kg > 0.0);
}

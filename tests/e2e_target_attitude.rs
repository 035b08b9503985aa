//! End-to-end: the target holds its attitude with its own control moment gyros (issue 6
//! point 6; vehicles/skylab.toml `[attitude_control]`, `attitude_hold` in `[[vehicles]]`).
//!
//! Skylab flies 3 h in the docking attitude of missions/docking_approach.toml (body x =
//! -V-bar, z radial out) under J2-J4 gravity and gravity-gradient torque, its CMGs holding
//! that attitude in its LVLH frame; an orbiter coasts 10 km behind (a mission needs one).
//! With the vehicle file's estimated inertia the gravity-gradient torque in that attitude is a
//! steady 3 n^2 |I_xz| = 1.4 N m about body y (the ATM's product of inertia): the gyros store
//! it, so
//!
//! - until they are full the attitude stays within 0.5 deg of the LVLH reference (the PD's
//!   steady error is 1.4 N m / (I_yy wn^2) = 0.04 deg);
//! - the stored momentum grows as that torque's integral and reaches the 9,355 N m s capacity
//!   after about 1.8 h, which the summary records; it never exceeds the capacity;
//! - without desaturation (not modelled) the attitude then drifts.
//!
//! Run with `--nocapture` for the figures.

use missions::load::load_mission_str;
use missions::runner::run_mission_headless;
use missions::summary::Outcome;
use sim::constants::MU_EARTH;
use std::path::Path;
use std::time::Instant;

const MISSION: &str = r#"[mission]
name = "target_attitude"
epoch = "2026-12-14T12:00:00Z"
duration = "3 h"
seed = 5

[environment]
gravity = "j2j3j4"
gravity_gradient = true
drag = false

[integrator]
coast = { method = "dop853", rtol = 1e-12, atol = 1e-9, max_step = "600 s" }
powered = { method = "rk4", step = "0.04 s" }

[telemetry]
coast_interval = "60 s"
proximity_interval = "5 s"
proximity_range = "1 km"

[[vehicles]]
name = "skylab"
role = "target"
file = "../vehicles/skylab.toml"
initial_state = { elements = { altitude = "435 km", e = 0.0, i = "50 deg", raan = "30 deg", argp = "0 deg", true_anomaly = "30 deg" } }
initial_attitude = { frame = "lvlh", quaternion = [0.5, -0.5, 0.5, 0.5] }
attitude_hold = "lvlh"

[[vehicles]]
name = "orbiter"
role = "orbiter"
file = "../vehicles/orbiter.toml"
initial_state = { relative = { to = "skylab", frame = "lvlh", r = ["0 m", "-10 km", "0 m"], v = [0, 0, 0] } }
initial_attitude = { frame = "lvlh", quaternion = [-0.70710678118654752, 0, 0, 0.70710678118654752] }

[navigation]
mode = "truth"
"#;

#[test]
fn e2e_target_attitude_cmg_holds_lvlh_until_the_gyros_are_full() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("missions/target_attitude.toml");
    let m = load_mission_str(MISSION, &path).expect("mission loads");
    let skylab = &m.vehicles[0].model;
    let control = skylab
        .attitude_control
        .expect("skylab has [attitude_control]");
    // The steady gravity-gradient torque of the held attitude (body z radial): 3 n^2 |J_xz|.
    let a = sim::constants::R_EARTH + 435e3;
    let n2 = MU_EARTH / a.powi(3);
    let j_xz = skylab.dry.inertia_body_kg_m2[(0, 2)].abs();
    let tau_gg = 3.0 * n2 * j_xz;
    let t_full = control.momentum_capacity_nms / tau_gg;
    println!("gravity-gradient torque {tau_gg:.3} N m: the gyros fill in {t_full:.0} s");
    // (t, error deg, |h| N m s) at every telemetry sample.
    let mut hist: Vec<(f64, f64, f64)> = Vec::new();
    let wall = Instant::now();
    let s = run_mission_headless(
        &m,
        &mut |t, vs| {
            if let Some(st) = vs[0].hold_stats {
                hist.push((
                    t.secs(),
                    st.error_rad.to_degrees(),
                    vs[0].cmg_momentum_nms(),
                ));
            }
        },
        &mut |_| {},
    )
    .expect("run");
    let wall = wall.elapsed().as_secs_f64();
    assert_eq!(s.outcome, Outcome::Completed, "{:?}", s.outcome);
    let h = s.vehicles[0]
        .attitude_hold
        .clone()
        .expect("skylab's hold summary");
    println!("{h:#?}");
    println!("integration: {:?}, wall {wall:.2} s", s.integration);
    assert_eq!(h.mode, "lvlh");
    assert!(s.vehicles[1].attitude_hold.is_none());

    // Until the gyros are full: within 0.5 deg of the LVLH reference, the momentum growing as
    // the torque's integral (within 5 %).
    let before: Vec<_> = hist.iter().filter(|p| p.0 < 0.9 * t_full).collect();
    assert!(before.len() > 50, "{} samples", before.len());
    let max_err = before.iter().map(|p| p.1).fold(0.0, f64::max);
    println!("largest error before saturation {max_err:.4} deg");
    assert!(max_err < 0.5, "attitude error {max_err} deg");
    for p in before.iter().filter(|p| p.0 > 600.0) {
        let expected = tau_gg * p.0;
        assert!(
            (p.2 - expected).abs() < 0.05 * expected,
            "t = {} s: |h| {} N m s, expected {expected}",
            p.0,
            p.2
        );
        assert!(p.2 < control.momentum_capacity_nms);
    }
    // Then full: recorded, near the predicted time, never beyond the capacity.
    let sat = h.saturated_at_s.expect("the gyros reached their capacity");
    println!(
        "saturated at {sat:.0} s (predicted {t_full:.0} s), for {:.0} s",
        h.saturated_s
    );
    assert!((sat - t_full).abs() < 0.05 * t_full, "saturated at {sat} s");
    assert!(h.saturated_s > 0.0);
    assert!(h.peak_momentum_nms <= control.momentum_capacity_nms * (1.0 + 1e-9));
    assert!(
        hist.iter()
            .all(|p| p.2 <= control.momentum_capacity_nms * (1.0 + 1e-9))
    );
    // The attitude drifts once the gyros cannot absorb the torque any more.
    assert!(h.max_error_deg > max_err, "{h:?}");
}

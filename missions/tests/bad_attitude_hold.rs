//! Bad `attitude_hold` input in `[[vehicles]]`: one located diagnostic each (file, line,
//! column, key, message, what is valid); never a panic. The base mission's Skylab has
//! `[attitude_control]` (vehicles/skylab.toml), its orbiter has none.

#[allow(unused_imports)]
use diag_common::{Want, check, locate, want};
use missions::load::load_mission_str;
use missions::model::AttitudeHoldMode;
use std::path::{Path, PathBuf};

mod diag_common;

const GOOD: &str = diag_common::BASE_MISSION;

/// A mission path in the missions/ folder (the file itself need not exist).
fn mission_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("bad.toml")
}

/// `GOOD` with a line added after the first `after` (which must occur).
fn add_after(after: &str, line: &str) -> String {
    assert!(GOOD.contains(after), "{after:?} not in the base mission");
    GOOD.replacen(after, &format!("{after}\n{line}"), 1)
}

const SKYLAB_ATTITUDE: &str =
    "initial_attitude = { frame = \"lvlh\", euler_321 = [\"0 deg\", \"0 deg\", \"0 deg\"] }";
const ORBITER_ATTITUDE: &str = "initial_attitude = { frame = \"eci\", quaternion = [0, 0, 0, 1] }";

#[test]
fn regress_attitude_hold_modes_load() {
    for (text, mode) in [
        ("attitude_hold = \"lvlh\"", AttitudeHoldMode::Lvlh),
        ("attitude_hold = \"inertial\"", AttitudeHoldMode::Inertial),
    ] {
        let t = add_after(SKYLAB_ATTITUDE, text);
        match load_mission_str(&t, &mission_path()) {
            Ok(m) => {
                assert_eq!(m.vehicles[0].attitude_hold, Some(mode));
                assert_eq!(m.vehicles[1].attitude_hold, None);
            }
            Err(e) => panic!("{e}"),
        }
    }
    // Omitted: no control (today's behaviour).
    match load_mission_str(GOOD, &mission_path()) {
        Ok(m) => assert!(m.vehicles.iter().all(|v| v.attitude_hold.is_none())),
        Err(e) => panic!("{e}"),
    }
}

#[test]
fn regress_attitude_hold_without_attitude_control() {
    let t = add_after(ORBITER_ATTITUDE, "attitude_hold = \"lvlh\"");
    let after = t.find("attitude_hold").unwrap_or(0);
    diag_common::run(
        &t,
        &mission_path(),
        Want {
            after,
            ..want(
                "\"lvlh\"",
                "vehicles[1].attitude_hold",
                "vehicle `orbiter` has no attitude control to hold an attitude with",
                "attitude_hold only on a vehicle whose file has [attitude_control]",
            )
        },
    );
}

#[test]
fn regress_attitude_hold_unknown_mode() {
    let t = add_after(SKYLAB_ATTITUDE, "attitude_hold = \"solar_inertial\"");
    diag_common::run(
        &t,
        &mission_path(),
        want(
            "\"solar_inertial\"",
            "vehicles[0].attitude_hold",
            "solar_inertial",
            "lvlh",
        ),
    );
}

//! Bad `[[flight_plan]]` and `[control]` input: one located diagnostic each (file, line,
//! column, key, message, what is valid); never a panic.

#[allow(unused_imports)]
use diag_common::{Want, check, locate, want};
use missions::error::MissionError;
use missions::load::load_mission_str;
use std::path::{Path, PathBuf};

mod diag_common;

/// The flight-plan commands and `[control]` appended to the shared base mission.
const PLAN: &str = r#"
[[flight_plan]]
at = "1 min"
command = "attitude_hold"
frame = "lvlh"
jets = "primary"

[[flight_plan]]
at = "20 min"
command = "delta_v_burn"
propulsion = "omps"
engines = ["oms_left", "oms_right"]
align = "5 min"
delta_v = ["0 m/s", "3 m/s", "0 m/s"]

[[flight_plan]]
at = "40 min"
command = "lambert_burn"
propulsion = "acps"
aim = { vehicle = "skylab", offset = ["0 m", "-1 km", "0 m"], transfer_time = "30 min" }

[control]
translation_deadband = "0.0017 m/s"

[control.primary]
attitude_deadband = "1 deg"
"#;

static GOOD_TEXT: std::sync::LazyLock<String> =
    std::sync::LazyLock::new(|| format!("{}{PLAN}", diag_common::BASE_MISSION));

/// A mission path in the missions/ folder (the file itself need not exist).
fn mission_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("bad.toml")
}

/// `GOOD` with the first `from` replaced by `to` (which must occur).
fn edit(from: &str, to: &str) -> String {
    assert!(GOOD_TEXT.contains(from), "{from:?} not in the base mission");
    GOOD_TEXT.replacen(from, to, 1)
}

fn run(text: &str, w: Want<'_>) -> MissionError {
    diag_common::run(text, &mission_path(), w)
}

#[test]
fn regress_flight_plan_base_mission_is_good() {
    let m = match load_mission_str(&GOOD_TEXT, &mission_path()) {
        Ok(m) => m,
        Err(e) => panic!("{e}"),
    };
    assert_eq!(m.flight_plan.len(), 3);
    assert!((m.control.translation_deadband_m_s - 0.0017).abs() < 1e-15);
}

#[test]
fn bad_flight_plan_unknown_key() {
    let t = edit("jets = \"primary\"\n", "jet = \"primary\"\n");
    run(
        &t,
        want(
            "jet = ",
            "flight_plan[0].jet",
            "unknown key \"jet\"",
            "one of: at, command",
        ),
    );
}

#[test]
fn bad_flight_plan_unknown_command() {
    let t = edit("command = \"attitude_hold\"", "command = \"hold\"");
    run(
        &t,
        want(
            "\"hold\"",
            "flight_plan[0].command",
            "unknown value \"hold\"",
            "attitude_hold",
        ),
    );
}

#[test]
fn bad_flight_plan_missing_delta_v() {
    let t = edit("delta_v = [\"0 m/s\", \"3 m/s\", \"0 m/s\"]\n", "");
    run(
        &t,
        want(
            "\"delta_v_burn\"",
            "flight_plan[1].delta_v",
            "missing key \"delta_v\"",
            "speeds",
        ),
    );
}

#[test]
fn bad_flight_plan_key_of_another_command() {
    let t = edit(
        "frame = \"lvlh\"\njets = \"primary\"",
        "frame = \"lvlh\"\njets = \"primary\"\nalign = \"1 min\"",
    );
    let after = t.find("align = \"1 min\"").unwrap();
    run(
        &t,
        Want {
            after,
            ..want(
                "\"1 min\"",
                "flight_plan[0].align",
                "does not apply to attitude_hold",
                "frame, attitude and jets",
            )
        },
    );
}

#[test]
fn bad_flight_plan_unknown_engine() {
    let t = edit(
        "engines = [\"oms_left\", \"oms_right\"]\nalign",
        "engines = [\"oms_left\", \"oms_rite\"]\nalign",
    );
    run(
        &t,
        want(
            "\"oms_rite\"",
            "flight_plan[1].engines[1]",
            "has no engine \"oms_rite\"",
            "oms_left, oms_right",
        ),
    );
}

#[test]
fn bad_flight_plan_align_before_start() {
    let t = edit("align = \"5 min\"", "align = \"30 min\"");
    let after = t.find("align = \"30 min\"").unwrap();
    run(
        &t,
        Want {
            after,
            ..want(
                "\"30 min\"",
                "flight_plan[1].align",
                "before mission start",
                "align <= at",
            )
        },
    );
}

#[test]
fn bad_flight_plan_zero_delta_v() {
    let t = edit(
        "delta_v = [\"0 m/s\", \"3 m/s\", \"0 m/s\"]",
        "delta_v = [\"0 m/s\", \"0 m/s\", \"0 m/s\"]",
    );
    run(
        &t,
        want(
            "[\"0 m/s\", \"0 m/s\", \"0 m/s\"]",
            "flight_plan[1].delta_v",
            "not zero",
            "non-zero",
        ),
    );
}

#[test]
fn bad_flight_plan_aim_at_the_orbiter() {
    let t = edit(
        "aim = { vehicle = \"skylab\"",
        "aim = { vehicle = \"orbiter\"",
    );
    run(
        &t,
        want(
            "\"orbiter\", offset",
            "flight_plan[2].aim.vehicle",
            "is not a target vehicle",
            "skylab",
        ),
    );
}

#[test]
fn bad_flight_plan_command_after_the_end() {
    let t = edit("at = \"40 min\"", "at = \"3 h\"");
    run(
        &t,
        want(
            "\"3 h\"",
            "flight_plan[2].at",
            "not before the mission ends",
            "at < mission.duration",
        ),
    );
}

#[test]
fn bad_control_wrong_unit() {
    let t = edit(
        "translation_deadband = \"0.0017 m/s\"",
        "translation_deadband = \"0.0017 deg\"",
    );
    run(
        &t,
        want("\"0.0017 deg\"", "control.translation_deadband", "", "m/s"),
    );
}

#[test]
fn bad_control_negative_deadband() {
    let t = edit(
        "attitude_deadband = \"1 deg\"",
        "attitude_deadband = \"-1 deg\"",
    );
    run(
        &t,
        want("\"-1 deg\"", "control.primary.attitude_deadband", "", ""),
    );
}

#[test]
fn regress_control_steering_keys_load() {
    let t = edit(
        "translation_deadband = \"0.0017 m/s\"",
        "translation_deadband = \"0.0017 m/s\"\ntvc_steering = \"external_delta_v\"\n\
         k_steer = \"0.3 rad/s\"\nsteer_start = \"1 s\"\nsteer_cutoff = \"4 s\"\n\
         thrust_offset_start = \"5 s\"",
    );
    let m = match load_mission_str(&t, &mission_path()) {
        Ok(m) => m,
        Err(e) => panic!("{e}"),
    };
    assert_eq!(
        m.control.tvc_steering,
        missions::model::OmpsSteering::ExternalDeltaV
    );
    assert!((m.control.k_steer_rad_s - 0.3).abs() < 1e-15);
    assert_eq!(
        (
            m.control.steer_start_s,
            m.control.steer_cutoff_s,
            m.control.thrust_offset_start_s
        ),
        (1.0, 4.0, 5.0)
    );
}

#[test]
fn bad_control_zero_k_steer() {
    let t = edit(
        "translation_deadband = \"0.0017 m/s\"",
        "translation_deadband = \"0.0017 m/s\"\nk_steer = \"0 rad/s\"",
    );
    run(&t, want("\"0 rad/s\"", "control.k_steer", "", ""));
}

#[test]
fn bad_control_unknown_steering_law() {
    let t = edit(
        "translation_deadband = \"0.0017 m/s\"",
        "translation_deadband = \"0.0017 m/s\"\ntvc_steering = \"apollo\"",
    );
    run(
        &t,
        want("\"apollo\"", "control.tvc_steering", "", "cross_product"),
    );
}

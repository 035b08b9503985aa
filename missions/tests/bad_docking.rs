//! Bad `[rendezvous]` docking-phase input (`[rendezvous.docking]`, the phase list): one
//! located diagnostic each (file, line, column, key, message, what is valid); never a panic.

#[allow(unused_imports)]
use diag_common::{Want, check, locate, want};
use missions::error::MissionError;
use missions::load::load_mission_str;
use std::path::{Path, PathBuf};

mod diag_common;

/// A sequence starting at station keeping, then docking, appended to the base mission.
const SEQUENCE: &str = r#"
[rendezvous]
target = "skylab"
phases = ["station_keeping", "docking"]
lead = "5 min"
omps_above = "3 m/s"
engines = ["oms_left", "oms_right"]
align = "5 min"
hold_range = "1000 ft"
station_keeping = "30 s"

[rendezvous.docking]
cycle = "0.2 s"
timeout = "40 min"
coast_distance = "12 ft"
handover_distance = "5.5 ft"
closing_high = "0.09 ft/s"
closing_aim = "0.08 ft/s"
authority_fraction = 0.8
"#;

static GOOD_TEXT: std::sync::LazyLock<String> =
    std::sync::LazyLock::new(|| format!("{}{SEQUENCE}", diag_common::BASE_MISSION));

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
fn regress_docking_base_mission_is_good() {
    let m = match load_mission_str(&GOOD_TEXT, &mission_path()) {
        Ok(m) => m,
        Err(e) => panic!("{e}"),
    };
    let r = m.rendezvous.expect("[rendezvous]");
    let d = r.docking.expect("[rendezvous.docking]");
    const FT: f64 = 0.3048;
    assert!((d.cycle_s - 0.2).abs() < 1e-12);
    // Seed defaults where the table is silent (part3 7.7-7.9).
    assert!((d.standoff_m - 150.0 * FT).abs() < 1e-9);
    assert!((d.phase1_timeout_s - 300.0).abs() < 1e-12);
    assert!((d.closing_low_mps - 0.05 * FT).abs() < 1e-12);
    assert!((d.roll_deadband_rad - 2f64.to_radians()).abs() < 1e-12);
    assert!((d.handover_distance_m - 5.5 * FT).abs() < 1e-9);
    assert_eq!(r.phases.len(), 2);
}

#[test]
fn bad_docking_closing_speeds_out_of_order() {
    let t = edit("closing_aim = \"0.08 ft/s\"", "closing_aim = \"0.2 ft/s\"");
    run(
        &t,
        want(
            "\"0.2 ft/s\"",
            "rendezvous.docking.closing_aim",
            "closing speeds",
            "closing_low < closing_aim < closing_high",
        ),
    );
}

#[test]
fn bad_docking_handover_beyond_the_coast_distance() {
    let t = edit(
        "handover_distance = \"5.5 ft\"",
        "handover_distance = \"20 ft\"",
    );
    run(
        &t,
        want(
            "\"20 ft\"",
            "rendezvous.docking.handover_distance",
            "beyond the coast distance",
            "handover_distance <= coast_distance",
        ),
    );
}

#[test]
fn bad_docking_authority_fraction_out_of_range() {
    let t = edit("authority_fraction = 0.8", "authority_fraction = 1.5");
    run(
        &t,
        want(
            "1.5",
            "rendezvous.docking.authority_fraction",
            "out of range",
            "0 < authority_fraction <= 1",
        ),
    );
}

#[test]
fn bad_docking_negative_cycle() {
    let t = edit("cycle = \"0.2 s\"", "cycle = \"-0.2 s\"");
    run(
        &t,
        want(
            "\"-0.2 s\"",
            "rendezvous.docking.cycle",
            "out of range",
            "0 < cycle",
        ),
    );
}

#[test]
fn bad_docking_phase_without_its_table() {
    let start = GOOD_TEXT.find("[rendezvous.docking]").expect("table");
    let t = GOOD_TEXT[..start].to_string();
    run(
        &t,
        want(
            "[\"station_keeping\", \"docking\"]",
            "rendezvous.phases",
            "has no [rendezvous.docking] table",
            "[rendezvous.docking]",
        ),
    );
}

#[test]
fn bad_docking_before_station_keeping() {
    let t = edit(
        "phases = [\"station_keeping\", \"docking\"]",
        "phases = [\"docking\", \"station_keeping\"]",
    );
    run(
        &t,
        want(
            "\"station_keeping\"]",
            "rendezvous.phases[1]",
            "cannot follow \"docking\"",
            "phases in the order",
        ),
    );
}

#[test]
fn bad_docking_targeting_phases_need_tpi() {
    let t = edit(
        "phases = [\"station_keeping\", \"docking\"]",
        "phases = [\"insertion\", \"NC1\", \"NC2\", \"NCC\", \"NSR\", \"TPI\", \"MC1\", \"MC2\", \"braking\", \"station_keeping\", \"docking\"]\nnc1 = \"40 min\"",
    );
    run(
        &t,
        want(
            "[rendezvous]",
            "rendezvous.tpi",
            "missing tpi",
            "the targeting phases",
        ),
    );
}

#[test]
fn bad_docked_phase_without_its_table() {
    let t = edit(
        "phases = [\"station_keeping\", \"docking\"]",
        "phases = [\"station_keeping\", \"docking\", \"docked\"]",
    );
    run(
        &t,
        want(
            "[\"station_keeping\", \"docking\", \"docked\"]",
            "rendezvous.phases",
            "has no [rendezvous.docked] table",
            "[rendezvous.docked]",
        ),
    );
}

#[test]
fn bad_docked_table_without_its_phase() {
    let t = format!(
        "{}\n[rendezvous.docked]\nduration = \"10 min\"\n",
        *GOOD_TEXT
    );
    run(
        &t,
        want(
            "[rendezvous.docked]",
            "rendezvous.docked",
            "without the phase \"docked\"",
            "\"docked\" as the last of rendezvous.phases",
        ),
    );
}

#[test]
fn bad_docked_phase_without_docking() {
    let t = edit(
        "phases = [\"station_keeping\", \"docking\"]",
        "phases = [\"station_keeping\", \"docked\"]",
    );
    let t = format!("{t}\n[rendezvous.docked]\nduration = \"10 min\"\n");
    run(
        &t,
        want(
            "[\"station_keeping\", \"docked\"]",
            "rendezvous.phases",
            "has no phase \"docking\"",
            "the stack flies after the docking phase's hard dock",
        ),
    );
}

#[test]
fn bad_docked_duration_and_hold() {
    let with = |extra: &str| {
        let t = edit(
            "phases = [\"station_keeping\", \"docking\"]",
            "phases = [\"station_keeping\", \"docking\", \"docked\"]",
        );
        format!("{t}\n[rendezvous.docked]\n{extra}\n")
    };
    run(
        &with("duration = \"-10 min\""),
        want(
            "\"-10 min\"",
            "rendezvous.docked.duration",
            "out of range",
            "0 < duration",
        ),
    );
    run(
        &with("duration = \"10 min\"\nattitude_hold = \"sun\""),
        want(
            "\"sun\"",
            "rendezvous.docked.attitude_hold",
            "unknown value \"sun\"",
            "one of: lvlh, inertial",
        ),
    );
}

#[test]
fn bad_docking_ambiguity_gate_not_positive() {
    let t = edit(
        "cycle = \"0.2 s\"",
        "cycle = \"0.2 s\"\nambiguity_gate = -1.0",
    );
    run(
        &t,
        want(
            "-1.0",
            "rendezvous.docking.ambiguity_gate",
            "is not positive",
            "a chi-square value > 0",
        ),
    );
    let ok = edit(
        "cycle = \"0.2 s\"",
        "cycle = \"0.2 s\"\nambiguity_gate = 16.81",
    );
    let m = load_mission_str(&ok, &mission_path()).unwrap_or_else(|e| panic!("{e}"));
    let d = m.rendezvous.and_then(|r| r.docking).expect("docking");
    assert_eq!(d.ambiguity_gate, 16.81);
}

#[test]
fn bad_docking_negative_coast_hold_margin() {
    let t = edit(
        "authority_fraction = 0.8",
        "authority_fraction = 0.8\ncoast_hold_margin = \"-0.3 m\"",
    );
    run(
        &t,
        want(
            "\"-0.3 m\"",
            "rendezvous.docking.coast_hold_margin",
            "is negative",
            "coast_hold_margin >= 0",
        ),
    );
}

#[test]
fn bad_rendezvous_track_rate_not_positive() {
    let t = edit(
        "station_keeping = \"30 s\"",
        "station_keeping = \"30 s\"\ntrack_rate = \"0 deg/s\"",
    );
    run(
        &t,
        want(
            "\"0 deg/s\"",
            "rendezvous.track_rate",
            "is not positive",
            "track_rate > 0",
        ),
    );
}

#[test]
fn regress_docking_coast_hold_margin_and_track_rate_are_read() {
    let t = edit(
        "authority_fraction = 0.8",
        "authority_fraction = 0.8\ncoast_hold_margin = \"1 ft\"",
    )
    .replacen(
        "station_keeping = \"30 s\"",
        "station_keeping = \"30 s\"\ntrack_rate = \"0.3 deg/s\"",
        1,
    );
    let m = load_mission_str(&t, &mission_path()).unwrap_or_else(|e| panic!("{e}"));
    let r = m.rendezvous.expect("[rendezvous]");
    assert!((r.track_rate_rad_s.unwrap() - 0.3f64.to_radians()).abs() < 1e-15);
    assert!((r.docking.unwrap().coast_hold_margin_m - 0.3048).abs() < 1e-12);
    // Absent: the group's maneuver rate and no margin.
    let m = load_mission_str(&GOOD_TEXT, &mission_path()).unwrap_or_else(|e| panic!("{e}"));
    let r = m.rendezvous.expect("[rendezvous]");
    assert!(r.track_rate_rad_s.is_none());
    assert_eq!(r.docking.unwrap().coast_hold_margin_m, 0.0);
}

#[test]
fn bad_docking_post_contact_pulse_longer_than_the_cycle() {
    let t = edit(
        "authority_fraction = 0.8",
        "authority_fraction = 0.8\npost_contact_pulse = \"0.5 s\"",
    );
    run(
        &t,
        want(
            "\"0.5 s\"",
            "rendezvous.docking.post_contact_pulse",
            "longer than the docking cycle (0.2 s)",
            "0 s (none) up to one cycle",
        ),
    );
}

#[test]
fn bad_docking_post_contact_interval_not_positive() {
    let t = edit(
        "authority_fraction = 0.8",
        "authority_fraction = 0.8\npost_contact_interval = \"0 s\"",
    );
    run(
        &t,
        want(
            "\"0 s\"",
            "rendezvous.docking.post_contact_interval",
            "is not positive",
            "post_contact_interval > 0",
        ),
    );
}

#[test]
fn regress_docking_post_contact_thrust_is_read() {
    let t = edit(
        "authority_fraction = 0.8",
        "authority_fraction = 0.8\npost_contact_pulse = \"80 ms\"\npost_contact_interval = \"3 s\"",
    );
    let m = load_mission_str(&t, &mission_path()).unwrap_or_else(|e| panic!("{e}"));
    let d = m.rendezvous.and_then(|r| r.docking).expect("docking");
    assert!((d.post_contact_pulse_s - 0.08).abs() < 1e-15);
    assert_eq!(d.post_contact_interval_s, 3.0);
    // Absent: none, every 2 s.
    let m = load_mission_str(&GOOD_TEXT, &mission_path()).unwrap_or_else(|e| panic!("{e}"));
    let d = m.rendezvous.and_then(|r| r.docking).expect("docking");
    assert_eq!(
        (d.post_contact_pulse_s, d.post_contact_interval_s),
        (0.0, 2.0)
    );
}

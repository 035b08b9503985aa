//! Bad mission input: each case is one clear diagnostic with file, line, column, key path,
//! message and what was expected; never a panic. The vehicle files are the repository's.

#[allow(unused_imports)]
use diag_common::{Want, check, locate, want};
use missions::error::MissionError;
use missions::load::load_mission_str;
use std::path::{Path, PathBuf};

mod diag_common;

const GOOD: &str = diag_common::BASE_MISSION;

/// A mission path in the missions/ folder (the file itself need not exist).
fn mission_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("bad.toml")
}

/// `GOOD` with the first `from` replaced by `to` (which must occur).
fn edit(from: &str, to: &str) -> String {
    assert!(GOOD.contains(from), "{from:?} not in the base mission");
    GOOD.replacen(from, to, 1)
}

fn error_of(text: &str) -> MissionError {
    diag_common::error_of(text, &mission_path())
}

fn run(text: &str, w: Want<'_>) -> MissionError {
    diag_common::run(text, &mission_path(), w)
}

#[test]
fn regress_bad_input_base_mission_is_good() {
    if let Err(e) = load_mission_str(GOOD, &mission_path()) {
        panic!("{e}");
    }
}

#[test]
fn regress_bad_input_unknown_key() {
    let t = edit("seed = 7", "seed = 7\nduraton = \"1 d\"");
    let e = run(
        &t,
        want(
            "duraton",
            "mission.duraton",
            "unknown key \"duraton\" in [mission]",
            "one of: name, description, epoch, duration, seed",
        ),
    );
    assert!(matches!(e, MissionError::Invalid(_)));
    // The exact line, as the CLI prints it.
    assert!(e.to_string().ends_with(
        "6:1: mission.duraton: unknown key \"duraton\" in [mission]; expected one of: name, \
         description, epoch, duration, seed"
    ));
}

#[test]
fn regress_bad_input_wrong_type() {
    let t = edit("seed = 7", "seed = \"seven\"");
    run(
        &t,
        want(
            "\"seven\"",
            "mission.seed",
            "invalid type: string \"seven\"",
            "a non-negative integer",
        ),
    );
}

#[test]
fn regress_bad_input_missing_key() {
    let t = edit("epoch = \"2026-12-14T12:00:00Z\"\n", "");
    run(
        &t,
        want(
            "[mission]",
            "mission.epoch",
            "missing key \"epoch\" in [mission]",
            "a value for \"epoch\"",
        ),
    );
}

#[test]
fn regress_bad_input_unparseable_unit() {
    let t = edit("duration = \"2 h\"", "duration = \"2 hours\"");
    run(
        &t,
        want(
            "\"2 hours\"",
            "mission.duration",
            "unknown unit \"hours\"",
            "a time: s, ms, min, h, d",
        ),
    );
}

#[test]
fn regress_bad_input_unit_of_wrong_dimension() {
    let t = edit("step = \"0.1 s\"", "step = \"0.1 m\"");
    run(
        &t,
        want(
            "\"0.1 m\"",
            "integrator.powered.step",
            "\"m\" is a unit of length, not of time",
            "a time: s, ms, min, h, d",
        ),
    );
}

#[test]
fn regress_bad_input_eccentricity_not_elliptic() {
    let t = edit("e = 0.0", "e = 1.2");
    run(
        &t,
        want(
            "1.2",
            "vehicles[0].initial_state.elements.e",
            "eccentricity 1.2 is not elliptic",
            "0 <= e < 1",
        ),
    );
}

#[test]
fn regress_bad_input_inclination_in_bare_degrees() {
    let t = edit("i = \"50 deg\"", "i = 50");
    let e = run(
        &t,
        want(
            "50,",
            "vehicles[0].initial_state.elements.i",
            "inclination 50 rad",
            "0 deg <= inclination <= 180 deg",
        ),
    );
    assert!(e.to_string().contains("hint: a bare number is in radians"));
}

#[test]
fn regress_bad_input_missing_vehicle_file() {
    let t = edit("../vehicles/skylab.toml", "../vehicles/skylab_b.toml");
    let e = run(
        &t,
        want(
            "\"../vehicles/skylab_b.toml\"",
            "vehicles[0].file",
            "vehicle file \"../vehicles/skylab_b.toml\" not found",
            "relative to the mission file's folder",
        ),
    );
    match e {
        MissionError::MissingVehicleFile { tried, .. } => {
            assert!(
                tried[0].ends_with("missions/../vehicles/skylab_b.toml"),
                "{tried:?}"
            );
        }
        other => panic!("{other}"),
    }
}

#[test]
fn regress_bad_input_quaternion_not_unit() {
    let t = edit("quaternion = [0, 0, 0, 1]", "quaternion = [0, 0, 0.1, 1]");
    run(
        &t,
        want(
            "[0, 0, 0.1, 1]",
            "vehicles[1].initial_attitude.quaternion",
            "has norm 1.004987562112",
            "norm within 1e-9 of 1",
        ),
    );
}

#[test]
fn regress_bad_input_relative_to_unknown_vehicle() {
    let t = edit("to = \"skylab\"", "to = \"mir\"");
    run(
        &t,
        want(
            "\"mir\"",
            "vehicles[1].initial_state.relative.to",
            "unknown vehicle \"mir\"",
            "one of: skylab, orbiter",
        ),
    );
}

#[test]
fn regress_bad_input_relative_to_itself() {
    let t = edit("to = \"skylab\"", "to = \"orbiter\"");
    run(
        &t,
        want(
            "\"orbiter\", frame",
            "vehicles[1].initial_state.relative.to",
            "relative to itself",
            "another vehicle",
        ),
    );
}

#[test]
fn regress_bad_input_relative_cycle() {
    let t = edit(
        "initial_state = { elements = { altitude = \"435 km\", e = 0.0, i = \"50 deg\", raan = \"0 deg\", argp = \"0 deg\", true_anomaly = \"0 deg\" } }",
        "initial_state = { relative = { to = \"orbiter\", frame = \"lvlh\", r = [0, 1, 0], v = [0, 0, 0] } }",
    );
    run(
        &t,
        want(
            "\"orbiter\", frame",
            "vehicles[0].initial_state.relative.to",
            "relative states form a cycle: skylab -> orbiter -> skylab",
            "ends at a vehicle given by elements or eci",
        ),
    );
}

#[test]
fn regress_bad_input_duplicate_vehicle_name() {
    let t = edit("name = \"orbiter\"", "name = \"skylab\"");
    let after = t
        .find("[[vehicles]]\nname = \"skylab\"\nrole = \"orbiter\"")
        .unwrap_or(0);
    run(
        &t,
        Want {
            needle: "\"skylab\"",
            after,
            key: "vehicles[1].name",
            message: "duplicate vehicle name \"skylab\"",
            expected: "a vehicle name used once",
        },
    );
}

#[test]
fn regress_bad_input_two_orbiters() {
    let t = edit("role = \"target\"", "role = \"orbiter\"");
    let after = t.find("name = \"orbiter\"").unwrap_or(0);
    run(
        &t,
        Want {
            needle: "\"orbiter\"",
            after: after + 16,
            key: "vehicles[1].role",
            message: "a second orbiter: vehicles[0] is already the orbiter",
            expected: "exactly one orbiter",
        },
    );
}

#[test]
fn regress_bad_input_no_orbiter() {
    let start = GOOD.find("[[vehicles]]\nname = \"orbiter\"").unwrap_or(0);
    let end = GOOD.find("[[timeline]]").unwrap_or(0);
    let t = format!("{}{}", &GOOD[..start], &GOOD[end..]);
    run(
        &t,
        want(
            "[[vehicles]]",
            "vehicles",
            "no vehicle has role = \"orbiter\"",
            "exactly one orbiter",
        ),
    );
}

#[test]
fn regress_bad_input_command_after_mission_end() {
    let t = edit("at = \"30 min\"", "at = \"119.99 min\"");
    run(
        &t,
        want(
            "\"119.99 min\"",
            "timeline[1].at",
            "after the mission ends at 7200 s",
            "at + duration <= mission.duration",
        ),
    );
}

#[test]
fn regress_bad_input_unknown_engine() {
    let t = edit("\"oms_right\"]", "\"oms_center\"]");
    run(
        &t,
        want(
            "\"oms_center\"",
            "timeline[0].engines[1]",
            "vehicle \"orbiter\" has no engine \"oms_center\"",
            "one of: oms_left, oms_right",
        ),
    );
}

#[test]
fn regress_bad_input_gimbal_beyond_limit() {
    let t = edit("pitch = \"1 deg\"", "pitch = \"5 deg\"");
    run(
        &t,
        want(
            "\"5 deg\"",
            "timeline[0].gimbal.pitch",
            "pitch 5.0000 deg is beyond the 4.0000 deg gimbal limit of engine \"oms_left\"",
            "|pitch| <= 4.0000 deg",
        ),
    );
}

#[test]
fn regress_bad_input_jet_below_minimum_on_time() {
    let t = edit("duration = \"2 s\"", "duration = \"50 ms\"");
    run(
        &t,
        want(
            "\"50 ms\"",
            "timeline[1].duration",
            "below the 0.08 s minimum on-time of jet \"L1A\"",
            "duration >= 0.08 s",
        ),
    );
}

#[test]
fn regress_bad_input_syntax_error() {
    let t = edit("name = \"bad\"", "name = \"bad");
    let e = error_of(&t);
    let d = match e.diagnostic() {
        Some(d) => d.clone(),
        None => panic!("{e}"),
    };
    assert_eq!(d.file, mission_path());
    assert_eq!(d.line, 2, "{d}");
    assert!(d.message.contains("invalid basic string"), "{d}");
    assert!(d.expected.as_deref().unwrap_or("").contains('"'), "{d}");
}

#[test]
fn regress_bad_input_negative_interval() {
    let t = edit("coast_interval = \"60 s\"", "coast_interval = \"-60 s\"");
    run(
        &t,
        want(
            "\"-60 s\"",
            "telemetry.coast_interval",
            "interval -60 s is out of range",
            "0 < interval <= 100 d",
        ),
    );
}

#[test]
fn regress_bad_input_bad_epoch() {
    let t = edit("2026-12-14T12:00:00Z", "2026-13-14T12:00:00Z");
    run(
        &t,
        want(
            "\"2026-13-14T12:00:00Z\"",
            "mission.epoch",
            "month must be 1..=12",
            "an ISO 8601 UTC instant",
        ),
    );
}

#[test]
fn regress_bad_input_unknown_gravity_model() {
    let t = edit("gravity = \"j2j3j4\"", "gravity = \"j5\"");
    run(
        &t,
        want(
            "\"j5\"",
            "environment.gravity",
            "unknown value \"j5\"",
            "one of: none, point_mass, j2, j2j3j4",
        ),
    );
}

#[test]
fn regress_bad_input_integrator_setting_of_other_method() {
    let t = edit(
        "max_step = \"600 s\" }",
        "max_step = \"600 s\", step = \"1 s\" }",
    );
    run(
        &t,
        want(
            "\"1 s\"",
            "integrator.coast.step",
            "\"step\" is not a setting of dop853",
            "dop853 takes rtol, atol, max_step",
        ),
    );
}

#[test]
fn regress_bad_input_two_initial_state_forms() {
    let t = edit(
        "true_anomaly = \"0 deg\" } }",
        "true_anomaly = \"0 deg\" }, eci = { r = [7e6, 0, 0], v = [0, 7.5e3, 0] } }",
    );
    run(
        &t,
        want(
            "{ elements",
            "vehicles[0].initial_state",
            "found elements and eci",
            "exactly one of elements, eci, relative",
        ),
    );
}

#[test]
fn regress_bad_input_key_of_other_command() {
    let t = edit(
        "jets = [\"L1A\", \"R1A\"]",
        "jets = [\"L1A\", \"R1A\"]\nengines = [\"oms_left\"]",
    );
    run(
        &t,
        want(
            "[\"oms_left\"]\n",
            "timeline[1].engines",
            "\"engines\" does not apply to jet_fire",
            "jet_fire takes jets and duration",
        ),
    );
}

#[test]
fn regress_bad_input_overlapping_burns() {
    let t = edit("jets = [\"L1A\", \"R1A\"]", "jets = [\"L1A\", \"R1A\"]")
        .replacen("at = \"30 min\"", "at = \"10.5 min\"", 1)
        .replacen("command = \"jet_fire\"", "command = \"engine_burn\"", 1)
        .replacen("jets = [\"L1A\", \"R1A\"]", "engines = [\"oms_left\"]", 1);
    run(
        &t,
        want(
            "\"10.5 min\"",
            "timeline[1].at",
            "engine \"oms_left\" is still commanded by timeline[0] (600 s to 660 s)",
            "do not overlap",
        ),
    );
}

#[test]
fn regress_bad_input_error_in_vehicle_file_is_located_there() {
    let dir = std::env::temp_dir().join(format!("rvd-bad-vehicle-{}", std::process::id()));
    if let Err(e) = std::fs::create_dir_all(&dir) {
        panic!("{e}");
    }
    let orbiter = Path::new(env!("CARGO_MANIFEST_DIR")).join("../vehicles/orbiter.toml");
    let good = match std::fs::read_to_string(&orbiter) {
        Ok(s) => s,
        Err(e) => panic!("{e}"),
    };
    let bad = good.replacen("thrust = \"10000 lbf\"", "thrust = \"10000 lbs\"", 1);
    let vehicle_path = dir.join("orbiter.toml");
    if let Err(e) = std::fs::write(&vehicle_path, &bad) {
        panic!("{e}");
    }
    let t = edit(
        "\"../vehicles/orbiter.toml\"",
        &format!("{:?}", vehicle_path.display().to_string()),
    );
    let e = error_of(&t);
    let d = match &e {
        MissionError::Vehicle {
            source,
            referenced_at,
        } => {
            assert_eq!(referenced_at.key_path, "vehicles[1].file");
            match source.diagnostic() {
                Some(d) => d.clone(),
                None => panic!("{e}"),
            }
        }
        other => panic!("{other}"),
    };
    check(
        &bad,
        &d,
        &vehicle_path,
        want(
            "\"10000 lbs\"",
            "engines[0].thrust",
            "unknown unit \"lbs\"",
            "a force: N, kN, lbf",
        ),
    );
    assert!(e.to_string().contains("note: "), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn regress_bad_input_unreadable_mission_file() {
    let missing = Path::new(env!("CARGO_MANIFEST_DIR")).join("no_such_mission.toml");
    match missions::load::load_mission(&missing) {
        Err(MissionError::Io { path, .. }) => assert_eq!(path, missing),
        other => panic!("{other:?}"),
    }
}

#[test]
fn regress_bad_input_unknown_array_of_tables() {
    let t = edit(
        "[[timeline]]\nat = \"10 min\"",
        "[[timelines]]\nat = \"10 min\"",
    );
    run(
        &t,
        want(
            "timelines",
            "timelines",
            "unknown key \"timelines\" at the top level",
            "one of: mission, environment, integrator, telemetry, output, vehicles, timeline",
        ),
    );
}

#[test]
fn regress_bad_input_bare_toml_datetime_epoch_is_accepted() {
    let t = edit(
        "epoch = \"2026-12-14T12:00:00Z\"",
        "epoch = 2026-12-14T12:00:00Z",
    );
    match load_mission_str(&t, &mission_path()) {
        Ok(m) => assert_eq!(m.epoch.to_string(), "2026-12-14T12:00:00Z"),
        Err(e) => panic!("{e}"),
    }
    // A local date-time (no Z) is still rejected, at the value.
    let t = edit(
        "epoch = \"2026-12-14T12:00:00Z\"",
        "epoch = 2026-12-14T12:00:00",
    );
    run(
        &t,
        want(
            "2026-12-14T12:00:00\n",
            "mission.epoch",
            "must end in `Z` (UTC)",
            "an ISO 8601 UTC instant",
        ),
    );
}

#[test]
fn regress_bad_input_mutations_never_panic() {
    // Delete or overwrite characters all over the base mission: every result is Ok or a
    // located error, never a panic, and every error's line and column lie in the text.
    let chars: Vec<(usize, char)> = GOOD.char_indices().collect();
    let mut errors = 0;
    for (n, &(i, c)) in chars.iter().enumerate().step_by(3) {
        let replacement = ["", "\"", "[", "=", "0", "-", "x", "{"][n % 8];
        let text = format!("{}{}{}", &GOOD[..i], replacement, &GOOD[i + c.len_utf8()..]);
        let result = std::panic::catch_unwind(|| load_mission_str(&text, &mission_path()));
        match result {
            Err(_) => panic!("panic at byte {i} with {replacement:?}"),
            Ok(Ok(_)) => {}
            Ok(Err(e)) => {
                errors += 1;
                if let Some(d) = e.diagnostic() {
                    let lines = text.lines().count() + 1;
                    assert!(d.line >= 1 && d.line <= lines && d.column >= 1, "{d}");
                }
            }
        }
    }
    assert!(errors > 100, "only {errors} mutations were rejected");
}

/// The orbiter entry of the base mission with a `propellant` loading line.
fn with_loading(line: &str) -> String {
    edit(
        "initial_attitude = { frame = \"eci\", quaternion = [0, 0, 0, 1] }",
        &format!("initial_attitude = {{ frame = \"eci\", quaternion = [0, 0, 0, 1] }}\n{line}"),
    )
}

#[test]
fn regress_bad_input_propellant_loading() {
    // A loading below the file's: accepted, and it changes the tank.
    let t = with_loading("propellant = { oms_left = \"8000 kg\", rcs_forward = \"1000 lb\" }");
    let m = load_mission_str(&t, &mission_path()).unwrap_or_else(|e| panic!("{e}"));
    let o = m.vehicles.iter().find(|v| v.name == "orbiter").unwrap();
    let kg = |n: &str| {
        o.model
            .tanks
            .iter()
            .find(|k| k.name == n)
            .unwrap()
            .propellant_kg
    };
    assert_eq!(kg("oms_left"), 8000.0);
    assert!((kg("rcs_forward") - 453.59237).abs() < 1e-6);
    assert_eq!(kg("oms_right"), 10830.0);
    // An unknown tank, more than the tank holds, a negative load, a wrong dimension.
    run(
        &with_loading("propellant = { oms_centre = \"100 kg\" }"),
        want(
            "\"100 kg\"",
            "vehicles[1].propellant.oms_centre",
            "vehicle `orbiter` has no tank `oms_centre`",
            "one of: oms_left, oms_right, rcs_forward, rcs_aft",
        ),
    );
    run(
        &with_loading("propellant = { oms_left = \"11000 kg\" }"),
        want(
            "\"11000 kg\"",
            "vehicles[1].propellant.oms_left",
            "11000 kg is more than tank `oms_left` holds (10830 kg, the vehicle file's load)",
            "0 <= load <= 10830 kg",
        ),
    );
    let e = error_of(&with_loading("propellant = { oms_left = \"-1 kg\" }"));
    assert!(
        e.to_string().contains("vehicles[1].propellant.oms_left"),
        "{e}"
    );
    let e = error_of(&with_loading("propellant = { oms_left = \"1 m\" }"));
    assert!(e.to_string().contains("not of mass"), "{e}");
}

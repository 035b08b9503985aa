//! Navigation in the loop (GitHub issue 4): the flight software estimates the vehicles from
//! its sensors during a run, says so in the summary and the telemetry, and rejects and counts
//! the radar frames that carry nothing.

use missions::load::{load_mission, load_mission_str};
use missions::model::Mission;
use missions::runner::fsw::{NavSummary, marks_topic, relative_topic};
use missions::runner::{RunOptions, RunReport, run_mission, run_mission_headless};
use missions::summary::{Outcome, Summary};
use serde_json::Value;
use std::path::{Path, PathBuf};

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
}

fn out(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("rvd-nav-{}-{name}", std::process::id()))
}

/// A shipped mission, its text edited by `(from, to)` pairs (each must match).
fn shipped(file: &str, edits: &[(&str, &str)]) -> Mission {
    let path = root().join("missions").join(file);
    let mut text = match std::fs::read_to_string(&path) {
        Ok(t) => t,
        Err(e) => panic!("{}: {e}", path.display()),
    };
    for (from, to) in edits {
        assert!(text.contains(from), "{file}: `{from}` not found");
        text = text.replacen(from, to, 1);
    }
    match load_mission_str(&text, &path) {
        Ok(m) => m,
        Err(e) => panic!("{e}"),
    }
}

fn fly(mission: &Mission, name: &str) -> (RunReport, PathBuf) {
    let dir = out(name);
    let report = match run_mission(
        mission,
        &RunOptions {
            out_dir: dir.clone(),
        },
        &mut |_| {},
    ) {
        Ok(r) => r,
        Err(e) => panic!("{e}"),
    };
    assert_eq!(report.summary.outcome, Outcome::Completed, "{name}");
    (report, dir)
}

fn nav(s: &Summary) -> &NavSummary {
    match &s.nav {
        Some(n) => n,
        None => panic!("no navigation summary"),
    }
}

fn messages(report: &RunReport, topic: &str) -> Vec<Value> {
    let r = match sim::telemetry::TelemetryReader::open(&report.telemetry_path) {
        Ok(r) => r,
        Err(e) => panic!("{e}"),
    };
    match r.read_json::<Value>(topic) {
        Ok(v) => v.into_iter().map(|(_, m)| m).collect(),
        Err(e) => panic!("{e}"),
    }
}

fn f(m: &Value, key: &str, i: usize) -> f64 {
    m[key][i].as_f64().unwrap_or(f64::NAN)
}

#[test]
fn nav_loop_radar_coast_converges_within_three_sigma() {
    // 20 km behind Skylab with the radar tracking for two orbits: the AIR initialises the
    // relative filter from two fixes, and its error ends small, well below its first error
    // and within 3 sigma on every axis.
    let mission = match load_mission(&root().join("missions/nav_coast.toml")) {
        Ok(m) => m,
        Err(e) => panic!("{e}"),
    };
    let (report, dir) = fly(&mission, "coast20");
    let s = &report.summary;
    assert!(
        s.navigation
            .starts_with("navigated: the flight software estimates")
    );
    let n = nav(s);
    let rel = n.relative.as_ref().unwrap_or_else(|| panic!("no relative"));
    assert_eq!(rel.source, "filter");
    assert_eq!(rel.initialized_at_s, Some(300.0));
    let radar = n.radar.as_ref().unwrap_or_else(|| panic!("no radar"));
    assert!(radar.frames_incorporated > 300, "{radar:?}");
    assert_eq!(radar.marks.rejected, 0, "{radar:?}");

    let samples: Vec<Value> = messages(&report, &relative_topic("orbiter"))
        .into_iter()
        .filter(|m| m["source"] == "filter")
        .collect();
    let first = &samples[0];
    let last = &samples[samples.len() - 1];
    let norm = |m: &Value, k: &str| (0..3).map(|i| f(m, k, i).powi(2)).sum::<f64>().sqrt();
    let (e0, e1) = (norm(first, "error_r_lvlh_m"), norm(last, "error_r_lvlh_m"));
    let (s0, s1) = (norm(first, "sigma_r_lvlh_m"), norm(last, "sigma_r_lvlh_m"));
    println!(
        "relative error: at the AIR {e0:.1} m (sigma {s0:.1} m), final {e1:.1} m: {:?} sigma {:?}",
        rel.error_r_lvlh_m, rel.sigma_r_lvlh_m
    );
    // The AIR's uncertainty (about 100 m at 20 km) shrinks to metres; the error ends far
    // below both it and the 1 km of the initial onboard state.
    assert!(
        e1 < 30.0 && e1 < 0.25 * s0 && s1 < 0.25 * s0,
        "{e0} {s0} -> {e1} {s1}"
    );
    assert!(rel.within_3_sigma, "{rel:?}");
    for i in 0..3 {
        assert!(
            rel.error_r_lvlh_m[i].abs() < 3.0 * rel.sigma_r_lvlh_m[i],
            "{rel:?}"
        );
        assert!(
            rel.error_v_lvlh_m_s[i].abs() < 3.0 * rel.sigma_v_lvlh_m_s[i],
            "{rel:?}"
        );
        assert!(f(last, "sigma_r_lvlh_m", i) < f(first, "sigma_r_lvlh_m", i));
    }
    // Consistent over the run, not only at the end: after the first orbit, 95 % of the
    // samples are within 3 sigma on each position axis.
    let late: Vec<&Value> = samples
        .iter()
        .filter(|m| m["met_s"].as_f64().unwrap_or(0.0) > 5_500.0)
        .collect();
    for i in 0..3 {
        let inside = late
            .iter()
            .filter(|m| f(m, "error_r_lvlh_m", i).abs() <= 3.0 * f(m, "sigma_r_lvlh_m", i))
            .count();
        assert!(
            inside * 100 >= 95 * late.len(),
            "axis {i}: {inside}/{}",
            late.len()
        );
    }
    // Each frame is a marks message with its four quantities; accepted marks carry residuals.
    let marks = messages(&report, &marks_topic("orbiter"));
    assert_eq!(marks.len() as u64, radar.frames);
    let filtered: Vec<&Value> = marks.iter().filter(|m| m["usage"] == "filter").collect();
    assert!(
        filtered
            .iter()
            .all(|m| m["marks"].as_array().map_or(0, Vec::len) == 4)
    );
    assert!(
        filtered
            .iter()
            .all(|m| m["marks"][0]["residual"].is_number())
    );
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn nav_loop_truth_mode_has_no_navigation_error_and_says_so() {
    let mission = shipped(
        "nav_coast.toml",
        &[
            ("mode = \"navigated\"", "mode = \"truth\""),
            ("duration = \"3 h\"", "duration = \"20 min\""),
        ],
    );
    let (report, dir) = fly(&mission, "truth");
    let s = &report.summary;
    assert_eq!(
        s.navigation,
        "truth: DEBUG, the flight software is given the true state"
    );
    let n = nav(s);
    assert_eq!(n.mode, "truth");
    assert_eq!(n.inertial.position_error_m, 0.0);
    assert_eq!(n.inertial.velocity_error_m_s, 0.0);
    // The same quaternion on both sides: q q^-1 is the identity only to rounding.
    assert!(
        n.inertial.attitude_error_deg < 1e-12,
        "{}",
        n.inertial.attitude_error_deg
    );
    let rel = n.relative.as_ref().unwrap_or_else(|| panic!("no relative"));
    assert_eq!(rel.source, "truth");
    assert_eq!(rel.position_error_m, 0.0);
    assert!(n.radar.is_none(), "no sensor is sampled in mode truth");
    let r = match sim::telemetry::TelemetryReader::open(&report.telemetry_path) {
        Ok(r) => r,
        Err(e) => panic!("{e}"),
    };
    assert!(r.meta().navigation_mode.starts_with("truth: DEBUG"));
    assert!(!r.topics().contains(&marks_topic("orbiter")));
    for m in messages(&report, &relative_topic("orbiter")) {
        assert_eq!(m["source"], "truth");
        for i in 0..3 {
            assert_eq!(f(&m, "error_r_lvlh_m", i), 0.0, "{m}");
        }
    }
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn nav_loop_radar_beyond_range_is_rejected_counted_and_never_used() {
    // coast.toml: Skylab 40 km away, beyond the radar's 22 km. Every frame the radar takes
    // while it searches has nothing; each quantity is rejected and counted, the filter never
    // starts, and the orbiter navigates on its IMU alone.
    let mission = shipped(
        "coast.toml",
        &[("duration = \"1 d\"", "duration = \"2 h\"")],
    );
    let (report, dir) = fly(&mission, "far");
    let n = nav(&report.summary);
    let radar = n.radar.as_ref().unwrap_or_else(|| panic!("no radar"));
    assert_eq!(radar.frames, 121, "a search frame every 60 s, t = 0 to 2 h");
    assert_eq!(radar.frames_valid, 0);
    assert_eq!(radar.frames_incorporated, 0);
    assert_eq!(radar.marks.accepted, 0);
    assert_eq!(radar.marks.rejected, 4 * radar.frames);
    assert_eq!(radar.marks.sensor_invalid, 4 * radar.frames);
    let rel = n.relative.as_ref().unwrap_or_else(|| panic!("no relative"));
    assert_eq!(rel.source, "none");
    assert_eq!(rel.initialized_at_s, None);
    let marks = messages(&report, &marks_topic("orbiter"));
    assert_eq!(marks.len() as u64, radar.frames);
    for m in &marks {
        assert_eq!(m["status"], "out_of_range");
        assert_eq!(m["usage"], "awaiting_initialization");
        for q in m["marks"].as_array().map_or(&[][..], Vec::as_slice) {
            assert_eq!(q["outcome"], "rejected");
            assert_eq!(q["reason"], "sensor_invalid");
            assert!(q["measured"].is_null());
        }
    }
    let last = &marks[marks.len() - 1];
    assert_eq!(
        last["counters"]["rejected"].as_u64(),
        Some(4 * radar.frames)
    );
    for m in messages(&report, &relative_topic("orbiter")) {
        assert_eq!(m["source"], "none");
        assert!(m["r_lvlh_m"][0].is_null() && m["true_r_lvlh_m"][0].is_number());
    }
    assert_eq!(n.inertial.imu.rejected, 0);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn nav_loop_burn_is_navigated_through_its_command_window() {
    // With exact initial states the onboard state after the 60 m/s open-loop burn is off by
    // the IMU's errors only: average-g integrated the sensed delta-v in 1 s cycles.
    let mission = shipped(
        "open_loop_burn.toml",
        &[
            ("orbiter_position = \"1 km\"", "orbiter_position = \"0 m\""),
            (
                "orbiter_velocity = \"1 m/s\"",
                "orbiter_velocity = \"0 m/s\"",
            ),
            (
                "orbiter_attitude = \"0.05 deg\"",
                "orbiter_attitude = \"0 deg\"",
            ),
            ("duration = \"1.5 h\"", "duration = \"20 min\""),
        ],
    );
    let (report, dir) = fly(&mission, "burn");
    let s = &report.summary;
    let n = nav(s);
    let dv = s.vehicles[0].dv_sensed_m_s;
    println!("burn: sensed {dv:.3} m/s; nav error {:?}", n.inertial);
    assert!(dv > 50.0);
    // Accelerometer bias (50 ug) and scale factor (100 ppm) over the window: centimetres per
    // second, against the 60 m/s a missed burn would leave.
    assert!(n.inertial.velocity_error_m_s < 0.2, "{:?}", n.inertial);
    assert!(n.inertial.position_error_m < 200.0, "{:?}", n.inertial);
    assert_eq!(n.inertial.imu.rejected, 0);
    // 10 coast cycles of 60 s to the burn, about 100 one-second cycles in its window, then
    // 60 s cycles again.
    assert!(n.cycles > 100 && n.cycles < 140, "{}", n.cycles);
    let _ = std::fs::remove_dir_all(dir);
}

/// open_loop_burn.toml without its burn, with exact initial states and `edits`.
fn coasting_orbiter(edits: &[(&str, &str)]) -> Mission {
    let path = root().join("missions/open_loop_burn.toml");
    let text = match std::fs::read_to_string(&path) {
        Ok(t) => t,
        Err(e) => panic!("{e}"),
    };
    let (a, b) = match (text.find("[[timeline]]"), text.find("# Navigation (")) {
        (Some(a), Some(b)) => (a, b),
        _ => panic!("open_loop_burn.toml has no timeline or no navigation table"),
    };
    let mut text = format!("{}{}", &text[..a], &text[b..]);
    let mut all = vec![
        ("orbiter_position = \"1 km\"", "orbiter_position = \"0 m\""),
        (
            "orbiter_velocity = \"1 m/s\"",
            "orbiter_velocity = \"0 m/s\"",
        ),
        ("duration = \"1.5 h\"", "duration = \"95 min\""),
    ];
    all.extend_from_slice(edits);
    for (from, to) in all {
        assert!(text.contains(from), "`{from}` not found");
        text = text.replacen(from, to, 1);
    }
    match load_mission_str(&text, &path) {
        Ok(m) => m,
        Err(e) => panic!("{e}"),
    }
}

#[test]
fn nav_loop_average_g_coasts_like_the_orbit() {
    // Average-g with zero sensed delta-v is orbit propagation: one orbit of 1 s cycles and
    // the same orbit in 60 s precision cycles end within metres of the truth (exact initial
    // state; onboard J2 against the truth's J2-J4; accelerometer output below the coasting
    // threshold).
    let slow = run_mission_headless(&coasting_orbiter(&[]), &mut |_, _| {}, &mut |_| {});
    let fast = run_mission_headless(
        &coasting_orbiter(&[("coast_cycle = \"60 s\"", "coast_cycle = \"1 s\"")]),
        &mut |_, _| {},
        &mut |_| {},
    );
    let (slow, fast) = match (slow, fast) {
        (Ok(a), Ok(b)) => (a, b),
        (a, b) => panic!("{a:?} {b:?}"),
    };
    let (ns, nf) = (nav(&slow), nav(&fast));
    println!(
        "precision {:?} m; average-g {:?} m; cycles {} / {}",
        ns.inertial.error_r_lvlh_m, nf.inertial.error_r_lvlh_m, ns.cycles, nf.cycles
    );
    assert!(nf.cycles > 50 * ns.cycles);
    for n in [ns, nf] {
        assert!(n.inertial.position_error_m < 100.0, "{:?}", n.inertial);
        assert!(n.inertial.velocity_error_m_s < 0.1, "{:?}", n.inertial);
        assert_eq!(n.inertial.imu.rejected, 0);
    }
}

#[test]
fn nav_loop_headless_runs_fly_like_runs_with_telemetry() {
    // Monte Carlo batches rerun a headless run with telemetry: the flight software must not
    // depend on whether telemetry is written.
    let mission = shipped(
        "nav_coast.toml",
        &[("duration = \"3 h\"", "duration = \"30 min\"")],
    );
    let (report, dir) = fly(&mission, "headless");
    let headless = match run_mission_headless(&mission, &mut |_, _| {}, &mut |_| {}) {
        Ok(s) => s,
        Err(e) => panic!("{e}"),
    };
    assert_eq!(report.summary.nav, headless.nav);
    assert_eq!(report.summary.vehicles, headless.vehicles);
    let _ = std::fs::remove_dir_all(dir);
}

/// Each (from, to, key) edit of `text` (the mission file at `path`) is rejected with a
/// diagnostic at `key`, on a line of the file.
fn assert_each_bad_value_is_located(path: &Path, text: &str, cases: &[(&str, &str, &str)]) {
    for &(from, to, key) in cases {
        let bad = text.replacen(from, to, 1);
        assert_ne!(bad, text, "{from}");
        match load_mission_str(&bad, path) {
            Ok(_) => panic!("{to}: accepted"),
            Err(e) => {
                let d = e.diagnostic().unwrap_or_else(|| panic!("{e}"));
                assert_eq!(d.key_path, key, "{to}: {e}");
                assert!(d.line > 1, "{to}: {e}");
                println!("{e}");
            }
        }
    }
}

#[test]
fn nav_loop_bad_navigation_values_are_located() {
    let path = root().join("missions/nav_coast.toml");
    let text = match std::fs::read_to_string(&path) {
        Ok(t) => t,
        Err(e) => panic!("{e}"),
    };
    let cases = [
        ("cycle = \"1 s\"", "cycle = \"20 s\"", "navigation.cycle"),
        (
            "coast_cycle = \"60 s\"",
            "coast_cycle = \"0.5 s\"",
            "navigation.coast_cycle",
        ),
        (
            "radar_interval = \"30 s\"",
            "radar_interval = \"-3 s\"",
            "navigation.radar_interval",
        ),
        (
            "option = \"d\"",
            "option = \"c\"",
            "navigation.relative.biases",
        ),
        (
            "residual_gate = 5.0",
            "residual_gate = -1.0",
            "navigation.relative.residual_gate",
        ),
        (
            "range_floor = \"20 m\"",
            "range_floor = \"0 m\"",
            "navigation.relative.noise.range_floor",
        ),
        (
            "orbiter_position = \"1 km\"",
            "orbiter_position = \"-1 km\"",
            "navigation.initial_error.orbiter_position",
        ),
        (
            "mode = \"navigated\"",
            "mode = \"guessed\"",
            "navigation.mode",
        ),
        (
            "air_spacing = \"300 s\"",
            "air_spacing = \"300 m\"",
            "navigation.air_spacing",
        ),
    ];
    assert_each_bad_value_is_located(&path, &text, &cases);
}

#[test]
fn nav_loop_readme_navigation_table_loads_and_is_the_default() {
    let readme = match std::fs::read_to_string(root().join("missions/README.md")) {
        Ok(t) => t,
        Err(e) => panic!("{e}"),
    };
    let block = readme
        .split("```toml\n")
        .find(|b| b.starts_with("[navigation]"))
        .and_then(|b| b.split("```").next())
        .unwrap_or_else(|| panic!("no [navigation] example in missions/README.md"));
    let path = root().join("missions/coast.toml");
    let text = match std::fs::read_to_string(&path) {
        Ok(t) => t,
        Err(e) => panic!("{e}"),
    };
    let cut = text
        .find("# Navigation (")
        .unwrap_or_else(|| panic!("coast.toml has no navigation table"));
    let with_block = load_mission_str(&format!("{}{block}", &text[..cut]), &path);
    let without = load_mission_str(&text[..cut], &path);
    match (with_block, without) {
        (Ok(a), Ok(b)) => {
            assert_eq!(a.navigation, b.navigation);
            assert_eq!(a.navigation, missions::model::NavigationSettings::default());
        }
        (a, b) => panic!("{:?} {:?}", a.err(), b.err()),
    }
}

#[test]
fn nav_loop_a_priori_target_state_starts_the_filter_at_once() {
    // An uplinked target state (1 km, 1 m/s off per axis) instead of the AIR: the filter
    // runs from t = 0, every frame is used, and it converges the same way.
    let mission = shipped(
        "nav_coast.toml",
        &[
            ("initialization = \"air\"", "initialization = \"a_priori\""),
            ("air_spacing = \"300 s\"", ""),
            (
                "orbiter_attitude = \"0.01 deg\"",
                "orbiter_attitude = \"0.01 deg\"\ntarget_position = \"1 km\"\ntarget_velocity = \"1 m/s\"",
            ),
        ],
    );
    let s = match run_mission_headless(&mission, &mut |_, _| {}, &mut |_| {}) {
        Ok(s) => s,
        Err(e) => panic!("{e}"),
    };
    let n = nav(&s);
    let rel = n.relative.as_ref().unwrap_or_else(|| panic!("no relative"));
    let radar = n.radar.as_ref().unwrap_or_else(|| panic!("no radar"));
    assert_eq!(rel.initialized_at_s, Some(0.0));
    assert_eq!(radar.frames_incorporated, radar.frames);
    assert!(rel.within_3_sigma && rel.position_error_m < 30.0, "{rel:?}");
}

#[test]
fn nav_loop_orbit_navigation_and_alignment_bound_the_onboard_errors() {
    // missions/orbit_nav.toml: the orbiter alone for a day, 1 km / 1 m/s / 0.1 deg initial
    // errors. Beacons and the horizon sensor (9.6.1.3) hold the orbit, the star trackers
    // (9.6.2.1) the attitude; the same file with both off is IMU only.
    let with = shipped("orbit_nav.toml", &[]);
    let imu_only = shipped(
        "orbit_nav.toml",
        &[
            ("beacons = true", "beacons = false"),
            ("horizon = true", "horizon = false"),
            ("enabled = true", "enabled = false"),
        ],
    );
    let (rw, _) = fly(&with, "orbit-nav");
    let (ri, _) = fly(&imu_only, "orbit-nav-imu");
    let (nw, ni) = (nav(&rw.summary), nav(&ri.summary));
    let o = nw
        .orbit
        .as_ref()
        .unwrap_or_else(|| panic!("no orbit summary"));
    let a = nw
        .alignment
        .as_ref()
        .unwrap_or_else(|| panic!("no alignment summary"));
    println!(
        "orbit_nav: final position error {:.1} m (IMU only {:.0} m), attitude {:.4} deg (IMU \
         only {:.4} deg); beacon marks {} accepted / {} rejected, horizon {} / {}, W reinits \
         {}; alignments {} (no pair {}, rejected {}), last {:.4} -> {:.4} deg",
        nw.inertial.position_error_m,
        ni.inertial.position_error_m,
        nw.inertial.attitude_error_deg,
        ni.inertial.attitude_error_deg,
        o.beacon_marks.accepted,
        o.beacon_marks.rejected,
        o.horizon_marks.accepted,
        o.horizon_marks.rejected,
        o.w_reinitializations,
        a.applied,
        a.no_star_pair,
        a.rejected,
        a.last_error_before_deg.unwrap_or(f64::NAN),
        a.last_error_after_deg.unwrap_or(f64::NAN),
    );
    assert!(ni.orbit.is_none() && ni.alignment.is_none());
    assert!(ni.notes.iter().any(|n| n.contains("[navigation.orbit]")));
    assert!(!nw.notes.iter().any(|n| n.contains("[navigation.orbit]")));
    // The orbit: tens of metres with the marks, hundreds of kilometres without.
    assert!(nw.inertial.position_error_m < 100.0);
    assert!(ni.inertial.position_error_m > 1.0e5);
    assert!(o.beacon_marks.accepted > 500 && o.horizon_marks.accepted > 100);
    assert!(o.beacon_marks.residual_test * 100 < o.beacon_marks.accepted);
    // The attitude: the alignments take out the gyro drift.
    assert!(a.applied >= 1);
    assert!(a.last_error_after_deg.is_some_and(|e| e < 0.05));
    assert!(nw.inertial.attitude_error_deg < 0.5 * ni.inertial.attitude_error_deg);
    // Consistency in the loop: the error against the filter's own sigma, every 60 s.
    let msgs = messages(&rw, &missions::runner::fsw::inertial_topic("orbiter"));
    assert!(msgs.len() > 1000);
    let inside = msgs
        .iter()
        .filter(|m| {
            (0..3).all(|i| {
                f(m, "error_r_eci_m", i).abs() <= 3.0 * f(m, "sigma_r_eci_m", i)
                    && f(m, "error_v_eci_m_s", i).abs() <= 3.0 * f(m, "sigma_v_eci_m_s", i)
            })
        })
        .count();
    let frac = inside as f64 / msgs.len() as f64;
    println!(
        "orbit_nav: all six errors within 3 sigma in {:.1} % of samples",
        100.0 * frac
    );
    assert!(frac > 0.8);
    // Every mark in telemetry: its residual against its predicted sigma (normalised
    // innovation squared, 1 on average for a consistent filter), per quantity.
    let marks = messages(&rw, &missions::runner::fsw::orbit_marks_topic("orbiter"));
    let mut nis = std::collections::BTreeMap::<String, (f64, u64)>::new();
    let mut rejected = 0u64;
    for m in &marks {
        for k in m["marks"].as_array().unwrap_or(&Vec::new()) {
            if k["outcome"] == "accepted" {
                let q = format!(
                    "{}.{}",
                    k["source"].as_str().unwrap_or(""),
                    k["quantity"].as_str().unwrap_or("")
                );
                let r = k["residual"].as_f64().unwrap_or(f64::NAN)
                    / k["residual_sigma"].as_f64().unwrap_or(f64::NAN);
                let e = nis.entry(q).or_insert((0.0, 0));
                e.0 += r * r;
                e.1 += 1;
            } else {
                rejected += 1;
                assert!(k["reason"].is_string(), "{k}");
            }
        }
    }
    let last = marks.last().unwrap_or_else(|| panic!("no orbit marks"));
    assert_eq!(
        last["beacon_counters"]["accepted"].as_u64(),
        Some(o.beacon_marks.accepted)
    );
    assert_eq!(rejected, o.beacon_marks.rejected + o.horizon_marks.rejected);
    for (q, (sum, n)) in &nis {
        let mean = sum / *n as f64;
        println!("orbit_nav: {q}: {n} accepted, mean normalised residual squared {mean:.2}");
        assert!(*n > 100 && (0.3..3.0).contains(&mean), "{q}: {mean}");
    }
    assert_eq!(nis.len(), 3);
}

#[test]
fn nav_loop_bad_orbit_and_alignment_values_are_located() {
    let path = root().join("missions/orbit_nav.toml");
    let text = match std::fs::read_to_string(&path) {
        Ok(t) => t,
        Err(e) => panic!("{e}"),
    };
    let cases = [
        (
            "interval = \"60 s\"\nrange_noise",
            "interval = \"0 s\"\nrange_noise",
            "navigation.orbit.interval",
        ),
        (
            "residual_gate = 5.0",
            "residual_gate = 0.0",
            "navigation.orbit.residual_gate",
        ),
        (
            "range_noise = \"11.2 m\"",
            "range_noise = \"11.2 s\"",
            "navigation.orbit.range_noise",
        ),
        (
            "tolerance = \"0.1 deg\"",
            "tolerance = \"-0.1 deg\"",
            "navigation.alignment.tolerance",
        ),
        ("beacons = true", "beacon = true", "navigation.orbit.beacon"),
        (
            "file = \"../vehicles/orbiter.toml\"",
            "file = \"../vehicles/skylab.toml\"",
            "navigation.orbit.beacons",
        ),
    ];
    assert_each_bad_value_is_located(&path, &text, &cases);
}

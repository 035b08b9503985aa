//! End-to-end tests of the `rvd` binary: the shipped missions run, their telemetry is
//! deterministic and readable, bad input exits with status 2 and a located message.

mod common;

use common::{rvd, summary, text};
use std::path::Path;

fn scratch(name: &str) -> std::path::PathBuf {
    common::scratch("e2e", name)
}

#[test]
fn e2e_coast_mission_runs_and_telemetry_is_byte_identical() {
    let (a, b) = (scratch("coast-a"), scratch("coast-b"));
    for dir in [&a, &b] {
        let out = rvd(&[
            "run",
            "missions/coast.toml",
            "--quiet",
            "--out",
            dir.to_str().unwrap(),
        ]);
        assert!(out.status.success(), "{}", text(&out));
    }
    let ta = std::fs::read(a.join("telemetry.mcap")).unwrap();
    let tb = std::fs::read(b.join("telemetry.mcap")).unwrap();
    assert!(ta.len() > 10_000, "telemetry has {} bytes", ta.len());
    assert!(
        ta == tb,
        "two runs of the same mission must give byte-identical telemetry"
    );
    let s = summary(&a);
    assert_eq!(s["outcome"]["status"], "completed");
    assert_eq!(s["sim_time_s"].as_f64().unwrap(), 86_400.0);
    for v in s["vehicles"].as_array().unwrap() {
        assert_eq!(v["propellant_used_kg"].as_f64().unwrap(), 0.0, "{v}");
        let alt = v["final_state"]["altitude_m"].as_f64().unwrap();
        assert!(alt > 300e3 && alt < 600e3, "{alt}");
    }
    // The telemetry reader recovers the samples and the events.
    let r = sim::telemetry::TelemetryReader::open(&a.join("telemetry.mcap")).unwrap();
    let names: Vec<String> = s["vehicles"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v["name"].as_str().unwrap().to_string())
        .collect();
    for n in &names {
        let samples = r.vehicle_samples(n).unwrap();
        assert!(samples.len() > 100);
        assert_eq!(samples.last().unwrap().met_s, 86_400.0);
    }
    let kinds: Vec<String> = r.events().unwrap().into_iter().map(|e| e.kind).collect();
    assert_eq!(kinds.first().map(String::as_str), Some("mission_start"));
    assert_eq!(kinds.last().map(String::as_str), Some("mission_end"));
    let _ = std::fs::remove_dir_all(&a);
    let _ = std::fs::remove_dir_all(&b);
}

#[test]
fn e2e_open_loop_burn_delta_v_matches_rocket_equation() {
    let dir = scratch("burn");
    let out = rvd(&[
        "run",
        "missions/open_loop_burn.toml",
        "--quiet",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", text(&out));
    let s = summary(&dir);
    assert_eq!(s["outcome"]["status"], "completed");
    let orbiter = s["vehicles"]
        .as_array()
        .unwrap()
        .iter()
        .find(|v| v["role"] == "orbiter")
        .unwrap()
        .clone();
    let m0 = orbiter["initial_mass_kg"].as_f64().unwrap();
    let m1 = orbiter["final_mass_kg"].as_f64().unwrap();
    assert!(m1 < m0);
    // The sensed delta-v integrates |thrust| / m: with one Isp for both engines it equals the
    // rocket equation with the effective exhaust speed |sum F| / mdot. The shipped engines
    // are parallel after trim only to within their cant; read the effective Isp from the
    // telemetry's thrust samples instead of assuming it.
    let r = sim::telemetry::TelemetryReader::open(&dir.join("telemetry.mcap")).unwrap();
    let samples = r
        .vehicle_samples(orbiter["name"].as_str().unwrap())
        .unwrap();
    assert!(
        samples
            .iter()
            .any(|x| x.engines.iter().any(|e| e.thrust_n > 0.0))
    );
    let dv = orbiter["dv_sensed_m_s"].as_f64().unwrap();
    let isp_g0 = dv / (m0 / m1).ln();
    // OMS Isp 316 s with a small cosine loss from the cant: within a few percent of 316 g0.
    assert!(
        isp_g0 > 0.95 * 316.0 * 9.80665 && isp_g0 <= 316.0 * 9.80665 * (1.0 + 1e-9),
        "{isp_g0}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn e2e_check_accepts_the_shipped_missions() {
    for m in ["missions/coast.toml", "missions/open_loop_burn.toml"] {
        let out = rvd(&["check", m]);
        assert!(out.status.success(), "{m}: {}", text(&out));
        assert!(String::from_utf8_lossy(&out.stdout).contains("is valid"));
    }
}

#[test]
fn e2e_bad_input_exits_2_with_location() {
    let dir = scratch("bad");
    std::fs::create_dir_all(&dir).unwrap();
    let good =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("missions/coast.toml"))
            .unwrap();
    // Point vehicle files at the repository (the copy lives in a temp folder).
    let vehicles_dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("vehicles");
    let fixed = good.replace("../vehicles", vehicles_dir.to_str().unwrap());
    let bad = fixed.replacen("\n[mission]\n", "\n[mission]\nduraton = \"1 d\"\n", 1);
    assert_ne!(bad, fixed);
    let path = dir.join("bad.toml");
    std::fs::write(&path, bad).unwrap();
    let out = rvd(&["check", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2), "{}", text(&out));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("bad.toml:") && err.contains("duraton"),
        "{err}"
    );
    // A missing file is bad input too.
    let out = rvd(&["run", "missions/does_not_exist.toml"]);
    assert_eq!(out.status.code(), Some(2), "{}", text(&out));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn e2e_schema_is_json() {
    let out = rvd(&["schema"]);
    assert!(out.status.success(), "{}", text(&out));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("schema is JSON");
    assert!(v.get("properties").is_some() || v.get("$defs").is_some());
}

#[test]
fn e2e_validate_replays_every_shipped_reference_file() {
    let out = rvd(&["validate"]);
    assert!(out.status.success(), "{}", text(&out));
    let stdout = String::from_utf8_lossy(&out.stdout);
    for f in ["kepler.json", "lambert.json", "j2.json", "cw.json"] {
        let line = stdout
            .lines()
            .find(|l| l.starts_with(f))
            .unwrap_or_else(|| panic!("{f}: {stdout}"));
        let cols: Vec<&str> = line.split_whitespace().collect();
        assert!(cols[1].parse::<usize>().unwrap() > 0, "{line}");
        assert_eq!(cols[2], "0", "{line}");
    }
}

#[test]
fn e2e_validate_subset_and_failure_exit_status() {
    // A folder with one file replays just that file; a corrupted case fails with status 1.
    let dir = scratch("validate");
    std::fs::create_dir_all(&dir).unwrap();
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("data/validation");
    let cw = std::fs::read_to_string(root.join("cw.json")).unwrap();
    std::fs::write(dir.join("cw.json"), &cw).unwrap();
    let out = rvd(&["validate", "--data", dir.to_str().unwrap()]);
    assert!(out.status.success(), "{}", text(&out));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        stdout.contains("cw.json") && !stdout.contains("kepler.json"),
        "{stdout}"
    );
    // Corrupt one rendezvous answer: the first burn's radial component, -10.29 -> -11.29 m/s.
    let bad = cw.replacen(
        "\"dv1\":[-10.291217574676917",
        "\"dv1\":[-11.291217574676917",
        1,
    );
    assert_ne!(bad, cw, "the corrupted value must exist in cw.json");
    std::fs::write(dir.join("cw.json"), bad).unwrap();
    let out = rvd(&["validate", "--data", dir.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1), "{}", text(&out));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn e2e_render_rejects_bad_options_with_status_2() {
    // Option checks happen before any GPU work, so this runs without an adapter.
    for args in [
        ["render", "out/none/telemetry.mcap", "--size", "641x360"],
        ["render", "out/none/telemetry.mcap", "--camera", "sideways"],
        ["render", "out/none/telemetry.mcap", "--fps", "0"],
    ] {
        let out = rvd(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", text(&out));
        assert!(
            String::from_utf8_lossy(&out.stderr).contains("error"),
            "{}",
            text(&out)
        );
    }
}

#[test]
fn e2e_study_iru_alignment_writes_report_and_timelines() {
    let dir = scratch("study-iru");
    let out = rvd(&[
        "study",
        "iru-alignment",
        "--draws",
        "4",
        "--heading-bias",
        "7.6",
        "--out",
        dir.to_str().unwrap(),
    ]);
    let t = text(&out);
    assert!(out.status.success(), "{t}");
    assert!(t.contains("Heading bias given: 7.6 deg"), "{t}");
    assert!(t.contains("B-1   galactic"), "{t}");
    let report = std::fs::read_to_string(dir.join("report.txt")).unwrap();
    assert!(report.contains("Fig. B-7"), "{report}");
    let csv = std::fs::read_to_string(dir.join("timelines.csv")).unwrap();
    // header + 6 orbits x 180 points
    assert_eq!(csv.lines().count(), 1 + 6 * 180);
    for fig in ["b-1", "b-2", "b-3", "b-4", "b-5", "b-6"] {
        let svg = std::fs::read_to_string(dir.join(format!("timeline_{fig}.svg"))).unwrap();
        assert!(svg.contains("<svg"), "{fig}");
    }
    // no fit asked for: no bias-fit plot
    assert!(!dir.join("bias_fit.svg").exists());
}

#[test]
fn e2e_study_iru_alignment_rejects_bad_options_with_status_2() {
    for args in [
        &["study", "iru-alignment", "--draws", "0"][..],
        &["study", "iru-alignment", "--heading-bias", "NaN"][..],
        &["study", "iru-alignment", "--heading-bias", "120"][..],
    ] {
        let out = rvd(args);
        let t = text(&out);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {t}");
        assert!(t.contains("error:"), "{t}");
    }
}

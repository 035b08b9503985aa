//! End to end: `rvd run missions/skylab.toml` flies the whole mission from insertion into
//! the docking phase (9.8.1.1 plan and re-solves, every maneuver burned, 9.8.1.2 braking, 9.9
//! station keeping, the 9.10 docking phase and, when it hands over, the probe-and-drogue
//! contact segment), and `rvd check` locates sequence errors.
//!
//! The shipped seed docks (issue 6): the test checks every phase, the docking's record, that
//! first contact is within the seed's limits (part3 section 7) and that the stack flies its
//! 30 min. Of seeds 1..12 about half dock (README status); the docking approach alone is
//! checked end to end on `missions/docking_approach.toml` (`tests/e2e_docking_approach.rs`).

mod common;

use common::{rvd, scratch, summary, text};

/// `missions/skylab.toml` with its vehicle paths made absolute (for copies written elsewhere).
fn skylab_source() -> String {
    std::fs::read_to_string("missions/skylab.toml")
        .unwrap()
        .replace(
            "../vehicles",
            &format!("{}/vehicles", env!("CARGO_MANIFEST_DIR")),
        )
}

/// The summary's first contact (`contact`) inside the seed's limits (part3 section 7.9):
/// closing 0.05-0.1 ft/s, lateral at the probe <= 1 ft, pitch and yaw misalignment and roll
/// <= 2 deg.
fn assert_first_contact_within_seed_limits(c: &serde_json::Value) {
    const FT: f64 = 0.3048;
    let closing = c["closing_speed_m_s"].as_f64().unwrap() / FT;
    assert!(
        (0.05..=0.1).contains(&closing),
        "closing {closing} ft/s: {c}"
    );
    let lateral = c["lateral_miss_m"].as_f64().unwrap() / FT;
    assert!(lateral <= 1.0, "lateral {lateral} ft: {c}");
    for m in &c["misalignment_deg"].as_array().unwrap()[..2] {
        assert!(m.as_f64().unwrap().abs() <= 2.0, "{c}");
    }
    assert!(c["roll_deg"].as_f64().unwrap().abs() <= 2.0, "{c}");
}

#[test]
fn e2e_skylab_mission_flies_every_phase_to_a_hard_dock() {
    let dir = scratch("e2e_rendezvous", "skylab");
    let out = dir.to_str().unwrap();
    let o = rvd(&["run", "missions/skylab.toml", "--out", out]);
    assert!(o.status.success(), "{}", text(&o));
    let s = summary(&dir);
    let r = &s["rendezvous"];
    // the insertion plan, a re-solve before each of the 7 maneuvers, and one when the
    // relative filter converged in the coasts before TPI and MC2 (the phases with a hold)
    assert_eq!(r["plans"].as_u64(), Some(10), "{r}");
    let reached: Vec<&str> = r["phases_reached"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p.as_str().unwrap())
        .collect();
    // every phase up to docking; "docked" follows only a hard dock
    assert_eq!(
        reached[..11],
        [
            "insertion",
            "NC1",
            "NC2",
            "NCC",
            "NSR",
            "TPI",
            "MC1",
            "MC2",
            "braking",
            "station_keeping",
            "docking",
        ]
    );
    assert!(
        reached.len() == 11 || reached[11] == "docked",
        "{reached:?}"
    );
    assert_eq!(r["station_keeping_reached"].as_bool(), Some(true));
    // every planned maneuver flown: the first 7 burns match the re-solved plan
    let burns = s["control"]["burns"].as_array().unwrap();
    let flown = r["flown_plan"].as_array().unwrap();
    assert_eq!(flown.len(), 7);
    for (b, f) in burns.iter().zip(flown) {
        let vg: f64 = b["vg_ignition_eci_m_s"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap().powi(2))
            .sum::<f64>()
            .sqrt();
        let planned = f[2].as_f64().unwrap();
        assert!((vg - planned).abs() < 1e-6 * planned.max(1.0), "{b} {f}");
        // Within the mission's residual_threshold (0.03 m/s: larger residuals are nulled
        // with the ACPS, smaller ones are left).
        assert!(b["residual_final_m_s"].as_f64().unwrap() < 0.03, "{b}");
        assert!(!b["timed_out"].as_bool().unwrap());
    }
    // the phases: contiguous, with per-vehicle figures; the orbiter's altitude is Skylab's
    let phases = s["phases"].as_array().unwrap();
    // No burn of an earlier phase runs on into the docking phase, whose law fires its own
    // jets (regression: a station-keeping correction commanded in the last cycle of the
    // phase ran on under the docking law and fired after its hand-over, stopping the
    // approach 1.7 m from contact).
    let docking_start = phases
        .iter()
        .find(|p| p["name"] == "docking")
        .map(|p| p["start_s"].as_f64().unwrap())
        .expect("a docking phase");
    for b in burns {
        if b["t_ignition_s"].as_f64().unwrap() < docking_start {
            let done = b["t_complete_s"].as_f64().unwrap_or(f64::INFINITY);
            assert!(done <= docking_start + 1e-6, "{b}");
        }
    }
    assert!(phases.len() >= 11, "{}", phases.len());
    // Per phase: start, duration, delta-v and propellant of each vehicle (issue 6).
    for p in phases {
        assert!(p["duration_s"].as_f64().unwrap() >= 0.0, "{p}");
        let v = p["vehicles"].as_array().unwrap();
        assert_eq!(v.len(), 2, "{p}");
        for x in v {
            assert!(x["dv_m_s"].as_f64().unwrap() >= 0.0, "{p}");
            assert!(x["propellant_kg"].as_f64().unwrap() >= -1e-9, "{p}");
        }
    }
    for w in phases.windows(2) {
        let end = w[0]["start_s"].as_f64().unwrap() + w[0]["duration_s"].as_f64().unwrap();
        assert!((end - w[1]["start_s"].as_f64().unwrap()).abs() < 1e-6);
    }
    let braking = &phases[8];
    let end_range = braking["range_end_m"].as_f64().unwrap();
    // Braking ends in the station-keeping zone (800-1200 ft, at most 1 ft/s relative speed,
    // as the flight software estimates it): the true range and speed within the zone's
    // bounds widened by the relative navigation's error at that range.
    assert!((150.0..500.0).contains(&end_range), "{braking}");
    assert!(
        braking["speed_end_m_s"].as_f64().unwrap() < 0.5,
        "{braking}"
    );
    // The radar tracked the target through the proximity phases (radar pointing between
    // maneuvers): most frames from MC2 on are valid.
    let radar = &s["nav"]["radar"];
    assert!(radar["frames_valid"].as_u64().unwrap() > 100, "{radar}");
    // TPI is re-solved on the relative filter (radar from 45 nmi against Skylab's cross-
    // section): the relative position it knows there is good to a few hundred metres
    // (about 5 km at NSR on the uplinked target state alone); braking starts on metres.
    let nav_err = |k: usize| phases[k]["nav_pos_error_start_m"].as_f64().unwrap();
    assert_eq!(phases[5]["name"], "TPI");
    assert!(nav_err(5) < 500.0, "{}", phases[5]);
    assert!(nav_err(8) < 50.0, "{braking}");
    // Skylab held its torque-equilibrium attitude on its CMGs, far from saturation (the
    // largest error comes from the docking's push during the contact, which flies Skylab
    // without its CMG torque: 0.01 deg on the shipped seed, 0.9-2.1 deg on seeds whose
    // first contact is 1-2 deg misaligned).
    let hold = &s["vehicles"][0]["attitude_hold"];
    assert!(hold["max_error_deg"].as_f64().unwrap() < 2.0, "{hold}");
    assert!(
        hold["peak_momentum_nms"].as_f64().unwrap() < 1000.0,
        "{hold}"
    );
    // The docking phase: phase 1 within the seed's 300 s, then phase 2 hands over to the
    // contact mechanism, which docks.
    let dock = &r["docking"];
    println!("skylab docking: {dock}");
    assert_eq!(dock["outcome"].as_str(), Some("coast_to_contact"), "{dock}");
    assert_eq!(dock["phase1_within_limit"].as_bool(), Some(true), "{dock}");
    // Post-contact thrust: the head's contact indicator came on before capture, and the
    // phase pushed along the probe axis (two pulses on the shipped seed).
    assert!(
        dock["post_contact_pulses"].as_u64().unwrap_or(0) >= 1,
        "{dock}"
    );
    let c = &s["contact"];
    println!("skylab contact: {c}");
    let outcome = c["outcome"].as_str().unwrap_or("none");
    assert_eq!(outcome, "docked", "{c}");
    {
        // First contact within the seed's limits, then the stack flies its 30 min as one
        // body under the orbiter's DAP (phase "docked") and the run ends.
        assert_first_contact_within_seed_limits(c);
        let st = &s["stack"];
        let formed = st["formed_at_s"].as_f64().unwrap();
        assert!(
            (s["sim_time_s"].as_f64().unwrap() - (formed + 1800.0)).abs() < 1e-6,
            "{st}"
        );
        assert!(st["momentum_residual"].as_f64().unwrap() < 1e-9, "{st}");
        assert_eq!(phases[11]["name"], "docked");
    }
    assert_eq!(s["outcome"]["status"], "completed");
    // The quick-look report of the full mission (issue 9): 19 plots, each an SVG image;
    // without a first contact the two contact plots say so instead of drawing it.
    let html = std::fs::read_to_string(dir.join("report/index.html")).unwrap();
    assert!(html.contains("19 plots, "), "report summary line");
    assert!(!html.contains("class=\"nodata\""));
    for f in [
        "approach.svg",
        "approach_near.svg",
        "range_rate.svg",
        "nav_position.svg",
        "attitude_orbiter.svg",
        "jets_orbiter.svg",
        "phases_propellant.svg",
        "contact_speed_lateral.svg",
        "contact_angles.svg",
        "contact_force.svg",
    ] {
        let svg = std::fs::read_to_string(dir.join("report").join(f)).unwrap();
        assert!(svg.starts_with("<svg"), "{f}");
    }
}

#[test]
fn e2e_rendezvous_sequence_errors_are_located() {
    let src = skylab_source();
    let dir = scratch("e2e_rendezvous", "check");
    std::fs::create_dir_all(&dir).unwrap();
    let cases = [
        (
            "\"NCC\", \"NSR\"",
            "\"NSR\", \"NCC\"",
            "cannot follow \"NSR\" (impossible ordering)",
        ),
        (
            "\"braking\", \"station_keeping\"",
            "\"braking\", \"berthing\"",
            "unknown phase \"berthing\"",
        ),
        (
            "\"station_keeping\", \"docking\", \"docked\"]",
            "\"docking\", \"docked\"]",
            "the sequence has no phase \"station_keeping\"",
        ),
        (
            "phase = \"MC2\"",
            "phase = \"MC9\"",
            "references \"MC9\", which is no phase",
        ),
        (
            "zone_cone = \"30 deg\"",
            "zone_cone = \"120 deg\"",
            "a cone half-angle about the approach axis in (0, 90] deg",
        ),
        (
            "track_range = \"45 nmi\"",
            "track_range = \"45 nmi\"\ntrack_wing = \"up\"",
            "minus_orbit_normal",
        ),
    ];
    for (k, (from, to, want)) in cases.iter().enumerate() {
        let p = dir.join(format!("bad{k}.toml"));
        assert!(src.contains(from), "{from}");
        std::fs::write(&p, src.replacen(from, to, 1)).unwrap();
        let o = rvd(&["check", p.to_str().unwrap()]);
        let t = text(&o);
        assert!(!o.status.success(), "{t}");
        assert!(t.contains(want), "{t}");
        assert!(t.contains("rendezvous."), "{t}");
    }
}

/// Seed 9 used to fly TPI 866 s after the time its dv was solved for: the elevation-angle
/// search of the TPI re-solve, on the radar-refined target, landed before the alignment
/// could be done, and the burn went at the earliest time with the stale dv (MC1 15.1 m/s,
/// MC2 42.7 m/s, braking never ended). Now the plan is re-solved once when the relative
/// filter converges in the coast before TPI, and a search time still too early is solved
/// again at the earliest burn time (events "rendezvous_refresh", "rendezvous_late").
#[test]
fn regress_late_tpi_search_is_flown_at_a_time_it_was_solved_for() {
    let src = skylab_source();
    let seed_line = src.lines().find(|l| l.starts_with("seed = ")).unwrap();
    let src = src.replacen(seed_line, "seed = 9", 1);
    let dir = scratch("e2e_rendezvous", "late_tpi");
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join("skylab_seed9.toml");
    std::fs::write(&p, src).unwrap();
    let out = dir.join("out");
    let o = rvd(&[
        "run",
        p.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--no-report",
        "--quiet",
    ]);
    assert!(o.status.success(), "{}", text(&o));
    let s = summary(&out);
    let r = &s["rendezvous"];
    let flown = r["flown_plan"].as_array().unwrap();
    let dv = |name: &str| {
        flown
            .iter()
            .find(|f| f[0] == name)
            .and_then(|f| f[2].as_f64())
            .unwrap()
    };
    assert!(dv("MC1") < 3.0, "{r}");
    assert!(dv("MC2") < 3.0, "{r}");
    let reached: Vec<&str> = r["phases_reached"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_str().unwrap())
        .collect();
    assert!(reached.contains(&"docking"), "{reached:?}");
    // The insertion plan, 7 maneuver re-solves and the refresh on convergence before TPI.
    // (Until the coast integration carried its trajectory across wake-ups, seed 9's
    // refreshed search also landed too early and was solved again, "rendezvous_late": 11
    // plans; no seed of 1..40 takes that path now.)
    assert!(r["plans"].as_u64().unwrap() >= 9, "{r}");
}

/// The second mission (issue 6: another target orbit, insertion phase angle and vehicle
/// loading, a new file and no per-mission code) docks on its shipped seed, with first
/// contact inside the seed's limits.
#[test]
fn e2e_second_mission_docks_in_another_orbit() {
    let dir = scratch("e2e_rendezvous", "skylab_28deg");
    let out = dir.to_str().unwrap();
    let o = rvd(&[
        "run",
        "missions/skylab_28deg.toml",
        "--out",
        out,
        "--no-report",
    ]);
    assert!(o.status.success(), "{}", text(&o));
    let s = summary(&dir);
    // The loading reached the vehicle: the OMS pods start at 8,000 kg, not the file's 10,830.
    let orbiter = s["vehicles"]
        .as_array()
        .unwrap()
        .iter()
        .find(|v| v["name"] == "orbiter")
        .unwrap();
    for t in orbiter["tanks"].as_array().unwrap() {
        if t["name"].as_str().unwrap().starts_with("oms_") {
            assert_eq!(t["initial_kg"].as_f64(), Some(8000.0), "{t}");
        }
    }
    let c = &s["contact"];
    println!("skylab_28deg contact: {c}");
    assert_eq!(c["outcome"].as_str(), Some("docked"), "{c}");
    assert_first_contact_within_seed_limits(c);
    assert_eq!(s["outcome"]["status"], "completed");
}

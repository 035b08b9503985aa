//! Every dispersion really changes the run it is applied to (a simulator in this field once
//! shipped dispersions that silently did nothing): for each declared dispersion alone, the
//! run's figures differ from the undispersed run's.

mod mc_common;

use mc_common::*;
use missions::load::load_mission_str;
use missions::mc::run::record;
use missions::model::Mission;

const SEED: u64 = 7;

/// The open-loop burn, 15 min, with drag on and a jet firing (a primary and a vernier jet),
/// so that every propulsion, mass and drag parameter is used.
fn burn_variant() -> String {
    without_mc(&shipped("open_loop_burn.toml", "15 min")).replacen("drag = false", "drag = true", 1)
        + "\n[[timeline]]\nat = \"12 min\"\nvehicle = \"orbiter\"\ncommand = \"jet_fire\"\n\
           jets = [\"L1A\", \"F5L\"]\nduration = \"2 s\"\n"
}

const BURN_DISPERSIONS: &str = r#"
[monte_carlo]
runs = 1

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.initial_state"
distribution = "multivariate_normal"
frame = "lvlh"
sigma = ["100 m", "300 m", "100 m", "0.1 m/s", "0.1 m/s", "0.1 m/s"]

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.initial_attitude"
distribution = "normal"
sigma = "0.1 deg"

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.initial_rate"
distribution = "normal"
sigma = "0.01 deg/s"

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.dry.mass"
distribution = "normal"
sigma = "0.5 %"

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.dry.centre_of_mass"
distribution = "normal"
sigma = "1 in"

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.dry.inertia.xx"
distribution = "truncated_normal"
sigma = "1 %"
low = "-3 %"
high = "3 %"

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.dry.inertia.xy"
distribution = "normal"
sigma = "10000 kg m^2"

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.tanks.oms_left.propellant"
distribution = "uniform"
low = "-0.5 %"
high = "0.5 %"

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.engines.oms_left.thrust"
distribution = "normal"
sigma = "1 %"

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.engines.oms_right.isp"
distribution = "normal"
sigma = "1 s"

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.engines.oms_left.misalignment"
distribution = "normal"
sigma = "0.1 deg"

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.engines.oms_right.misalignment"
distribution = "multivariate_normal"
sigma = ["0.1 deg", "0.05 deg"]
correlation = [[1, 0.3], [0.3, 1]]

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.engines.oms_left.gimbal.k"
distribution = "uniform"
low = "-10 %"
high = "10 %"

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.engines.oms_right.gimbal.k_r"
distribution = "normal"
sigma = "5 %"

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.jets.L1A.thrust"
distribution = "normal"
sigma = "2 %"

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.jets.L1A.isp"
distribution = "normal"
sigma = "2 s"

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.jets.L1A.misalignment"
distribution = "normal"
sigma = "0.5 deg"

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.jet_groups.vernier.thrust"
distribution = "normal"
sigma = "3 %"

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.jet_groups.primary.isp"
distribution = "normal"
sigma = "1 %"
common = true

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.jet_groups.vernier.misalignment"
distribution = "normal"
sigma = "0.5 deg"

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.drag.cd"
distribution = "normal"
sigma = "5 %"

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.drag.area"
distribution = "normal"
sigma = "5 %"

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.sensors.imu.gyro.bias"
distribution = "normal"
sigma = "20 %"

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.sensors.imu.accel.scale_factor"
distribution = "uniform"
low = "-20 %"
high = "20 %"

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.sensors.imu.mount"
distribution = "normal"
sigma = "0.05 deg"

[[monte_carlo.dispersion]]
path = "navigation.initial_error.orbiter_position"
distribution = "normal"
sigma = "10 %"

[[monte_carlo.dispersion]]
path = "navigation.initial_error.orbiter_attitude"
distribution = "normal"
sigma = "10 %"
"#;

const BURN_ECI: &str = r#"
[monte_carlo]
runs = 1

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.initial_state"
distribution = "multivariate_normal"
frame = "eci"
sigma = ["100 m", "100 m", "100 m", "0.1 m/s", "0.1 m/s", "0.1 m/s"]
"#;

/// The coast with the orbiter 10 km behind (inside the radar's 12 nmi), so that the radar
/// tracks and the relative navigation initialises.
const RADAR_DISPERSIONS: &str = r#"
[monte_carlo]
runs = 1

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.sensors.radar.range_noise"
distribution = "normal"
sigma = "20 %"

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.sensors.radar.angle_bias"
distribution = "normal"
sigma = "20 %"

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.sensors.radar.mount"
distribution = "normal"
sigma = "0.1 deg"
"#;

const COAST_DISPERSIONS: &str = r#"
[monte_carlo]
runs = 1

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.initial_state"
distribution = "multivariate_normal"
frame = "lvlh"
sigma = ["10 m", "50 m", "10 m", "0.01 m/s", "0.01 m/s", "0.01 m/s"]

[[monte_carlo.dispersion]]
path = "vehicles.skylab.initial_state"
distribution = "multivariate_normal"
frame = "eci"
sigma = ["100 m", "100 m", "100 m", "0.1 m/s", "0.1 m/s", "0.1 m/s"]

[[monte_carlo.dispersion]]
path = "vehicles.skylab.initial_attitude"
distribution = "normal"
sigma = "0.5 deg"

[[monte_carlo.dispersion]]
path = "vehicles.skylab.initial_rate"
distribution = "uniform"
low = "-0.001 deg/s"
high = "0.001 deg/s"

[[monte_carlo.dispersion]]
path = "vehicles.skylab.dry.mass"
distribution = "normal"
sigma = "1 %"

[[monte_carlo.dispersion]]
path = "vehicles.skylab.dry.centre_of_mass"
distribution = "normal"
sigma = "1 cm"

[[monte_carlo.dispersion]]
path = "vehicles.skylab.dry.inertia.yy"
distribution = "normal"
sigma = "2 %"

[[monte_carlo.dispersion]]
path = "vehicles.skylab.dry.inertia.xz"
distribution = "normal"
sigma = "1000 kg m^2"

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.dry.inertia.zz"
distribution = "normal"
sigma = "1 %"

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.docking.position"
distribution = "normal"
sigma = "1 cm"

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.docking.axis"
distribution = "normal"
sigma = "0.5 deg"

[[monte_carlo.dispersion]]
path = "vehicles.skylab.docking.axis"
distribution = "multivariate_normal"
sigma = ["0.5 deg", "0.5 deg"]
"#;

/// Docking-mechanism geometry, on the probe arriving at 3 ft/s (structural limit): the
/// contact figures of the attempt change with each.
const DOCKING_GEOMETRY: &str = r#"
[monte_carlo]
runs = 2

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.docking.length"
distribution = "normal"
sigma = "2 cm"

[[monte_carlo.dispersion]]
path = "vehicles.orbiter.docking.radius"
distribution = "normal"
sigma = "5 mm"
"#;

/// The load limit, on the gentle docking (peak interface load about 2.6 kN against the
/// ports' 20 kN): drawn between 2.0 and 2.4 kN, it trips the structural limit.
const DOCKING_LOAD: &str = r#"
[monte_carlo]
runs = 2

[[monte_carlo.dispersion]]
path = "vehicles.skylab.docking.load_limit"
distribution = "uniform"
low = "-90 %"
high = "-88 %"
"#;

/// Whether a runs.csv record is of a run that flew to its end: a success, or a docking that
/// ended without a hard dock (`docking_contact_fast.toml` exceeds the load limit by design).
fn flew(fields: &[&str]) -> bool {
    const DOCKING: [&str; 6] = [
        "missed_capture",
        "bounced_off",
        "structural_limit",
        "contact_timeout",
        "no_contact",
        "not_docked",
    ];
    fields[2] == "success" || DOCKING.contains(&fields[3])
}

fn load(text: &str) -> Mission {
    load_mission_str(text, &root().join("missions/mc_test.toml")).unwrap_or_else(|e| panic!("{e}"))
}

/// Check each dispersion of `text` alone against the run without dispersions; returns how
/// many were checked.
fn each_changes_the_run(name: &str, text: &str) -> usize {
    let mission = load(text);
    assert!(
        missions::mc::check_used(&mission, text).is_ok(),
        "{name}: {:?}",
        missions::mc::unused(&mission)
    );
    let all = mission.monte_carlo.clone().unwrap().dispersions;
    let mut nominal = mission.clone();
    nominal.monte_carlo.as_mut().unwrap().dispersions.clear();
    let base = record(&nominal, SEED, 0);
    let base_fields: Vec<&str> = base.split(',').collect();
    assert!(flew(&base_fields), "{name}: {base}");
    let header = missions::mc::figures::Layout::new(&nominal, &[]).names();
    let n = base_fields.len();
    let mut dead = Vec::new();
    for d in &all {
        let mut one = mission.clone();
        one.monte_carlo.as_mut().unwrap().dispersions = vec![d.clone()];
        let rec = record(&one, SEED, 0);
        let f: Vec<&str> = rec.split(',').collect();
        assert!(flew(&f), "{name} {}: {rec}", d.path);
        let changed: Vec<&str> = (5..n)
            .filter(|&i| f[i] != base_fields[i])
            .map(|i| header[i].as_str())
            .collect();
        println!(
            "{name}: {} changes {} figures: {changed:?}",
            d.path,
            changed.len()
        );
        if changed.is_empty() {
            dead.push(d.path.clone());
        }
    }
    assert!(
        dead.is_empty(),
        "{name}: dispersions that change nothing: {dead:?}"
    );
    all.len()
}

#[test]
fn val_mc_every_dispersion_changes_the_run() {
    let mut n = each_changes_the_run("burn", &(burn_variant() + BURN_DISPERSIONS));
    n += each_changes_the_run("burn-eci", &(burn_variant() + BURN_ECI));
    n += each_changes_the_run(
        "coast",
        &(without_mc(&shipped("coast.toml", "30 min")) + COAST_DISPERSIONS),
    );
    let close =
        without_mc(&shipped("coast.toml", "40 min")).replacen("\"-40 km\"", "\"-10 km\"", 1);
    n += each_changes_the_run("coast at 10 km", &(close + RADAR_DISPERSIONS));
    // The shipped batch of missions/open_loop_burn.toml, every dispersion alone.
    n += each_changes_the_run(
        "shipped open_loop_burn",
        &shipped("open_loop_burn.toml", "15 min"),
    );
    // Docking contact: the probe's length and head radius, the drogue's load limit.
    n += each_changes_the_run(
        "docking contact, fast",
        &(without_mc(&shipped("docking_contact_fast.toml", "200 s")) + DOCKING_GEOMETRY),
    );
    n += each_changes_the_run(
        "docking contact, gentle",
        &(without_mc(&shipped("docking_contact.toml", "200 s")) + DOCKING_LOAD),
    );
    assert!(n >= 62, "{n} dispersions checked");
}

#[test]
fn val_mc_draws_follow_the_declared_distributions() {
    // 400 runs' draws of the shipped thrust dispersion (normal, 1 % of 10,000 lbf) and of a
    // group dispersion with one shared draw: sample moments within 4 standard errors.
    let mut text = shipped("open_loop_burn.toml", "15 min");
    text.push_str("\n[[monte_carlo.dispersion]]\npath = \"vehicles.orbiter.jet_groups.primary.thrust\"\ndistribution = \"uniform\"\nlow = \"-2 %\"\nhigh = \"2 %\"\ncommon = true\n");
    text.push_str("\n[[timeline]]\nat = \"12 min\"\nvehicle = \"orbiter\"\ncommand = \"jet_fire\"\njets = [\"L1A\"]\nduration = \"1 s\"\n");
    let mission = load(&text);
    let mc = mission.monte_carlo.clone().unwrap();
    let cols: Vec<(String, &str)> = mc
        .dispersions
        .iter()
        .flat_map(|d| missions::mc::apply::columns(d, &mission))
        .collect();
    let thrust = cols
        .iter()
        .position(|c| c.0 == "d.vehicles.orbiter.engines.oms_left.thrust")
        .unwrap();
    let l1a = cols
        .iter()
        .position(|c| c.0 == "d.vehicles.orbiter.jet_groups.primary.thrust.L1A")
        .unwrap();
    let r1a = cols
        .iter()
        .position(|c| c.0 == "d.vehicles.orbiter.jet_groups.primary.thrust.R1A")
        .unwrap();
    let nominal = 10_000.0 * 4.448_221_615_260_5;
    let n = 400;
    let mut xs = Vec::new();
    for i in 0..n {
        let seed = missions::mc::run_seed(3, i);
        let mut m = mission.clone();
        let (v, problem) = missions::mc::apply::apply_all(&mut m, &mc.dispersions, seed);
        assert!(problem.is_none(), "{problem:?}");
        xs.push(v[thrust]);
        // One shared draw: every primary jet gets the same factor.
        assert_eq!(v[l1a], v[r1a]);
        assert!((v[l1a] / (870.0 * 4.448_221_615_260_5) - 1.0).abs() <= 0.02 + 1e-12);
        assert_eq!(m.vehicles[0].model.engines[0].thrust_n, v[thrust]);
    }
    let mean = xs.iter().sum::<f64>() / n as f64;
    let sd = (xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt();
    let sigma = 0.01 * nominal;
    assert!(
        (mean - nominal).abs() < 4.0 * sigma / (n as f64).sqrt(),
        "{mean}"
    );
    assert!(
        (sd / sigma - 1.0).abs() < 4.0 / (2.0 * n as f64).sqrt(),
        "{sd}"
    );
}

/// A docking mission succeeds only with a hard dock: the gentle contact docks (success), the
/// 3 ft/s one exceeds the drogue's load limit (failure, reason `structural_limit`).
#[test]
fn regress_mc_docking_outcome_decides_success() {
    let fields = |file: &str| {
        let rec = record(&load(&without_mc(&shipped(file, "200 s"))), SEED, 0);
        rec.split(',').map(str::to_string).collect::<Vec<_>>()
    };
    let gentle = fields("docking_contact.toml");
    assert_eq!((gentle[2].as_str(), gentle[3].as_str()), ("success", ""));
    let fast = fields("docking_contact_fast.toml");
    assert_eq!(
        (fast[2].as_str(), fast[3].as_str()),
        ("failure", "structural_limit"),
        "{fast:?}"
    );
}

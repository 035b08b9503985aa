//! The shipped vehicle files load and give the numbers their sources give.

use nalgebra::{Matrix3, Vector3};
use std::path::PathBuf;
use vehicles::load::load_vehicle;
use vehicles::model::{JetGroup, PortMechanism, VehicleModel};
use vehicles::units::factor::{INCH, POUND_FORCE, POUND_MASS, SLUG};

fn repo_file(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join(rel)
}

fn load(rel: &str) -> VehicleModel {
    match load_vehicle(&repo_file(rel)) {
        Ok(v) => v,
        Err(e) => panic!("{e}"),
    }
}

/// Whole-vehicle mass, centre of mass and inertia about it, tanks as loaded.
fn composite(v: &VehicleModel) -> (f64, Vector3<f64>, Matrix3<f64>) {
    let shift = |d: Vector3<f64>| Matrix3::identity() * d.norm_squared() - d * d.transpose();
    let m: f64 = v.dry.mass_kg + v.tanks.iter().map(|t| t.propellant_kg).sum::<f64>();
    let c = (v.dry.com_body_m * v.dry.mass_kg
        + v.tanks
            .iter()
            .map(|t| t.position_body_m * t.propellant_kg)
            .sum::<Vector3<f64>>())
        / m;
    let mut i = v.dry.inertia_body_kg_m2 + shift(v.dry.com_body_m - c) * v.dry.mass_kg;
    for t in &v.tanks {
        i += shift(t.position_body_m - c) * t.propellant_kg;
    }
    (m, c, i)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

#[test]
fn seed_orbiter_loaded_mass_properties_match_table_i() {
    let v = load("vehicles/orbiter.toml");
    let (m, c, i) = composite(&v);
    // Table I, insertion, 65K payload: 327,359 lb; cg (1710.8, 0.2, 376.7) in structural
    // coordinates = (-1710.8, 0.2, -376.7) in body axes.
    assert!(rel(m, 327_359.0 * POUND_MASS) < 1e-12, "{m}");
    let c_seed = Vector3::new(-1710.8, 0.2, -376.7) * INCH;
    assert!((c - c_seed).norm() < 1e-9, "{c}");
    let slug_ft2 = SLUG * 0.3048 * 0.3048;
    assert!(rel(i[(0, 0)], 2.60e6 * slug_ft2) < 1e-9);
    assert!(rel(i[(1, 1)], 19.80e6 * slug_ft2) < 1e-9);
    assert!(rel(i[(2, 2)], 21.30e6 * slug_ft2) < 1e-9);
    assert!(i[(0, 1)].abs() < 1e-3 && i[(0, 2)].abs() < 1e-3 && i[(1, 2)].abs() < 1e-3);
    // Dry mass: the seed's weight less 2 x 10,830 kg OMS and 3 x 2,405 lb RCS propellant.
    let dry = 327_359.0 * POUND_MASS - 21_660.0 - 3.0 * 2405.0 * POUND_MASS;
    assert!(rel(v.dry.mass_kg, dry) < 1e-12);
    assert!(v.dry.mass_kg > 1.2e5 && v.dry.mass_kg < 1.3e5);
}

#[test]
fn seed_orbiter_engines_match_9_7_4_2() {
    let v = load("vehicles/orbiter.toml");
    assert_eq!(v.engines.len(), 2);
    let total: Vector3<f64> = v
        .engines
        .iter()
        .map(|e| e.direction_body * e.thrust_n)
        .sum();
    // T = 19,896 lb for the canted pair (part2 section 5.2).
    assert!(
        rel(total.norm(), 19_896.0 * POUND_FORCE) < 1e-6,
        "{}",
        total.norm()
    );
    for (k, e) in v.engines.iter().enumerate() {
        assert_eq!(e.gimbal_slot, Some(k));
        assert!(rel(e.thrust_n, 10_000.0 * POUND_FORCE) < 1e-12);
        assert_eq!(e.isp_s, 316.0);
        let g = match e.gimbal {
            Some(g) => g,
            None => panic!("engine {} not gimballed", e.name),
        };
        assert!(rel(g.limit_rad, 4.0_f64.to_radians()) < 1e-12);
        assert!(rel(g.rate_limit_rad_s, 7.0_f64.to_radians()) < 1e-12);
        assert!(rel(g.accel_limit_rad_s2, 35.0_f64.to_radians()) < 1e-12);
        assert_eq!((g.k_per_s2, g.k_r_s), (100.0, 0.1));
        assert_eq!(g.pitch_axis_body, Vector3::y());
        assert_eq!(g.yaw_axis_body, Vector3::z());
    }
    // The resultant thrust line passes within 0.3 in of the loaded centre of mass (the
    // seed's cg y = 0.2 in is the only offset).
    let (_, c, _) = composite(&v);
    let mid = (v.engines[0].position_body_m + v.engines[1].position_body_m) / 2.0;
    let miss = (c - mid).cross(&total.normalize()).norm();
    assert!(miss < 0.3 * INCH, "miss {} in", miss / INCH);
    // Pivot-to-cg distance in the pitch plane: the seed's l = 58.3 ft.
    let d = c - mid;
    let l_ft = (d.x * d.x + d.z * d.z).sqrt() / 0.3048;
    assert!((l_ft - 58.3).abs() < 0.05, "{l_ft}");
}

#[test]
fn regress_orbiter_jets_cover_all_axes() {
    let v = load("vehicles/orbiter.toml");
    let primaries = v
        .jets
        .iter()
        .filter(|j| j.group == JetGroup::Primary)
        .count();
    let verniers = v
        .jets
        .iter()
        .filter(|j| j.group == JetGroup::Vernier)
        .count();
    assert_eq!((primaries, verniers), (14, 6));
    let (_, c, _) = composite(&v);
    for axis in 0..3 {
        for sign in [-1.0, 1.0] {
            let force = v
                .jets
                .iter()
                .any(|j| j.group == JetGroup::Primary && sign * j.direction_body[axis] > 0.5);
            let torque = v.jets.iter().any(|j| {
                let t = (j.position_body_m - c).cross(&j.direction_body) * j.thrust_n;
                j.group == JetGroup::Primary && sign * t[axis] > 1e3
            });
            assert!(
                force && torque,
                "axis {axis} sign {sign}: force {force} torque {torque}"
            );
        }
    }
    for j in &v.jets {
        let expect = if j.group == JetGroup::Primary {
            870.0
        } else {
            24.0
        };
        assert!(rel(j.thrust_n, expect * POUND_FORCE) < 1e-12);
        assert!(j.min_on_time_s == 0.08 || j.min_on_time_s == 0.04);
    }
    // Pitch acceleration of one forward up-firing and one aft pair, order of the seed's
    // derived 0.8 deg/s^2 (part3 section 7.9): between 0.1 and 2 deg/s^2.
    let (_, _, i) = composite(&v);
    let pitch: f64 = v
        .jets
        .iter()
        .filter(|j| ["F2U", "L2D", "R2D"].contains(&j.name.as_str()))
        .map(|j| ((j.position_body_m - c).cross(&j.direction_body) * j.thrust_n).y)
        .sum();
    let deg_s2 = (pitch / i[(1, 1)]).abs().to_degrees();
    assert!(deg_s2 > 0.1 && deg_s2 < 2.0, "{deg_s2}");
}

#[test]
fn regress_orbiter_docking_probe_in_payload_bay() {
    let v = load("vehicles/orbiter.toml");
    let d = match &v.docking {
        Some(d) => d.clone(),
        None => panic!("no docking port"),
    };
    assert_eq!(d.axis_body, -Vector3::z());
    assert_eq!(d.up_body, Vector3::x());
    assert!(d.position_body_m.z < -500.0 * INCH);
    let PortMechanism::Probe(p) = d.mechanism else {
        panic!("no probe mechanism: {:?}", d.mechanism)
    };
    assert_eq!(p.head_mass_kg, 5.0);
    assert_eq!(p.attenuator_stiffness_n_m, 5e3);
    assert_eq!(p.alignment_damping_n_m_s_rad, 2e6);
    assert!((p.hard_dock_gap_m - 2e-3).abs() < 1e-18);
    assert!((p.capture_misalignment_rad - 5f64.to_radians()).abs() < 1e-15);
}

#[test]
fn regress_skylab_loads_plausibly() {
    let v = load("vehicles/skylab.toml");
    assert_eq!(v.name, "skylab");
    assert_eq!(v.dry.mass_kg, 77_088.0);
    assert!(v.tanks.is_empty() && v.engines.is_empty() && v.jets.is_empty());
    let i = v.dry.inertia_body_kg_m2;
    assert!(i[(0, 0)] > 1e5 && i[(0, 0)] < 1e7);
    assert!(i[(1, 1)] > 1e6 && i[(1, 1)] < 1e7);
    assert_eq!(i[(0, 2)], -3.68e5);
    let d = match &v.docking {
        Some(d) => d.clone(),
        None => panic!("no docking port"),
    };
    assert_eq!(d.axis_body, Vector3::x());
    assert!(d.position_body_m.x > 25.0);
    let PortMechanism::Drogue(g) = d.mechanism else {
        panic!("no drogue mechanism: {:?}", d.mechanism)
    };
    assert_eq!((g.socket_radius_m, g.socket_depth_m), (0.11, 0.05));
    assert!(g.socket_radius_m < d.radius_m && g.socket_depth_m < d.length_m);
    assert_eq!((g.friction, g.restitution), (0.1, 0.0));
}

#[test]
fn stack_merge_adds_the_payload_rigidly() {
    // The orbiter with Skylab attached, Skylab's centre of mass 30 m out along orbiter body
    // -z, its axes turned 90 deg about orbiter z: the merged model's mass properties (tanks
    // as loaded) are those of the two bodies combined by the parallel-axis theorem.
    let o = load("vehicles/orbiter.toml");
    let s = load("vehicles/skylab.toml");
    let sp = vehicles::dynamics::mass_properties(&s, &s.initial_tank_masses());
    let rot = nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), std::f64::consts::FRAC_PI_2);
    let payload = sim::body::MassProperties {
        mass_kg: sp.mass_kg,
        com_body_m: Vector3::new(0.0, 0.0, -30.0),
        inertia_body_kg_m2: rot.matrix() * sp.inertia_body_kg_m2 * rot.matrix().transpose(),
    };
    let stack = o.merged_with(&payload, "stack");
    let tanks = o.initial_tank_masses();
    let (mo, so) = (
        vehicles::dynamics::mass_properties(&o, &tanks),
        vehicles::dynamics::mass_properties(&stack, &tanks),
    );
    let m = mo.mass_kg + payload.mass_kg;
    assert!((so.mass_kg - m).abs() < 1e-6);
    let c = (mo.com_body_m * mo.mass_kg + payload.com_body_m * payload.mass_kg) / m;
    assert!((so.com_body_m - c).norm() < 1e-9);
    let shift = |mass: f64, d: Vector3<f64>| {
        (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * mass
    };
    let j = mo.inertia_body_kg_m2
        + shift(mo.mass_kg, mo.com_body_m - c)
        + payload.inertia_body_kg_m2
        + shift(payload.mass_kg, payload.com_body_m - c);
    assert!((so.inertia_body_kg_m2 - j).norm() < 1e-6 * j.norm());
    assert_eq!(stack.jets.len(), o.jets.len());
    assert!(stack.docking.is_none() && stack.attitude_control.is_none());
}

/// `settle_gimbals`: gimbals inside `gimbals_settled`'s 1e-9 band are put exactly on their
/// commands at rest (their servo's derivative is then exactly zero, so a long coast step
/// keeps them there); gimbals still moving are left alone.
#[test]
fn regress_orbiter_settled_gimbals_snap_onto_their_commands() {
    use sim::body::RigidState;
    use vehicles::dynamics::{IDX_GIMBAL, gimbals_settled, initial_state, settle_gimbals};
    use vehicles::propulsion::{Actuators, gimbal_axis_rates};
    let v = load("vehicles/orbiter.toml");
    let rest = RigidState {
        r_eci: Vector3::new(6.8e6, 0.0, 0.0),
        v_eci: Vector3::new(0.0, 7.6e3, 0.0),
        q_eci_to_body: nalgebra::UnitQuaternion::identity(),
        omega_body: Vector3::zeros(),
    };
    let mut act = Actuators::new(&v);
    let gimballed: Vec<_> = v
        .engines
        .iter()
        .filter_map(|e| Some((e.gimbal?, e.gimbal_slot?)))
        .collect();
    assert!(!gimballed.is_empty(), "the OMS engines are gimballed");
    let mut y = initial_state(&v, &rest);
    for &(_, slot) in &gimballed {
        act.gimbal_cmd_rad[slot] = (0.01, -0.005);
        let b = IDX_GIMBAL + 4 * slot;
        y[b] = 0.01 + 4e-10;
        y[b + 1] = -3e-10;
        y[b + 2] = -0.005 - 2e-10;
        y[b + 3] = 1e-10;
    }
    assert!(gimbals_settled(&v, &act, &y));
    let mut moving = y;
    moving[IDX_GIMBAL + 4 * gimballed[0].1 + 1] = 1e-6;
    let before = moving;
    settle_gimbals(&v, &act, &mut moving);
    assert_eq!(moving, before, "a moving gimbal is not snapped");
    settle_gimbals(&v, &act, &mut y);
    for &(g, slot) in &gimballed {
        let b = IDX_GIMBAL + 4 * slot;
        assert_eq!(
            [y[b], y[b + 1], y[b + 2], y[b + 3]],
            [0.01, 0.0, -0.005, 0.0]
        );
        assert_eq!(gimbal_axis_rates(&g, 0.01, y[b], y[b + 1]), (0.0, 0.0));
        assert_eq!(
            gimbal_axis_rates(&g, -0.005, y[b + 2], y[b + 3]),
            (0.0, 0.0)
        );
    }
}

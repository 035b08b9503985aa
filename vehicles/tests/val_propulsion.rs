//! Propulsion physics of the vehicle equations of motion: the rocket equation, the inertia
//! rate of a draining tank, and jet torques.

use nalgebra::{Matrix3, UnitQuaternion, Vector3};
use sim::body::RigidState;
use sim::dynamics::{Environment, Loads};
use sim::gravity::{Gravity, GravityTerms};
use sim::integrate::{Dop853, Ode, Tolerances, rk4_integrate};
use vehicles::dynamics::{
    IDX_DV, IDX_DV_MAG, VehicleOde, initial_state, mass_properties, rigid_state, tank_masses,
};
use vehicles::model::*;
use vehicles::propulsion::{Actuators, EngineTiming};

fn test_vehicle(start_s: f64, tail_off_s: f64) -> VehicleModel {
    VehicleModel {
        name: "test".into(),
        description: "a one-engine test vehicle".into(),
        dry: DryMass {
            mass_kg: 10_000.0,
            com_body_m: Vector3::new(0.0, 0.0, 0.0),
            inertia_body_kg_m2: Matrix3::from_diagonal(&Vector3::new(2.0e4, 5.0e4, 5.0e4)),
        },
        tanks: vec![
            Tank {
                name: "main".into(),
                propellant_kg: 4_000.0,
                position_body_m: Vector3::new(-1.0, 0.0, 0.0),
            },
            Tank {
                name: "rcs".into(),
                propellant_kg: 500.0,
                position_body_m: Vector3::new(2.0, 0.5, 0.0),
            },
        ],
        engines: vec![Engine {
            name: "main".into(),
            position_body_m: Vector3::new(-4.0, 0.0, 0.0),
            direction_body: Vector3::x(),
            thrust_n: 26_700.0,
            isp_s: 316.0,
            tank: 0,
            gimbal: None,
            gimbal_slot: None,
            transients: Transients {
                start_s,
                tail_off_s,
            },
        }],
        jets: vec![Jet {
            name: "yaw".into(),
            position_body_m: Vector3::new(5.0, 1.0, 0.0),
            direction_body: Vector3::y(),
            thrust_n: 3870.0,
            isp_s: 280.0,
            min_on_time_s: 0.08,
            group: JetGroup::Primary,
            tank: 1,
        }],
        docking: None,
        drag: Drag {
            cd: 2.2,
            area_m2: 100.0,
        },
        sensors: Default::default(),
        docking_lights: None,
        radar_cross_section_m2: None,
        attitude_control: None,
    }
}

fn rest() -> RigidState {
    RigidState {
        r_eci: Vector3::new(7.0e6, 0.0, 0.0),
        v_eci: Vector3::zeros(),
        q_eci_to_body: UnitQuaternion::identity(),
        omega_body: Vector3::zeros(),
    }
}

#[test]
fn val_burn_delta_v_matches_rocket_equation() {
    // Gravity off, thrust through the centre of mass's line: the sensed delta-v equals
    // Isp g0 ln(m0/m1) for any thrust history, here with start and tail-off ramps.
    let model = test_vehicle(0.6, 1.1);
    let env = Environment {
        gravity: Gravity::earth(GravityTerms::None),
        gravity_gradient: false,
    };
    let mut act = Actuators::new(&model);
    act.engines[0] = EngineTiming {
        ignition_s: Some(0.0),
        cutoff_s: Some(120.0),
    };
    let y0 = initial_state(&model, &rest());
    let mut ode = VehicleOde {
        model: &model,
        env: &env,
        act: &act,
        drag_cd_area_m2: None,
        extra: Loads::default(),
        hold: None,
    };
    // Split at the kinks of the thrust profile, as the executive does.
    let mut y = y0;
    let mut t = 0.0;
    for t1 in [0.6, 120.0, 121.1, 130.0] {
        y = rk4_integrate(&mut ode, t, &y, t1, 0.1).unwrap().0;
        t = t1;
    }
    let m0 = mass_properties(&model, &tank_masses(&y0)).mass_kg;
    let m1 = mass_properties(&model, &tank_masses(&y)).mass_kg;
    let rocket = 316.0 * sim::constants::G0 * (m0 / m1).ln();
    let dv_mag = y[IDX_DV_MAG];
    let rel = (dv_mag - rocket).abs() / rocket;
    println!("delta-v {dv_mag:.9} m/s, rocket equation {rocket:.9} m/s, relative {rel:.2e}");
    assert!(rel < 1e-9, "{rel}");
    // The velocity change equals the sensed delta-v vector (no gravity).
    let s = rigid_state(&y);
    assert!((s.v_eci - Vector3::new(y[IDX_DV], y[IDX_DV + 1], y[IDX_DV + 2])).norm() < 1e-9);
    // Mass flow: used propellant = impulse / (Isp g0); impulse of the ramps = half their length.
    let impulse = 26_700.0 * (120.0 - 0.6 / 2.0 + 1.1 / 2.0);
    let used = 4_000.0 - tank_masses(&y)[0];
    assert!(
        (used - impulse / (316.0 * sim::constants::G0)).abs() < 1e-6,
        "{used}"
    );
    // The engine sits on the x axis but the tanks do not: the centre of mass moves, the
    // engine's line misses it, and the body turns a little.
    assert!(s.omega_body.norm() > 0.0);
}

#[test]
fn val_inertia_rate_matches_finite_difference() {
    // The analytic dJ/dt of a draining tank equals the difference quotient of J(m(t)).
    let model = test_vehicle(0.0, 0.0);
    let mut act = Actuators::new(&model);
    act.engines[0].ignition_s = Some(0.0);
    let env = Environment {
        gravity: Gravity::earth(GravityTerms::None),
        gravity_gradient: false,
    };
    // With omega = 0 the torque-free Euler equation gives J w_dot = tau - Jdot w = tau: so
    // compare a spinning body's w_dot against tau - w x Jw - Jdot_fd w.
    let mut s = rest();
    s.omega_body = Vector3::new(0.1, -0.05, 0.2);
    let y = initial_state(&model, &s);
    let mut ode = VehicleOde {
        model: &model,
        env: &env,
        act: &act,
        drag_cd_area_m2: None,
        extra: Loads::default(),
        hold: None,
    };
    let d = ode.derivative(0.0, &y);
    let mdot = d[13];
    let h = 1e-3;
    let tanks = tank_masses(&y);
    let mut t_plus = tanks;
    t_plus[0] += mdot * h;
    let mut t_minus = tanks;
    t_minus[0] -= mdot * h;
    let j = mass_properties(&model, &tanks);
    let jdot_fd = (mass_properties(&model, &t_plus).inertia_body_kg_m2
        - mass_properties(&model, &t_minus).inertia_body_kg_m2)
        / (2.0 * h);
    let w = s.omega_body;
    let com = j.com_body_m;
    let f = Vector3::new(26_700.0, 0.0, 0.0);
    let tau = (model.engines[0].position_body_m - com).cross(&f);
    let jw = j.inertia_body_kg_m2 * w;
    let want = j.inertia_body_kg_m2.try_inverse().unwrap() * (tau - w.cross(&jw) - jdot_fd * w);
    let got = Vector3::new(d[10], d[11], d[12]);
    assert!(
        (got - want).norm() < 1e-9 * want.norm().max(1e-12),
        "{got} vs {want}"
    );
}

#[test]
fn val_jet_torque_and_translation() {
    // A side jet ahead of the centre of mass gives F/m and tau = r x F.
    let model = test_vehicle(0.0, 0.0);
    let mut act = Actuators::new(&model);
    act.jets_on[0] = true;
    let env = Environment {
        gravity: Gravity::earth(GravityTerms::None),
        gravity_gradient: false,
    };
    let y = initial_state(&model, &rest());
    let mut ode = VehicleOde {
        model: &model,
        env: &env,
        act: &act,
        drag_cd_area_m2: None,
        extra: Loads::default(),
        hold: None,
    };
    let d = ode.derivative(0.0, &y);
    let mp = mass_properties(&model, &tank_masses(&y));
    let f = Vector3::new(0.0, 3870.0, 0.0);
    assert!((Vector3::new(d[3], d[4], d[5]) - f / mp.mass_kg).norm() < 1e-15);
    let tau = (model.jets[0].position_body_m - mp.com_body_m).cross(&f);
    let w_dot = mp.inertia_body_kg_m2.try_inverse().unwrap() * tau;
    assert!((Vector3::new(d[10], d[11], d[12]) - w_dot).norm() < 1e-15);
    // Only the RCS tank drains.
    assert_eq!(d[13], 0.0);
    assert!((d[14] + 3870.0 / (280.0 * sim::constants::G0)).abs() < 1e-15);
}

#[test]
fn regress_coast_is_unchanged_by_empty_actuators() {
    // With gravity on and nothing firing, the vehicle ODE's translation equals the plain
    // orbit ODE's.
    let model = test_vehicle(0.0, 0.0);
    let act = Actuators::new(&model);
    let env = Environment {
        gravity: Gravity::earth(GravityTerms::J2J3J4),
        gravity_gradient: true,
    };
    let mut s = rest();
    s.v_eci = Vector3::new(0.0, 7546.0, 0.0);
    let y0 = initial_state(&model, &s);
    let mut ode = VehicleOde {
        model: &model,
        env: &env,
        act: &act,
        drag_cd_area_m2: None,
        extra: Loads::default(),
        hold: None,
    };
    let mut int = Dop853::new(Tolerances::default(), 60.0);
    let y = int.integrate(&mut ode, 0.0, &y0, 5_000.0).unwrap();
    let mut orbit = sim::dynamics::OrbitOde {
        gravity: env.gravity,
        drag_cd_area_over_mass: None,
    };
    let mut int2 = Dop853::new(Tolerances::default(), 60.0);
    let p0 = nalgebra::SVector::<f64, 6>::new(7.0e6, 0.0, 0.0, 0.0, 7546.0, 0.0);
    let p = int2.integrate(&mut orbit, 0.0, &p0, 5_000.0).unwrap();
    assert!((Vector3::new(y[0], y[1], y[2]) - Vector3::new(p[0], p[1], p[2])).norm() < 1e-3);
    assert_eq!(tank_masses(&y), tank_masses(&y0));
}

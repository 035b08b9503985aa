//! Hot paths of the truth world (issue: foundation benchmarks).
//!
//! * `gravity_j2j3j4`: one evaluation of the J2-J4 acceleration (goal <= 50 ns).
//! * `rk4_6dof_step_j2j3j4`: one RK4 step of one rigid body (13 states) with J2-J4 and
//!   gravity-gradient torque (goal <= 0.5 us).
//! * `coast_1day_j2_dop853`: a 1-day LEO coast with J2 by DOP853 at rtol 1e-12 (1 cm
//!   accuracy with a 100x margin, see `tests/val_j2.rs`) (goal <= 1 ms).
//! * `coast_1000s_read_every_80ms_{arcs,dense}`: the same coast for 1000 s, its state wanted
//!   at every 0.08 s DAP wake-up: one DOP853 arc landing on each wake-up, against one
//!   trajectory read from its dense output (`sim::integrate::dense`, what the mission
//!   executive does between commands).

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::{Matrix3, SVector, UnitQuaternion, Vector3};
use sim::body::{MassProperties, RigidState};
use sim::dynamics::{Environment, OrbitOde, RigidBodyOde, pack_rigid};
use sim::gravity::{Gravity, GravityTerms};
use sim::integrate::{DenseTrack, Dop853, Tolerances, rk4_step};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let g = Gravity::earth(GravityTerms::J2J3J4);
    let r = Vector3::new(6.1e6, 2.3e6, 1.9e6);
    c.bench_function("gravity_j2j3j4", |b| {
        b.iter(|| g.acceleration(black_box(&r)))
    });

    let env = Environment {
        gravity: g,
        gravity_gradient: true,
    };
    let mp = MassProperties {
        mass_kg: 1.0e5,
        com_body_m: Vector3::zeros(),
        inertia_body_kg_m2: Matrix3::from_diagonal(&Vector3::new(1.2e6, 8.9e6, 9.3e6)),
    };
    let mut ode = RigidBodyOde::new(env, mp).unwrap();
    let mut y = SVector::<f64, 13>::zeros();
    pack_rigid(
        &RigidState {
            r_eci: r,
            v_eci: Vector3::new(-2.0e3, 6.9e3, 1.0e3),
            q_eci_to_body: UnitQuaternion::from_euler_angles(0.1, 0.2, 0.3),
            omega_body: Vector3::new(0.0, -1.1e-3, 0.0),
        },
        &mut y,
    );
    c.bench_function("rk4_6dof_step_j2j3j4", |b| {
        b.iter(|| rk4_step(&mut ode, 0.0, black_box(&y), 0.1))
    });

    let data: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../data/validation/j2.json"
        ))
        .unwrap(),
    )
    .unwrap();
    let s: Vec<f64> = data["orbits"][0]["initial_state"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    let y0 = SVector::<f64, 6>::from_row_slice(&s);
    let mut orbit = OrbitOde {
        gravity: Gravity::earth(GravityTerms::J2),
        drag_cd_area_over_mass: None,
    };
    c.bench_function("coast_1day_j2_dop853", |b| {
        b.iter(|| {
            let mut int = Dop853::new(Tolerances::default(), 3600.0);
            int.integrate(&mut orbit, 0.0, black_box(&y0), 86_400.0)
                .unwrap()
        })
    });
    c.bench_function("coast_1000s_read_every_80ms_arcs", |b| {
        b.iter(|| {
            let mut int = Dop853::new(Tolerances::default(), 600.0);
            let mut y = y0;
            for k in 0..12_500 {
                let t0 = f64::from(k) * 0.08;
                y = int.integrate(&mut orbit, t0, &y, t0 + 0.08).unwrap();
            }
            y
        })
    });
    c.bench_function("coast_1000s_read_every_80ms_dense", |b| {
        b.iter(|| {
            let mut int = Dop853::new(Tolerances::default(), 600.0);
            let mut track = DenseTrack::start(&mut int, &mut orbit, 0.0, black_box(&y0)).unwrap();
            let mut y = y0;
            for k in 1..=12_500 {
                y = track
                    .state_at(&mut int, &mut orbit, f64::from(k) * 0.08)
                    .unwrap();
            }
            y
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);

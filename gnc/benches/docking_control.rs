//! Criterion benchmark of 9.10.2: one docking-control-law cycle (`DockingLaw::update`), in
//! Phase 1 translation and in Phase 2.
//!
//! Run: `cargo bench -p gnc --bench docking_control`.

use criterion::{Criterion, criterion_group, criterion_main};
use gnc::docking_control::{
    DockingControlConfig, DockingLaw, DockingLawInput, DockingPhase, JetAuthority, PortFrame,
};
use nalgebra::{Matrix3, Vector3};
use std::hint::black_box;

const FT: f64 = 0.3048;

fn input(t_s: f64, r_hatch_body_m: Vector3<f64>) -> DockingLawInput {
    let l = 71.6 * FT;
    DockingLawInput {
        t_s,
        cycle_s: 0.2,
        r_hatch_body_m,
        v_hatch_body_mps: Vector3::new(-0.1, 0.01, 0.0),
        m_body_to_target: Matrix3::identity(),
        omega_body_radps: Vector3::zeros(),
        r_cg_body_m: Vector3::new(-l, 0.0, 0.0),
        authority: JetAuthority {
            translation_mps2: Vector3::repeat(0.2 * FT),
            rotation_radps2: Vector3::new(0.5f64.to_radians(), FT / l, FT / l),
            min_on_time_s: 0.04,
        },
        proceed_to_contact: true,
        omega_target_body_radps: Vector3::zeros(),
        tidal_accel_body_mps2: Vector3::zeros(),
    }
}

fn benches(c: &mut Criterion) {
    let cfg = DockingControlConfig::seed(PortFrame::seed_body_x(0.0));
    // Phase 1: 1000 ft out, aligned, translating.
    let mut law = DockingLaw::new(cfg).unwrap();
    let far = Vector3::new(1000.0 * FT, 20.0 * FT, -10.0 * FT);
    let mut t = 0.0;
    law.update(&input(t, far)).unwrap();
    c.bench_function("docking_control_cycle_phase1", |b| {
        b.iter(|| {
            t += 0.2;
            black_box(law.update(black_box(&input(t, far))).unwrap())
        })
    });
    // Phase 2: at the station point, held until IP2FLG, then final approach.
    let mut law = DockingLaw::new(DockingControlConfig {
        station_hold_s: 0.0,
        ..cfg
    })
    .unwrap();
    let near = Vector3::new(78.4 * FT, 0.5 * FT, -0.3 * FT);
    let mut t = 0.0;
    let mut i = input(t, near);
    i.v_hatch_body_mps = Vector3::zeros();
    for _ in 0..3 {
        law.update(&i).unwrap();
        t += 0.2;
        i.t_s = t;
    }
    assert_eq!(law.switch().phase, DockingPhase::Final);
    c.bench_function("docking_control_cycle_phase2", |b| {
        b.iter(|| {
            t += 0.2;
            i.t_s = t;
            black_box(law.update(black_box(&i)).unwrap())
        })
    });
}

criterion_group!(docking, benches);
criterion_main!(docking);

//! Validation and regression tests of the contact world (impacts, drift, errors, determinism).
//!
//! Tolerances: with [`ContactParams::default`] the observed errors are ~1e-7 of the closing
//! speed (rapier's iterative solve, converged to that level by 10 stabilization sweeps) and
//! ~1e-15 relative for momentum (impulses are applied pairwise, equal and opposite). The
//! asserted bounds leave a margin of ~100x over what was observed, far tighter than the
//! ~1 % a soft impulse solver is usually credited with.

use nalgebra::{Matrix3, UnitQuaternion, Vector3};

use super::*;

/// A solid cube of side `2 half_m` with its centre of mass at the body origin.
pub(super) fn cube(
    name: &str,
    mass_kg: f64,
    half_m: f64,
    friction: f64,
    e: f64,
) -> ContactBodySpec {
    let i = mass_kg / 3.0 * (2.0 * half_m * half_m);
    ContactBodySpec {
        name: name.to_string(),
        mass_kg,
        com_body_m: Vector3::zeros(),
        inertia_body_kg_m2: Matrix3::from_diagonal_element(i),
        colliders: vec![ColliderSpec::centred(
            Shape::Box {
                half_extents_m: Vector3::repeat(half_m),
            },
            friction,
            e,
        )],
    }
}

pub(super) fn moving(r_frame_m: Vector3<f64>, v_frame_m_s: Vector3<f64>) -> RelState {
    RelState {
        v_frame_m_s,
        ..RelState::at_rest(r_frame_m)
    }
}

/// World-axes inertia tensor of a body in a state.
fn inertia_frame(spec: &ContactBodySpec, s: &RelState) -> Matrix3<f64> {
    let r = s
        .q_frame_to_body
        .inverse()
        .to_rotation_matrix()
        .into_inner();
    r * spec.inertia_body_kg_m2 * r.transpose()
}

/// Angular momentum about the frame origin (N m s).
fn angular_momentum_origin(spec: &ContactBodySpec, s: &RelState) -> Vector3<f64> {
    let omega_frame = s.q_frame_to_body.inverse() * s.omega_body_rad_s;
    s.r_frame_m.cross(&(spec.mass_kg * s.v_frame_m_s)) + inertia_frame(spec, s) * omega_frame
}

const CLOSING_SPEED_M_S: f64 = 0.1;

#[test]
fn val_contact_head_on_boxes_momentum() {
    let (m1, m2) = (1000.0, 3000.0);
    let (v1, v2) = (0.08, 0.08 - CLOSING_SPEED_M_S);
    for e in [0.0, 0.5, 1.0] {
        let mut w = ContactWorld::new(ContactParams::default()).expect("default params");
        let spec1 = cube("chaser", m1, 0.5, 0.3, e);
        let spec2 = cube("target", m2, 1.0, 0.3, e);
        // 5 cm gap: first contact after 0.5 s.
        let a = w
            .add_body(
                &spec1,
                moving(Vector3::new(-0.55, 0.0, 0.0), Vector3::x() * v1),
            )
            .expect("chaser");
        let b = w
            .add_body(
                &spec2,
                moving(Vector3::new(1.0, 0.0, 0.0), Vector3::x() * v2),
            )
            .expect("target");
        let (mut impulse, mut impulse_on_a, mut first_contacts, mut peak) =
            (0.0, Vector3::zeros(), 0, 0.0_f64);
        for _ in 0..40 {
            let report = w.step(0.05).expect("step");
            if let Some(p) = report.pair(a, b) {
                impulse += p.normal_impulse_n_s;
                impulse_on_a += p.impulse_on_a_frame_n_s;
                first_contacts += usize::from(p.first_contact);
                peak = peak.max(p.peak_force_n);
            }
        }
        let (s1, s2) = (w.state(a).expect("a"), w.state(b).expect("b"));
        let p0 = m1 * v1 + m2 * v2;
        let v1_expected = (p0 - m2 * e * (v1 - v2)) / (m1 + m2);
        let v2_expected = (p0 + m1 * e * (v1 - v2)) / (m1 + m2);
        let tol_m_s = 1e-5 * CLOSING_SPEED_M_S;
        assert!(
            (s1.v_frame_m_s.x - v1_expected).abs() < tol_m_s,
            "e = {e}: v1' = {} expected {v1_expected}",
            s1.v_frame_m_s.x
        );
        assert!(
            (s2.v_frame_m_s.x - v2_expected).abs() < tol_m_s,
            "e = {e}: v2' = {} expected {v2_expected}",
            s2.v_frame_m_s.x
        );
        // Momentum: impulses are equal and opposite, so conserved to round-off.
        let p1 = m1 * s1.v_frame_m_s + m2 * s2.v_frame_m_s;
        assert!((p1 - Vector3::x() * p0).norm() <= 1e-12 * m1 * CLOSING_SPEED_M_S);
        // The reported impulse is the momentum change of either body.
        let dp1 = m1 * (s1.v_frame_m_s - Vector3::x() * v1);
        let dp2 = m2 * (s2.v_frame_m_s - Vector3::x() * v2);
        assert!(
            (impulse_on_a.x - dp1.x).abs() < 1e-9 * dp1.norm(),
            "{impulse_on_a} vs {dp1}"
        );
        assert!((impulse - dp2.x).abs() < 1e-9 * dp2.x, "{impulse} vs {dp2}");
        // Friction (not reported) is negligible in a centred hit.
        assert!(
            (dp1 - impulse_on_a).norm() < 1e-6 * dp1.norm(),
            "{impulse_on_a} vs {dp1}"
        );
        let j_expected = m1 * m2 / (m1 + m2) * (1.0 + e) * CLOSING_SPEED_M_S;
        assert!((impulse - j_expected).abs() < 1e-5 * j_expected);
        // A centred hit: no spin, no sideways motion.
        for s in [&s1, &s2] {
            assert!(
                s.omega_body_rad_s.norm() < 1e-6,
                "spin {}",
                s.omega_body_rad_s
            );
            assert!(s.v_frame_m_s.yz().norm() < 1e-7, "drift {}", s.v_frame_m_s);
        }
        assert_eq!(first_contacts, 1, "exactly one impact");
        assert!(peak > 0.0);
    }
}

#[test]
fn val_contact_offset_hit_spins() {
    // Frictionless, so the whole impulse is normal (+x on the target); e = 0.5.
    let (m1, m2, e) = (1000.0, 3000.0, 0.5);
    let spec1 = cube("chaser", m1, 0.5, 0.0, e);
    let spec2 = cube("target", m2, 1.0, 0.0, e);
    let mut w = ContactWorld::new(ContactParams::default()).expect("params");
    // The chaser is 1.2 m off the target's axis: the faces overlap over y in [0.7, 1.0].
    let r1 = Vector3::new(-1.55, 1.2, 0.0);
    let a = w
        .add_body(&spec1, moving(r1, Vector3::x() * CLOSING_SPEED_M_S))
        .expect("chaser");
    let b = w
        .add_body(&spec2, RelState::at_rest(Vector3::zeros()))
        .expect("target");
    let l0 = angular_momentum_origin(&spec1, &w.state(a).expect("a"));
    let (mut j_b, mut m_b, mut points, mut impacts) =
        (Vector3::zeros(), Vector3::zeros(), Vec::new(), 0);
    for _ in 0..20 {
        let report = w.step(0.05).expect("step");
        if let Some(p) = report.pair(a, b) {
            j_b -= p.impulse_on_a_frame_n_s;
            m_b -= p.moment_on_a_frame_n_m_s;
            points.extend(p.points.iter().map(|c| (c.p_frame_m, c.normal_impulse_n_s)));
            impacts += 1;
        }
    }
    assert_eq!(impacts, 1, "one impact, then the bodies separate");
    let (s1, s2) = (w.state(a).expect("a"), w.state(b).expect("b"));
    // Rigid-body solution: the target's spin makes its top edge (y = 1 m) the only point of
    // the patch that carries impulse. Lever arms along y from each centre of mass to that
    // edge: target 1.0 m, chaser -0.2 m; cubes have isotropic inertia.
    let (i1, i2) = (
        spec1.inertia_body_kg_m2[(0, 0)],
        spec2.inertia_body_kg_m2[(0, 0)],
    );
    let (ry1, ry2) = (1.0 - r1.y, 1.0);
    let inv_m_eff = 1.0 / m1 + 1.0 / m2 + ry1 * ry1 / i1 + ry2 * ry2 / i2;
    let j_expected = (1.0 + e) * CLOSING_SPEED_M_S / inv_m_eff;
    assert!(
        (j_b.x - j_expected).abs() < 1e-5 * j_expected,
        "J {j_b} vs {j_expected}"
    );
    assert!(j_b.yz().norm() < 1e-9 * j_b.x);
    for (p, _) in &points {
        assert!(
            (p.y - 1.0).abs() < 1e-9 && (p.x + 1.0).abs() < 1e-6,
            "contact point {p}"
        );
    }
    // Linear and angular momentum of each body: J and r x J.
    assert!((m2 * s2.v_frame_m_s - j_b).norm() < 1e-9 * j_b.norm());
    let omega1 = s1.q_frame_to_body.inverse() * s1.omega_body_rad_s;
    let omega2 = s2.q_frame_to_body.inverse() * s2.omega_body_rad_s;
    let omega2_expected = Vector3::new(0.0, 0.0, -ry2 * j_expected / i2);
    let omega1_expected = Vector3::new(0.0, 0.0, ry1 * j_expected / i1);
    assert!(
        (omega2 - omega2_expected).norm() < 1e-5 * omega2_expected.norm(),
        "{omega2}"
    );
    assert!(
        (omega1 - omega1_expected).norm() < 1e-5 * omega1_expected.norm(),
        "{omega1}"
    );
    // The reported moment (about the origin, where the target's centre of mass was) is the
    // target's angular momentum about its centre of mass, r x J.
    let l2_com = inertia_frame(&spec2, &s2) * omega2;
    let r_x_j = Vector3::new(-1.0, 1.0, 0.0).cross(&j_b);
    assert!(
        (l2_com - m_b).norm() < 1e-9 * m_b.norm(),
        "{l2_com} vs {m_b}"
    );
    assert!(
        (l2_com - r_x_j).norm() < 1e-6 * r_x_j.norm(),
        "{l2_com} vs r x J {r_x_j}"
    );
    // Total angular momentum about the origin is conserved.
    let l1 = angular_momentum_origin(&spec1, &s1) + angular_momentum_origin(&spec2, &s2);
    assert!((l1 - l0).norm() < 1e-9 * l0.norm(), "{l1} vs {l0}");
}

#[test]
fn regress_contact_no_forces_free_drift() {
    let spec = cube("probe", 50.0, 0.2, 0.5, 0.0);
    let mut w = ContactWorld::new(ContactParams::default()).expect("params");
    let r0 = Vector3::new(-3.0, 2.0, 1.0);
    let v0 = Vector3::new(0.013, -0.021, 0.007);
    let omega0_body = Vector3::new(0.0, 0.0, 0.05); // about a principal axis
    let q0 = UnitQuaternion::from_euler_angles(0.1, 0.2, 0.3);
    let a = w
        .add_body(
            &spec,
            RelState {
                r_frame_m: r0,
                v_frame_m_s: v0,
                q_frame_to_body: q0,
                omega_body_rad_s: omega0_body,
            },
        )
        .expect("coaster");
    let b = w
        .add_body(&spec, moving(Vector3::new(5.0, 0.0, 0.0), Vector3::zeros()))
        .expect("still");
    let t_end = 20.0;
    for _ in 0..200 {
        let report = w.step(0.1).expect("step");
        assert!(!report.in_contact());
    }
    let s = w.state(a).expect("a");
    // 32,000 internal position updates, each rounded to half an ulp (~2e-16 m here).
    assert!(
        (s.r_frame_m - (r0 + v0 * t_end)).norm() < 1e-10,
        "{}",
        s.r_frame_m
    );
    assert_eq!(s.v_frame_m_s, v0);
    assert!((s.omega_body_rad_s - omega0_body).norm() < 1e-12);
    // The spin axis (body z) is fixed in the frame.
    let z_frame = |q: &UnitQuaternion<f64>| q.inverse() * Vector3::z();
    assert!((z_frame(&s.q_frame_to_body) - z_frame(&q0)).norm() < 1e-12);
    assert_eq!(
        w.state(b).expect("b").r_frame_m,
        Vector3::new(5.0, 0.0, 0.0)
    );

    // A constant force: v = a t exactly and x = a t^2 / 2 up to the symplectic-Euler offset
    // a t h / 2 (h the internal TGS sub-step), i.e. a relative error h / t.
    let params = ContactParams::default();
    let h_internal = params.substep_dt_s / params.solver_iterations as f64;
    let mut w = ContactWorld::new(params).expect("params");
    let a = w
        .add_body(&spec, RelState::at_rest(Vector3::zeros()))
        .expect("pushed");
    let f = Vector3::new(0.5, -0.25, 0.125);
    let acc = f / spec.mass_kg;
    for _ in 0..100 {
        w.apply_force(a, f, Vector3::zeros()).expect("force");
        w.step(0.1).expect("step");
    }
    let t = 10.0;
    let s = w.state(a).expect("a");
    assert!((s.v_frame_m_s - acc * t).norm() < 1e-12 * acc.norm() * t);
    let x_exact = acc * t * t / 2.0;
    let err = (s.r_frame_m - x_exact).norm() / x_exact.norm();
    assert!(
        err <= 1.01 * h_internal / t,
        "relative error {err:e}, h / t = {:e}",
        h_internal / t
    );
    assert_eq!(s.omega_body_rad_s, Vector3::zeros());
    // Loads last one step only.
    let v_before = s.v_frame_m_s;
    w.step(0.1).expect("coast");
    assert_eq!(w.state(a).expect("a").v_frame_m_s, v_before);
}

#[test]
fn regress_contact_nan_state_is_error() {
    let spec = cube("probe", 50.0, 0.2, 0.5, 0.0);
    let mut w = ContactWorld::new(ContactParams::default()).expect("params");
    let nan_state = moving(Vector3::new(f64::NAN, 0.0, 0.0), Vector3::zeros());
    assert!(matches!(
        w.add_body(&spec, nan_state),
        Err(ContactError::NonFinite { ref body, .. }) if body == "probe"
    ));
    assert_eq!(w.body_count(), 0, "a rejected body is not added");
    let a = w
        .add_body(&spec, moving(Vector3::zeros(), Vector3::x() * 0.1))
        .expect("valid");
    w.step(0.1).expect("step");
    let before = w.state(a).expect("a");
    let bad = RelState {
        v_frame_m_s: Vector3::new(0.0, f64::INFINITY, 0.0),
        ..before
    };
    let err = w.set_state(a, bad).expect_err("infinite velocity");
    assert!(
        err.to_string().contains("probe") && err.to_string().contains("t = 0.1"),
        "{err}"
    );
    assert_eq!(w.state(a).expect("a"), before, "the world is unchanged");
    assert!(matches!(
        w.apply_force(a, Vector3::new(0.0, 0.0, f64::NAN), Vector3::zeros()),
        Err(ContactError::NonFinite { .. })
    ));
    // Finite inputs that overflow inside the solver are caught, not propagated.
    w.apply_force(a, Vector3::x() * 1e308, Vector3::zeros())
        .expect("finite force");
    w.apply_force(a, Vector3::x() * 1e308, Vector3::zeros())
        .expect("finite force");
    let err = w.step(1.0).expect_err("overflow");
    assert!(
        matches!(err, ContactError::Quarantined { ref body, .. } | ContactError::NonFinite { ref body, .. } if body == "probe"),
        "{err}"
    );
}

#[test]
fn regress_contact_invalid_inputs_are_errors() {
    let bad = ContactParams {
        substep_dt_s: 0.0,
        ..ContactParams::default()
    };
    assert!(matches!(
        ContactWorld::new(bad),
        Err(ContactError::InvalidParameter { .. })
    ));
    let mut w = ContactWorld::new(ContactParams::default()).expect("params");
    let mut spec = cube("probe", 50.0, 0.2, 0.5, 0.0);
    spec.colliders[0].restitution = 1.5;
    assert!(matches!(
        w.add_body(&spec, RelState::at_rest(Vector3::zeros())),
        Err(ContactError::InvalidCollider { index: 0, .. })
    ));
    spec.colliders[0].restitution = 0.0;
    spec.colliders[0].shape = Shape::ConvexHull {
        points_m: vec![Vector3::zeros(), Vector3::x(), Vector3::y()],
    };
    assert!(
        w.add_body(&spec, RelState::at_rest(Vector3::zeros()))
            .is_err()
    );
    let ghost = ContactBodyId(7);
    assert_eq!(w.state(ghost), Err(ContactError::UnknownBody { id: 7 }));
    assert!(w.step(-1.0).is_err());
    assert!(w.step(f64::NAN).is_err());
}

/// One impact, an eccentric one, with friction, restitution, a spin and a load: every
/// output of two runs must be bit-identical.
fn scenario() -> (Vec<RelState>, Vec<StepReport>) {
    let mut w = ContactWorld::new(ContactParams::default()).expect("params");
    let mut spec = cube("chaser", 800.0, 0.5, 0.4, 0.5);
    spec.colliders.push(ColliderSpec {
        shape: Shape::Cylinder {
            half_height_m: 0.3,
            radius_m: 0.1,
        },
        offset_body_m: Vector3::new(0.8, 0.0, 0.0),
        rotation_body: UnitQuaternion::from_axis_angle(
            &Vector3::z_axis(),
            0.5 * std::f64::consts::PI,
        ),
        friction: 0.4,
        restitution: 0.5,
    });
    let a = w
        .add_body(
            &spec,
            RelState {
                omega_body_rad_s: Vector3::new(0.0, 0.01, 0.02),
                ..moving(Vector3::new(-1.5, 0.3, 0.1), Vector3::new(0.1, -0.01, 0.0))
            },
        )
        .expect("chaser");
    let b = w
        .add_body(
            &cube("target", 3000.0, 1.0, 0.4, 0.5),
            RelState::at_rest(Vector3::new(1.0, 0.0, 0.0)),
        )
        .expect("target");
    let mut reports = Vec::new();
    for k in 0..60 {
        w.apply_force(b, Vector3::new(0.0, 1e-3 * k as f64, 0.0), Vector3::zeros())
            .expect("load");
        reports.push(w.step(0.1).expect("step"));
    }
    (
        vec![w.state(a).expect("a"), w.state(b).expect("b")],
        reports,
    )
}

#[test]
fn regress_contact_deterministic() {
    let (s1, r1) = scenario();
    let (s2, r2) = scenario();
    assert!(
        r1.iter().any(|r| r.in_contact()),
        "the scenario has contact"
    );
    let bits = |s: &RelState| {
        let q = s.q_frame_to_body.quaternion().coords;
        s.r_frame_m
            .iter()
            .chain(s.v_frame_m_s.iter())
            .chain(q.iter())
            .chain(s.omega_body_rad_s.iter())
            .map(|x| x.to_bits())
            .collect::<Vec<_>>()
    };
    for (x, y) in s1.iter().zip(&s2) {
        assert_eq!(bits(x), bits(y));
    }
    // PartialEq on f64 fields: equal reports (no NaN anywhere) are bit-identical up to the
    // sign of zero, which the state comparison above covers.
    assert_eq!(r1, r2);
}

#[test]
fn regress_contact_full_inertia_torque_response() {
    // A full (non-diagonal) inertia tensor, tilted attitude: the angular momentum after a
    // short torque impulse is tau t, so omega = I_frame^-1 tau t.
    let r = nalgebra::Rotation3::from_euler_angles(0.3, -0.5, 0.8).into_inner();
    let inertia = r * Matrix3::from_diagonal(&Vector3::new(100.0, 200.0, 250.0)) * r.transpose();
    let mut spec = cube("probe", 50.0, 0.2, 0.5, 0.0);
    spec.inertia_body_kg_m2 = inertia;
    let q = UnitQuaternion::from_euler_angles(-0.2, 0.4, 1.0);
    let state = RelState {
        q_frame_to_body: q,
        ..RelState::at_rest(Vector3::new(1.0, 2.0, 3.0))
    };
    let mut w = ContactWorld::new(ContactParams::default()).expect("params");
    let a = w.add_body(&spec, state).expect("probe");
    let tau = Vector3::new(0.3, -0.2, 0.1);
    let dt = 0.01;
    w.apply_force(a, Vector3::zeros(), tau).expect("torque");
    w.step(dt).expect("step");
    let s = w.state(a).expect("a");
    let l_frame = inertia_frame(&spec, &s) * (s.q_frame_to_body.inverse() * s.omega_body_rad_s);
    assert!(
        (l_frame - tau * dt).norm() < 1e-6 * (tau * dt).norm(),
        "{l_frame}"
    );
    assert!(
        (s.r_frame_m - state.r_frame_m).norm() < 1e-15,
        "a pure torque does not translate"
    );
}

#[test]
fn regress_contact_offset_com_state_round_trip() {
    let mut spec = cube("probe", 50.0, 0.2, 0.5, 0.0);
    spec.com_body_m = Vector3::new(0.3, -0.1, 0.2);
    spec.colliders[0].offset_body_m = Vector3::new(0.5, 0.0, 0.0);
    let state = RelState {
        r_frame_m: Vector3::new(-2.0, 1.0, 0.5),
        v_frame_m_s: Vector3::new(0.02, 0.0, -0.01),
        q_frame_to_body: UnitQuaternion::from_euler_angles(0.7, -0.3, 0.2),
        omega_body_rad_s: Vector3::new(0.0, 0.1, 0.0), // principal axis of the cube
    };
    let mut w = ContactWorld::new(ContactParams::default()).expect("params");
    let a = w.add_body(&spec, state).expect("probe");
    let back = w.state(a).expect("a");
    assert!((back.r_frame_m - state.r_frame_m).norm() < 1e-15);
    assert!((back.v_frame_m_s - state.v_frame_m_s).norm() < 1e-15);
    assert!(back.q_frame_to_body.angle_to(&state.q_frame_to_body) < 1e-15);
    assert!((back.omega_body_rad_s - state.omega_body_rad_s).norm() < 1e-15);
    // The centre of mass, not the body origin, coasts in a straight line while spinning.
    for _ in 0..50 {
        w.step(0.1).expect("step");
    }
    let s = w.state(a).expect("a");
    assert!((s.r_frame_m - (state.r_frame_m + state.v_frame_m_s * 5.0)).norm() < 1e-12);
    assert!((s.omega_body_rad_s - state.omega_body_rad_s).norm() < 1e-12);
}

#[test]
fn val_contact_pushed_contact_settles_and_transmits_force() {
    // A chaser pushed by a constant thrust against a free target: after a few decaying
    // bounces (e = 0.5, approach speeds fall below the restitution threshold) the contact
    // rests and carries the force that accelerates the target: F m2 / (m1 + m2).
    let (m1, m2, f) = (1000.0, 3000.0, 100.0);
    let mut w = ContactWorld::new(ContactParams::default()).expect("params");
    let a = w
        .add_body(
            &cube("chaser", m1, 0.5, 0.3, 0.5),
            RelState::at_rest(Vector3::new(-0.501, 0.0, 0.0)),
        )
        .expect("chaser");
    let b = w
        .add_body(
            &cube("target", m2, 1.0, 0.3, 0.5),
            RelState::at_rest(Vector3::new(1.0, 0.0, 0.0)),
        )
        .expect("target");
    let mut last = None;
    for _ in 0..100 {
        w.apply_force(a, Vector3::x() * f, Vector3::zeros())
            .expect("thrust");
        last = Some(w.step(0.05).expect("step"));
    }
    let report = last.expect("stepped");
    let pair = report.pair(a, b).expect("resting contact");
    let force_expected = f * m2 / (m1 + m2);
    let force = pair.normal_impulse_n_s / report.dt_s;
    assert!(
        (force - force_expected).abs() < 1e-3 * force_expected,
        "{force} N"
    );
    assert!((pair.peak_force_n - force_expected).abs() < 1e-2 * force_expected);
    assert_eq!(
        pair.restitution_impulse_n_s, 0.0,
        "resting contact does not bounce"
    );
    let (s1, s2) = (w.state(a).expect("a"), w.state(b).expect("b"));
    assert!(
        (s1.v_frame_m_s - s2.v_frame_m_s).norm() < 1e-5,
        "moving together"
    );
    // Momentum = total thrust impulse.
    let p = m1 * s1.v_frame_m_s + m2 * s2.v_frame_m_s;
    assert!((p - Vector3::x() * f * 5.0).norm() < 1e-9 * f * 5.0);
}

/// `clearance_m`: two cubes of half-side 0.2 m with centres 1 m apart along x are 0.6 m
/// apart; touching, 0; a body without colliders is infinitely far. `step_with` one long
/// sub-step drifts a free body as the default sub-steps do.
#[test]
fn regress_contact_clearance_and_long_free_substeps() {
    let spec = cube("a", 50.0, 0.2, 0.5, 0.0);
    let mut w = ContactWorld::new(ContactParams::default()).expect("params");
    let v0 = Vector3::new(0.01, 0.002, 0.0);
    let a = w.add_body(&spec, moving(Vector3::zeros(), v0)).expect("a");
    let b = w
        .add_body(&spec, moving(Vector3::new(1.0, 0.0, 0.0), Vector3::zeros()))
        .expect("b");
    let bare = ContactBodySpec {
        colliders: vec![],
        ..spec.clone()
    };
    let c = w
        .add_body(
            &bare,
            moving(Vector3::new(-4.0, 0.0, 0.0), Vector3::zeros()),
        )
        .expect("c");
    assert!((w.clearance_m(a, b).expect("ab") - 0.6).abs() < 1e-12);
    assert_eq!(w.clearance_m(a, c).expect("ac"), f64::INFINITY);
    // One 0.1 s sub-step instead of 20: the same free drift.
    for _ in 0..10 {
        w.step_with(0.1, 0.1).expect("long sub-step");
    }
    let s = w.state(a).expect("a");
    assert!((s.r_frame_m - v0).norm() < 1e-12, "{}", s.r_frame_m);
    assert!((w.clearance_m(a, b).expect("ab") - 0.59).abs() < 1e-9);
    assert!(w.step_with(0.1, 0.0).is_err());
    assert!(w.step_with(0.1, f64::NAN).is_err());
}

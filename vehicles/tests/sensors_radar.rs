//! Rendezvous radar (9.8.2): beta/theta/range/range rate on hand-computed lines of sight,
//! gimbal and range limits, Earth blockage, the antenna lever arm, noise and bias
//! statistics, determinism and NaN safety.

use nalgebra::{UnitQuaternion, Vector3};
use sim::body::RigidState;
use sim::random::stream;
use vehicles::sensors::radar::{Radar, RadarSpec, earth_blocks, radar_truth};
use vehicles::sensors::{SensorMount, SensorStatus, mount_rotation};

const DEG: f64 = std::f64::consts::PI / 180.0;

fn state(r: Vector3<f64>, v: Vector3<f64>) -> RigidState {
    RigidState {
        r_eci: r,
        v_eci: v,
        q_eci_to_body: UnitQuaternion::identity(),
        omega_body: Vector3::zeros(),
    }
}

fn spec() -> RadarSpec {
    RadarSpec {
        mount: SensorMount::default(),
        gimbal_limit_rad: 90.0 * DEG,
        max_range_m: 22_224.0,
        reference_cross_section_m2: None,
        min_range_m: 30.48,
        range_noise_m: 0.0,
        range_noise_fraction: 0.0,
        range_bias_sigma_m: 0.0,
        range_rate_noise_mps: 0.0,
        range_rate_bias_sigma_mps: 0.0,
        angle_noise_rad: 0.0,
        angle_bias_sigma_rad: 0.0,
    }
}

fn radar(spec: &RadarSpec, seed: u64) -> Radar {
    Radar::new(spec, stream(seed, "sensor/test/radar"))
}

const R0: Vector3<f64> = Vector3::new(7.0e6, 0.0, 0.0);

#[test]
fn regress_radar_angles_of_a_known_line_of_sight() {
    // Frame m = body = ECI. Target at (r cos30 sin40, -r sin30, r cos30 cos40), r = 1000 m:
    // beta = 40 deg, theta = 30 deg. Relative velocity 2 m/s along the line of sight plus
    // 5 m/s across it: range rate 2 m/s.
    let (b, t, r) = (40.0 * DEG, 30.0 * DEG, 1000.0);
    let u = Vector3::new(t.cos() * b.sin(), -t.sin(), t.cos() * b.cos());
    let across = u.cross(&Vector3::x()).normalize();
    let chaser = state(R0, Vector3::new(0.0, 7500.0, 0.0));
    let target = state(R0 + u * r, chaser.v_eci + u * 2.0 + across * 5.0);
    let m = radar(&spec(), 1).sample(12.0, &chaser, &Vector3::zeros(), &target);
    assert_eq!(m.status, SensorStatus::Valid);
    let get = |x: Option<f64>| x.unwrap_or(f64::NAN);
    assert!((get(m.beta_rad) - b).abs() < 1e-12);
    assert!((get(m.theta_rad) - t).abs() < 1e-12);
    assert!((get(m.range_m) - r).abs() < 1e-9);
    assert!((get(m.range_rate_mps) - 2.0).abs() < 1e-9);
    assert_eq!(m.t_s, 12.0);
    // Straight along the boresight +z_m: beta = theta = 0; along -y_m: theta = +90 deg.
    let m = radar(&spec(), 1).sample(
        0.0,
        &chaser,
        &Vector3::zeros(),
        &state(R0 + Vector3::new(0.0, 0.0, 500.0), chaser.v_eci),
    );
    assert_eq!((m.beta_rad, m.theta_rad), (Some(0.0), Some(0.0)));
    let m = radar(&spec(), 1).sample(
        0.0,
        &chaser,
        &Vector3::zeros(),
        &state(R0 + Vector3::new(0.0, -500.0, 0.0), chaser.v_eci),
    );
    assert!((get(m.theta_rad) - 90.0 * DEG).abs() < 1e-12);
}

#[test]
fn regress_radar_mount_and_attitude_turn_the_frame() {
    // Radar looking up out of the payload bay (z_m = body -z, orientation [180, 0, 0] deg),
    // orbiter pitched so that body -z is ECI +x: a target at +x is on the boresight.
    let mut s = spec();
    s.mount.q_body_to_sensor = mount_rotation(180.0 * DEG, 0.0, 0.0);
    let mut chaser = state(R0, Vector3::zeros());
    // Body -z = ECI +x  <=>  body z = ECI -x: rotate ECI to body by -90 deg about y.
    chaser.q_eci_to_body = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 90.0 * DEG);
    assert!((chaser.q_eci_to_body * Vector3::new(-1.0, 0.0, 0.0) - Vector3::z()).norm() < 1e-12);
    let target = state(R0 + Vector3::new(800.0, 0.0, 0.0), Vector3::zeros());
    let Some(t) = radar_truth(&s, &chaser, &Vector3::zeros(), &target) else {
        panic!()
    };
    assert!(
        t.beta_rad.abs() < 1e-12 && t.theta_rad.abs() < 1e-12,
        "{t:?}"
    );
}

#[test]
fn regress_radar_limits() {
    let chaser = state(R0, Vector3::zeros());
    let m = |rel: Vector3<f64>| {
        radar(&spec(), 1).sample(
            0.0,
            &chaser,
            &Vector3::zeros(),
            &state(R0 + rel, Vector3::zeros()),
        )
    };
    // Behind the antenna (beta beyond 90 deg).
    let behind = m(Vector3::new(100.0, 0.0, -100.0));
    assert_eq!(behind.status, SensorStatus::OutOfRange);
    assert_eq!((behind.range_m, behind.beta_rad), (None, None));
    // Beyond the maximum range, inside the minimum.
    assert_eq!(
        m(Vector3::new(0.0, 0.0, 30_000.0)).status,
        SensorStatus::OutOfRange
    );
    assert_eq!(
        m(Vector3::new(0.0, 0.0, 20.0)).status,
        SensorStatus::OutOfRange
    );
    assert_eq!(
        m(Vector3::new(0.0, 0.0, 20_000.0)).status,
        SensorStatus::Valid
    );
    // A tighter gimbal limit.
    let mut s = spec();
    s.gimbal_limit_rad = 30.0 * DEG;
    let b = 35.0 * DEG;
    let out = radar(&s, 1).sample(
        0.0,
        &chaser,
        &Vector3::zeros(),
        &state(
            R0 + Vector3::new(b.sin(), 0.0, b.cos()) * 1000.0,
            Vector3::zeros(),
        ),
    );
    assert_eq!(out.status, SensorStatus::OutOfRange);
}

/// The radar range equation: a target of 16 times the reference cross-section is tracked to
/// twice the range (sigma^(1/4)); without a reference or a target cross-section the range
/// is the file's.
#[test]
fn regress_radar_range_scales_with_target_cross_section() {
    let mut s = spec();
    s.reference_cross_section_m2 = Some(1.0);
    let big = s.against_target(Some(16.0));
    assert!((big.max_range_m - 2.0 * s.max_range_m).abs() < 1e-6);
    let small = s.against_target(Some(1.0 / 16.0));
    assert!((small.max_range_m - 0.5 * s.max_range_m).abs() < 1e-6);
    assert_eq!(s.against_target(None), s);
    assert_eq!(spec().against_target(Some(16.0)), spec());
    // At 30 km: beyond the reference target's 22.2 km, inside the big target's 44.4 km.
    let chaser = state(R0, Vector3::zeros());
    let target = state(R0 + Vector3::new(0.0, 0.0, 30_000.0), Vector3::zeros());
    let seen = |spec: &RadarSpec| radar(spec, 1).sample(0.0, &chaser, &Vector3::zeros(), &target);
    assert_eq!(seen(&s).status, SensorStatus::OutOfRange);
    assert_eq!(seen(&big).status, SensorStatus::Valid);
}

#[test]
fn regress_radar_earth_blocks_the_line_of_sight() {
    let a = Vector3::new(6.8e6, 0.0, 0.0);
    assert!(earth_blocks(&a, &-a));
    assert!(!earth_blocks(&a, &Vector3::new(6.8e6, 1.0e4, 0.0)));
    let mut s = spec();
    s.max_range_m = 2.0e7;
    let chaser = state(a, Vector3::zeros());
    // Target on the far side of the Earth, on the boresight (z_m = body z = ECI -x).
    let mut c = chaser;
    c.q_eci_to_body = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 90.0 * DEG);
    let target = state(Vector3::new(-6.8e6, 0.0, 0.0), Vector3::zeros());
    let Some(t) = radar_truth(&s, &c, &Vector3::zeros(), &target) else {
        panic!()
    };
    assert!(t.beta_rad.abs() < 1e-9 && t.theta_rad.abs() < 1e-9, "{t:?}");
    let m = radar(&s, 1).sample(0.0, &c, &Vector3::zeros(), &target);
    assert_eq!(m.status, SensorStatus::NoData);
}

#[test]
fn regress_radar_lever_arm_of_a_rotating_chaser() {
    // Antenna 10 m along body x from the centre of mass, body spinning at 0.1 rad/s about z:
    // the antenna moves at 1 m/s along body y. Target 100 m along body y from the antenna,
    // at rest: range 100 m, range rate -1 m/s.
    let mut s = spec();
    s.mount.position_body_m = Vector3::new(10.0, 0.0, 0.0);
    s.mount.q_body_to_sensor = mount_rotation(-90.0 * DEG, 0.0, 0.0); // z_m = body +y
    let mut chaser = state(R0, Vector3::zeros());
    chaser.omega_body = Vector3::new(0.0, 0.0, 0.1);
    let target = state(R0 + Vector3::new(10.0, 100.0, 0.0), Vector3::zeros());
    let Some(t) = radar_truth(&s, &chaser, &Vector3::zeros(), &target) else {
        panic!()
    };
    assert!((t.range_m - 100.0).abs() < 1e-9);
    assert!((t.range_rate_mps + 1.0).abs() < 1e-9, "{t:?}");
    // Centre of mass moved 10 m along body x: the antenna is at it, no lever arm.
    let Some(t) = radar_truth(&s, &chaser, &Vector3::new(10.0, 0.0, 0.0), &target) else {
        panic!()
    };
    assert!((t.range_m - (100f64.powi(2) + 100.0).sqrt()).abs() < 1e-9);
    assert!(t.range_rate_mps.abs() < 1e-12);
}

#[test]
fn regress_radar_noise_and_bias_statistics() {
    let mut s = spec();
    s.range_noise_m = 3.0;
    s.range_noise_fraction = 0.001;
    s.range_rate_noise_mps = 0.03;
    s.angle_noise_rad = 2e-3;
    let chaser = state(R0, Vector3::zeros());
    let target = state(R0 + Vector3::new(0.0, 0.0, 5000.0), Vector3::zeros());
    let mut r = radar(&s, 7);
    let n = 10_000;
    let mut e: [Vec<f64>; 4] = Default::default();
    for k in 0..n {
        let m = r.sample(k as f64, &chaser, &Vector3::zeros(), &target);
        let v =
            [m.range_m, m.range_rate_mps, m.beta_rad, m.theta_rad].map(|x| x.unwrap_or(f64::NAN));
        for (i, x) in v.iter().enumerate() {
            e[i].push(x - [5000.0, 0.0, 0.0, 0.0][i]);
        }
    }
    let sigmas = [3.0 + 5.0, 0.03, 2e-3, 2e-3];
    for (x, sigma) in e.iter().zip(sigmas) {
        let mean = x.iter().sum::<f64>() / n as f64;
        let sd = (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt();
        assert!((sd / sigma - 1.0).abs() < 0.05, "sigma {sd} vs {sigma}");
        assert!(mean.abs() < 5.0 * sigma / (n as f64).sqrt());
    }
    // Biases: one draw per run, 1 sigma over many runs.
    let mut b = spec();
    b.range_bias_sigma_m = 5.0;
    b.angle_bias_sigma_rad = 1e-3;
    let draws: Vec<[f64; 4]> = (0..5000).map(|seed| radar(&b, seed).biases()).collect();
    let sd =
        |i: usize| (draws.iter().map(|d| d[i] * d[i]).sum::<f64>() / draws.len() as f64).sqrt();
    assert!(
        (sd(0) / 5.0 - 1.0).abs() < 0.05
            && (sd(2) / 1e-3 - 1.0).abs() < 0.05
            && (sd(3) / 1e-3 - 1.0).abs() < 0.05
    );
    assert_eq!(sd(1), 0.0);
    let m = radar(&b, 3).sample(0.0, &chaser, &Vector3::zeros(), &target);
    let bias = radar(&b, 3).biases();
    assert_eq!(m.range_m, Some(5000.0 + bias[0]));
    assert_eq!(m.beta_rad, Some(bias[2]));
}

#[test]
fn regress_radar_never_returns_nan() {
    let chaser = state(R0, Vector3::zeros());
    let mut bad = chaser;
    bad.r_eci.x = f64::NAN;
    let mut r = radar(&spec(), 1);
    let m = r.sample(0.0, &chaser, &Vector3::zeros(), &bad);
    assert_eq!(m.status, SensorStatus::Failed);
    assert_eq!(
        (m.range_m, m.range_rate_mps, m.beta_rad, m.theta_rad),
        (None, None, None, None)
    );
    // Coincident antenna and target.
    let m = r.sample(0.0, &chaser, &Vector3::zeros(), &chaser);
    assert_eq!(m.status, SensorStatus::NoData);
}

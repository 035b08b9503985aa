//! Docking sensor (9.10.1): the shipped light layout, azimuth and elevation of the four
//! lights from a known relative pose, the operating cone, field of view and range, the
//! unordered output, noise statistics and NaN safety.

use nalgebra::{UnitQuaternion, Vector3};
use sim::body::RigidState;
use sim::random::stream;
use std::path::PathBuf;
use vehicles::load::load_vehicle;
use vehicles::sensors::docking_sensor::{
    DockingLights, DockingSensor, DockingSensorSpec, layout_offsets_t,
};
use vehicles::sensors::{SensorMount, SensorStatus, mount_rotation};

const DEG: f64 = std::f64::consts::PI / 180.0;
const R0: Vector3<f64> = Vector3::new(7.0e6, 0.0, 0.0);
const Z: Vector3<f64> = Vector3::new(0.0, 0.0, 0.0);

/// The shipped Skylab layout (vehicles/skylab.toml): rho 0.3 m, source 1 at
/// (26.85, -0.775, 0.096) m, X_T = -x, Y_T = +y.
fn shipped_lights() -> DockingLights {
    DockingLights::new(
        0.3,
        Vector3::new(26.85, -0.775, 0.096),
        -Vector3::x(),
        Vector3::y(),
    )
}

/// A test layout (the former shipped one): rho 0.5 m, source 1 at (27.16, 0, -2.0) m,
/// X_T = -x, Y_T = -z.
fn lights() -> DockingLights {
    DockingLights::new(
        0.5,
        Vector3::new(27.16, 0.0, -2.0),
        -Vector3::x(),
        -Vector3::z(),
    )
}

fn spec(fov_deg: f64) -> DockingSensorSpec {
    DockingSensorSpec {
        // Sensor X = body -x (facing the target), Y = body -y, Z = body z.
        mount: SensorMount {
            q_body_to_sensor: mount_rotation(0.0, 0.0, 180.0 * DEG),
            position_body_m: Vector3::zeros(),
        },
        fov_half_angle_rad: fov_deg * DEG,
        operating_cone_rad: 30.0 * DEG,
        max_range_m: 600.0,
        noise_sigma_rad: 0.0,
    }
}

fn rigid(r: Vector3<f64>, q: UnitQuaternion<f64>) -> RigidState {
    RigidState {
        r_eci: r,
        v_eci: Vector3::new(0.0, 7500.0, 0.0),
        q_eci_to_body: q,
        omega_body: Vector3::zeros(),
    }
}

/// Target at R0, unrotated; chaser's sensor `d` metres beyond source 1 on the docking axis.
fn pose(d: f64) -> (RigidState, RigidState) {
    let target = rigid(R0, UnitQuaternion::identity());
    let chaser = rigid(
        R0 + Vector3::new(27.16 + d, 0.0, 0.0),
        UnitQuaternion::identity(),
    );
    (chaser, target)
}

#[test]
fn regress_docking_shipped_layout_is_the_seed_layout() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("skylab.toml");
    let m = match load_vehicle(&path) {
        Ok(m) => m,
        Err(e) => panic!("{e}"),
    };
    let Some(l) = m.docking_lights else {
        panic!("skylab has no docking lights")
    };
    assert_eq!(l.rho_m, 0.3);
    let p = l.positions_body_m;
    let d = |i: usize, j: usize| (p[i] - p[j]).norm() / l.rho_m;
    // 9.10.1 derived distances: r_12 0.4, r_13 1, r_14 2.5, r_32 0.83099, r_34 2.07747 (rho).
    for (got, want) in [
        (d(0, 1), 0.4),
        (d(0, 2), 1.0),
        (d(0, 3), 2.5),
        (d(2, 1), 0.83099),
        (d(2, 3), 2.07747),
    ] {
        assert!((got - want).abs() < 1e-5, "{got} vs {want}");
    }
    // Sources 1, 2, 4 collinear; X_T along -x (into Skylab).
    assert!((p[1] - p[0]).cross(&(p[3] - p[0])).norm() < 1e-12);
    assert!((l.c_t_to_body.column(0) - Vector3::new(-1.0, 0.0, 0.0)).norm() < 1e-12);
    assert_eq!(p, shipped_lights().positions_body_m);
    // Z_T is the drogue's -up: the docking law's roll goal is the mechanism's.
    let Some(port) = m.docking.as_ref() else {
        panic!()
    };
    assert!((l.c_t_to_body.column(2) + port.up_body).norm() < 1e-12);
    // The seed's z_T (source 1 to the target hatch) from the drogue position.
    let Some(port) = m.docking else { panic!() };
    let z_t = l.from_source_1_t(&port.position_body_m);
    assert!((l.c_t_to_body * z_t + p[0] - port.position_body_m).norm() < 1e-12);
    assert!(
        (layout_offsets_t(1.0)[2]
            - Vector3::new(40f64.to_radians().cos(), 0.0, 40f64.to_radians().sin()))
        .norm()
            < 1e-15
    );
}

#[test]
fn regress_docking_azimuth_elevation_from_a_known_pose() {
    let (chaser, target) = pose(20.0);
    let mut s = DockingSensor::new(&spec(20.0), stream(1, "sensor/test/docking"));
    let f = s.sample(2.0, &chaser, &Z, &target, &Z, &lights());
    assert_eq!(f.status, SensorStatus::Valid);
    assert_eq!(f.sightings.len(), 4);
    // Lights in the target frame (body axes), hand-computed from the layout:
    // 1 (27.16, 0, -2), 2 = 1 + 0.2 (-C, 0, S), 3 = 1 + 0.5 (-C, -S, 0), 4 = 1 + 1.25 (-C, 0, S).
    let (sn, c) = 40f64.to_radians().sin_cos();
    let p1 = Vector3::new(27.16, 0.0, -2.0);
    let lights_body = [
        p1,
        p1 + Vector3::new(-c, 0.0, sn) * 0.2,
        p1 + Vector3::new(-c, -sn, 0.0) * 0.5,
        p1 + Vector3::new(-c, 0.0, sn) * 1.25,
    ];
    let sensor = Vector3::new(47.16, 0.0, 0.0);
    let mut ranges = Vec::new();
    for p in lights_body {
        // Sensor axes: X = -x, Y = -y, Z = z.
        let rel = p - sensor;
        let u = Vector3::new(-rel.x, -rel.y, rel.z) / rel.norm();
        ranges.push(rel.norm());
        let (az, el) = (u.y.atan2(u.x), u.z.asin());
        let hit = f
            .sightings
            .iter()
            .any(|s| (s.azimuth_rad - az).abs() < 1e-9 && (s.elevation_rad - el).abs() < 1e-9);
        assert!(hit, "no sighting at az {az}, el {el}: {:?}", f.sightings);
    }
    // Inside the operating cone the seed's range order holds: r_1 < r_2 < r_3 < r_4.
    assert!(ranges.windows(2).all(|w| w[0] < w[1]), "{ranges:?}");
    // Source 1: az 0, el = -asin(2 / sqrt(404)).
    assert!(f.sightings.iter().any(|s| s.azimuth_rad.abs() < 1e-15
        && (s.elevation_rad + (2.0 / 404f64.sqrt()).asin()).abs() < 1e-9));
}

#[test]
fn regress_docking_operating_cone_field_of_view_and_range() {
    let (chaser, target) = pose(20.0);
    let l = lights();
    let mut s = DockingSensor::new(&spec(60.0), stream(1, "sensor/test/docking"));
    // Target turned 29 deg / 31 deg about its z axis through its origin: the sensor's X and
    // the target's X_T are that far apart.
    for (deg, n) in [(29.0, 4), (31.0, 0)] {
        let mut t = target;
        t.q_eci_to_body = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), deg * DEG);
        let mut c = chaser;
        // Keep the sensor in front of the lights: move it with the turned target.
        c.r_eci = R0 + t.q_eci_to_body.inverse() * Vector3::new(47.16, 0.0, 0.0);
        let f = s.sample(0.0, &c, &Z, &t, &Z, &l);
        assert_eq!(f.sightings.len(), n, "{deg} deg");
        if n == 0 {
            assert_eq!(f.status, SensorStatus::NoData);
        }
    }
    // Field of view 4.5 deg at 20 m: only source 4 (3.27 deg off the axis) is seen.
    let mut narrow = DockingSensor::new(&spec(4.5), stream(1, "sensor/test/docking"));
    let f = narrow.sample(0.0, &chaser, &Z, &target, &Z, &l);
    assert_eq!(f.sightings.len(), 1);
    let want = -(1.196515 / 20.957556f64).atan();
    assert!(
        (f.sightings[0].elevation_rad - want).abs() < 1e-4,
        "{:?}",
        f.sightings
    );
    // Beyond the maximum range: nothing.
    let (far, t) = pose(700.0);
    let f = s.sample(0.0, &far, &Z, &t, &Z, &l);
    assert_eq!((f.sightings.len(), f.status), (0, SensorStatus::NoData));
}

#[test]
fn regress_docking_sightings_are_unordered() {
    let (chaser, target) = pose(20.0);
    let mut s = DockingSensor::new(&spec(20.0), stream(2, "sensor/test/docking"));
    let mut first_is_source_1 = 0;
    for _ in 0..400 {
        let f = s.sample(0.0, &chaser, &Z, &target, &Z, &lights());
        if f.sightings[0].azimuth_rad.abs() < 1e-15 && f.sightings[0].elevation_rad < -0.095 {
            first_is_source_1 += 1;
        }
    }
    // Source 1 comes first about a quarter of the time.
    assert!(
        (60..140).contains(&first_is_source_1),
        "{first_is_source_1}"
    );
}

#[test]
fn regress_docking_noise_statistics() {
    let (chaser, target) = pose(20.0);
    let mut sp = spec(4.5); // source 4 only, so the sighting is identified
    sp.noise_sigma_rad = 3e-4;
    let mut s = DockingSensor::new(&sp, stream(3, "sensor/test/docking"));
    let el0 = -(1.196515 / 20.957556f64).atan();
    let n = 10_000;
    let (mut ea, mut ee) = (Vec::new(), Vec::new());
    for _ in 0..n {
        let f = s.sample(0.0, &chaser, &Z, &target, &Z, &lights());
        ea.push(f.sightings[0].azimuth_rad);
        ee.push(f.sightings[0].elevation_rad - el0);
    }
    for e in [ea, ee] {
        let mean = e.iter().sum::<f64>() / n as f64;
        let sd = (e.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt();
        assert!((sd / 3e-4 - 1.0).abs() < 0.05, "{sd}");
        assert!(mean.abs() < 5.0 * 3e-4 / (n as f64).sqrt() + 1e-5, "{mean}");
    }
}

#[test]
fn regress_docking_never_returns_nan() {
    let (mut chaser, target) = pose(20.0);
    chaser.r_eci.y = f64::NAN;
    let mut s = DockingSensor::new(&spec(20.0), stream(1, "sensor/test/docking"));
    let f = s.sample(0.0, &chaser, &Z, &target, &Z, &lights());
    assert_eq!((f.sightings.len(), f.status), (0, SensorStatus::Failed));
}

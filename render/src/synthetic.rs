//! Synthetic telemetry for tests and benchmarks: hand-made samples written with
//! `sim::telemetry::TelemetryWriter` in the real format, and a complete final approach and
//! docking (Skylab in a circular orbit, the orbiter closing along Skylab's docking axis).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};
use sim::frames::Lvlh;
use sim::telemetry::{
    EngineSample, Event, RelativeSample, RunMeta, TelemetryWriter, VehicleSample,
};

use crate::error::RenderError;
use crate::scene::vehicles::MeshKind;

/// Epoch of the synthetic runs: 2026-03-20T12:00:00Z (Unix ns).
pub const EPOCH_UNIX_NS: i64 = 1_774_008_000_000_000_000;
/// Centre of mass of the orbiter in body axes (m), about the vehicle file's insertion value.
pub const ORBITER_COM: [f64; 3] = [-43.455, 0.005, -9.568];
/// Centre of mass of Skylab in body axes (m), as its vehicle file.
pub const SKYLAB_COM: [f64; 3] = [14.31, 0.0, 0.54];

/// One vehicle's state for [`vehicle_sample`].
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    /// Centre of mass, ECI (m).
    pub r_eci: Vector3<f64>,
    /// Velocity, ECI (m/s).
    pub v_eci: Vector3<f64>,
    /// Attitude, `v_body = q * v_eci`.
    pub q_eci_to_body: UnitQuaternion<f64>,
    /// Centre of mass, body axes (m).
    pub com_body: Vector3<f64>,
    /// Jets firing.
    pub jets_on: Vec<String>,
    /// Engines burning (name, thrust N).
    pub engines: Vec<(String, f64)>,
}

/// Position and velocity on a circular orbit of radius `radius` (m), inclination `inc`
/// (rad), ascending node on ECI x, at time `t` (s) from the node.
pub fn circular_orbit(radius: f64, inc: f64, t: f64) -> (Vector3<f64>, Vector3<f64>) {
    let mu = 3.986_004_418e14;
    let n = (mu / radius.powi(3)).sqrt();
    let (s, c) = (n * t).sin_cos();
    let p = Vector3::new(c, s * inc.cos(), s * inc.sin());
    let q = Vector3::new(-s, c * inc.cos(), c * inc.sin());
    (p * radius, q * radius * n)
}

/// A telemetry sample of `name`, with `rel` its motion relative to `target` (if given).
pub fn vehicle_sample(
    name: &str,
    met_s: f64,
    s: &State,
    rel: Option<(&str, &State)>,
) -> VehicleSample {
    let q = s.q_eci_to_body;
    let rel_lvlh = rel.map(|(of, t)| {
        let lvlh = Lvlh::new(t.r_eci, t.v_eci);
        let (r, v) = lvlh.relative_from_eci(&s.r_eci, &s.v_eci);
        let range = r.norm();
        RelativeSample {
            of: of.to_owned(),
            r_lvlh_m: r.into(),
            v_lvlh_m_s: v.into(),
            range_m: range,
            range_rate_m_s: if range > 0.0 { r.dot(&v) / range } else { 0.0 },
        }
    });
    VehicleSample {
        vehicle: name.to_owned(),
        met_s,
        r_eci_m: s.r_eci.into(),
        v_eci_m_s: s.v_eci.into(),
        q_eci_to_body_xyzw: [q.coords[0], q.coords[1], q.coords[2], q.coords[3]],
        omega_body_rad_s: [0.0; 3],
        mass_kg: 1.0e5,
        com_body_m: s.com_body.into(),
        inertia_body_kg_m2: [1e6, 1e6, 1e6, 0.0, 0.0, 0.0],
        propellant_kg: Vec::new(),
        engines: s
            .engines
            .iter()
            .map(|(n, thrust)| EngineSample {
                name: n.clone(),
                thrust_n: *thrust,
                gimbal_pitch_rad: 0.0,
                gimbal_yaw_rad: 0.0,
                on: *thrust > 0.0,
            })
            .collect(),
        jets_on: s.jets_on.clone(),
        dv_sensed_m_s: 0.0,
        altitude_m: sim::frames::altitude_m(&s.r_eci),
        rel_lvlh,
        attitude_hold: None,
    }
}

/// Run metadata with the given vehicle files (name -> path).
pub fn run_meta(mission: &str, vehicle_files: &[(&str, &Path)]) -> RunMeta {
    let mut extra = BTreeMap::new();
    for (name, path) in vehicle_files {
        extra.insert(format!("vehicle.{name}"), path.display().to_string());
    }
    RunMeta {
        mission: mission.to_owned(),
        epoch_unix_ns: EPOCH_UNIX_NS,
        seed: 1,
        navigation_mode: "truth".to_owned(),
        extra,
    }
}

/// One instant of a synthetic run.
#[derive(Debug, Clone, PartialEq)]
pub struct Instant {
    /// Mission time (s).
    pub met_s: f64,
    /// The orbiter.
    pub orbiter: State,
    /// Skylab.
    pub skylab: State,
}

/// Writes a run: the orbiter (with relative samples) and Skylab at each instant, and events.
pub fn write_run(
    path: &Path,
    meta: &RunMeta,
    instants: &[Instant],
    events: &[Event],
) -> Result<(), RenderError> {
    let mut w = TelemetryWriter::create(path, meta)?;
    let mut pending: Vec<&Event> = events.iter().collect();
    pending.sort_by(|a, b| a.met_s.total_cmp(&b.met_s));
    let mut next = 0;
    for i in instants {
        let ns = (i.met_s * 1e9).round() as i64;
        while next < pending.len() && pending[next].met_s <= i.met_s {
            w.write_event((pending[next].met_s * 1e9).round() as i64, pending[next])?;
            next += 1;
        }
        w.write_vehicle(ns, &vehicle_sample("skylab", i.met_s, &i.skylab, None))?;
        w.write_vehicle(
            ns,
            &vehicle_sample("orbiter", i.met_s, &i.orbiter, Some(("skylab", &i.skylab))),
        )?;
    }
    for e in &pending[next..] {
        w.write_event((e.met_s * 1e9).round() as i64, e)?;
    }
    w.finish()?;
    Ok(())
}

/// A synthetic final approach and docking.
#[derive(Debug, Clone, PartialEq)]
pub struct Approach {
    /// Port-to-port distance at the start (m).
    pub start_gap_m: f64,
    /// Time docked after contact (s).
    pub docked_s: f64,
    /// Sample interval (s).
    pub interval_s: f64,
    /// Orbit radius (m): Skylab's 435 km.
    pub radius_m: f64,
}

impl Default for Approach {
    fn default() -> Self {
        Self {
            start_gap_m: 300.0,
            docked_s: 60.0,
            interval_s: 1.0,
            radius_m: 6_378_137.0 + 435_000.0,
        }
    }
}

/// Closing profile: d(gap)/dt = -(0.001 gap + 0.03) m/s (0.33 m/s at 300 m, 0.03 m/s at
/// contact); returns the gap and its rate at `t`, and the time of contact.
pub fn gap_profile(start: f64, t: f64) -> (f64, f64, f64) {
    let k = 0.001;
    let c = 0.03 / k;
    let t_contact = ((start + c) / c).ln() / k;
    if t >= t_contact {
        return (0.0, 0.0, t_contact);
    }
    let g = (start + c) * (-k * t).exp() - c;
    (g, -(k * g + 0.03), t_contact)
}

/// The states at `t` of the approach: Skylab holds an LVLH attitude with its docking port
/// forward (+V-bar) and its telescope mount up; the orbiter approaches from ahead along that
/// axis, bay toward Skylab, nose up, ports aligned.
pub fn approach_instant(spec: &Approach, t: f64) -> Instant {
    let (gap, gap_rate, t_contact) = gap_profile(spec.start_gap_m, t);
    // Start 75 deg before the subsolar point (the Sun is near ECI +x at the epoch), so that
    // the whole approach is in daylight.
    let period = std::f64::consts::TAU * (spec.radius_m.powi(3) / 3.986_004_418e14).sqrt();
    let (r_t, v_t) = circular_orbit(
        spec.radius_m,
        50.0f64.to_radians(),
        t - period * 75.0 / 360.0,
    );
    let lvlh = Lvlh::new(r_t, v_t);
    let c = lvlh.c_lvlh_to_eci;
    // Skylab: body x = LVLH y (port forward), body z = LVLH x (ATM up).
    let sky_body_to_lvlh = Matrix3::from_columns(&[Vector3::y(), Vector3::z(), Vector3::x()]);
    // Orbiter: body x (nose) = LVLH x, body z = LVLH y (bay toward -y, i.e. toward Skylab).
    let orb_body_to_lvlh = Matrix3::from_columns(&[Vector3::x(), -Vector3::z(), Vector3::y()]);
    let sky_com = Vector3::from(SKYLAB_COM);
    let orb_com = Vector3::from(ORBITER_COM);
    let sky_port = MeshKind::Skylab.default_port();
    let orb_port = MeshKind::Orbiter.default_port();
    let port_l = sky_body_to_lvlh * (sky_port.position - sky_com);
    let axis_l = sky_body_to_lvlh * sky_port.axis;
    let chaser_com_l = port_l + axis_l * gap - orb_body_to_lvlh * (orb_port.position - orb_com);
    let chaser_vel_l = axis_l * gap_rate;
    let (r_c, v_c) = lvlh.eci_from_relative(&chaser_com_l, &chaser_vel_l);
    let q = |body_to_lvlh: &Matrix3<f64>| {
        let r = Rotation3::from_matrix_unchecked(c * body_to_lvlh);
        UnitQuaternion::from_rotation_matrix(&r).inverse()
    };
    // Braking pulses with the up-firing jets (plumes toward Skylab) every 10 s before contact.
    let pulse = t < t_contact && (t.rem_euclid(10.0)) < 0.5;
    let jets_on = if pulse {
        vec!["F2U".to_owned(), "L2U".to_owned(), "R2U".to_owned()]
    } else {
        Vec::new()
    };
    Instant {
        met_s: t,
        orbiter: State {
            r_eci: r_c,
            v_eci: v_c,
            q_eci_to_body: q(&orb_body_to_lvlh),
            com_body: orb_com,
            jets_on,
            engines: Vec::new(),
        },
        skylab: State {
            r_eci: r_t,
            v_eci: v_t,
            q_eci_to_body: q(&sky_body_to_lvlh),
            com_body: sky_com,
            jets_on: Vec::new(),
            engines: Vec::new(),
        },
    }
}

/// Writes the approach of `spec` to `path`, with the repository's vehicle files in the
/// metadata when they exist. Returns the time of contact (s).
pub fn write_approach(path: &Path, spec: &Approach) -> Result<f64, RenderError> {
    let (_, _, t_contact) = gap_profile(spec.start_gap_m, 0.0);
    let end = t_contact + spec.docked_s;
    let n = (end / spec.interval_s).ceil() as u64;
    let instants: Vec<Instant> = (0..=n)
        .map(|i| approach_instant(spec, (i as f64 * spec.interval_s).min(end)))
        .collect();
    let ev = |t: f64, kind: &str, text: &str| Event {
        met_s: t,
        kind: kind.to_owned(),
        vehicle: Some("orbiter".to_owned()),
        text: text.to_owned(),
    };
    let events = vec![
        ev(0.0, "phase", "Final approach"),
        ev(t_contact, "contact", "contact"),
        ev(t_contact + 2.0, "capture", "capture"),
        ev(t_contact + 2.0, "phase", "Docked"),
    ];
    let root = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join("vehicles");
    let files: Vec<(&str, PathBuf)> = [
        ("orbiter", root.join("orbiter.toml")),
        ("skylab", root.join("skylab.toml")),
    ]
    .into_iter()
    .filter(|(_, p)| p.is_file())
    .collect();
    let refs: Vec<(&str, &Path)> = files.iter().map(|(n, p)| (*n, p.as_path())).collect();
    write_run(
        path,
        &run_meta("synthetic final approach", &refs),
        &instants,
        &events,
    )?;
    Ok(t_contact)
}

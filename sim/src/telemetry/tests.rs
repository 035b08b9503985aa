//! Tests of the telemetry writer and reader.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

use nalgebra::{Quaternion as NaQuaternion, UnitQuaternion, Vector3 as NaVector3};

use super::*;

const EPOCH_UNIX_NS: i64 = 1_796_817_600_000_000_000; // 2026-12-10T12:00:00Z
const SEC: i64 = 1_000_000_000;

/// A unique temporary file, removed when dropped.
struct TempFile(PathBuf);

impl TempFile {
    fn new(tag: &str) -> Self {
        static COUNTER: AtomicUsize = AtomicUsize::new(0);
        let n = COUNTER.fetch_add(1, Ordering::Relaxed);
        let name = format!("rvd-telemetry-{}-{tag}-{n}.mcap", std::process::id());
        Self(std::env::temp_dir().join(name))
    }

    fn path(&self) -> &Path {
        &self.0
    }
}

impl Drop for TempFile {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}

fn run_meta() -> RunMeta {
    let mut extra = BTreeMap::new();
    extra.insert(
        "vehicle_file".to_owned(),
        "vehicles/orbiter.toml".to_owned(),
    );
    RunMeta {
        mission: "skylab_rendezvous".to_owned(),
        epoch_unix_ns: EPOCH_UNIX_NS,
        seed: 42,
        navigation_mode: "truth".to_owned(),
        extra,
    }
}

fn sample(vehicle: &str, met_s: f64, with_rel: bool) -> VehicleSample {
    let h = std::f64::consts::FRAC_1_SQRT_2;
    VehicleSample {
        vehicle: vehicle.to_owned(),
        met_s,
        r_eci_m: [6_778_137.0 + met_s, -12.5, 0.125],
        v_eci_m_s: [0.0, 7_668.558_1, 1.0e-3],
        q_eci_to_body_xyzw: [0.0, 0.0, h, h],
        omega_body_rad_s: [1.0e-4, -2.0e-4, 0.001_1],
        mass_kg: 110_000.0 - met_s * 0.1,
        com_body_m: [10.7, 0.0, 9.4],
        inertia_body_kg_m2: [1.2e6, 8.8e6, 9.1e6, -1.0, 2.5e5, 3.0],
        propellant_kg: vec![TankSample {
            name: "oms_left_ox".to_owned(),
            mass_kg: 4_000.0 - met_s,
        }],
        engines: vec![EngineSample {
            name: "oms_left".to_owned(),
            thrust_n: 26_700.0,
            gimbal_pitch_rad: 0.01,
            gimbal_yaw_rad: -0.02,
            on: true,
        }],
        jets_on: vec!["F1F".to_owned(), "L3D".to_owned()],
        dv_sensed_m_s: 3.25,
        altitude_m: 400_000.0,
        rel_lvlh: with_rel.then(|| RelativeSample {
            of: "skylab".to_owned(),
            r_lvlh_m: [-100.0, -2_000.0 + met_s, 5.0],
            v_lvlh_m_s: [0.1, 1.0, 0.0],
            range_m: 2_002.5,
            range_rate_m_s: -1.0,
        }),
        attitude_hold: Some(AttitudeHoldSample {
            error_deg: 0.04,
            momentum_body_nms: [0.0, -2_000.0, 1.5],
            momentum_nms: 2_000.0,
            full: false,
        }),
    }
}

fn event(met_s: f64, kind: &str, vehicle: Option<&str>, text: &str) -> Event {
    Event {
        met_s,
        kind: kind.to_owned(),
        vehicle: vehicle.map(str::to_owned),
        text: text.to_owned(),
    }
}

/// A small but complete run: every message type, `steps` vehicle cycles.
fn write_run(w: &mut TelemetryWriter, steps: i64) -> Result<(), TelemetryError> {
    w.write_event(0, &event(0.0, "phase", None, "coast"))?;
    for k in 0..steps {
        let met_ns = k * SEC;
        let met_s = k as f64;
        let lvlh = lvlh_frame_id("skylab");
        w.write_frame_transform(
            met_ns,
            FRAME_ECI,
            &lvlh,
            [6.8e6, 0.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        )?;
        let s = sample("orbiter", met_s, true);
        let pose = s.rel_lvlh.as_ref().map(|rel| LvlhPose {
            frame_id: &lvlh,
            r_lvlh_m: rel.r_lvlh_m,
            q_lvlh_to_body_xyzw: [0.0, 0.0, 0.0, 1.0],
        });
        w.write_vehicle_frames(met_ns, "orbiter", s.r_eci_m, s.q_eci_to_body_xyzw, pose)?;
        w.write_vehicle(met_ns, &s)?;
        let t = sample("skylab", met_s, false);
        w.write_vehicle_frames(met_ns, "skylab", t.r_eci_m, t.q_eci_to_body_xyzw, None)?;
        w.write_vehicle(met_ns, &t)?;
    }
    w.write_event(
        steps * SEC,
        &event(steps as f64, "burn_start", Some("orbiter"), "NC1"),
    )?;
    w.write_json(
        "/nav/orbiter/estimate",
        "rvd.Test",
        "{}",
        7,
        &[1.5_f64, 2.5],
    )?;
    Ok(())
}

#[test]
fn roundtrip_every_message_type() -> Result<(), TelemetryError> {
    let file = TempFile::new("roundtrip");
    let mut w = TelemetryWriter::create(file.path(), &run_meta())?;
    write_run(&mut w, 3)?;
    w.finish()?;

    let r = TelemetryReader::open(file.path())?;
    let orbiter = r.vehicle_samples("orbiter")?;
    let expected: Vec<_> = (0..3).map(|k| sample("orbiter", k as f64, true)).collect();
    assert_eq!(orbiter, expected);
    let skylab = r.vehicle_samples("skylab")?;
    assert_eq!(skylab[2], sample("skylab", 2.0, false));

    let events = r.events()?;
    assert_eq!(
        events,
        vec![
            event(0.0, "phase", None, "coast"),
            event(3.0, "burn_start", Some("orbiter"), "NC1"),
        ]
    );
    let logs: Vec<(i64, LogMsg)> = r.read_json(TOPIC_LOG)?;
    assert_eq!(logs[1].1.message, "[burn_start] NC1");
    assert_eq!(logs[1].1.name, "orbiter");
    assert_eq!(logs[1].1.level, LogLevel::Info as u8);

    let to_lvlh = r.frame_transforms(FRAME_ECI, "skylab_lvlh")?;
    assert_eq!(to_lvlh.len(), 3);
    assert_eq!(to_lvlh[1].0, SEC);
    assert_eq!(
        to_lvlh[1].1.translation,
        Vector3 {
            x: 6.8e6,
            y: 0.0,
            z: 0.0
        }
    );
    let orbiter_tf = r.frame_transforms("skylab_lvlh", "orbiter")?;
    assert_eq!(orbiter_tf.len(), 3);
    assert_eq!(orbiter_tf[2].1.translation.y, -1_998.0);
    // A frame has one parent: the chaser is not also written under eci.
    assert!(r.frame_transforms(FRAME_ECI, "orbiter")?.is_empty());
    assert_eq!(r.frame_transforms(FRAME_ECI, "skylab")?.len(), 3);

    let nav: Vec<(i64, [f64; 2])> = r.read_json("/nav/orbiter/estimate")?;
    assert_eq!(nav, vec![(7, [1.5, 2.5])]);
    Ok(())
}

#[test]
fn regress_telemetry_byte_identical() -> Result<(), TelemetryError> {
    let (a, b) = (TempFile::new("same-a"), TempFile::new("same-b"));
    for file in [&a, &b] {
        let mut w = TelemetryWriter::create(file.path(), &run_meta())?;
        // Enough cycles for several 1 MiB chunks.
        write_run(&mut w, 1_500)?;
        w.finish()?;
    }
    let bytes_a = std::fs::read(a.path()).map_err(|source| TelemetryError::Read {
        path: a.path().to_path_buf(),
        source,
    })?;
    let bytes_b = std::fs::read(b.path()).map_err(|source| TelemetryError::Read {
        path: b.path().to_path_buf(),
        source,
    })?;
    assert!(bytes_a.len() > 100_000);
    assert!(
        bytes_a == bytes_b,
        "two identical runs gave different files"
    );
    let summary = mcap::Summary::read(&bytes_a).map_err(|source| TelemetryError::McapRead {
        path: a.path().to_path_buf(),
        source,
    })?;
    let chunks = summary.map(|s| s.chunk_indexes.len()).unwrap_or(0);
    assert!(chunks > 1, "expected several chunks, got {chunks}");
    Ok(())
}

/// A run that fails half way: the writer is dropped by `?`, never finished.
fn failing_run(path: &Path) -> Result<(), TelemetryError> {
    let mut w = TelemetryWriter::create(path, &run_meta())?;
    write_run(&mut w, 2)?;
    w.write_event(
        2 * SEC,
        &event(2.0, "error", Some("orbiter"), "non-finite state"),
    )?;
    w.write_vehicle(-EPOCH_UNIX_NS - 1, &sample("orbiter", -1e9, false))?;
    w.finish()
}

#[test]
fn dropped_writer_leaves_readable_file() -> Result<(), TelemetryError> {
    let file = TempFile::new("dropped");
    let err = failing_run(file.path());
    assert!(
        matches!(err, Err(TelemetryError::TimeOutOfRange { .. })),
        "{err:?}"
    );

    let r = TelemetryReader::open(file.path())?;
    assert_eq!(r.vehicle_samples("orbiter")?.len(), 2);
    let last = r.events()?.pop();
    assert_eq!(last.map(|e| e.kind), Some("error".to_owned()));
    let logs: Vec<(i64, LogMsg)> = r.read_json(TOPIC_LOG)?;
    assert_eq!(logs.last().map(|l| l.1.level), Some(LogLevel::Error as u8));

    // The summary section is there too (indexed readers, Foxglove's seek bar).
    let bytes = std::fs::read(file.path()).map_err(|source| TelemetryError::Read {
        path: file.path().to_path_buf(),
        source,
    })?;
    let summary = mcap::Summary::read(&bytes).map_err(|source| TelemetryError::McapRead {
        path: file.path().to_path_buf(),
        source,
    })?;
    let total: u64 = r.message_counts().values().sum();
    assert_eq!(
        summary.and_then(|s| s.stats).map(|s| s.message_count),
        Some(total)
    );
    Ok(())
}

#[test]
fn topics_schemas_and_metadata_present() -> Result<(), TelemetryError> {
    let file = TempFile::new("topics");
    let mut w = TelemetryWriter::create(file.path(), &run_meta())?;
    write_run(&mut w, 2)?;
    let mut outcome = BTreeMap::new();
    outcome.insert("result".to_owned(), "docked".to_owned());
    w.write_metadata("rvd.outcome", &outcome)?;
    let counts = w.summary_counts();
    w.finish()?;

    let r = TelemetryReader::open(file.path())?;
    assert_eq!(r.meta(), &run_meta());
    assert_eq!(r.metadata("rvd.outcome"), Some(&outcome));
    let topics = r.topics();
    for topic in [
        "/tf",
        "/events",
        "/log",
        "/vehicle/orbiter/state",
        "/vehicle/skylab/state",
    ] {
        assert!(
            topics.iter().any(|t| t == topic),
            "missing {topic} in {topics:?}"
        );
    }
    assert_eq!(r.schema_name("/tf"), Some("foxglove.FrameTransform"));
    assert_eq!(r.schema_name("/log"), Some("foxglove.Log"));
    assert_eq!(r.schema_name("/events"), Some("rvd.Event"));
    assert_eq!(
        r.schema_name("/vehicle/orbiter/state"),
        Some("rvd.VehicleSample")
    );
    assert_eq!(r.message_counts(), counts);
    assert_eq!(counts.get("/tf"), Some(&6));
    Ok(())
}

#[test]
fn log_time_is_epoch_plus_met() -> Result<(), TelemetryError> {
    let file = TempFile::new("logtime");
    let mut w = TelemetryWriter::create(file.path(), &run_meta())?;
    let mets_ns = [0, 1, 999_999_999, 5_400 * SEC + 123];
    for &met_ns in &mets_ns {
        w.write_frame_transform(met_ns, "eci", "orbiter", [0.0; 3], [0.0, 0.0, 0.0, 1.0])?;
    }
    w.finish()?;

    let r = TelemetryReader::open(file.path())?;
    let expected: Vec<u64> = mets_ns.iter().map(|m| (EPOCH_UNIX_NS + m) as u64).collect();
    assert_eq!(r.log_times_ns(TOPIC_TF), expected);
    let tfs = r.frame_transforms("eci", "orbiter")?;
    let mets: Vec<i64> = tfs.iter().map(|(met, _)| *met).collect();
    assert_eq!(mets, mets_ns);
    for (tf, unix_ns) in tfs.iter().zip(&expected) {
        assert_eq!(tf.1.timestamp.unix_ns(), *unix_ns);
        assert!(tf.1.timestamp.nsec < 1_000_000_000);
    }
    Ok(())
}

#[test]
fn vehicle_frame_rotation_is_body_to_parent() -> Result<(), TelemetryError> {
    let file = TempFile::new("rotation");
    let q_eci_to_body = UnitQuaternion::from_euler_angles(0.3, -0.2, 1.1);
    let c = q_eci_to_body.quaternion().coords; // x, y, z, w
    let mut w = TelemetryWriter::create(file.path(), &run_meta())?;
    w.write_vehicle_frames(0, "orbiter", [1.0, 2.0, 3.0], [c.x, c.y, c.z, c.w], None)?;
    w.finish()?;

    let r = TelemetryReader::open(file.path())?;
    let tf = &r.frame_transforms("eci", "orbiter")?[0].1;
    let rot = UnitQuaternion::from_quaternion(NaQuaternion::new(
        tf.rotation.w,
        tf.rotation.x,
        tf.rotation.y,
        tf.rotation.z,
    ));
    let v_eci = NaVector3::new(0.4, -1.0, 2.0);
    let v_body = q_eci_to_body * v_eci;
    assert!((rot * v_body - v_eci).norm() < 1e-12);
    assert_eq!(
        tf.translation,
        Vector3 {
            x: 1.0,
            y: 2.0,
            z: 3.0
        }
    );
    Ok(())
}

#[test]
fn non_finite_values_read_back_as_nan() -> Result<(), TelemetryError> {
    let file = TempFile::new("nan");
    let mut s = sample("orbiter", 1.0, true);
    s.r_eci_m[1] = f64::NAN;
    s.mass_kg = f64::INFINITY;
    let mut w = TelemetryWriter::create(file.path(), &run_meta())?;
    w.write_vehicle(SEC, &s)?;
    w.write_frame_transform(SEC, "eci", "orbiter", [f64::NAN; 3], [0.0, 0.0, 0.0, 1.0])?;
    w.finish()?;

    let r = TelemetryReader::open(file.path())?;
    let back = &r.vehicle_samples("orbiter")?[0];
    assert!(back.r_eci_m[1].is_nan() && back.mass_kg.is_nan());
    assert_eq!(back.r_eci_m[0], s.r_eci_m[0]);
    assert!(
        r.frame_transforms("eci", "orbiter")?[0]
            .1
            .translation
            .x
            .is_nan()
    );
    Ok(())
}

#[test]
fn misuse_and_bad_files_are_typed_errors() -> Result<(), TelemetryError> {
    let file = TempFile::new("misuse");
    let mut w = TelemetryWriter::create(file.path(), &run_meta())?;
    w.write_json("/x", "rvd.A", "{}", 0, &1)?;
    let err = w.write_json("/x", "rvd.B", "{}", 1, &2);
    assert!(
        matches!(err, Err(TelemetryError::SchemaMismatch { .. })),
        "{err:?}"
    );
    w.finish()?;

    let r = TelemetryReader::open(file.path())?;
    let err = r.vehicle_samples("nobody");
    assert!(
        matches!(err, Err(TelemetryError::NoSuchTopic { .. })),
        "{err:?}"
    );
    assert!(r.events()?.is_empty());
    let err = r.read_json::<String>("/x");
    assert!(
        matches!(err, Err(TelemetryError::Decode { index: 0, .. })),
        "{err:?}"
    );

    // Truncated (a killed process) and foreign files: errors, not panics.
    let bytes = std::fs::read(file.path()).map_err(|source| TelemetryError::Read {
        path: file.path().to_path_buf(),
        source,
    })?;
    let cut = TempFile::new("truncated");
    let written = std::fs::write(cut.path(), &bytes[..bytes.len() / 2]);
    assert!(written.is_ok());
    let err = TelemetryReader::open(cut.path());
    assert!(
        matches!(err, Err(TelemetryError::McapRead { .. })),
        "{err:?}"
    );
    let missing = TelemetryReader::open(&std::env::temp_dir().join("rvd-no-such-file.mcap"));
    assert!(
        matches!(missing, Err(TelemetryError::Read { .. })),
        "{missing:?}"
    );
    Ok(())
}

#[test]
fn run_meta_requires_its_keys() {
    let path = Path::new("run.mcap");
    let mut map = run_meta().to_metadata();
    assert_eq!(RunMeta::from_metadata(path, &map).ok(), Some(run_meta()));
    map.insert("seed".to_owned(), "-1".to_owned());
    let err = RunMeta::from_metadata(path, &map);
    assert!(matches!(&err, Err(TelemetryError::BadRunMeta { key, .. }) if key == "seed"));
    map.remove("epoch_unix_ns");
    let err = RunMeta::from_metadata(path, &map);
    assert!(matches!(&err, Err(TelemetryError::BadRunMeta { key, .. }) if key == "epoch_unix_ns"));
}

/// Property names of a JSON Schema object (or of `properties` under `pointer`).
fn schema_keys(schema: &str, pointer: &str) -> Vec<String> {
    let value: serde_json::Value = serde_json::from_str(schema).unwrap_or_default();
    let mut keys: Vec<String> = value
        .pointer(pointer)
        .and_then(|p| p.as_object())
        .map(|o| o.keys().cloned().collect())
        .unwrap_or_default();
    keys.sort();
    keys
}

/// Field names of a message as serialised.
fn message_keys<T: serde::Serialize>(msg: &T, pointer: &str) -> Vec<String> {
    let value = serde_json::to_value(msg).unwrap_or_default();
    let mut keys: Vec<String> = value
        .pointer(pointer)
        .and_then(|p| p.as_object())
        .map(|o| o.keys().cloned().collect())
        .unwrap_or_default();
    keys.sort();
    keys
}

#[test]
fn schemas_are_json_and_match_the_messages() {
    for text in [
        schema::FRAME_TRANSFORM,
        schema::LOG,
        schema::EVENT,
        schema::VEHICLE_SAMPLE,
    ] {
        assert!(
            serde_json::from_str::<serde_json::Value>(text).is_ok(),
            "{text}"
        );
    }
    let s = sample("orbiter", 1.0, true);
    assert_eq!(
        schema_keys(schema::VEHICLE_SAMPLE, "/properties"),
        message_keys(&s, "")
    );
    assert_eq!(
        schema_keys(schema::VEHICLE_SAMPLE, "/properties/rel_lvlh/properties"),
        message_keys(&s, "/rel_lvlh")
    );
    assert_eq!(
        schema_keys(
            schema::VEHICLE_SAMPLE,
            "/properties/engines/items/properties"
        ),
        message_keys(&s, "/engines/0")
    );
    assert_eq!(
        schema_keys(
            schema::VEHICLE_SAMPLE,
            "/properties/propellant_kg/items/properties"
        ),
        message_keys(&s, "/propellant_kg/0")
    );
    assert_eq!(
        schema_keys(
            schema::VEHICLE_SAMPLE,
            "/properties/attitude_hold/properties"
        ),
        message_keys(&s, "/attitude_hold")
    );
    let e = event(1.0, "phase", None, "x");
    assert_eq!(
        schema_keys(schema::EVENT, "/properties"),
        message_keys(&e, "")
    );
    let log = LogMsg::from_event(&e, 5);
    assert_eq!(
        schema_keys(schema::LOG, "/properties"),
        message_keys(&log, "")
    );
    let tf = FrameTransformMsg {
        timestamp: FoxgloveTime::from_unix_ns(5),
        parent_frame_id: "eci".to_owned(),
        child_frame_id: "orbiter".to_owned(),
        translation: Vector3 {
            x: 0.0,
            y: 0.0,
            z: 0.0,
        },
        rotation: Quaternion {
            x: 0.0,
            y: 0.0,
            z: 0.0,
            w: 1.0,
        },
    };
    assert_eq!(
        schema_keys(schema::FRAME_TRANSFORM, "/properties"),
        message_keys(&tf, "")
    );
    assert_eq!(
        schema_keys(schema::FRAME_TRANSFORM, "/properties/rotation/properties"),
        message_keys(&tf, "/rotation")
    );
}

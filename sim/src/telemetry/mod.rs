//! # Telemetry: the MCAP record of a run
//!
//! [`TelemetryWriter`] writes one run to an [MCAP](https://mcap.dev) file; [`TelemetryReader`]
//! reads it back (render, tests). Messages are JSON (`message_encoding = "json"`) described
//! by JSON Schemas (`"jsonschema"`, see [`schema`]), which Foxglove reads directly.
//!
//! ## Contents
//!
//! | topic | schema | written by |
//! |---|---|---|
//! | `/tf` | `foxglove.FrameTransform` | [`TelemetryWriter::write_frame_transform`], [`TelemetryWriter::write_vehicle_frames`] |
//! | `/vehicle/<name>/state` | `rvd.VehicleSample` | [`TelemetryWriter::write_vehicle`] |
//! | `/events` | `rvd.Event` | [`TelemetryWriter::write_event`] |
//! | `/log` | `foxglove.Log` | [`TelemetryWriter::write_event`] (mirror, for the Log panel) |
//! | any | any | [`TelemetryWriter::write_json`] (navigation, commands, ...) |
//!
//! plus the MCAP Metadata record `rvd.run` ([`RunMeta`]: mission, epoch, seed, navigation
//! mode, extras). The runner decides when to write (coast and proximity rates per mission).
//!
//! ## Time and determinism
//!
//! Log time = publish time = mission epoch (UTC, Unix ns, from [`RunMeta`]) + mission elapsed
//! time in integer ns. Nothing reads the clock, channels get ids in first-use order and maps
//! are ordered, so the same calls give byte-identical files
//! (`regress_telemetry_byte_identical`).
//!
//! ## Frames
//!
//! Frame ids: `eci`, `<target>_lvlh` ([`lvlh_frame_id`]) and one per vehicle (its name).
//! Foxglove's transform tree allows one parent per frame, so the tree is
//! `eci -> <target>_lvlh -> <chaser>` (the runner writes `eci -> <target>_lvlh`, the chaser's
//! pose in LVLH keeps full precision at docking distances) and `eci -> <vehicle>` for a
//! vehicle written without an LVLH pose. A rotation is child-to-parent: for a body it is the
//! inverse of `q_eci_to_body` (or `q_lvlh_to_body`).
//!
//! ## Errors
//!
//! A run that ends in an error still leaves a complete file: dropping the writer finishes it
//! (summary, footer). Non-finite numbers are written as `null` and read back as NaN.
//!
//! ## Opening a run in Foxglove
//!
//! Open the `.mcap` file in Foxglove (File > Open local file, or drag it in). Then:
//! - **3D panel**: set *Display frame* (fixed frame) to `eci` for the orbit view, or to
//!   `<target>_lvlh` (e.g. `skylab_lvlh`) for the approach as the target sees it; each
//!   vehicle is drawn as the axes of its frame.
//! - **Plot panel**: add series such as `/vehicle/orbiter/state.rel_lvlh.range_m`,
//!   `/vehicle/orbiter/state.rel_lvlh.range_rate_m_s`, `/vehicle/orbiter/state.mass_kg` or
//!   `/vehicle/orbiter/state.r_eci_m[0]`.
//! - **Log panel**: topic `/log` lists the mission events; **Raw Messages** shows `/events`.

pub mod error;
pub mod messages;
pub mod meta;
mod nullable;
pub mod reader;
pub mod schema;
pub mod writer;

#[cfg(test)]
mod tests;

pub use error::TelemetryError;
pub use messages::{
    AttitudeHoldSample, EngineSample, Event, FoxgloveTime, FrameTransformMsg, LogLevel, LogMsg,
    Quaternion, RelativeSample, TankSample, Vector3, VehicleSample,
};
pub use meta::{RUN_META_NAME, RunMeta, TELEMETRY_FORMAT};
pub use reader::TelemetryReader;
pub use writer::{
    FRAME_ECI, LvlhPose, TOPIC_EVENTS, TOPIC_LOG, TOPIC_TF, TelemetryWriter, lvlh_frame_id,
    vehicle_topic,
};

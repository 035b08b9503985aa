//! The JSON messages of an rvd telemetry file (serde structs).
//!
//! Plain `f64` arrays rather than nalgebra types, so that every component is a plottable
//! field path in Foxglove (`/vehicle/orbiter/state.r_eci_m[0]`). Non-finite numbers are
//! written as JSON `null` and read back as NaN (see `nullable`).

use serde::{Deserialize, Serialize};

use super::nullable::{f64_or_nan, f64s_or_nan};

/// Truth state of one vehicle at one instant: topic `/vehicle/<vehicle>/state`, schema
/// [`super::schema::VEHICLE_SAMPLE_NAME`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VehicleSample {
    /// Vehicle name (as in the mission file), e.g. "orbiter".
    pub vehicle: String,
    /// Mission elapsed time (s).
    #[serde(deserialize_with = "f64_or_nan")]
    pub met_s: f64,
    /// Position of the centre of mass in ECI (m).
    #[serde(deserialize_with = "f64s_or_nan")]
    pub r_eci_m: [f64; 3],
    /// Velocity in ECI (m/s).
    #[serde(deserialize_with = "f64s_or_nan")]
    pub v_eci_m_s: [f64; 3],
    /// Attitude quaternion (x, y, z, w) with `v_body = q_eci_to_body * v_eci`.
    #[serde(deserialize_with = "f64s_or_nan")]
    pub q_eci_to_body_xyzw: [f64; 4],
    /// Angular velocity of the body relative to ECI, in body axes (rad/s).
    #[serde(deserialize_with = "f64s_or_nan")]
    pub omega_body_rad_s: [f64; 3],
    /// Total mass (kg).
    #[serde(deserialize_with = "f64_or_nan")]
    pub mass_kg: f64,
    /// Centre of mass in the body structural frame (m).
    #[serde(deserialize_with = "f64s_or_nan")]
    pub com_body_m: [f64; 3],
    /// Inertia about the centre of mass in body axes: xx, yy, zz, xy, xz, yz (kg m^2).
    #[serde(deserialize_with = "f64s_or_nan")]
    pub inertia_body_kg_m2: [f64; 6],
    /// Propellant left in each tank.
    pub propellant_kg: Vec<TankSample>,
    /// State of each main engine.
    pub engines: Vec<EngineSample>,
    /// Names of the reaction-control jets firing at this instant.
    pub jets_on: Vec<String>,
    /// Accumulated sensed (non-gravitational) delta-v since the start of the run (m/s).
    #[serde(deserialize_with = "f64_or_nan")]
    pub dv_sensed_m_s: f64,
    /// Altitude above the reference ellipsoid (m).
    #[serde(deserialize_with = "f64_or_nan")]
    pub altitude_m: f64,
    /// Relative motion with respect to a target, in the target's LVLH frame, if any.
    #[serde(default)]
    pub rel_lvlh: Option<RelativeSample>,
    /// The vehicle's own attitude hold (a target's CMGs), if it flies one; absent otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub attitude_hold: Option<AttitudeHoldSample>,
}

/// State of a vehicle's own attitude hold (control moment gyros).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AttitudeHoldSample {
    /// Angle between the body and the held attitude (deg).
    #[serde(deserialize_with = "f64_or_nan")]
    pub error_deg: f64,
    /// Stored momentum, body axes (N m s).
    #[serde(deserialize_with = "f64s_or_nan")]
    pub momentum_body_nms: [f64; 3],
    /// Magnitude of the stored momentum (N m s).
    #[serde(deserialize_with = "f64_or_nan")]
    pub momentum_nms: f64,
    /// The gyros are full (no torque that would load them further).
    pub full: bool,
}

/// Propellant left in one tank.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TankSample {
    /// Tank name, e.g. "oms_left_ox".
    pub name: String,
    /// Propellant mass left (kg).
    #[serde(deserialize_with = "f64_or_nan")]
    pub mass_kg: f64,
}

/// State of one main engine.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EngineSample {
    /// Engine name, e.g. "oms_left".
    pub name: String,
    /// Thrust delivered (N).
    #[serde(deserialize_with = "f64_or_nan")]
    pub thrust_n: f64,
    /// Gimbal pitch angle (rad).
    #[serde(deserialize_with = "f64_or_nan")]
    pub gimbal_pitch_rad: f64,
    /// Gimbal yaw angle (rad).
    #[serde(deserialize_with = "f64_or_nan")]
    pub gimbal_yaw_rad: f64,
    /// Whether the engine is commanded on.
    pub on: bool,
}

/// Motion of a vehicle relative to a target, in the target's LVLH frame (x radial, y
/// along-track, z orbit normal; see `sim::frames`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RelativeSample {
    /// Name of the target vehicle.
    pub of: String,
    /// Position relative to the target in its LVLH frame (m).
    #[serde(deserialize_with = "f64s_or_nan")]
    pub r_lvlh_m: [f64; 3],
    /// Velocity relative to the target seen in the rotating LVLH frame (m/s).
    #[serde(deserialize_with = "f64s_or_nan")]
    pub v_lvlh_m_s: [f64; 3],
    /// Distance to the target (m).
    #[serde(deserialize_with = "f64_or_nan")]
    pub range_m: f64,
    /// Rate of change of the range (m/s, negative when closing).
    #[serde(deserialize_with = "f64_or_nan")]
    pub range_rate_m_s: f64,
}

/// A mission event: topic `/events`, schema [`super::schema::EVENT_NAME`] (mirrored to
/// `/log` as `foxglove.Log` for Foxglove's Log panel).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Event {
    /// Mission elapsed time (s).
    #[serde(deserialize_with = "f64_or_nan")]
    pub met_s: f64,
    /// Kind of event, e.g. "burn_start", "burn_end", "phase", "error".
    pub kind: String,
    /// Vehicle concerned, if any.
    #[serde(default)]
    pub vehicle: Option<String>,
    /// Human-readable description.
    pub text: String,
}

/// A Foxglove time: seconds and nanoseconds since the Unix epoch.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct FoxgloveTime {
    /// Whole seconds.
    pub sec: u64,
    /// Nanoseconds, 0..=999_999_999.
    pub nsec: u32,
}

impl FoxgloveTime {
    /// Splits a Unix time in nanoseconds.
    pub fn from_unix_ns(unix_ns: u64) -> Self {
        Self {
            sec: unix_ns / 1_000_000_000,
            // The remainder is below 1e9, so it fits in a u32.
            nsec: (unix_ns % 1_000_000_000) as u32,
        }
    }

    /// Unix time in nanoseconds (saturating).
    pub fn unix_ns(&self) -> u64 {
        self.sec
            .saturating_mul(1_000_000_000)
            .saturating_add(u64::from(self.nsec))
    }
}

/// `foxglove.Vector3`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Vector3 {
    /// x component.
    #[serde(deserialize_with = "f64_or_nan")]
    pub x: f64,
    /// y component.
    #[serde(deserialize_with = "f64_or_nan")]
    pub y: f64,
    /// z component.
    #[serde(deserialize_with = "f64_or_nan")]
    pub z: f64,
}

/// `foxglove.Quaternion` (x, y, z, w).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Quaternion {
    /// x component.
    #[serde(deserialize_with = "f64_or_nan")]
    pub x: f64,
    /// y component.
    #[serde(deserialize_with = "f64_or_nan")]
    pub y: f64,
    /// z component.
    #[serde(deserialize_with = "f64_or_nan")]
    pub z: f64,
    /// Scalar component.
    #[serde(deserialize_with = "f64_or_nan")]
    pub w: f64,
}

/// `foxglove.FrameTransform`: pose of `child_frame_id` in `parent_frame_id`, i.e.
/// `p_parent = rotation * p_child + translation`. Topic `/tf`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FrameTransformMsg {
    /// Time of the transform (= MCAP log time).
    pub timestamp: FoxgloveTime,
    /// Parent frame, e.g. "eci" or "skylab_lvlh".
    pub parent_frame_id: String,
    /// Child frame, e.g. "orbiter".
    pub child_frame_id: String,
    /// Origin of the child frame in the parent frame (m).
    pub translation: Vector3,
    /// Orientation of the child frame in the parent frame (child-to-parent rotation).
    pub rotation: Quaternion,
}

/// `foxglove.Log` severity levels used by rvd.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u8)]
pub enum LogLevel {
    /// Informational (Foxglove INFO = 2).
    Info = 2,
    /// Warning (Foxglove WARNING = 3).
    Warning = 3,
    /// Error (Foxglove ERROR = 4).
    Error = 4,
}

/// `foxglove.Log`: the Foxglove Log panel's message. Topic `/log`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LogMsg {
    /// Time of the message (= MCAP log time).
    pub timestamp: FoxgloveTime,
    /// Severity (Foxglove `LogLevel`: 2 info, 3 warning, 4 error).
    pub level: u8,
    /// The text.
    pub message: String,
    /// Source: the vehicle, or "mission".
    pub name: String,
    /// Source file (unused: empty).
    pub file: String,
    /// Source line (unused: 0).
    pub line: u32,
}

impl LogMsg {
    /// The Foxglove log message mirroring a mission event at `unix_ns`: level ERROR for
    /// kind "error", WARNING for kind "warning", INFO otherwise; text `"[kind] text"`.
    pub fn from_event(event: &Event, unix_ns: u64) -> Self {
        let level = match event.kind.as_str() {
            "error" => LogLevel::Error,
            "warning" => LogLevel::Warning,
            _ => LogLevel::Info,
        };
        Self {
            timestamp: FoxgloveTime::from_unix_ns(unix_ns),
            level: level as u8,
            message: format!("[{}] {}", event.kind, event.text),
            name: event
                .vehicle
                .clone()
                .unwrap_or_else(|| "mission".to_owned()),
            file: String::new(),
            line: 0,
        }
    }
}

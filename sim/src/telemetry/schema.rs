//! JSON Schemas (MCAP schema encoding `jsonschema`) of the rvd telemetry channels.
//!
//! The `foxglove.*` schemas follow Foxglove's published JSON Schemas (same names and fields),
//! so Foxglove's 3D and Log panels recognise the channels. The `rvd.*` schemas describe rvd's
//! own plot messages ([`super::messages`]). Only plain `type`s are used (no `$ref`, no type
//! lists), which Foxglove's schema parser accepts; at run time any number may be `null` (a
//! non-finite value) and the optional objects and strings may be `null`.

/// MCAP schema encoding of every rvd schema.
pub const SCHEMA_ENCODING: &str = "jsonschema";

/// MCAP message encoding of every rvd channel.
pub const MESSAGE_ENCODING: &str = "json";

/// Name of Foxglove's frame-transform schema.
pub const FRAME_TRANSFORM_NAME: &str = "foxglove.FrameTransform";

/// `foxglove.FrameTransform` (pose of a child frame in its parent frame).
pub const FRAME_TRANSFORM: &str = r#"{
  "title": "foxglove.FrameTransform",
  "description": "A transform between two reference frames in 3D space: pose of the child frame in the parent frame (translation, then rotation).",
  "type": "object",
  "properties": {
    "timestamp": {
      "type": "object",
      "title": "time",
      "properties": {
        "sec": { "type": "integer", "minimum": 0 },
        "nsec": { "type": "integer", "minimum": 0, "maximum": 999999999 }
      },
      "description": "Timestamp of transform"
    },
    "parent_frame_id": { "type": "string", "description": "Name of the parent frame" },
    "child_frame_id": { "type": "string", "description": "Name of the child frame" },
    "translation": {
      "title": "foxglove.Vector3",
      "description": "Position of the child frame's origin in the parent frame (m)",
      "type": "object",
      "properties": {
        "x": { "type": "number" },
        "y": { "type": "number" },
        "z": { "type": "number" }
      },
      "required": ["x", "y", "z"]
    },
    "rotation": {
      "title": "foxglove.Quaternion",
      "description": "Orientation of the child frame in the parent frame",
      "type": "object",
      "properties": {
        "x": { "type": "number" },
        "y": { "type": "number" },
        "z": { "type": "number" },
        "w": { "type": "number" }
      },
      "required": ["x", "y", "z", "w"]
    }
  },
  "required": ["timestamp", "parent_frame_id", "child_frame_id", "translation", "rotation"]
}"#;

/// Name of Foxglove's log schema.
pub const LOG_NAME: &str = "foxglove.Log";

/// `foxglove.Log` (Foxglove's Log panel).
pub const LOG: &str = r#"{
  "title": "foxglove.Log",
  "description": "A log message",
  "type": "object",
  "properties": {
    "timestamp": {
      "type": "object",
      "title": "time",
      "properties": {
        "sec": { "type": "integer", "minimum": 0 },
        "nsec": { "type": "integer", "minimum": 0, "maximum": 999999999 }
      },
      "description": "Timestamp of log message"
    },
    "level": {
      "title": "foxglove.LogLevel",
      "description": "Log level",
      "oneOf": [
        { "title": "UNKNOWN", "const": 0 },
        { "title": "DEBUG", "const": 1 },
        { "title": "INFO", "const": 2 },
        { "title": "WARNING", "const": 3 },
        { "title": "ERROR", "const": 4 },
        { "title": "FATAL", "const": 5 }
      ]
    },
    "message": { "type": "string", "description": "Log message" },
    "name": { "type": "string", "description": "Process or node name" },
    "file": { "type": "string", "description": "Filename" },
    "line": { "type": "integer", "minimum": 0, "description": "Line number in the file" }
  },
  "required": ["timestamp", "level", "message", "name", "file", "line"]
}"#;

/// Name of rvd's mission-event schema.
pub const EVENT_NAME: &str = "rvd.Event";

/// `rvd.Event` ([`super::messages::Event`]).
pub const EVENT: &str = r#"{
  "title": "rvd.Event",
  "description": "A mission event (burn start/end, phase change, error)",
  "type": "object",
  "properties": {
    "met_s": { "type": "number", "description": "Mission elapsed time (s)" },
    "kind": { "type": "string", "description": "burn_start, burn_end, phase, error, ..." },
    "vehicle": { "type": "string", "description": "Vehicle concerned, or null" },
    "text": { "type": "string", "description": "Description" }
  },
  "required": ["met_s", "kind", "text"]
}"#;

/// Name of rvd's vehicle truth-state schema.
pub const VEHICLE_SAMPLE_NAME: &str = "rvd.VehicleSample";

/// `rvd.VehicleSample` ([`super::messages::VehicleSample`]).
pub const VEHICLE_SAMPLE: &str = r#"{
  "title": "rvd.VehicleSample",
  "description": "Truth state of one vehicle: orbit, attitude, mass properties, propellant, engines, jets, relative motion",
  "type": "object",
  "properties": {
    "vehicle": { "type": "string", "description": "Vehicle name" },
    "met_s": { "type": "number", "description": "Mission elapsed time (s)" },
    "r_eci_m": { "type": "array", "items": { "type": "number" }, "description": "Position in ECI (m)" },
    "v_eci_m_s": { "type": "array", "items": { "type": "number" }, "description": "Velocity in ECI (m/s)" },
    "q_eci_to_body_xyzw": { "type": "array", "items": { "type": "number" }, "description": "Attitude quaternion x, y, z, w with v_body = q * v_eci" },
    "omega_body_rad_s": { "type": "array", "items": { "type": "number" }, "description": "Angular velocity in body axes (rad/s)" },
    "mass_kg": { "type": "number", "description": "Total mass (kg)" },
    "com_body_m": { "type": "array", "items": { "type": "number" }, "description": "Centre of mass in the body frame (m)" },
    "inertia_body_kg_m2": { "type": "array", "items": { "type": "number" }, "description": "Inertia about the centre of mass: xx, yy, zz, xy, xz, yz (kg m^2)" },
    "propellant_kg": {
      "type": "array",
      "description": "Propellant left per tank",
      "items": {
        "type": "object",
        "properties": {
          "name": { "type": "string", "description": "Tank" },
          "mass_kg": { "type": "number", "description": "Propellant left (kg)" }
        }
      }
    },
    "engines": {
      "type": "array",
      "description": "Main engines",
      "items": {
        "type": "object",
        "properties": {
          "name": { "type": "string", "description": "Engine" },
          "thrust_n": { "type": "number", "description": "Thrust (N)" },
          "gimbal_pitch_rad": { "type": "number", "description": "Gimbal pitch (rad)" },
          "gimbal_yaw_rad": { "type": "number", "description": "Gimbal yaw (rad)" },
          "on": { "type": "boolean", "description": "Commanded on" }
        }
      }
    },
    "jets_on": { "type": "array", "items": { "type": "string" }, "description": "Jets firing" },
    "dv_sensed_m_s": { "type": "number", "description": "Accumulated sensed delta-v (m/s)" },
    "altitude_m": { "type": "number", "description": "Altitude above the ellipsoid (m)" },
    "rel_lvlh": {
      "type": "object",
      "description": "Motion relative to a target in its LVLH frame (x radial, y along-track, z orbit normal), or null",
      "properties": {
        "of": { "type": "string", "description": "Target vehicle" },
        "r_lvlh_m": { "type": "array", "items": { "type": "number" }, "description": "Relative position (m)" },
        "v_lvlh_m_s": { "type": "array", "items": { "type": "number" }, "description": "Relative velocity (m/s)" },
        "range_m": { "type": "number", "description": "Range (m)" },
        "range_rate_m_s": { "type": "number", "description": "Range rate (m/s)" }
      }
    },
    "attitude_hold": {
      "type": "object",
      "description": "The vehicle's own attitude hold (CMGs); absent without one",
      "properties": {
        "error_deg": { "type": "number", "description": "Error from the held attitude (deg)" },
        "momentum_body_nms": { "type": "array", "items": { "type": "number" }, "description": "Stored CMG momentum, body axes (N m s)" },
        "momentum_nms": { "type": "number", "description": "Stored CMG momentum magnitude (N m s)" },
        "full": { "type": "boolean", "description": "CMGs full: no torque that loads them" }
      }
    }
  }
}"#;

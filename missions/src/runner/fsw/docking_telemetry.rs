//! `/gnc/<vehicle>/docking_nav`: each docking-sensor frame of the docking phase as the
//! flight software's 9.10.1 docking navigation solved it (estimate, sightings, source
//! identification, rejection reason), the docking filter's estimate that the law is fed,
//! with the true hatch vector and the error for
//! analysis (plain `type`s, the style of `sim::telemetry::schema`; numbers may be `null`).

use super::report::MarkCounts;
use serde::Serialize;
use sim::telemetry::{TelemetryError, TelemetryWriter};

/// Topic of the docking navigation of `vehicle`.
pub fn docking_nav_topic(vehicle: &str) -> String {
    format!("/gnc/{vehicle}/docking_nav")
}

/// One docking-navigation frame.
#[derive(Debug, Clone, Serialize)]
pub(crate) struct DockingNavMsg<'a> {
    pub vehicle: &'a str,
    pub target: &'a str,
    pub met_s: f64,
    pub outcome: &'static str,
    pub reason: Option<&'static str>,
    pub sightings: u64,
    pub identification: [i64; 4],
    pub r_hatch_body_m: [f64; 3],
    pub v_hatch_body_m_s: [f64; 3],
    pub gamma_rad: [f64; 3],
    pub range_m: f64,
    pub cone_angle_rad: f64,
    pub residual_rms_rad: f64,
    pub ambiguous: bool,
    pub true_r_hatch_body_m: [f64; 3],
    pub error_r_hatch_body_m: [f64; 3],
    pub filtered_r_hatch_body_m: [f64; 3],
    pub filtered_v_cg_t_m_s: [f64; 3],
    pub filtered_sigma_r_t_m: [f64; 3],
    pub filtered_sigma_v_t_m_s: [f64; 3],
    pub filtered_error_r_hatch_body_m: [f64; 3],
    pub frames: u64,
    pub solved: u64,
    pub counters: MarkCounts,
}

/// Write one frame's message.
pub(crate) fn write_docking_nav(
    w: &mut TelemetryWriter,
    met_ns: i64,
    msg: &DockingNavMsg<'_>,
) -> Result<(), TelemetryError> {
    w.write_json(
        &docking_nav_topic(msg.vehicle),
        DOCKING_NAV_NAME,
        DOCKING_NAV,
        met_ns,
        msg,
    )
}

/// Schema name of `/gnc/<vehicle>/docking_nav`.
pub const DOCKING_NAV_NAME: &str = "rvd.DockingNav";

/// `rvd.DockingNav`.
pub const DOCKING_NAV: &str = r#"{
  "title": "rvd.DockingNav",
  "description": "One docking-sensor frame as the flight software's docking navigation (9.10.1) solved it: the hatch vector r_S (target port relative to the orbiter's port, orbiter body axes), its rate, the relative attitude angles, the source identification, or the rejection reason; with the true r_S and the error (estimate minus truth)",
  "type": "object",
  "properties": {
    "vehicle": { "type": "string", "description": "Navigating vehicle" },
    "target": { "type": "string", "description": "Target vehicle" },
    "met_s": { "type": "number", "description": "Mission elapsed time of the frame (s)" },
    "outcome": { "type": "string", "description": "solved or rejected" },
    "reason": { "type": "string", "description": "Why rejected: sensor_invalid (no data: outside the sensor's operating cone or no light detected), missing (fewer than 3 lights in the field of view), non_finite, out_of_range, bad_time_tag, geometry (no identification or admissible solution, or outside the 30 deg operating cone); or null" },
    "sightings": { "type": "integer", "description": "Light sightings in the frame" },
    "identification": { "type": "array", "items": { "type": "integer" }, "description": "Sighting index of sources 1 to 4 (-1: not seen)" },
    "r_hatch_body_m": { "type": "array", "items": { "type": "number" }, "description": "Estimated r_S, body axes (m)" },
    "v_hatch_body_m_s": { "type": "array", "items": { "type": "number" }, "description": "d r_S/dt by f-cycle differencing, body axes (m/s)" },
    "gamma_rad": { "type": "array", "items": { "type": "number" }, "description": "Relative attitude angles gamma 1, 2, 3 (rad)" },
    "range_m": { "type": "number", "description": "|r_S| (m)" },
    "cone_angle_rad": { "type": "number", "description": "Angle between the docking axes (rad)" },
    "residual_rms_rad": { "type": "number", "description": "RMS angular residual of the fit (rad)" },
    "ambiguous": { "type": "boolean", "description": "More than one admissible solution existed" },
    "true_r_hatch_body_m": { "type": "array", "items": { "type": "number" }, "description": "True r_S, true body axes (m)" },
    "error_r_hatch_body_m": { "type": "array", "items": { "type": "number" }, "description": "Estimate minus truth of r_S (m)" },
    "filtered_r_hatch_body_m": { "type": "array", "items": { "type": "number" }, "description": "The docking filter's r_S (what the law is fed), body axes (m)" },
    "filtered_v_cg_t_m_s": { "type": "array", "items": { "type": "number" }, "description": "The filter's c.g. velocity relative to the target port, target docking axes T (m/s)" },
    "filtered_sigma_r_t_m": { "type": "array", "items": { "type": "number" }, "description": "Its 1-sigma c.g. position per T axis (m)" },
    "filtered_sigma_v_t_m_s": { "type": "array", "items": { "type": "number" }, "description": "Its 1-sigma c.g. velocity per T axis (m/s)" },
    "filtered_error_r_hatch_body_m": { "type": "array", "items": { "type": "number" }, "description": "Filtered minus true r_S (m)" },
    "frames": { "type": "integer", "description": "Frames so far" },
    "solved": { "type": "integer", "description": "Frames solved so far" },
    "counters": {
      "type": "object",
      "description": "Frames accepted and rejected, by reason (cumulative)",
      "properties": {
        "accepted": { "type": "integer" },
        "rejected": { "type": "integer" },
        "sensor_invalid": { "type": "integer" },
        "missing": { "type": "integer" },
        "non_finite": { "type": "integer" },
        "out_of_range": { "type": "integer" },
        "bad_time_tag": { "type": "integer" },
        "residual_test": { "type": "integer" },
        "geometry": { "type": "integer" },
        "unknown": { "type": "integer" }
      }
    }
  },
  "required": ["vehicle", "target", "met_s", "outcome", "sightings", "counters"]
}"#;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn docking_nav_schema_is_json_with_plain_types() {
        let v: serde_json::Value = match serde_json::from_str(DOCKING_NAV) {
            Ok(v) => v,
            Err(e) => panic!("{e}"),
        };
        assert_eq!(v["type"], "object");
        assert!(!DOCKING_NAV.contains("$ref"));
        assert_eq!(docking_nav_topic("orbiter"), "/gnc/orbiter/docking_nav");
    }
}

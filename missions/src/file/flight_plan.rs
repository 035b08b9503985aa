//! `[[flight_plan]]` and `[control]` as written (serde): closed-loop commands to the
//! orbiter's flight software and the constants of its autopilots. Checked in
//! `crate::load` (module `flight_plan`); the format is documented in `missions/README.md`,
//! section "Flight plan".
//!
//! ```toml
//! [[flight_plan]]
//! at = "1 min"
//! command = "attitude_hold"        # attitude_hold | attitude_maneuver | delta_v_burn | lambert_burn
//! frame = "lvlh"                   # lvlh | eci
//! attitude = ["0 deg", "0 deg", "0 deg"]   # euler 3-2-1 of the body in `frame`
//! jets = "vernier"                 # primary | vernier
//!
//! [[flight_plan]]
//! at = "20 min"
//! command = "delta_v_burn"
//! propulsion = "omps"              # omps | acps
//! engines = ["oms_left", "oms_right"]
//! delta_v = ["0 m/s", "30 m/s", "0 m/s"]   # orbiter LVLH at ignition
//! align = "5 min"                  # maneuver to the burn attitude this long before ignition
//! ```

use schemars::JsonSchema;
use serde::Deserialize;
use vehicles::located::Located;
use vehicles::units::{Angle, AngularRate, Length, Quantity, Speed, Time, Vec3};

/// Closed-loop flight-software commands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum FlightCommandName {
    /// Hold an attitude (`frame`, optional `attitude`: omitted, the attitude at `at`).
    AttitudeHold,
    /// Eigenaxis maneuver to `attitude` in `frame`, then hold it.
    AttitudeManeuver,
    /// External delta-v burn (`propulsion`, `delta_v` in the orbiter's LVLH at ignition).
    DeltaVBurn,
    /// Lambert-targeted burn (`propulsion`, `aim`).
    LambertBurn,
}

/// Attitude frames of the flight plan.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum PlanFrameName {
    /// The orbiter's LVLH frame (the held attitude rotates at the orbital rate).
    Lvlh,
    /// Inertial.
    Eci,
}

/// Jet groups.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum JetGroupName {
    /// Primary jets.
    Primary,
    /// Vernier jets.
    Vernier,
}

/// Propulsion of a burn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum PropulsionName {
    /// OMPS main engines (`engines`), gimballed TVC (9.7.4.2).
    Omps,
    /// ACPS translation jets with attitude hold (`jets` names the group).
    Acps,
}

/// Aim point of a Lambert burn: a point in the target's LVLH frame (as the flight software
/// predicts the target) reached `transfer_time` after ignition.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct AimSpec {
    /// Target vehicle name.
    pub vehicle: Located<String>,
    /// Aim point in the target's LVLH frame at arrival (x radial, y along-track, z normal).
    pub offset: Located<Vec3<Length>>,
    /// Time of flight from ignition to the aim point.
    pub transfer_time: Located<Quantity<Time>>,
}

/// `[[flight_plan]]`: one closed-loop command to the orbiter's flight software.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FlightPlanEntry {
    /// Mission elapsed time of the command (a burn: its ignition).
    pub at: Located<Quantity<Time>>,
    /// What to do.
    pub command: Located<FlightCommandName>,
    /// Attitude commands: frame of `attitude`.
    pub frame: Option<Located<PlanFrameName>>,
    /// Attitude commands: [yaw, pitch, roll] of the body axes in `frame`.
    pub attitude: Option<Located<Vec3<Angle>>>,
    /// Jet group for attitude control (and ACPS burns). Default "primary".
    pub jets: Option<Located<JetGroupName>>,
    /// Burns: "omps" or "acps".
    pub propulsion: Option<Located<PropulsionName>>,
    /// OMPS burns: engine names of the vehicle file.
    pub engines: Option<Located<Vec<Located<String>>>>,
    /// delta_v_burn: the delta-v, orbiter LVLH at ignition (x radial, y along-track, z
    /// orbit normal).
    pub delta_v: Option<Located<Vec3<Speed>>>,
    /// lambert_burn: the aim point.
    pub aim: Option<Located<AimSpec>>,
    /// OMPS burns: start the maneuver to the burn attitude this long before ignition.
    pub align: Option<Located<Quantity<Time>>>,
}

/// One DAP's constants (`[control.primary]`, `[control.vernier]`); omitted keys take the
/// recommended values of `gnc::control::coast_dap` (its module table).
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct DapSpec {
    /// DAP cycle.
    pub cycle: Option<Located<Quantity<Time>>>,
    /// Attitude deadband (every axis).
    pub attitude_deadband: Option<Located<Quantity<Angle>>>,
    /// Rate deadband (every axis).
    pub rate_deadband: Option<Located<Quantity<AngularRate>>>,
    /// Eigenaxis maneuver rate.
    pub maneuver_rate: Option<Located<Quantity<AngularRate>>>,
    /// Drift rate after a deadband firing, fraction of the rate deadband (0..1].
    pub drift_rate_fraction: Option<Located<f64>>,
    /// Maneuver ramp acceleration, fraction of the weakest axis's jet acceleration.
    pub maneuver_accel_fraction: Option<Located<f64>>,
    /// Hold error above which an automatic maneuver is planned.
    pub auto_maneuver_threshold: Option<Located<Quantity<Angle>>>,
    /// Share of an axis's rotation authority the translation jets' torque may use.
    pub translation_authority_fraction: Option<Located<f64>>,
}

/// `[control]`: the orbiter's autopilot and burn constants.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ControlSection {
    /// Primary-jet DAP.
    pub primary: Option<Located<DapSpec>>,
    /// Vernier-jet DAP.
    pub vernier: Option<Located<DapSpec>>,
    /// Translation deadband per body axis (ACPS burns and residual nulling).
    pub translation_deadband: Option<Located<Quantity<Speed>>>,
    /// Residual nulling after an OMPS cut-off: null with ACPS when the residual exceeds it.
    pub residual_threshold: Option<Located<Quantity<Speed>>>,
    /// Longest time residual nulling or an ACPS burn may take before it is abandoned.
    pub translation_timeout: Option<Located<Quantity<Time>>>,
    /// OMPS burn steering: "cross_product" (9.7.3) or "external_delta_v" (9.7.4.2's own).
    pub tvc_steering: Option<Located<TvcSteeringName>>,
    /// 9.7.3 k_steer: rate command per unit sine of the thrust-direction error.
    pub k_steer: Option<Located<Quantity<AngularRate>>>,
    /// 9.7.3 Delta t_t2: time after ignition at which steering starts.
    pub steer_start: Option<Located<Quantity<Time>>>,
    /// 9.7.3 Delta t_cut-off: t_go below which steering stops.
    pub steer_cutoff: Option<Located<Quantity<Time>>>,
    /// Cross-product steering: the sensed thrust direction's offset is averaged from this
    /// long after ignition.
    pub thrust_offset_start: Option<Located<Quantity<Time>>>,
}

/// OMPS burn steering laws (`control.tvc_steering`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum TvcSteeringName {
    /// 9.7.3 cross-product steering through the 9.7.4.2 rate loop.
    CrossProduct,
    /// 9.7.4.2's own External Delta-V steering loop.
    ExternalDeltaV,
}

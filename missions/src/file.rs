//! The mission file (`missions/*.toml`) as written: raw serde structures, before unit checks
//! across fields, vehicle loading and validation (`crate::load`). The format is documented in
//! `missions/README.md`; [`crate::schema::mission_json_schema`] gives its JSON Schema.
//!
//! ```toml
//! [mission]
//! name = "coast"
//! epoch = "2026-12-14T12:00:00Z"
//! duration = "1 d"
//! seed = 1
//!
//! [environment]
//! gravity = "j2j3j4"
//! gravity_gradient = true
//! drag = false
//!
//! [integrator]
//! coast = { method = "dop853", rtol = 1e-12, atol = 1e-9, max_step = "600 s" }
//! powered = { method = "rk4", step = "0.1 s" }
//!
//! [telemetry]
//! coast_interval = "60 s"
//! proximity_interval = "1 s"
//! proximity_range = "1 km"
//!
//! [[vehicles]]
//! name = "skylab"
//! role = "target"
//! file = "../vehicles/skylab.toml"
//! initial_state = { elements = { altitude = "435 km", e = 0, i = "50 deg", raan = "0 deg", argp = "0 deg", true_anomaly = "0 deg" } }
//! initial_attitude = { frame = "lvlh", euler_321 = ["0 deg", "0 deg", "0 deg"] }
//!
//! [[timeline]]
//! at = "10 min"
//! vehicle = "orbiter"
//! command = "engine_burn"
//! engines = ["oms_left", "oms_right"]
//! duration = "100 s"
//! ```

mod flight_plan;
mod monte_carlo;
mod navigation;
mod rendezvous;

pub use flight_plan::{
    AimSpec, ControlSection, DapSpec, FlightCommandName, FlightPlanEntry, JetGroupName,
    PlanFrameName, PropulsionName, TvcSteeringName,
};

pub use rendezvous::{
    BrakingModeName, DockedHoldName, DockedSpec, DockingSpec, HoldSpec, RendezvousSection,
    TrackWingName,
};

pub use navigation::{
    AlignmentSpec, BiasName, FilterOptionName, InitialErrorSpec, InitialWSpec, InitializationName,
    NavigationModeName, NavigationSection, OnboardGravityName, OrbitNavSpec, RadarNoiseSpec,
    RelativeFilterSpec,
};

pub use monte_carlo::{
    DispersionEntry, DistributionName, MonteCarloSection, ParamScalar, ParamValue, StateFrameName,
    TelemetryModeName,
};

use schemars::{JsonSchema, Schema, SchemaGenerator, json_schema};
use serde::Deserialize;
use serde::de::{self, Deserializer, MapAccess, Visitor};
use std::borrow::Cow;
use std::fmt;
use vehicles::located::Located;
use vehicles::units::{Angle, AngularRate, Length, Mass, Quantity, Speed, Time, Vec3};

/// A whole mission file.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MissionFile {
    /// Name, epoch, duration, seed.
    pub mission: MissionSection,
    /// Gravity, gravity-gradient torque, drag.
    pub environment: EnvironmentSection,
    /// Integrators for coasting and for powered or proximity arcs.
    pub integrator: IntegratorSection,
    /// Telemetry sample rates.
    pub telemetry: TelemetrySection,
    /// Output folder.
    pub output: Option<OutputSection>,
    /// The vehicles: exactly one orbiter, at most one target.
    pub vehicles: Located<Vec<VehicleEntry>>,
    /// Open-loop commands (engine burns, jet firings).
    #[serde(default)]
    pub timeline: Vec<TimelineEntry>,
    /// Monte Carlo batch defaults and dispersions (`rvd mc`).
    pub monte_carlo: Option<MonteCarloSection>,
    /// How the orbiter's flight software navigates (default: navigated).
    pub navigation: Option<Located<NavigationSection>>,
    /// Closed-loop commands to the orbiter's flight software (attitude, guided burns).
    #[serde(default)]
    pub flight_plan: Vec<FlightPlanEntry>,
    /// Autopilot and burn constants of the orbiter's flight software.
    pub control: Option<Located<ControlSection>>,
    /// The rendezvous sequence from insertion to station keeping.
    pub rendezvous: Option<Located<RendezvousSection>>,
}

/// `[mission]`.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MissionSection {
    /// Mission name: letters, digits, `_` and `-` (the default output folder `out/<name>/`).
    pub name: Located<String>,
    /// Free text.
    #[serde(default)]
    pub description: String,
    /// UTC epoch of mission elapsed time zero, ISO 8601 with `Z`: "2026-12-14T12:00:00Z"
    /// (quoted, or a bare TOML date-time).
    pub epoch: Located<EpochText>,
    /// How long to fly (at most 100 days).
    pub duration: Located<Quantity<Time>>,
    /// Master random seed of the run.
    pub seed: u64,
}

/// The text of an epoch, written as a string or as a bare TOML offset date-time.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct EpochText(pub String);

struct EpochVisitor;

impl<'de> Visitor<'de> for EpochVisitor {
    type Value = EpochText;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a UTC epoch such as \"2026-12-14T12:00:00Z\"")
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<EpochText, E> {
        Ok(EpochText(v.to_string()))
    }

    fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<EpochText, A::Error> {
        // The toml deserialiser hands a bare date-time over as a one-entry map.
        let dt = toml::value::Datetime::deserialize(de::value::MapAccessDeserializer::new(map))?;
        Ok(EpochText(dt.to_string()))
    }
}

impl<'de> Deserialize<'de> for EpochText {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_any(EpochVisitor)
    }
}

impl JsonSchema for EpochText {
    fn schema_name() -> Cow<'static, str> {
        Cow::Borrowed("Epoch")
    }

    fn json_schema(_generator: &mut SchemaGenerator) -> Schema {
        json_schema!({
            "description": "UTC epoch, ISO 8601 with Z, e.g. \"2026-12-14T12:00:00Z\"",
            "type": "string",
            "format": "date-time"
        })
    }
}

/// Gravity field choices.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, JsonSchema)]
pub enum GravityModel {
    /// No gravity (isolated propulsion or attitude tests).
    #[serde(rename = "none")]
    None,
    /// Point mass only.
    #[serde(rename = "point_mass")]
    PointMass,
    /// Point mass and J2.
    #[serde(rename = "j2")]
    J2,
    /// Point mass, J2, J3 and J4.
    #[serde(rename = "j2j3j4")]
    J2J3J4,
}

/// `[environment]`.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct EnvironmentSection {
    /// Gravity terms: "j2j3j4", "j2", "point_mass" or "none".
    pub gravity: GravityModel,
    /// Apply the gravity-gradient torque.
    pub gravity_gradient: bool,
    /// Apply exponential-atmosphere drag.
    pub drag: bool,
}

/// Integration methods.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum MethodName {
    /// Fixed-step classical Runge-Kutta 4; takes `step`.
    Rk4,
    /// Adaptive Dormand-Prince 8(5,3); takes `rtol`, `atol`, `max_step`.
    Dop853,
}

/// One integrator: `{ method = "dop853", rtol = 1e-12, atol = 1e-9, max_step = "600 s" }` or
/// `{ method = "rk4", step = "0.1 s" }`.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct IntegratorSpec {
    /// "rk4" or "dop853".
    pub method: Located<MethodName>,
    /// dop853: relative tolerance (0 < rtol < 1).
    pub rtol: Option<Located<f64>>,
    /// dop853: absolute tolerance, in the units of each state component (m, m/s, ...).
    pub atol: Option<Located<f64>>,
    /// dop853: largest step.
    pub max_step: Option<Located<Quantity<Time>>>,
    /// rk4: step.
    pub step: Option<Located<Quantity<Time>>>,
}

/// `[integrator]`.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct IntegratorSection {
    /// Used while no engine or jet is active.
    pub coast: Located<IntegratorSpec>,
    /// Used while engines or jets are active.
    pub powered: Located<IntegratorSpec>,
}

/// `[telemetry]`.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TelemetrySection {
    /// Sample interval while the vehicles are far apart.
    pub coast_interval: Located<Quantity<Time>>,
    /// Sample interval within `proximity_range` of each other.
    pub proximity_interval: Located<Quantity<Time>>,
    /// Range below which the proximity interval applies.
    pub proximity_range: Located<Quantity<Length>>,
}

/// `[output]`.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct OutputSection {
    /// Output folder, relative to the working directory of `rvd` (the CLI's `--out` wins).
    pub dir: Option<String>,
}

/// Vehicle roles.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum RoleName {
    /// The active, chasing vehicle (exactly one).
    Orbiter,
    /// The passive target (at most one).
    Target,
}

/// Classical orbital elements; give exactly one of `a` and `altitude`.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ElementsSpec {
    /// Semi-major axis.
    pub a: Option<Located<Quantity<Length>>>,
    /// Semi-major axis minus the Earth's equatorial radius 6,378,137 m (WGS-84).
    pub altitude: Option<Located<Quantity<Length>>>,
    /// Eccentricity, 0 <= e < 1.
    pub e: Located<f64>,
    /// Inclination, 0 to 180 deg.
    pub i: Located<Quantity<Angle>>,
    /// Right ascension of the ascending node, -360 to 360 deg.
    pub raan: Located<Quantity<Angle>>,
    /// Argument of perigee, -360 to 360 deg.
    pub argp: Located<Quantity<Angle>>,
    /// True anomaly, -360 to 360 deg.
    pub true_anomaly: Located<Quantity<Angle>>,
}

/// Inertial state of the centre of mass.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct EciSpec {
    /// Position, ECI.
    pub r: Located<Vec3<Length>>,
    /// Velocity, ECI.
    pub v: Vec3<Speed>,
}

/// Relative-state frames.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum RelativeFrameName {
    /// The reference vehicle's LVLH frame: x radial out, y along-track, z orbit normal.
    Lvlh,
}

/// State relative to another vehicle of the mission.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RelativeSpec {
    /// Name of the reference vehicle (another entry of `vehicles`).
    pub to: Located<String>,
    /// "lvlh".
    pub frame: RelativeFrameName,
    /// Position in the reference frame.
    pub r: Vec3<Length>,
    /// Velocity seen in the rotating reference frame.
    pub v: Vec3<Speed>,
}

/// Initial translational state: exactly one of `elements`, `eci`, `relative`.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct InitialStateSpec {
    /// Classical orbital elements.
    pub elements: Option<Located<ElementsSpec>>,
    /// ECI position and velocity.
    pub eci: Option<Located<EciSpec>>,
    /// Relative to another vehicle.
    pub relative: Option<Located<RelativeSpec>>,
}

/// Attitude reference frames.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum AttitudeFrameName {
    /// The vehicle's own LVLH frame (the attitude then rotates with it).
    Lvlh,
    /// Inertial.
    Eci,
}

/// Initial attitude: `frame` and exactly one of `euler_321` and `quaternion`.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct AttitudeSpec {
    /// Reference frame of the attitude and of the rate.
    pub frame: AttitudeFrameName,
    /// [yaw, pitch, roll]: the body axes are the frame's axes turned about z by yaw, then
    /// about the new y by pitch, then about the new x by roll.
    pub euler_321: Option<Vec3<Angle>>,
    /// [x, y, z, w], scalar last, unit within 1e-9: v_body = q * v_frame.
    pub quaternion: Option<Located<[f64; 4]>>,
    /// Body rate relative to the frame, body axes; omitted: zero.
    pub rate: Option<Vec3<AngularRate>>,
}

/// Vehicle entries of `[[vehicles]]`.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct VehicleEntry {
    /// Name in the mission (unique; telemetry topics use it).
    pub name: Located<String>,
    /// "orbiter" or "target".
    pub role: Located<RoleName>,
    /// Vehicle file, relative to the mission file's folder (or to a folder above it, such
    /// as the repository root).
    pub file: Located<String>,
    /// Initial translational state.
    pub initial_state: Located<InitialStateSpec>,
    /// Initial attitude and rate.
    pub initial_attitude: Located<AttitudeSpec>,
    /// Propellant loaded for this mission, per tank (`{ oms_left = "8000 kg" }`), at most
    /// the vehicle file's load (its tanks' capacity); tanks not named keep the file's load.
    pub propellant: Option<Located<std::collections::BTreeMap<String, Located<Quantity<Mass>>>>>,
    /// The attitude the vehicle's own controller holds, from its initial attitude: "lvlh"
    /// (fixed in its own LVLH frame, turning at the orbital rate) or "inertial". Needs
    /// `[attitude_control]` in the vehicle file. Omitted: no attitude control.
    pub attitude_hold: Option<Located<AttitudeHoldName>>,
}

/// Attitude holds a vehicle's own controller can fly.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum AttitudeHoldName {
    /// Hold the initial attitude fixed in the vehicle's own LVLH frame.
    Lvlh,
    /// Hold the initial inertial attitude.
    Inertial,
}

/// Open-loop command kinds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum CommandName {
    /// Fire OMPS engines (`engines`, `duration`, optional `gimbal`).
    EngineBurn,
    /// Fire ACPS jets (`jets`, `duration`).
    JetFire,
}

/// Gimbal commands of a burn, held for the whole burn; omitted angles are zero.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct GimbalCommandSpec {
    /// Pitch deflection.
    pub pitch: Option<Located<Quantity<Angle>>>,
    /// Yaw deflection.
    pub yaw: Option<Located<Quantity<Angle>>>,
}

/// `[[timeline]]`: one open-loop command.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TimelineEntry {
    /// Mission elapsed time of the start.
    pub at: Located<Quantity<Time>>,
    /// Name of the vehicle (as in `[[vehicles]]`).
    pub vehicle: Located<String>,
    /// "engine_burn" or "jet_fire".
    pub command: Located<CommandName>,
    /// engine_burn: engine names of the vehicle file.
    pub engines: Option<Located<Vec<Located<String>>>>,
    /// jet_fire: jet names of the vehicle file.
    pub jets: Option<Located<Vec<Located<String>>>>,
    /// Burn duration or jet on-time.
    pub duration: Located<Quantity<Time>>,
    /// engine_burn: gimbal deflections.
    pub gimbal: Option<Located<GimbalCommandSpec>>,
}

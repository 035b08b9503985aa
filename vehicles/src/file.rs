//! The vehicle file (`vehicles/*.toml`) as written: raw serde structures, before unit
//! checks across fields, frame conversion and validation (`crate::load`).
//!
//! Layout of a file (every physical value a bare SI number or a `"<number> <unit>"` string;
//! vectors are arrays of three, see `crate::units`):
//!
//! ```toml
//! [vehicle]
//! name = "orbiter"
//! description = "..."
//!
//! [frame]                         # file axes -> body axes
//! body_axes = ["-x", "+y", "-z"]  # body x = -X_file, body y = +Y_file, body z = -Z_file
//!
//! [mass]
//! basis = "loaded"                # "dry", or "loaded" = totals with the tanks as listed
//! mass = "327359 lb"
//! centre_of_mass = ["1710.8 in", "0.2 in", "376.7 in"]
//! inertia = { xx = "2.60e6 slug ft^2", yy = "19.80e6 slug ft^2", zz = "21.30e6 slug ft^2" }
//!
//! [[tanks]]
//! name = "oms_left"
//! propellant = "10830 kg"
//! position = ["2200 in", "-90 in", "480 in"]
//!
//! [[engines]]
//! name = "oms_left"
//! tank = "oms_left"
//! position = ["2399 in", "-53 in", "502 in"]
//! direction = [-0.98, 0.1, -0.17]   # unit, force on the vehicle, file axes
//! thrust = "10000 lbf"
//! isp = "316 s"
//! gimbal = { limit = "4 deg", rate_limit = "7 deg/s", accel_limit = "35 deg/s^2",
//!            k = "100 s^-2", k_r = "0.1 s", pitch_axis = [0, 1, 0], yaw_axis = [0, 0, 1] }
//!
//! [jet_groups.primary]            # defaults of every jet of the group
//! thrust = "870 lbf"
//! isp = "289 s"
//! min_on_time = "80 ms"
//!
//! [[jets]]
//! name = "F2F"
//! group = "primary"
//! tank = "rcs_forward"
//! position = ["307 in", "0 in", "375 in"]
//! direction = [1, 0, 0]
//!
//! [docking]
//! kind = "probe"
//! position = [...]
//! axis = [0, 0, 1]
//! up = [-1, 0, 0]
//! radius = "0.15 m"
//! length = "0.8 m"
//! load_limit = "20 kN"
//!
//! [docking.probe]                 # a probe's mechanism (a drogue has [docking.drogue]:
//! head_mass = "5 kg"              #  socket_radius, socket_depth, wall_thickness,
//! attenuator_stiffness = "5 kN/m" #  friction, restitution)
//! ...                             # see ProbeSection
//!
//! [drag]
//! cd = 2.2
//! area = "250 m^2"
//!
//! [sensors.radar]                 # and imu, star_tracker, docking_sensor, horizon, beacon
//! ...                             # see crate::sensors::file
//!
//! [docking_lights]                # on a target: the four lights of 9.10.1
//! ...
//!
//! [attitude_control]              # a target's own controller (crate::attitude_control)
//! kind = "cmg"
//! max_torque = "217 N m"          # each body axis
//! momentum_capacity = "6900 ft lbf s"
//! bandwidth = "0.02 rad/s"        # closed-loop natural frequency
//! damping = 0.7
//! ```

use crate::located::Located;
use crate::units::{
    Angle, AngularAccel, AngularDamping, AngularMomentum, AngularRate, AngularStiffness, Area,
    Damping, Force, Inertia, InverseTimeSquared, Length, Mass, Quantity, Speed, Stiffness, Time,
    Torque, Vec3,
};
use schemars::JsonSchema;
use serde::Deserialize;

/// A whole vehicle file.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct VehicleFile {
    /// Name and description.
    pub vehicle: VehicleSection,
    /// How the file's coordinate axes map onto the body axes.
    pub frame: FrameSection,
    /// Mass properties of the whole vehicle (dry, or loaded with the tanks as listed).
    pub mass: MassSection,
    /// Propellant tanks (at most `model::MAX_TANKS`).
    #[serde(default)]
    pub tanks: Vec<TankEntry>,
    /// OMPS main engines (at most `model::MAX_GIMBALLED` gimballed).
    #[serde(default)]
    pub engines: Vec<EngineEntry>,
    /// Default thrust, Isp and minimum on-time of each jet group.
    #[serde(default)]
    pub jet_groups: JetGroupsSection,
    /// ACPS reaction-control jets.
    #[serde(default)]
    pub jets: Vec<JetEntry>,
    /// Docking interface, if any.
    pub docking: Option<DockingSection>,
    /// Aerodynamic drag data.
    pub drag: DragSection,
    /// Sensor hardware (`crate::sensors::file`); omitted: none.
    #[serde(default)]
    pub sensors: crate::sensors::file::SensorsSection,
    /// The four docking light sources of 9.10.1 (on a target); omitted: none.
    pub docking_lights: Option<crate::sensors::file::DockingLightsSection>,
    /// How the vehicle looks to another vehicle's rendezvous radar (on a target); omitted:
    /// the radar's reference target.
    pub radar_signature: Option<RadarSignatureSection>,
    /// The vehicle's own attitude-control hardware (a target's CMGs); omitted: none. A
    /// mission's `attitude_hold` needs it.
    pub attitude_control: Option<AttitudeControlSection>,
}

/// `[vehicle]`.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct VehicleSection {
    /// Vehicle name: letters, digits, `_` and `-`.
    pub name: Located<String>,
    /// Free text: what the vehicle is and where its data come from.
    #[serde(default)]
    pub description: String,
}

/// A signed file axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, JsonSchema)]
pub enum SignedAxis {
    /// +X of the file's coordinates.
    #[serde(rename = "+x")]
    PlusX,
    /// -X of the file's coordinates.
    #[serde(rename = "-x")]
    MinusX,
    /// +Y of the file's coordinates.
    #[serde(rename = "+y")]
    PlusY,
    /// -Y of the file's coordinates.
    #[serde(rename = "-y")]
    MinusY,
    /// +Z of the file's coordinates.
    #[serde(rename = "+z")]
    PlusZ,
    /// -Z of the file's coordinates.
    #[serde(rename = "-z")]
    MinusZ,
}

/// `[frame]`: every position and direction in the file is written in the file's coordinates
/// (e.g. orbiter structural coordinates); the loader converts them to body axes.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FrameSection {
    /// The file axis along body x, body y and body z, e.g. `["-x", "+y", "-z"]`. Must be a
    /// right-handed signed permutation. The origin is the file's origin.
    pub body_axes: Located<[SignedAxis; 3]>,
}

/// What `[mass]` describes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum MassBasis {
    /// The dry vehicle alone.
    Dry,
    /// The vehicle with every tank loaded as listed; the loader subtracts the tanks.
    Loaded,
}

/// `[mass]`.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MassSection {
    /// Whether the figures are dry or loaded.
    pub basis: MassBasis,
    /// Mass.
    pub mass: Located<Quantity<Mass>>,
    /// Centre of mass, file coordinates.
    pub centre_of_mass: Vec3<Length>,
    /// Inertia about the centre of mass, file axes.
    pub inertia: Located<InertiaSpec>,
}

/// An inertia tensor. `xy`, `xz`, `yz` are products of inertia I_xy = integral of x y dm
/// (the tensor's off-diagonal element is -I_xy); they default to zero.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct InertiaSpec {
    /// Moment about x.
    pub xx: Quantity<Inertia>,
    /// Moment about y.
    pub yy: Quantity<Inertia>,
    /// Moment about z.
    pub zz: Quantity<Inertia>,
    /// Product of inertia I_xy.
    #[serde(default = "zero_inertia")]
    pub xy: Quantity<Inertia>,
    /// Product of inertia I_xz.
    #[serde(default = "zero_inertia")]
    pub xz: Quantity<Inertia>,
    /// Product of inertia I_yz.
    #[serde(default = "zero_inertia")]
    pub yz: Quantity<Inertia>,
}

fn zero_inertia() -> Quantity<Inertia> {
    Quantity::from_si(0.0)
}

/// `[[tanks]]`.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TankEntry {
    /// Tank name, referenced by engines and jets.
    pub name: Located<String>,
    /// Propellant loaded at mission start.
    pub propellant: Located<Quantity<Mass>>,
    /// Centre of the propellant (point mass), file coordinates.
    pub position: Vec3<Length>,
}

/// Thrust build-up and tail-off times (linear ramps). Omitted: ideal steps.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TransientsSpec {
    /// Ignition command to full thrust.
    pub start: Located<Quantity<Time>>,
    /// Cut-off command to zero thrust.
    pub tail_off: Located<Quantity<Time>>,
}

/// A gimbal actuator, per axis: delta/delta_c = K / (s^2 + K K_R s + K) with deflection,
/// rate and acceleration limits (9.7.4.2, part2 section 5.3).
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct GimbalSpec {
    /// Deflection limit (symmetric).
    pub limit: Located<Quantity<Angle>>,
    /// Rate limit.
    pub rate_limit: Located<Quantity<AngularRate>>,
    /// Acceleration limit.
    pub accel_limit: Located<Quantity<AngularAccel>>,
    /// Servo gain K.
    pub k: Located<Quantity<InverseTimeSquared>>,
    /// Tach (rate) feedback K_R.
    pub k_r: Located<Quantity<Time>>,
    /// Unit axis (file axes) about which a positive pitch deflection turns the thrust.
    pub pitch_axis: Located<[f64; 3]>,
    /// Unit axis (file axes) about which a positive yaw deflection turns the thrust.
    pub yaw_axis: Located<[f64; 3]>,
}

/// `[[engines]]`.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct EngineEntry {
    /// Engine name.
    pub name: Located<String>,
    /// Name of the tank that feeds it.
    pub tank: Located<String>,
    /// Gimbal pivot, file coordinates.
    pub position: Vec3<Length>,
    /// Unit thrust direction at zero gimbal (force on the vehicle), file axes.
    pub direction: Located<[f64; 3]>,
    /// Vacuum thrust.
    pub thrust: Located<Quantity<Force>>,
    /// Vacuum specific impulse.
    pub isp: Located<Quantity<Time>>,
    /// Start and tail-off transients; omitted: ideal steps.
    pub transients: Option<TransientsSpec>,
    /// Gimbal actuator; omitted: a fixed engine.
    pub gimbal: Option<GimbalSpec>,
}

/// Jet group names.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum JetGroupName {
    /// Primary jets.
    Primary,
    /// Vernier jets.
    Vernier,
}

/// Defaults shared by the jets of one group.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct JetClassSpec {
    /// Vacuum thrust.
    pub thrust: Located<Quantity<Force>>,
    /// Vacuum specific impulse.
    pub isp: Located<Quantity<Time>>,
    /// Shortest on-time a jet can produce.
    pub min_on_time: Located<Quantity<Time>>,
}

/// `[jet_groups]`.
#[derive(Debug, Default, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct JetGroupsSection {
    /// Primary-jet defaults.
    pub primary: Option<JetClassSpec>,
    /// Vernier-jet defaults.
    pub vernier: Option<JetClassSpec>,
}

/// `[[jets]]`. Thrust, Isp and minimum on-time come from the jet's group unless given here.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct JetEntry {
    /// Jet name.
    pub name: Located<String>,
    /// Primary or vernier.
    pub group: Located<JetGroupName>,
    /// Name of the tank that feeds it.
    pub tank: Located<String>,
    /// Nozzle exit, file coordinates.
    pub position: Vec3<Length>,
    /// Unit direction of the force on the vehicle (opposite to the plume), file axes.
    pub direction: Located<[f64; 3]>,
    /// Vacuum thrust (overrides the group's).
    pub thrust: Option<Located<Quantity<Force>>>,
    /// Vacuum specific impulse (overrides the group's).
    pub isp: Option<Located<Quantity<Time>>>,
    /// Minimum on-time (overrides the group's).
    pub min_on_time: Option<Located<Quantity<Time>>>,
}

/// Docking mechanism kinds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum DockingKindName {
    /// Active probe.
    Probe,
    /// Passive drogue.
    Drogue,
    /// Androgynous ring.
    Androgynous,
}

/// `[docking]`.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct DockingSection {
    /// Mechanism kind.
    pub kind: Located<DockingKindName>,
    /// Port reference point (probe tip, drogue apex, ring centre), file coordinates.
    pub position: Vec3<Length>,
    /// Unit outward axis of the port, file axes.
    pub axis: Located<[f64; 3]>,
    /// Unit roll reference of the port, normal to the axis, file axes.
    pub up: Located<[f64; 3]>,
    /// Characteristic radius (probe head, drogue mouth, ring).
    pub radius: Located<Quantity<Length>>,
    /// Probe length or drogue depth.
    pub length: Located<Quantity<Length>>,
    /// Largest interface load the structure accepts.
    pub load_limit: Located<Quantity<Force>>,
    /// The probe mechanism; required when `kind = "probe"`, refused otherwise.
    pub probe: Option<ProbeSection>,
    /// The drogue mechanism; required when `kind = "drogue"`, refused otherwise.
    pub drogue: Option<DrogueSection>,
}

/// `[docking.probe]`: the probe mechanism of the Apollo probe-and-drogue type (an attenuated,
/// retractable shaft with capture latches on its head; ring latches for the hard dock: NASA
/// TN D-6854). Every key is required.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ProbeSection {
    /// Mass of the probe head (a separate body on the shaft).
    pub head_mass: Located<Quantity<Mass>>,
    /// Axial attenuator stiffness, towards full extension (>= 0).
    pub attenuator_stiffness: Located<Quantity<Stiffness>>,
    /// Axial attenuator damping (>= 0).
    pub attenuator_damping: Located<Quantity<Damping>>,
    /// Largest axial attenuator (and retraction) force.
    pub attenuator_max_force: Located<Quantity<Force>>,
    /// Lateral stiffness of the probe at its head, each axis (>= 0).
    pub lateral_stiffness: Located<Quantity<Stiffness>>,
    /// Lateral damping of the probe at its head, each axis (>= 0).
    pub lateral_damping: Located<Quantity<Damping>>,
    /// Largest lateral probe force, each axis.
    pub lateral_max_force: Located<Quantity<Force>>,
    /// Angular stiffness of the captured probe towards axial alignment, each axis (>= 0).
    pub alignment_stiffness: Located<Quantity<AngularStiffness>>,
    /// Angular damping of the captured probe, each axis (>= 0).
    pub alignment_damping: Located<Quantity<AngularDamping>>,
    /// Largest alignment torque, each axis.
    pub alignment_max_torque: Located<Quantity<Torque>>,
    /// Capture-latch envelope: largest distance of the head centre from the drogue axis.
    pub capture_radius: Located<Quantity<Length>>,
    /// Capture-latch envelope: largest height of the head tip above the drogue apex.
    pub capture_depth: Located<Quantity<Length>>,
    /// Capture-latch envelope: largest probe-to-drogue axis misalignment (at most 90 deg).
    pub capture_misalignment: Located<Quantity<Angle>>,
    /// Retraction starts once the stroke rate has stayed below this ...
    pub retract_settle_rate: Located<Quantity<Speed>>,
    /// ... for this long (>= 0).
    pub retract_settle_time: Located<Quantity<Time>>,
    /// Ring latches close when the interface faces are closer than this ...
    pub hard_dock_gap: Located<Quantity<Length>>,
    /// ... and the axes are aligned within this (at most 90 deg).
    pub hard_dock_misalignment: Located<Quantity<Angle>>,
}

/// `[docking.drogue]`: the drogue mechanism (a receiving cone from the mouth, `radius` and
/// `length` of `[docking]`, down to a socket bore at the apex). Every key is required.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct DrogueSection {
    /// Radius of the socket bore the probe head seats in (below the mouth radius).
    pub socket_radius: Located<Quantity<Length>>,
    /// Depth of the socket bore (below the drogue depth).
    pub socket_depth: Located<Quantity<Length>>,
    /// Wall thickness of the cone and socket.
    pub wall_thickness: Located<Quantity<Length>>,
    /// Coefficient of friction of the probe head on the cone (>= 0).
    pub friction: Located<f64>,
    /// Coefficient of restitution of the probe head on the cone, 0 to 1.
    pub restitution: Located<f64>,
}

/// Kinds of attitude-control hardware.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum AttitudeControlKindName {
    /// Control moment gyros: an ideal torque source with a torque limit per axis and a
    /// momentum storage capacity.
    Cmg,
}

/// `[attitude_control]`: the vehicle's own attitude controller (truth hardware, not the
/// orbiter's flight software; `crate::attitude_control`). Every key is required.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct AttitudeControlSection {
    /// Hardware kind: "cmg".
    pub kind: Located<AttitudeControlKindName>,
    /// Largest control torque about each body axis (> 0).
    pub max_torque: Located<Quantity<Torque>>,
    /// Momentum storage capacity: the largest magnitude of the stored angular momentum (> 0).
    pub momentum_capacity: Located<Quantity<AngularMomentum>>,
    /// Closed-loop natural frequency of the attitude loop (> 0).
    pub bandwidth: Located<Quantity<AngularRate>>,
    /// Closed-loop damping ratio (> 0, at most 2).
    pub damping: Located<f64>,
}

/// `[drag]`.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct DragSection {
    /// Drag coefficient.
    pub cd: Located<f64>,
    /// Reference area.
    pub area: Located<Quantity<Area>>,
}

/// `[radar_signature]`: the vehicle as a skin-tracked radar target (9.8.2).
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RadarSignatureSection {
    /// Mean radar cross-section at the radar's frequency.
    pub cross_section: Located<Quantity<Area>>,
}

/// The JSON Schema of vehicle files, pretty-printed.
pub fn vehicle_json_schema() -> String {
    let schema = schemars::schema_for!(VehicleFile);
    format!("{:#}", schema.as_value())
}

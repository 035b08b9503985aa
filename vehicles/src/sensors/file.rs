//! The `[sensors.*]` and `[docking_lights]` sections of a vehicle file as written (serde),
//! before checks and conversion (`crate::load::sensors`).
//!
//! Every sensor is optional. A mount is a `position` (file coordinates, like every point of
//! the file) and an `orientation` `[gamma, delta, eta]`: the seed's NB2SI rotation
//! `R3(eta) R2(delta) R1(gamma)` from the **body** axes (the navigation base is parallel to
//! them, 9.6.2.1) to the sensor axes (passive rotations; e.g. `["0 deg", "0 deg", "120 deg"]`
//! is the seed's Table B-1 sensor 2, looking behind the right wing). Each sensor's
//! documentation says which sensor axis is its boresight.
//!
//! Error figures are 1-sigma values; a `bias` is drawn once per run from the sensor's random
//! stream, a `noise` or `random_walk` on every sample.

use crate::located::Located;
use crate::units::{
    Acceleration, Angle, AngularRandomWalk, AngularRate, Area, Length, Quantity, Speed, Vec3,
    VelocityRandomWalk,
};
use schemars::JsonSchema;
use serde::Deserialize;

/// `[sensors]`: the sensor hardware of the vehicle.
#[derive(Debug, Default, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SensorsSection {
    /// Strapdown IMU (delta-angles and delta-velocities).
    pub imu: Option<ImuSection>,
    /// Star trackers (the seed's Multi-Mode Optical Sensors, 9.6.2.1).
    pub star_tracker: Option<StarTrackerSection>,
    /// Rendezvous radar (9.8.2).
    pub radar: Option<RadarSection>,
    /// Docking sensor: angles to the target's four light sources (9.10.1).
    pub docking_sensor: Option<DockingSensorSection>,
    /// Horizon sensor (9.6.1.3 B).
    pub horizon: Option<HorizonSection>,
    /// Ground-beacon interrogator: range and range rate to ground stations (9.6.1.3 A).
    pub beacon: Option<BeaconSection>,
}

/// `[sensors.imu]`.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ImuSection {
    /// Accelerometer reference point, file coordinates.
    pub position: Vec3<Length>,
    /// Body to IMU axes, `[gamma, delta, eta]` (see the module doc).
    pub orientation: Vec3<Angle>,
    /// Gyro triad errors.
    pub gyro: GyroSection,
    /// Accelerometer triad errors.
    pub accelerometer: AccelerometerSection,
}

/// `[sensors.imu.gyro]`: errors per axis, 1 sigma.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct GyroSection {
    /// Rate bias (drawn once per run).
    pub bias: Located<Quantity<AngularRate>>,
    /// Scale-factor error, parts per million (drawn once per run).
    pub scale_factor_ppm: Located<f64>,
    /// Axis misalignment, each off-diagonal element (drawn once per run).
    pub misalignment: Located<Quantity<Angle>>,
    /// Angle random walk (white rate noise).
    pub random_walk: Located<Quantity<AngularRandomWalk>>,
    /// Angle per output pulse; 0 for none.
    pub quantum: Located<Quantity<Angle>>,
}

/// `[sensors.imu.accelerometer]`: errors per axis, 1 sigma.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct AccelerometerSection {
    /// Specific-force bias (drawn once per run).
    pub bias: Located<Quantity<Acceleration>>,
    /// Scale-factor error, parts per million (drawn once per run).
    pub scale_factor_ppm: Located<f64>,
    /// Axis misalignment, each off-diagonal element (drawn once per run).
    pub misalignment: Located<Quantity<Angle>>,
    /// Velocity random walk (white specific-force noise).
    pub random_walk: Located<Quantity<VelocityRandomWalk>>,
    /// Velocity per output pulse; 0 for none.
    pub quantum: Located<Quantity<Speed>>,
}

/// One mount: position and orientation.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct HeadEntry {
    /// Head name (letters, digits, `_`, `-`).
    pub name: Located<String>,
    /// Optical centre, file coordinates.
    pub position: Vec3<Length>,
    /// Body to sensor axes, `[gamma, delta, eta]`; +X of the sensor is the boresight.
    pub orientation: Vec3<Angle>,
}

/// `[sensors.star_tracker]`: one or more MMOS heads sharing their characteristics.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct StarTrackerSection {
    /// Full width of the square field of view (the seed: 17 deg x 17 deg).
    pub fov_width: Located<Quantity<Angle>>,
    /// Faintest visual magnitude acquired (the seed: +3.0).
    pub limiting_magnitude: Located<f64>,
    /// Tracking noise per angle, 1 sigma (the seed: 1 arcmin).
    pub noise: Located<Quantity<Angle>>,
    /// No star is read while the boresight is this close to the Sun (the seed: 30 deg).
    pub sun_exclusion: Located<Quantity<Angle>>,
    /// Stars this close to the Moon are not seen (the seed: about 5 deg).
    pub moon_exclusion: Located<Quantity<Angle>>,
    /// Stars within the Earth's disc plus this margin are not seen (the seed: 2 deg).
    pub earth_limb_margin: Located<Quantity<Angle>>,
    /// Full width of the directed reacquisition square (the seed: 2 deg).
    pub reacquisition_width: Located<Quantity<Angle>>,
    /// In a full-field search, stars within this many magnitudes of the brightest are
    /// confused with it (the seed: the brightest must exceed the others by 1 magnitude).
    pub brightest_margin: Located<f64>,
    /// The heads.
    pub heads: Located<Vec<HeadEntry>>,
}

/// `[sensors.radar]`.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RadarSection {
    /// Antenna gimbal centre, file coordinates.
    pub position: Vec3<Length>,
    /// Body to the zero-gimbal frame m, `[gamma, delta, eta]`; +z_m is the boresight.
    pub orientation: Vec3<Angle>,
    /// Gimbal limit of beta and theta (the seed: 90 deg).
    pub gimbal_limit: Located<Quantity<Angle>>,
    /// Longest range at which the target is tracked (against a target of
    /// `reference_cross_section`, if given).
    pub max_range: Located<Quantity<Length>>,
    /// Radar cross-section of the target `max_range` is quoted for; the range against
    /// another target scales with the fourth root of its `[radar_signature]` cross-section.
    /// Omitted: the range does not depend on the target.
    pub reference_cross_section: Option<Located<Quantity<Area>>>,
    /// Shortest range at which the target is tracked.
    pub min_range: Located<Quantity<Length>>,
    /// Range noise, 1 sigma, constant part.
    pub range_noise: Located<Quantity<Length>>,
    /// Range noise, 1 sigma, part proportional to range (a fraction, e.g. 0.001).
    pub range_noise_fraction: Located<f64>,
    /// Range bias, 1 sigma (drawn once per run).
    pub range_bias: Located<Quantity<Length>>,
    /// Range-rate noise, 1 sigma.
    pub range_rate_noise: Located<Quantity<Speed>>,
    /// Range-rate bias, 1 sigma (drawn once per run).
    pub range_rate_bias: Located<Quantity<Speed>>,
    /// Gimbal-angle noise, 1 sigma, each angle.
    pub angle_noise: Located<Quantity<Angle>>,
    /// Gimbal-angle bias, 1 sigma, each angle (drawn once per run).
    pub angle_bias: Located<Quantity<Angle>>,
}

/// `[sensors.docking_sensor]`.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct DockingSensorSection {
    /// Optical centre, file coordinates.
    pub position: Vec3<Length>,
    /// Body to sensor axes, `[gamma, delta, eta]`; +X is the sensor's docking axis.
    pub orientation: Vec3<Angle>,
    /// Half-angle of the conical field of view about +X.
    pub fov_half_angle: Located<Quantity<Angle>>,
    /// The sensor's +X must be within this angle of the target's docking axis (the seed:
    /// 30 deg).
    pub operating_cone: Located<Quantity<Angle>>,
    /// Longest range at which the lights are detected.
    pub max_range: Located<Quantity<Length>>,
    /// Azimuth and elevation noise, 1 sigma, each angle.
    pub noise: Located<Quantity<Angle>>,
}

/// `[sensors.horizon]`.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct HorizonSection {
    /// Sensor position, file coordinates.
    pub position: Vec3<Length>,
    /// Body to sensor axes, `[gamma, delta, eta]`; +X is the boresight, X-Z the scan plane.
    pub orientation: Vec3<Angle>,
    /// Largest |psi| (boresight to horizon) the scanner reads.
    pub fov_half_angle: Located<Quantity<Angle>>,
    /// Altitude of the sensed horizon above the ellipsoid (the seed's gamma_H).
    pub threshold_altitude: Located<Quantity<Length>>,
    /// Random variation of that altitude, 1 sigma per measurement (the seed's VAR_H).
    pub threshold_altitude_noise: Located<Quantity<Length>>,
    /// Angle noise, 1 sigma (the seed's VAR_psi).
    pub noise: Located<Quantity<Angle>>,
    /// Whether the horizon point must be sunlit (a UV or visible-band sensor).
    pub sunlit_only: bool,
}

/// `[sensors.beacon]`: the interrogator that ranges to ground beacons.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct BeaconSection {
    /// Longest range at which a beacon answers.
    pub max_range: Located<Quantity<Length>>,
    /// Range noise, 1 sigma.
    pub range_noise: Located<Quantity<Length>>,
    /// Range bias, 1 sigma (drawn once per run).
    pub range_bias: Located<Quantity<Length>>,
    /// Range-rate noise, 1 sigma.
    pub range_rate_noise: Located<Quantity<Speed>>,
    /// Range-rate bias, 1 sigma (drawn once per run).
    pub range_rate_bias: Located<Quantity<Speed>>,
}

/// `[docking_lights]`: the four light sources of 9.10.1 around the target's docking port,
/// in the seed's layout (part3 section 6.2): with origin at source 1 and target axes T,
/// `r_12 = 0.4 rho (C, -S, 0)`, `r_13 = rho (C, 0, S)`, `r_14 = 2.5 rho (C, -S, 0)`,
/// C = cos 40 deg, S = sin 40 deg.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct DockingLightsSection {
    /// The layout's scale factor rho.
    pub rho: Located<Quantity<Length>>,
    /// Source 1, file coordinates.
    pub source_1: Vec3<Length>,
    /// X_T: unit, parallel to the docking axis, pointing into the target (away from an
    /// approaching chaser), file axes.
    pub x_axis: Located<[f64; 3]>,
    /// Y_T: unit, normal to X_T, file axes (Z_T = X_T x Y_T).
    pub y_axis: Located<[f64; 3]>,
}

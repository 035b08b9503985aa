//! Configuration of relative navigation (9.8.2; the seed gives no numeric value for any
//! variance, W or threshold, part3 digest 3.6: every default below is [ASSUMED] and
//! documented).

use super::reinit::RelWReinitConfig;
use super::{BIAS0, REL_N, RelW};
use crate::precision::{GravityTerms, PrecisionConfig, ZonalGravity};

/// One of the two vehicles.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Vehicle {
    /// The primary (own vehicle, "SSV", carries the radar).
    Primary,
    /// The target.
    Target,
}

/// Which inertial states are estimated (9.8.2 Table I).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EstimatedVehicles {
    /// Only one vehicle's 6-state (options A and B): the other is "known".
    One(Vehicle),
    /// Both vehicles' inertial states (options C and D, the "optimum rendezvous navigation
    /// filter").
    Both,
}

/// Bias states gamma_B (9.8.2 b_gamma options, part3 digest 3.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BiasModel {
    /// No bias state.
    None,
    /// Constant biases in some of the measurement types (b_gamma options (a)/(b): one bias
    /// per selected measurement code; Q_EST = Q + gamma_hat, b_gamma = unit vector). Slots:
    /// range 12, range rate 13, beta 14, theta 15.
    Measurement {
        /// Estimate a range bias.
        range: bool,
        /// Estimate a range-rate bias.
        range_rate: bool,
        /// Estimate a beta (shaft) bias.
        beta: bool,
        /// Estimate a theta (trunnion) bias.
        theta: bool,
    },
    /// Three small misalignment angles of the radar frame (b_gamma option (c)), slots
    /// 12..15: the radar axes are the mount axes turned by the rotation vector gamma
    /// (radar components), `q_eci_to_radar = exp(-gamma) q_eci_to_radar_nominal`; b_gamma
    /// by finite differences (the digest's recommendation, since the printed partials are
    /// ambiguous).
    Misalignment,
}

/// A navigated-state option of 9.8.2 Table I.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StateOption {
    /// Estimated inertial states.
    pub vehicles: EstimatedVehicles,
    /// Bias states.
    pub biases: BiasModel,
}

impl StateOption {
    /// Option A: one vehicle, 6 states (the Apollo rendezvous filter).
    #[must_use]
    pub fn a(v: Vehicle) -> Self {
        Self {
            vehicles: EstimatedVehicles::One(v),
            biases: BiasModel::None,
        }
    }
    /// Option B: one vehicle plus j biases.
    #[must_use]
    pub fn b(v: Vehicle, biases: BiasModel) -> Self {
        Self {
            vehicles: EstimatedVehicles::One(v),
            biases,
        }
    }
    /// Option C: both vehicles, 12 states (the default).
    #[must_use]
    pub fn c() -> Self {
        Self {
            vehicles: EstimatedVehicles::Both,
            biases: BiasModel::None,
        }
    }
    /// Option D: both vehicles plus j biases.
    #[must_use]
    pub fn d(biases: BiasModel) -> Self {
        Self {
            vehicles: EstimatedVehicles::Both,
            biases,
        }
    }

    /// Which of the 16 slots are estimated.
    #[must_use]
    pub fn active(&self) -> [bool; REL_N] {
        let mut a = [false; REL_N];
        let (p, t) = match self.vehicles {
            EstimatedVehicles::One(Vehicle::Primary) => (true, false),
            EstimatedVehicles::One(Vehicle::Target) => (false, true),
            EstimatedVehicles::Both => (true, true),
        };
        a[..6].fill(p);
        a[6..12].fill(t);
        match self.biases {
            BiasModel::None => {}
            BiasModel::Measurement {
                range,
                range_rate,
                beta,
                theta,
            } => {
                a[BIAS0] = range;
                a[BIAS0 + 1] = range_rate;
                a[BIAS0 + 2] = beta;
                a[BIAS0 + 3] = theta;
            }
            BiasModel::Misalignment => a[BIAS0..BIAS0 + 3].fill(true),
        }
        a
    }

    /// n, the number of estimated states.
    #[must_use]
    pub fn n(&self) -> usize {
        self.active().iter().filter(|&&b| b).count()
    }
}

/// Radar measurement noise model, VAR per component (TBD in the seed: "constant, or a
/// function of range and range rate, possibly with a floor", part3 digest 3.3 step 5).
/// Defaults [ASSUMED]: the order of magnitude of the Apollo LM and Shuttle Ku-band
/// rendezvous radars (Griffin, Lindberg, Ahn & Harton, "Shuttle rendezvous radar
/// performance evaluation and simulation", IEEE AES Magazine 4(3), 1989, gives the Ku-band
/// performance; the exact values are the vehicle file's).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RadarNoise {
    /// Range sigma floor, m (recommended 3 m).
    pub range_floor_m: f64,
    /// Range sigma proportional part (sigma = max(floor, fraction * r); recommended 1e-3).
    pub range_fraction: f64,
    /// Range-rate sigma floor, m/s (recommended 0.03 m/s).
    pub range_rate_floor_mps: f64,
    /// Range-rate sigma proportional to |range rate| (recommended 1e-3).
    pub range_rate_fraction: f64,
    /// Gimbal-angle sigma (beta and theta), rad (recommended 1e-3 rad = 0.057 deg).
    pub angle_rad: f64,
    /// Angle noise from target glint / extent, m at the target (sigma_angle^2 =
    /// angle^2 + (glint / r)^2; recommended 1 m).
    pub glint_m: f64,
}

impl Default for RadarNoise {
    fn default() -> Self {
        Self {
            range_floor_m: 3.0,
            range_fraction: 1e-3,
            range_rate_floor_mps: 0.03,
            range_rate_fraction: 1e-3,
            angle_rad: 1e-3,
            glint_m: 1.0,
        }
    }
}

impl RadarNoise {
    /// Range variance at range `r`, m^2.
    #[must_use]
    pub fn var_range(&self, r: f64) -> f64 {
        self.range_floor_m.max(self.range_fraction * r).powi(2)
    }
    /// Range-rate variance, (m/s)^2.
    #[must_use]
    pub fn var_range_rate(&self, rdot: f64) -> f64 {
        self.range_rate_floor_mps
            .max(self.range_rate_fraction * rdot.abs())
            .powi(2)
    }
    /// Angle variance at range `r`, rad^2.
    #[must_use]
    pub fn var_angle(&self, r: f64) -> f64 {
        self.angle_rad.powi(2) + (self.glint_m / r.max(1.0)).powi(2)
    }
}

/// One-sigma uncertainties that build a diagonal W (W_I, W_F) over the 16 slots; only the
/// slots active in the [`StateOption`] are used.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RelativeUncertainty {
    /// Primary position sigma per axis, m.
    pub primary_r_m: f64,
    /// Primary velocity sigma per axis, m/s.
    pub primary_v_mps: f64,
    /// Target position sigma per axis, m.
    pub target_r_m: f64,
    /// Target velocity sigma per axis, m/s.
    pub target_v_mps: f64,
    /// Range-bias sigma, m.
    pub bias_range_m: f64,
    /// Range-rate-bias sigma, m/s.
    pub bias_range_rate_mps: f64,
    /// Angle-bias sigma (beta, theta), rad.
    pub bias_angle_rad: f64,
    /// Misalignment-angle sigma, rad.
    pub misalignment_rad: f64,
}

impl Default for RelativeUncertainty {
    /// Recommended W_I [ASSUMED]: 1 km and 1 m/s per axis for each vehicle (a ground-tracked
    /// state a few hours old; Apollo's rendezvous W initialisation was of this order,
    /// Muller & Kachmar, "The Apollo rendezvous navigation filter", MIT/CSDL R-649, 1970),
    /// 10 m range bias, 0.05 m/s range-rate bias, 2 mrad angle biases and misalignments.
    fn default() -> Self {
        Self {
            primary_r_m: 1_000.0,
            primary_v_mps: 1.0,
            target_r_m: 1_000.0,
            target_v_mps: 1.0,
            bias_range_m: 10.0,
            bias_range_rate_mps: 0.05,
            bias_angle_rad: 2e-3,
            misalignment_rad: 2e-3,
        }
    }
}

impl RelativeUncertainty {
    /// The diagonal W of these sigmas for `option` (inactive slots zero).
    #[must_use]
    pub fn w(&self, option: &StateOption) -> RelW {
        let active = option.active();
        let mut w = RelW::zeros();
        for (i, &on) in active.iter().enumerate() {
            if !on {
                continue;
            }
            w[(i, i)] = match i {
                0..=2 => self.primary_r_m,
                3..=5 => self.primary_v_mps,
                6..=8 => self.target_r_m,
                9..=11 => self.target_v_mps,
                _ => match option.biases {
                    BiasModel::Misalignment => self.misalignment_rad,
                    _ => match i - BIAS0 {
                        0 => self.bias_range_m,
                        1 => self.bias_range_rate_mps,
                        _ => self.bias_angle_rad,
                    },
                },
            };
        }
        w
    }
}

/// Configuration of [`super::RelativeNav`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RelativeNavConfig {
    /// mu of the onboard model, m^3/s^2.
    pub mu: f64,
    /// Onboard perturbation model of the precision extrapolation (recommended J2).
    pub gravity: ZonalGravity,
    /// Precision-extrapolation settings (recommended the seed's defaults).
    pub precision: PrecisionConfig,
    /// Navigated-state option (default: option C, 12 states).
    pub option: StateOption,
    /// Radar noise model.
    pub noise: RadarNoise,
    /// Residual-editing gate k (mark reject if residual^2 > k^2 (b^T P b + VAR); TBD in the
    /// seed, [ASSUMED] 3-5 sigma per the digest). Recommended 5; 0 disables.
    pub k_sigma_edit: f64,
    /// Pre-loaded W_I.
    pub initial: RelativeUncertainty,
    /// Pre-loaded reinitialisation W_F (= W_R).
    pub reinit_w: RelativeUncertainty,
    /// Automatic W reinitialisation rules.
    pub reinit: RelWReinitConfig,
    /// Incorporate range (FULLTRACK selection).
    pub use_range: bool,
    /// Incorporate range rate.
    pub use_range_rate: bool,
    /// Incorporate the gimbal angles.
    pub use_angles: bool,
    /// Largest physical radar range, m (plausibility; recommended 600 km).
    pub max_range_m: f64,
    /// Largest physical range rate, m/s (recommended 500 m/s).
    pub max_range_rate_mps: f64,
    /// Execution error of the orbiter's own maneuvers, added to its velocity uncertainty
    /// when a maneuver ends ([`super::RelativeNav::maneuvers_executed`]).
    pub maneuver_error: ManeuverError,
}

/// 1-sigma execution error of a maneuver as the navigation sees it \[RECON]: the seed's
/// 12-state options carry no process noise and reinitialise W only for options A/B, so a
/// filter that has converged believes its velocity to millimetres per second; but the
/// accelerometers integrate their bias over every second of thrusting and their scale
/// factor and misalignment over every m/s, so each maneuver leaves a velocity error the
/// filter must be told of, or it cannot see (and correct) it. Per axis:
/// `sigma^2 = (fraction |dv|)^2 + (accel t_thrust)^2 + floor^2`. Default all zero (none).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ManeuverError {
    /// Share of the maneuver's |delta-v| (scale factor and misalignment).
    pub fraction: f64,
    /// Unsensed acceleration over the thrusting time (accelerometer bias), m/s^2.
    pub accel_mps2: f64,
    /// Per-maneuver floor, m/s.
    pub floor_mps: f64,
}

impl ManeuverError {
    /// 1-sigma per axis for a maneuver of `dv_mps` (m/s) thrusting for `t_thrust_s` (s).
    #[must_use]
    pub fn sigma_mps(&self, dv_mps: f64, t_thrust_s: f64) -> f64 {
        let a = self.fraction * dv_mps.abs();
        let b = self.accel_mps2 * t_thrust_s.max(0.0);
        (a * a + b * b + self.floor_mps * self.floor_mps).sqrt()
    }
}

impl Default for RelativeNavConfig {
    fn default() -> Self {
        Self {
            mu: crate::constants::MU_EARTH,
            gravity: ZonalGravity::earth(GravityTerms::J2),
            precision: PrecisionConfig::default(),
            option: StateOption::c(),
            noise: RadarNoise::default(),
            k_sigma_edit: 5.0,
            initial: RelativeUncertainty::default(),
            reinit_w: RelativeUncertainty::default(),
            reinit: RelWReinitConfig::default(),
            use_range: true,
            use_range_rate: true,
            use_angles: true,
            max_range_m: 600e3,
            max_range_rate_mps: 500.0,
            maneuver_error: ManeuverError::default(),
        }
    }
}

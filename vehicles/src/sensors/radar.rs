//! Rendezvous radar of 9.8.2 (part3 digest 3.3): range, range rate and the gimbal angles
//! beta and theta of the line of sight to the target, in the seed's sensor frame m.
//!
//! Geometry: the line of sight is from the antenna gimbal centre (the mount position, moved
//! with the chaser's attitude about its centre of mass) to the target's centre of mass
//! (skin-track centroid). With `u` its unit vector in frame m (rows of `M_NB-m` applied to
//! body axes; `gnc::io::RadarMeasurement`):
//!
//! ```text
//! beta  = atan2(u . x_m, u . z_m)       theta = asin(-u . y_m)
//! range = |r_T - r_A|                   range rate = u . (v_T - v_A)
//! ```
//!
//! The target is tracked when |beta| and |theta| are within the gimbal limit (90 deg, seed
//! [DOC]), the range is within [min_range, max_range] (else `OutOfRange`), and the Earth does
//! not block the line of sight (else `NoData`). Readings add a per-run bias and a per-sample
//! noise to each quantity; the range noise is `range_noise + range_noise_fraction * range`
//! (1 sigma) [RECON: the seed leaves VAR "TBD", 9.8.2 step 5].

use crate::sensors::{SensorMount, SensorStatus, body_point_eci, state_finite};
use gnc::io::RadarMeasurement;
use nalgebra::Vector3;
use sim::body::RigidState;
use sim::constants::R_EARTH;
use sim::random::{ChaCha8Rng, normal};

/// The rendezvous radar of a vehicle file (`[sensors.radar]`), SI, 1-sigma errors.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RadarSpec {
    /// Mount: `q_body_to_sensor` maps body axes to frame m (+z_m the zero-gimbal
    /// boresight); `position_body_m` the antenna gimbal centre.
    pub mount: SensorMount,
    /// Gimbal limit of |beta| and |theta|, rad.
    pub gimbal_limit_rad: f64,
    /// Longest tracked range, m, against a target of `reference_cross_section_m2`.
    pub max_range_m: f64,
    /// Radar cross-section of the target at which `max_range_m` holds, m^2; `None`: the
    /// range does not depend on the target.
    pub reference_cross_section_m2: Option<f64>,
    /// Shortest tracked range, m.
    pub min_range_m: f64,
    /// Range noise, constant part, m.
    pub range_noise_m: f64,
    /// Range noise, part proportional to range (dimensionless).
    pub range_noise_fraction: f64,
    /// Range bias, drawn once per run, m.
    pub range_bias_sigma_m: f64,
    /// Range-rate noise, m/s.
    pub range_rate_noise_mps: f64,
    /// Range-rate bias, drawn once per run, m/s.
    pub range_rate_bias_sigma_mps: f64,
    /// Noise of each gimbal angle, rad.
    pub angle_noise_rad: f64,
    /// Bias of each gimbal angle, drawn once per run, rad.
    pub angle_bias_sigma_rad: f64,
}

impl RadarSpec {
    /// The radar skin-tracking a target of mean cross-section `target_cross_section_m2`: the
    /// radar range equation (received power proportional to sigma / R^4 for a fixed
    /// detection threshold) scales the maximum range as
    ///
    /// ```text
    /// R_max = max_range * (sigma_target / sigma_reference)^(1/4)
    /// ```
    ///
    /// [RECON: the seed leaves the radar "not specified", 9.8.2; the scaling is the one
    /// Griffin et al., "Shuttle rendezvous radar performance: evaluation and simulation",
    /// IEEE AES Magazine 4(3), 1989, use to predict the orbiter radar's range per target].
    /// Unchanged without a reference cross-section or without a target cross-section (the
    /// target is then the radar's reference target).
    pub fn against_target(&self, target_cross_section_m2: Option<f64>) -> RadarSpec {
        match (self.reference_cross_section_m2, target_cross_section_m2) {
            (Some(reference), Some(target)) if reference > 0.0 && target > 0.0 => RadarSpec {
                max_range_m: self.max_range_m * (target / reference).powf(0.25),
                ..*self
            },
            _ => *self,
        }
    }
}

/// True radar geometry (no errors): range m, range rate m/s, beta rad, theta rad.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RadarTruth {
    /// Range, m.
    pub range_m: f64,
    /// Range rate, m/s (positive opening).
    pub range_rate_mps: f64,
    /// Shaft angle beta, rad.
    pub beta_rad: f64,
    /// Trunnion angle theta, rad.
    pub theta_rad: f64,
    /// Whether the Earth blocks the line of sight.
    pub earth_blocked: bool,
}

/// Whether the segment from `a` to `b` (ECI) passes through the Earth (sphere of the
/// equatorial radius).
pub fn earth_blocks(a: &Vector3<f64>, b: &Vector3<f64>) -> bool {
    let d = b - a;
    let dd = d.norm_squared();
    if dd <= 0.0 {
        return a.norm() < R_EARTH;
    }
    let s = (-a.dot(&d) / dd).clamp(0.0, 1.0);
    (a + d * s).norm() < R_EARTH
}

/// The true geometry of `target` (centre of mass) seen by the radar of `spec` on `chaser`
/// (centre of mass at `chaser_com_body_m`). `None` when the two points coincide.
pub fn radar_truth(
    spec: &RadarSpec,
    chaser: &RigidState,
    chaser_com_body_m: &Vector3<f64>,
    target: &RigidState,
) -> Option<RadarTruth> {
    let (r_a, v_a) = body_point_eci(chaser, chaser_com_body_m, &spec.mount.position_body_m);
    let rel = target.r_eci - r_a;
    let range = rel.norm();
    if !(range.is_finite() && range > 0.0) {
        return None;
    }
    let u_eci = rel / range;
    let u_m = spec.mount.q_body_to_sensor * (chaser.q_eci_to_body * u_eci);
    let (beta, theta) = RadarMeasurement::angles_of(&u_m)?;
    Some(RadarTruth {
        range_m: range,
        range_rate_mps: u_eci.dot(&(target.v_eci - v_a)),
        beta_rad: beta,
        theta_rad: theta,
        earth_blocked: earth_blocks(&r_a, &target.r_eci),
    })
}

/// A rendezvous radar with its per-run biases.
#[derive(Debug, Clone)]
pub struct Radar {
    spec: RadarSpec,
    rng: ChaCha8Rng,
    /// Per-run biases: range m, range rate m/s, beta rad, theta rad.
    bias: [f64; 4],
}

impl Radar {
    /// The radar of `spec`; draws its biases (range, range rate, beta, theta) from its own
    /// stream `rng` (`stream_name(vehicle, "radar")`).
    pub fn new(spec: &RadarSpec, mut rng: ChaCha8Rng) -> Radar {
        let bias = [
            normal(&mut rng, spec.range_bias_sigma_m),
            normal(&mut rng, spec.range_rate_bias_sigma_mps),
            normal(&mut rng, spec.angle_bias_sigma_rad),
            normal(&mut rng, spec.angle_bias_sigma_rad),
        ];
        Radar {
            spec: *spec,
            rng,
            bias,
        }
    }

    /// The per-run biases drawn (range m, range rate m/s, beta rad, theta rad).
    pub fn biases(&self) -> [f64; 4] {
        self.bias
    }

    /// The specification.
    pub fn spec(&self) -> &RadarSpec {
        &self.spec
    }

    /// One radar frame at `t_s`. Draws four standard normals (range, range rate, beta,
    /// theta) every call.
    pub fn sample(
        &mut self,
        t_s: f64,
        chaser: &RigidState,
        chaser_com_body_m: &Vector3<f64>,
        target: &RigidState,
    ) -> RadarMeasurement {
        let n: [f64; 4] = std::array::from_fn(|_| normal(&mut self.rng, 1.0));
        let nothing = |status| RadarMeasurement {
            t_s,
            range_m: None,
            range_rate_mps: None,
            beta_rad: None,
            theta_rad: None,
            status,
        };
        if !(state_finite(chaser)
            && state_finite(target)
            && chaser_com_body_m.iter().all(|c| c.is_finite()))
        {
            return nothing(SensorStatus::Failed);
        }
        let Some(truth) = radar_truth(&self.spec, chaser, chaser_com_body_m, target) else {
            return nothing(SensorStatus::NoData);
        };
        let s = &self.spec;
        if truth.beta_rad.abs() > s.gimbal_limit_rad
            || truth.theta_rad.abs() > s.gimbal_limit_rad
            || truth.range_m > s.max_range_m
            || truth.range_m < s.min_range_m
        {
            return nothing(SensorStatus::OutOfRange);
        }
        if truth.earth_blocked {
            return nothing(SensorStatus::NoData);
        }
        let range_sigma = s.range_noise_m + s.range_noise_fraction * truth.range_m;
        RadarMeasurement {
            t_s,
            range_m: Some(truth.range_m + self.bias[0] + range_sigma * n[0]),
            range_rate_mps: Some(
                truth.range_rate_mps + self.bias[1] + s.range_rate_noise_mps * n[1],
            ),
            beta_rad: Some(truth.beta_rad + self.bias[2] + s.angle_noise_rad * n[2]),
            theta_rad: Some(truth.theta_rad + self.bias[3] + s.angle_noise_rad * n[3]),
            status: SensorStatus::Valid,
        }
    }
}

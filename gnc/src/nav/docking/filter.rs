//! Docking-navigation filter: the seed's planned "Kalman filtering in place of differencing"
//! (9.10.1, part3 6.6) and the docking law's rate filters (9.10.2, 7.10: "TBD; e.g. an
//! alpha-beta filter") \[RECON\].
//!
//! The f-cycle differencing of 9.10.1 amplifies the solution noise, which grows as the range
//! squared (axially) and the range (in attitude): at long range its rates are useless to the
//! docking law. This filter keeps, in the target docking frame T (treated as inertial, as the
//! law does, 7.5):
//!
//! * the relative attitude M (body to T), propagated with the gyro rate less an estimated
//!   rate of the target frame, and pulled toward each solution's M by a second-order
//!   complementary filter of time constant `attitude_time_constant_s` (critically damped:
//!   proportional gain 2/tau, integral gain 1/tau^2 on the target-rate estimate, so that a
//!   target turning at a steady rate, e.g. one holding an orbit-fixed attitude, leaves no
//!   lag);
//! * the chaser's c.g. position and velocity relative to the target port, T axes: a
//!   constant-velocity Kalman filter driven by the sensed (IMU) velocity change, measured by
//!   each solution (`c = -M (r_S + l)`, `l` the port relative to the c.g., body axes), with
//!   the solution's own covariance (plus the smoothed attitude error times the range) as the
//!   measurement noise, the Coriolis and centrifugal terms of the target frame's estimated
//!   rotation, and an acceleration noise that grows with speed (`accel_per_speed_ps` times
//!   |v|) above a floor (differential gravity is not modelled).
//!
//! The velocity starts at zero with `initial_velocity_sigma_mps`, or from a
//! [`VelocityPrior`] (another onboard estimate: the rendezvous relative filter at the
//! hand-over) when one is set before the first solution.
//!
//! Its output is given back in the law's terms (`r_S`, its body-axes derivative, M), so the
//! law's geometry (`RelativeGeometry::new`) recovers the filtered T-frame velocity exactly.
//! A cycle without a solution propagates only.

use super::DockingSolution;
use crate::GncError;
use crate::error::{check_finite, check_finite_vec};
use nalgebra::{Matrix3, Matrix6, Rotation3, SMatrix, Vector3, Vector6};

const ROUTINE: &str = "nav::docking::filter";

/// Configuration of the docking filter (all values \[ASSUMED\]; the seed has none).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DockingFilterConfig {
    /// Acceleration noise floor, 1 sigma, m/s^2 (unmodelled accelerations at rest).
    pub accel_floor_mps2: f64,
    /// Acceleration noise per unit relative speed, 1/s (about 2n for a target holding an
    /// orbit-fixed attitude: the Coriolis term of the rotating target frame).
    pub accel_per_speed_ps: f64,
    /// Correlation time of the acceleration noise, s (process noise density =
    /// sigma_a^2 * this).
    pub accel_correlation_s: f64,
    /// Time constant of the attitude blend, s.
    pub attitude_time_constant_s: f64,
    /// Floor of the measurement 1-sigma per axis, m.
    pub min_sigma_m: f64,
    /// Initial velocity 1-sigma, m/s (without a [`VelocityPrior`]).
    pub initial_velocity_sigma_mps: f64,
    /// Innovation gate: a solution whose normalised squared position innovation exceeds
    /// this is rejected (chi-square, 3 degrees of freedom; 16.27 is the 0.999 quantile).
    pub innovation_gate: f64,
}

impl Default for DockingFilterConfig {
    fn default() -> Self {
        Self {
            accel_floor_mps2: 2e-5,
            // 2n at a 90 min orbit.
            accel_per_speed_ps: 2.3e-3,
            accel_correlation_s: 60.0,
            attitude_time_constant_s: 10.0,
            min_sigma_m: 1e-3,
            initial_velocity_sigma_mps: 1.0,
            innovation_gate: 16.27,
        }
    }
}

impl DockingFilterConfig {
    /// Check every value (finite; positive, the noise terms not negative).
    ///
    /// # Errors
    /// [`GncError::NavConfig`] naming the first bad field.
    pub fn validate(&self) -> Result<(), GncError> {
        for (name, v, zero_ok) in [
            ("accel_floor_mps2", self.accel_floor_mps2, true),
            ("accel_per_speed_ps", self.accel_per_speed_ps, true),
            ("accel_correlation_s", self.accel_correlation_s, false),
            (
                "attitude_time_constant_s",
                self.attitude_time_constant_s,
                false,
            ),
            ("min_sigma_m", self.min_sigma_m, false),
            (
                "initial_velocity_sigma_mps",
                self.initial_velocity_sigma_mps,
                false,
            ),
            ("innovation_gate", self.innovation_gate, false),
        ] {
            let ok = v.is_finite() && (v > 0.0 || (zero_ok && v == 0.0));
            if !ok {
                return Err(GncError::NavConfig {
                    routine: ROUTINE,
                    name,
                    value: v,
                    reason: "must be finite and positive (noise terms: not negative)",
                });
            }
        }
        Ok(())
    }
}

/// The filter's estimate in the docking law's terms.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DockingEstimate {
    /// Time, s.
    pub t_s: f64,
    /// `r_S`: target port relative to the chaser port, body axes, m.
    pub r_hatch_body_m: Vector3<f64>,
    /// Its derivative seen in body axes, consistent with `omega_body` (so that
    /// `-M (w x r_S + r_S')` is the filtered port velocity in T), m/s.
    pub v_hatch_body_mps: Vector3<f64>,
    /// M: body to T.
    pub m_body_to_target: Matrix3<f64>,
    /// c.g. position relative to the target port, T axes, m.
    pub r_cg_t_m: Vector3<f64>,
    /// c.g. velocity, T axes, m/s.
    pub v_cg_t_mps: Vector3<f64>,
    /// 1-sigma of the c.g. position per T axis, m.
    pub sigma_r_t_m: Vector3<f64>,
    /// 1-sigma of the c.g. velocity per T axis, m/s.
    pub sigma_v_t_mps: Vector3<f64>,
    /// Estimated inertial rate of the target frame, chaser body axes, rad/s (the body rate
    /// at which the chaser holds its attitude relative to the target).
    pub omega_target_body_radps: Vector3<f64>,
    /// 1-sigma of the relative attitude M per axis, rad (the blend's variance).
    pub sigma_attitude_rad: f64,
    /// This cycle's solution passed the innovation gate and was incorporated.
    pub measurement_accepted: bool,
}

impl DockingEstimate {
    /// This estimate as the prior docking navigation resolves ambiguous three-source
    /// solutions with ([`super::DockingNav::update_with_prior`]) \[RECON\]: the predicted
    /// `r_S` and M; the position 1-sigma is the largest per-axis c.g. sigma combined with the
    /// attitude sigma times the range (`r_S = -M^T c - l`: an attitude error turns `c`),
    /// floored at `min_sigma_m`; the attitude 1-sigma is the blend's, floored at
    /// `min_sigma_rad`.
    #[must_use]
    pub fn pose_prior(&self, min_sigma_m: f64, min_sigma_rad: f64) -> super::PosePrior {
        let sig_c = self.sigma_r_t_m.max();
        let sig_a = self.sigma_attitude_rad.max(min_sigma_rad);
        let sig_p = (sig_c * sig_c + (sig_a * self.r_cg_t_m.norm()).powi(2)).sqrt();
        super::PosePrior {
            r_hatch_body_m: self.r_hatch_body_m,
            m_body_to_target: self.m_body_to_target,
            sigma_position_m: sig_p.max(min_sigma_m),
            sigma_attitude_rad: sig_a,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct State {
    t_s: f64,
    x: Vector6<f64>,
    p: Matrix6<f64>,
    m: Matrix3<f64>,
    att_var_rad2: f64,
    t_meas_s: f64,
    /// Rate of the target frame relative to inertial, body axes, rad/s (the gyro bias of
    /// the relative rate).
    b_body: Vector3<f64>,
}

/// A velocity for the filter's first state, from another onboard estimate (the rendezvous
/// relative filter at the hand-over to docking) \[RECON\].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VelocityPrior {
    /// Chaser c.g. velocity relative to the target as seen in the target frame T, resolved
    /// in chaser body axes, m/s (the filter turns it into T axes with the first solution's
    /// relative attitude M).
    pub v_cg_body_mps: Vector3<f64>,
    /// Its 1-sigma per axis, m/s.
    pub sigma_mps: f64,
}

/// The docking filter.
#[derive(Debug, Clone, PartialEq)]
pub struct DockingFilter {
    cfg: DockingFilterConfig,
    s: Option<State>,
    prior: Option<VelocityPrior>,
}

fn orthonormalize(m: &Matrix3<f64>) -> Matrix3<f64> {
    let svd = m.svd(true, true);
    match (svd.u, svd.v_t) {
        (Some(u), Some(vt)) => {
            let r = u * vt;
            if r.determinant() < 0.0 {
                let mut u2 = u;
                u2.column_mut(2).neg_mut();
                u2 * vt
            } else {
                r
            }
        }
        _ => *m,
    }
}

impl DockingFilter {
    /// A filter with no state.
    ///
    /// # Errors
    /// [`GncError::NavConfig`] for a bad configuration.
    pub fn try_new(cfg: DockingFilterConfig) -> Result<Self, GncError> {
        cfg.validate()?;
        Ok(Self {
            cfg,
            s: None,
            prior: None,
        })
    }

    /// Start the velocity from `prior` instead of zero with
    /// [`DockingFilterConfig::initial_velocity_sigma_mps`] when the first solution arrives
    /// (ignored once the filter has a state). At the docking range the solution's own
    /// position noise (its range error grows as the range squared: about 13 m at 300 m for
    /// the seed's layout) would otherwise be read as a velocity of a metre per second for
    /// the first tens of seconds, and the law would fly it \[RECON\].
    ///
    /// # Errors
    /// [`GncError::NonFiniteInput`] for a NaN velocity; [`GncError::NavConfig`] for a
    /// sigma that is not finite and positive.
    pub fn set_velocity_prior(&mut self, prior: VelocityPrior) -> Result<(), GncError> {
        check_finite_vec(ROUTINE, "v_cg_body_mps", &prior.v_cg_body_mps)?;
        if !(prior.sigma_mps.is_finite() && prior.sigma_mps > 0.0) {
            return Err(GncError::NavConfig {
                routine: ROUTINE,
                name: "velocity prior sigma_mps",
                value: prior.sigma_mps,
                reason: "must be finite and positive",
            });
        }
        self.prior = Some(prior);
        Ok(())
    }

    /// The configuration.
    #[must_use]
    pub fn config(&self) -> &DockingFilterConfig {
        &self.cfg
    }

    /// Whether the filter has been initialised by a solution.
    #[must_use]
    pub fn initialized(&self) -> bool {
        self.s.is_some()
    }

    /// One cycle at `t_s`: propagate with the gyro rate `omega_body_radps` (body relative
    /// to T) and the sensed c.g. velocity change `dv_body_mps` since the last cycle (body
    /// axes), then incorporate `solution` if there is one. `lever_body_m` = chaser port
    /// minus c.g., body axes. Returns the estimate, or `None` before the first solution.
    ///
    /// # Errors
    /// [`GncError::NonFiniteInput`] for a NaN input; [`GncError::InvalidInput`] when time
    /// goes backwards. The state is unchanged by a rejected input.
    pub fn step(
        &mut self,
        t_s: f64,
        omega_body_radps: &Vector3<f64>,
        dv_body_mps: &Vector3<f64>,
        lever_body_m: &Vector3<f64>,
        solution: Option<&DockingSolution>,
    ) -> Result<Option<DockingEstimate>, GncError> {
        check_finite(ROUTINE, &[("t_s", t_s)])?;
        check_finite_vec(ROUTINE, "omega_body_radps", omega_body_radps)?;
        check_finite_vec(ROUTINE, "dv_body_mps", dv_body_mps)?;
        check_finite_vec(ROUTINE, "lever_body_m", lever_body_m)?;
        let cfg = self.cfg;
        let mut s = match self.s {
            Some(s) => Self::propagate(&cfg, s, t_s, omega_body_radps, dv_body_mps)?,
            None => {
                let Some(sol) = solution else {
                    return Ok(None);
                };
                let m = orthonormalize(&sol.m_body_to_target);
                let c = -(m * (sol.r_hatch_body_m + lever_body_m));
                let mut p = Matrix6::zeros();
                let var0 = sol.r_hatch_body_m.norm_squared() * 1e-2 + cfg.min_sigma_m.powi(2);
                p.fixed_view_mut::<3, 3>(0, 0).fill_diagonal(var0);
                // The prior's velocity in T; its sigma widened by the first solution's
                // attitude uncertainty (0.1 rad, as `att_var_rad2` below) times its speed.
                let (v0, sig_v) =
                    self.prior
                        .map_or((Vector3::zeros(), cfg.initial_velocity_sigma_mps), |pr| {
                            let v = m * pr.v_cg_body_mps;
                            (v, pr.sigma_mps.hypot(0.1 * v.norm()))
                        });
                p.fixed_view_mut::<3, 3>(3, 3).fill_diagonal(sig_v.powi(2));
                State {
                    t_s,
                    x: Vector6::new(c.x, c.y, c.z, v0.x, v0.y, v0.z),
                    p,
                    m,
                    att_var_rad2: 1e-2,
                    t_meas_s: t_s,
                    b_body: Vector3::zeros(),
                }
            }
        };
        let mut accepted = false;
        if let Some(sol) = solution {
            check_finite_vec(ROUTINE, "r_hatch_body_m", &sol.r_hatch_body_m)?;
            if !sol.m_body_to_target.iter().all(|x| x.is_finite()) {
                return Err(GncError::NonFiniteInput {
                    routine: ROUTINE,
                    name: "m_body_to_target",
                });
            }
            // Gate on the position innovation (before anything of the solution is used).
            let m_meas = orthonormalize(&sol.m_body_to_target);
            let z = -(m_meas * (sol.r_hatch_body_m + lever_body_m));
            let range2 = sol.r_hatch_body_m.norm_squared();
            let pos_body = sol
                .covariance_pose
                .map_or(Matrix3::from_diagonal_element(1e-2 * range2), |c| {
                    c.fixed_view::<3, 3>(0, 0).into_owned()
                });
            let meas_var = |m: &Matrix3<f64>, att_var: f64| {
                m * pos_body * m.transpose()
                    + Matrix3::from_diagonal_element(att_var * range2 + cfg.min_sigma_m.powi(2))
            };
            let att_meas = sol
                .covariance_pose
                .map_or(1e-4, |c| c.fixed_view::<3, 3>(3, 3).trace() / 3.0);
            let y0 = z - s.x.fixed_rows::<3>(0);
            let s0 = s.p.fixed_view::<3, 3>(0, 0) + meas_var(&s.m, s.att_var_rad2 + att_meas);
            let d2 = s0
                .try_inverse()
                .map_or(f64::INFINITY, |si| (y0.transpose() * si * y0)[0]);
            accepted = d2.is_finite() && d2 <= cfg.innovation_gate;
            if !accepted {
                self.s = Some(s);
                return Ok(Some(Self::estimate(&s, omega_body_radps, lever_body_m)));
            }
            // Attitude blend.
            let tau = cfg.attitude_time_constant_s;
            let dt_m = t_s - s.t_meas_s;
            let k = (2.0 * dt_m / tau).clamp(0.0, 1.0);
            s.t_meas_s = t_s;
            let m_meas = orthonormalize(&sol.m_body_to_target);
            let d = Rotation3::from_matrix_unchecked(s.m.transpose() * m_meas).scaled_axis();
            s.m = orthonormalize(&(s.m * Rotation3::new(d * k).into_inner()));
            // M_meas = M exp(d): the relative rate was larger than w - b by d / tau.
            s.b_body -= d * (dt_m / (tau * tau));
            s.att_var_rad2 = (1.0 - k).powi(2) * s.att_var_rad2 + k * k * att_meas;
            // Position update in T.
            let z = -(s.m * (sol.r_hatch_body_m + lever_body_m));
            let rm = meas_var(&s.m, s.att_var_rad2);
            let h: SMatrix<f64, 3, 6> = SMatrix::<f64, 3, 6>::identity();
            let y = z - h * s.x;
            let sm = h * s.p * h.transpose() + rm;
            if let Some(si) = sm.try_inverse() {
                let kk = s.p * h.transpose() * si;
                s.x += kk * y;
                let ikh = Matrix6::identity() - kk * h;
                s.p = ikh * s.p * ikh.transpose() + kk * rm * kk.transpose();
            }
        }
        self.s = Some(s);
        let mut e = Self::estimate(&s, omega_body_radps, lever_body_m);
        e.measurement_accepted = accepted;
        Ok(Some(e))
    }

    /// Propagate `s` to `t_s` with the gyro rate and the sensed velocity change (no
    /// measurement).
    fn propagate(
        cfg: &DockingFilterConfig,
        s: State,
        t_s: f64,
        omega_body_radps: &Vector3<f64>,
        dv_body_mps: &Vector3<f64>,
    ) -> Result<State, GncError> {
        let dt = t_s - s.t_s;
        if dt < 0.0 {
            return Err(GncError::InvalidInput {
                routine: ROUTINE,
                name: "t_s",
                value: t_s,
                reason: "time went backwards",
            });
        }
        let mut s = s;
        // Attitude: the body turns by (w - b) dt relative to T.
        let m = s.m * Rotation3::new((omega_body_radps - s.b_body) * dt).into_inner();
        // c.g.: the sensed velocity change (taken at mid-cycle) and the apparent
        // accelerations of the rotating target frame (rate W = M b in T).
        let dv_t = s.m * dv_body_mps;
        let w_t = s.m * s.b_body;
        let v0 = s.x.fixed_rows::<3>(3).into_owned();
        let r0 = s.x.fixed_rows::<3>(0).into_owned();
        let a_app = -2.0 * w_t.cross(&v0) - w_t.cross(&w_t.cross(&r0));
        let r = r0 + (v0 + 0.5 * dv_t) * dt + 0.5 * a_app * dt * dt;
        let v = v0 + dv_t + a_app * dt;
        let sig_a = cfg.accel_floor_mps2 + cfg.accel_per_speed_ps * v.norm();
        let q = sig_a * sig_a * cfg.accel_correlation_s;
        let mut f = Matrix6::identity();
        f.fixed_view_mut::<3, 3>(0, 3).fill_diagonal(dt);
        let mut qm = Matrix6::zeros();
        qm.fixed_view_mut::<3, 3>(0, 0)
            .fill_diagonal(q * dt.powi(3) / 3.0);
        qm.fixed_view_mut::<3, 3>(0, 3)
            .fill_diagonal(q * dt * dt / 2.0);
        qm.fixed_view_mut::<3, 3>(3, 0)
            .fill_diagonal(q * dt * dt / 2.0);
        qm.fixed_view_mut::<3, 3>(3, 3).fill_diagonal(q * dt);
        s.p = f * s.p * f.transpose() + qm;
        s.x = Vector6::new(r.x, r.y, r.z, v.x, v.y, v.z);
        s.m = orthonormalize(&m);
        s.t_s = t_s;
        Ok(s)
    }

    /// The estimate predicted to `t_s` (gyro rate, sensed velocity change since the last
    /// cycle and lever as for [`Self::step`]) without changing the filter: what docking
    /// navigation is given to choose among ambiguous three-source solutions
    /// ([`super::DockingNav::update_with_prior`], [`DockingEstimate::pose_prior`]).
    /// `None` before the first solution.
    ///
    /// # Errors
    /// As [`Self::step`] (non-finite input, time going backwards).
    pub fn predict(
        &self,
        t_s: f64,
        omega_body_radps: &Vector3<f64>,
        dv_body_mps: &Vector3<f64>,
        lever_body_m: &Vector3<f64>,
    ) -> Result<Option<DockingEstimate>, GncError> {
        check_finite(ROUTINE, &[("t_s", t_s)])?;
        check_finite_vec(ROUTINE, "omega_body_radps", omega_body_radps)?;
        check_finite_vec(ROUTINE, "dv_body_mps", dv_body_mps)?;
        check_finite_vec(ROUTINE, "lever_body_m", lever_body_m)?;
        let Some(s) = self.s else {
            return Ok(None);
        };
        let s = Self::propagate(&self.cfg, s, t_s, omega_body_radps, dv_body_mps)?;
        Ok(Some(Self::estimate(&s, omega_body_radps, lever_body_m)))
    }

    fn estimate(s: &State, w: &Vector3<f64>, lever: &Vector3<f64>) -> DockingEstimate {
        let c = s.x.fixed_rows::<3>(0).into_owned();
        let v = s.x.fixed_rows::<3>(3).into_owned();
        let m = s.m;
        // Port in T: c + M l; its velocity v + M (w x l).
        let v_port = v + m * w.cross(lever);
        let r_s = -(m.transpose() * c) - lever;
        // -M (w x r_S + r_S') = v_port  =>  r_S' = -M^T v_port - w x r_S.
        let v_s = -(m.transpose() * v_port) - w.cross(&r_s);
        DockingEstimate {
            t_s: s.t_s,
            r_hatch_body_m: r_s,
            v_hatch_body_mps: v_s,
            m_body_to_target: m,
            r_cg_t_m: c,
            v_cg_t_mps: v,
            sigma_r_t_m: Vector3::from_fn(|i, _| s.p[(i, i)].sqrt()),
            sigma_v_t_mps: Vector3::from_fn(|i, _| s.p[(i + 3, i + 3)].sqrt()),
            omega_target_body_radps: s.b_body,
            sigma_attitude_rad: s.att_var_rad2.max(0.0).sqrt(),
            measurement_accepted: false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SplitMix64;

    fn solution(t: f64, r_s: Vector3<f64>, m: Matrix3<f64>, sigma: f64) -> DockingSolution {
        let mut c = SMatrix::<f64, 6, 6>::zeros();
        c.fixed_view_mut::<3, 3>(0, 0).fill_diagonal(sigma * sigma);
        c.fixed_view_mut::<3, 3>(3, 3).fill_diagonal(1e-6);
        DockingSolution {
            t_s: t,
            r_hatch_body_m: r_s,
            v_hatch_body_mps: None,
            m_body_to_target: m,
            q_body_to_target: nalgebra::UnitQuaternion::from_matrix(&m),
            gamma_rad: Vector3::zeros(),
            gamma_dot_radps: None,
            ranges_m: [0.0; 4],
            r_source1_body_m: r_s,
            cone_angle_rad: 0.0,
            identification: [0, 1, 2, 3],
            residual_rms_rad: 0.0,
            covariance_pose: Some(c),
            ambiguous: false,
        }
    }

    #[test]
    fn val_docking_filter_recovers_a_constant_closing_rate_from_noisy_positions() {
        let mut f = DockingFilter::try_new(DockingFilterConfig::default()).unwrap();
        let mut g = SplitMix64::new(5);
        let lever = Vector3::new(0.0, 0.0, -3.0);
        let m = Matrix3::identity();
        let v_true = Vector3::new(0.05, 0.0, -0.01);
        let sigma = 0.5;
        let mut last = None;
        for k in 0..1500 {
            let t = 0.2 * f64::from(k);
            let c = Vector3::new(-100.0, 2.0, 1.0) + v_true * t;
            let r_s = -(m.transpose() * c) - lever;
            let noisy = r_s + Vector3::new(g.normal(), g.normal(), g.normal()) * sigma;
            let sol = solution(t, noisy, m, sigma);
            last = f
                .step(t, &Vector3::zeros(), &Vector3::zeros(), &lever, Some(&sol))
                .unwrap();
        }
        let e = last.unwrap();
        let dv = (e.v_cg_t_mps - v_true).norm();
        println!(
            "docking filter: velocity error {dv:.4} m/s, sigma {:?}",
            e.sigma_v_t_mps
        );
        assert!(dv < 0.01, "{dv}");
    }

    /// At 300 m the solution's axial noise is metres: started from rest with 1 m/s, the
    /// filter reads it as a velocity of tens of cm/s within seconds; started from the
    /// hand-over's velocity (the rendezvous filter's, a few cm/s sigma) it stays there.
    #[test]
    fn regress_velocity_prior_keeps_the_far_start_from_reading_noise_as_speed() {
        let lever = Vector3::new(0.0, 0.0, -3.0);
        // Body to T: a 90 deg turn about z, so that the prior is rotated by M.
        let m =
            *Rotation3::from_axis_angle(&Vector3::z_axis(), std::f64::consts::FRAC_PI_2).matrix();
        let v_true_t = Vector3::new(0.02, 0.0, 0.0);
        let run = |prior: Option<VelocityPrior>| {
            let mut f = DockingFilter::try_new(DockingFilterConfig::default()).unwrap();
            if let Some(p) = prior {
                f.set_velocity_prior(p).unwrap();
            }
            let mut g = SplitMix64::new(9);
            let mut worst: f64 = 0.0;
            let mut first = None;
            for k in 0..100 {
                let t = 0.2 * f64::from(k);
                let c = Vector3::new(-300.0, 5.0, 3.0) + v_true_t * t;
                let r_s = -(m.transpose() * c) - lever;
                let noisy = r_s + Vector3::new(g.normal(), g.normal(), g.normal() * 4.0) * 3.0;
                let e = f
                    .step(
                        t,
                        &Vector3::zeros(),
                        &Vector3::zeros(),
                        &lever,
                        Some(&solution(t, noisy, m, 12.0)),
                    )
                    .unwrap()
                    .unwrap();
                first.get_or_insert(e.v_cg_t_mps);
                worst = worst.max((e.v_cg_t_mps - v_true_t).norm());
            }
            (first.unwrap(), worst)
        };
        let (_, worst_rest) = run(None);
        // The prior in body axes: v_t = M v_body.
        let v_body = m.transpose() * v_true_t;
        let (first, worst_prior) = run(Some(VelocityPrior {
            v_cg_body_mps: v_body,
            sigma_mps: 0.01,
        }));
        assert!((first - v_true_t).norm() < 0.01, "{first:?}");
        assert!(worst_prior < 0.05, "{worst_prior}");
        assert!(
            worst_rest > 4.0 * worst_prior,
            "{worst_rest} vs {worst_prior}"
        );
    }

    #[test]
    fn velocity_prior_rejects_nan_and_bad_sigma() {
        let mut f = DockingFilter::try_new(DockingFilterConfig::default()).unwrap();
        let bad = |v: Vector3<f64>, s: f64| VelocityPrior {
            v_cg_body_mps: v,
            sigma_mps: s,
        };
        assert!(
            f.set_velocity_prior(bad(Vector3::new(f64::NAN, 0.0, 0.0), 0.1))
                .is_err()
        );
        assert!(f.set_velocity_prior(bad(Vector3::zeros(), 0.0)).is_err());
        assert!(
            f.set_velocity_prior(bad(Vector3::zeros(), f64::INFINITY))
                .is_err()
        );
        assert!(f.set_velocity_prior(bad(Vector3::zeros(), 0.02)).is_ok());
    }

    #[test]
    fn predict_is_the_propagation_and_leaves_the_filter_unchanged() {
        let mut f = DockingFilter::try_new(DockingFilterConfig::default()).unwrap();
        let z = Vector3::zeros();
        let lever = Vector3::new(0.0, 0.0, -3.0);
        assert!(f.predict(1.0, &z, &z, &lever).unwrap().is_none());
        let sol = solution(1.0, Vector3::new(0.5, 0.2, 30.0), Matrix3::identity(), 0.1);
        f.step(1.0, &z, &z, &lever, Some(&sol)).unwrap();
        let w = Vector3::new(0.0, 1e-3, 0.0);
        let dv = Vector3::new(1e-3, 0.0, 0.0);
        let before = f.clone();
        let p = f.predict(1.2, &w, &dv, &lever).unwrap().unwrap();
        assert_eq!(f, before);
        let s = f.step(1.2, &w, &dv, &lever, None).unwrap().unwrap();
        assert_eq!(p, s);
        let prior = p.pose_prior(1e-3, 1e-4);
        assert_eq!(prior.r_hatch_body_m, p.r_hatch_body_m);
        assert!(prior.sigma_position_m >= p.sigma_r_t_m.max());
        assert!(prior.sigma_attitude_rad >= 1e-4);
    }

    #[test]
    fn docking_filter_rejects_nan_and_backwards_time() {
        let mut f = DockingFilter::try_new(DockingFilterConfig::default()).unwrap();
        let z = Vector3::zeros();
        let sol = solution(1.0, Vector3::new(0.0, 0.0, 30.0), Matrix3::identity(), 0.1);
        assert!(f.step(1.0, &z, &z, &z, Some(&sol)).unwrap().is_some());
        assert!(f.step(0.5, &z, &z, &z, None).is_err());
        assert!(
            f.step(2.0, &Vector3::new(f64::NAN, 0.0, 0.0), &z, &z, None)
                .is_err()
        );
        let bad = DockingFilterConfig {
            attitude_time_constant_s: -1.0,
            ..DockingFilterConfig::default()
        };
        assert!(DockingFilter::try_new(bad).is_err());
    }
}

//! The relative-navigation filter (9.8.2 Measurement Incorporation Routine and sequence at
//! each t_m, part3 digest 3.1, 3.3).

use super::air::AirOutput;
use super::config::{RelativeNavConfig, Vehicle};
use super::geometry::{RadarPrediction, radar_prediction, wrap_pi};
use super::reinit::RelWReinitState;
use super::{BIAS0, REL_N, RelState, RelW};
use crate::GncError;
use crate::io::{RadarMeasurement, RadarMount};
use crate::nav::counters::{MarkCounters, MarkOutcome};
use crate::nav::error::RejectReason;
use crate::nav::linalg::skew;
use crate::nav::orbit::filter::check_value;
use crate::nav::potter::{passes_residual_test, potter_update};
use crate::precision::precision_extrapolate_w;
use nalgebra::{Matrix3, Matrix6, SMatrix, SVector, UnitQuaternion, Vector3, Vector4};
use std::f64::consts::FRAC_PI_2;

const ROUTINE: &str = "relative_nav";
const T_SAME_S: f64 = 1e-6;
/// Below this cos(theta) the beta partial (1 / R_xz) is singular: angle marks rejected.
const COS_THETA_MIN: f64 = 1e-3;

/// An inertial state (ECI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VehicleState {
    /// Position, ECI, m.
    pub r_eci_m: Vector3<f64>,
    /// Velocity, ECI, m/s.
    pub v_eci_mps: Vector3<f64>,
}

/// The relative-navigation estimate (for guidance, targeting and telemetry).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RelativeEstimate {
    /// Time of the estimate, s.
    pub t_s: f64,
    /// Position of the primary (chaser) relative to the target, in the target's LVLH frame
    /// (x radial, y along-track, z orbit normal; `sim::frames` convention), m.
    pub r_rel_lvlh_m: Vector3<f64>,
    /// Velocity of the primary relative to the target as seen in the rotating target LVLH
    /// frame (two-body frame rate h/r^2), m/s.
    pub v_rel_lvlh_mps: Vector3<f64>,
    /// r_P - r_T, ECI, m.
    pub r_rel_eci_m: Vector3<f64>,
    /// v_P - v_T, ECI, m/s.
    pub v_rel_eci_mps: Vector3<f64>,
    /// Covariance of (r_rel_lvlh, v_rel_lvlh) (the LVLH frame's own sensitivity to the
    /// target's inertial error neglected).
    pub covariance_rel_lvlh: Matrix6<f64>,
    /// Covariance of (r_rel_eci, v_rel_eci), exact for the linearised filter.
    pub covariance_rel_eci: Matrix6<f64>,
    /// 1-sigma of r_rel_lvlh per axis, m.
    pub sigma_r_rel_lvlh_m: Vector3<f64>,
    /// 1-sigma of v_rel_lvlh per axis, m/s.
    pub sigma_v_rel_lvlh_mps: Vector3<f64>,
    /// Estimated primary inertial state.
    pub primary: VehicleState,
    /// Estimated target inertial state.
    pub target: VehicleState,
    /// Bias states (slots 12..16: range m, range rate m/s, beta rad, theta rad; or three
    /// misalignment angles rad and 0).
    pub biases: Vector4<f64>,
}

/// Outcome of one radar frame; `None` for a component that the configuration does not
/// incorporate (`use_range`, `use_range_rate`, `use_angles`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RadarOutcome {
    /// Range.
    pub range: Option<MarkOutcome>,
    /// Range rate.
    pub range_rate: Option<MarkOutcome>,
    /// Shaft angle beta.
    pub beta: Option<MarkOutcome>,
    /// Trunnion angle theta.
    pub theta: Option<MarkOutcome>,
}

impl RadarOutcome {
    /// Number of accepted components.
    #[must_use]
    pub fn accepted(&self) -> usize {
        [self.range, self.range_rate, self.beta, self.theta]
            .iter()
            .filter(|o| o.is_some_and(|o| o.is_accepted()))
            .count()
    }
}

/// 9.8.2 relative-state filter.
#[derive(Debug, Clone)]
pub struct RelativeNav {
    /// Configuration.
    pub config: RelativeNavConfig,
    t_s: f64,
    x: RelState,
    w: RelW,
    active: [bool; REL_N],
    /// Accepted / rejected scalar marks.
    pub counters: MarkCounters,
    /// Automatic W-reinitialisation flags (9.8.2 sec. 2.2).
    pub reinit: RelWReinitState,
}

impl RelativeNav {
    /// A filter at `t_s` from the two inertial states with W = W_I (`config.initial`).
    ///
    /// # Errors
    /// [`GncError::NonFiniteInput`] for non-finite states.
    pub fn new(
        config: RelativeNavConfig,
        t_s: f64,
        primary: VehicleState,
        target: VehicleState,
    ) -> Result<Self, GncError> {
        let mut x = RelState::zeros();
        x.fixed_rows_mut::<3>(0).copy_from(&primary.r_eci_m);
        x.fixed_rows_mut::<3>(3).copy_from(&primary.v_eci_mps);
        x.fixed_rows_mut::<3>(6).copy_from(&target.r_eci_m);
        x.fixed_rows_mut::<3>(9).copy_from(&target.v_eci_mps);
        let w = config.initial.w(&config.option);
        Self::with_w(config, t_s, x, w)
    }

    /// A filter from an explicit state and W (rows of slots the option does not estimate
    /// are zeroed).
    ///
    /// # Errors
    /// [`GncError::NonFiniteInput`].
    pub fn with_w(
        config: RelativeNavConfig,
        t_s: f64,
        x: RelState,
        mut w: RelW,
    ) -> Result<Self, GncError> {
        if !t_s.is_finite() || !x.iter().all(|c| c.is_finite()) || !w.iter().all(|c| c.is_finite())
        {
            return Err(GncError::NonFiniteInput {
                routine: ROUTINE,
                name: "initial state or W",
            });
        }
        let active = config.option.active();
        for (i, &on) in active.iter().enumerate() {
            if !on {
                w.row_mut(i).fill(0.0);
            }
        }
        Ok(Self {
            config,
            t_s,
            x,
            w,
            active,
            counters: MarkCounters::default(),
            reinit: RelWReinitState::new(t_s),
        })
    }

    /// A filter initialised by the Automatic Initialization Routine (9.8.2 sec. 2.3).
    ///
    /// # Errors
    /// As [`RelativeNav::with_w`].
    pub fn from_air(config: RelativeNavConfig, air: &AirOutput) -> Result<Self, GncError> {
        Self::with_w(config, air.t_s, air.x, air.w)
    }

    /// Filter time, s.
    #[must_use]
    pub fn t_s(&self) -> f64 {
        self.t_s
    }
    /// The 16-slot state.
    #[must_use]
    pub fn x(&self) -> RelState {
        self.x
    }
    /// W (E = W W^T).
    #[must_use]
    pub fn w(&self) -> RelW {
        self.w
    }

    /// One vehicle's estimated inertial state.
    #[must_use]
    pub fn vehicle(&self, v: Vehicle) -> VehicleState {
        let k = match v {
            Vehicle::Primary => 0,
            Vehicle::Target => 6,
        };
        VehicleState {
            r_eci_m: self.x.fixed_rows::<3>(k).into_owned(),
            v_eci_mps: self.x.fixed_rows::<3>(k + 3).into_owned(),
        }
    }

    /// Replace one vehicle's inertial state (after a burn navigated by
    /// [`crate::nav::powered::PoweredNav`]; W is kept: call
    /// [`RelativeNav::maneuver_completed`] too).
    pub fn set_vehicle(&mut self, v: Vehicle, s: VehicleState) {
        let k = match v {
            Vehicle::Primary => 0,
            Vehicle::Target => 6,
        };
        self.x.fixed_rows_mut::<3>(k).copy_from(&s.r_eci_m);
        self.x.fixed_rows_mut::<3>(k + 3).copy_from(&s.v_eci_mps);
    }

    /// Add an impulsive delta-v to one vehicle's velocity and, optionally, its execution
    /// error (1-sigma per axis, m/s) to that vehicle's velocity uncertainty (the W rows
    /// gain three columns' worth of variance, folded in by re-factorising).
    pub fn apply_delta_v(&mut self, v: Vehicle, dv_eci_mps: Vector3<f64>, sigma_mps: f64) {
        let k = match v {
            Vehicle::Primary => 3,
            Vehicle::Target => 9,
        };
        let dv = self.x.fixed_rows::<3>(k) + dv_eci_mps;
        self.x.fixed_rows_mut::<3>(k).copy_from(&dv);
        if sigma_mps > 0.0 && self.active[k] {
            let mut p = self.w * self.w.transpose();
            for i in k..k + 3 {
                p[(i, i)] += sigma_mps * sigma_mps;
            }
            self.w = crate::nav::linalg::psd_cholesky(&p, 1e-300);
        }
    }

    /// Tell the reinitialisation logic that a maneuver completed at `t_s` (MANEUVER = 1;
    /// `was_tpi` sets TPIMAN).
    pub fn maneuver_completed(&mut self, t_s: f64, was_tpi: bool) {
        self.reinit.maneuver_completed(t_s, was_tpi);
    }

    /// The orbiter's own maneuvers since the filter's last cycle have ended: the sum of
    /// their execution-error variances (each [`super::config::ManeuverError::sigma_mps`]
    /// squared, m^2/s^2 per axis) is added to the primary's velocity uncertainty (the state
    /// is the navigated one: nothing to add).
    pub fn maneuvers_executed(&mut self, variance_mps2: f64) {
        if variance_mps2.is_finite() && variance_mps2 > 0.0 {
            self.apply_delta_v(Vehicle::Primary, Vector3::zeros(), variance_mps2.sqrt());
        }
    }

    /// Set MANTM, the time of the next maneuver's final targeting computation (`None`: none
    /// planned).
    pub fn set_next_maneuver_time(&mut self, mantm_s: Option<f64>) {
        self.reinit.mantm_s = mantm_s;
    }

    /// Set W to the pre-loaded W_F now (RENDWFLAG = 1).
    pub fn reinitialize_w(&mut self) {
        self.w = self.config.reinit_w.w(&self.config.option);
    }

    /// Extrapolate both inertial states and W to `t_s` (9.6.1.2 two-vehicle form: the
    /// primary's rows with G_P, the target's with G_T, bias rows constant).
    ///
    /// # Errors
    /// [`GncError::TimeReversal`]; kernel failures.
    pub fn propagate_to(&mut self, t_s: f64) -> Result<(), GncError> {
        if !t_s.is_finite() {
            return Err(GncError::NonFiniteInput {
                routine: ROUTINE,
                name: "t_s",
            });
        }
        if t_s < self.t_s - T_SAME_S {
            return Err(GncError::TimeReversal {
                routine: ROUTINE,
                t_s,
                t_filter_s: self.t_s,
            });
        }
        if t_s - self.t_s <= T_SAME_S {
            return Ok(());
        }
        for k in [0usize, 6] {
            let out = precision_extrapolate_w(
                self.config.mu,
                &self.config.gravity,
                &self.config.precision,
                self.x.fixed_rows::<3>(k).into_owned(),
                self.x.fixed_rows::<3>(k + 3).into_owned(),
                self.t_s,
                t_s,
                &mut self.w,
                k,
            )
            .map_err(|e| GncError::nav_kernel(ROUTINE, e))?;
            self.x.fixed_rows_mut::<3>(k).copy_from(&out.r_eci);
            self.x.fixed_rows_mut::<3>(k + 3).copy_from(&out.v_eci);
        }
        self.t_s = t_s;
        Ok(())
    }

    /// The estimate, with the relative state in the target's LVLH frame.
    #[must_use]
    pub fn estimate(&self) -> RelativeEstimate {
        let p = self.vehicle(Vehicle::Primary);
        let t = self.vehicle(Vehicle::Target);
        let (c, omega) = lvlh(&t.r_eci_m, &t.v_eci_mps);
        let ct = c.transpose();
        let dr = p.r_eci_m - t.r_eci_m;
        let dv = p.v_eci_mps - t.v_eci_mps;
        let r_rel = ct * dr;
        let v_rel = ct * (dv - omega.cross(&dr));
        // J = d(r_rel, v_rel)/d(x): the frame's own sensitivity (|dr|/|r| small) neglected.
        let mut j = SMatrix::<f64, 6, REL_N>::zeros();
        let cw = ct * skew(&omega);
        j.fixed_view_mut::<3, 3>(0, 0).copy_from(&ct);
        j.fixed_view_mut::<3, 3>(0, 6).copy_from(&-ct);
        j.fixed_view_mut::<3, 3>(3, 0).copy_from(&-cw);
        j.fixed_view_mut::<3, 3>(3, 3).copy_from(&ct);
        j.fixed_view_mut::<3, 3>(3, 6).copy_from(&cw);
        j.fixed_view_mut::<3, 3>(3, 9).copy_from(&-ct);
        let jw = j * self.w;
        let cov = jw * jw.transpose();
        let dw = self.w.fixed_rows::<6>(0) - self.w.fixed_rows::<6>(6);
        let cov_eci = dw * dw.transpose();
        let d = cov.diagonal().map(|v| v.max(0.0).sqrt());
        RelativeEstimate {
            t_s: self.t_s,
            r_rel_lvlh_m: r_rel,
            v_rel_lvlh_mps: v_rel,
            r_rel_eci_m: dr,
            v_rel_eci_mps: dv,
            covariance_rel_lvlh: cov,
            covariance_rel_eci: cov_eci,
            sigma_r_rel_lvlh_m: d.fixed_rows::<3>(0).into_owned(),
            sigma_v_rel_lvlh_mps: d.fixed_rows::<3>(3).into_owned(),
            primary: p,
            target: t,
            biases: self.x.fixed_rows::<4>(BIAS0).into_owned(),
        }
    }

    fn reject(&mut self, r: RejectReason) -> Option<MarkOutcome> {
        self.counters.record_reject(r);
        Some(MarkOutcome::Rejected(r))
    }

    fn scalar(&mut self, b: &SVector<f64, REL_N>, residual: f64, var: f64) -> MarkOutcome {
        let out = if !residual.is_finite()
            || !b.iter().all(|c| c.is_finite())
            || var.is_nan()
            || var <= 0.0
        {
            MarkOutcome::Rejected(RejectReason::Geometry)
        } else if !passes_residual_test(&self.w, b, residual, var, self.config.k_sigma_edit) {
            MarkOutcome::Rejected(RejectReason::ResidualTest)
        } else {
            MarkOutcome::Accepted(potter_update(&mut self.x, &mut self.w, b, residual, var))
        };
        self.counters.record(&out);
        out
    }

    fn predict(
        &self,
        q_eci_to_radar: &UnitQuaternion<f64>,
        antenna_eci: &Vector3<f64>,
    ) -> RadarPrediction {
        radar_prediction(
            &self.x,
            q_eci_to_radar,
            antenna_eci,
            self.config.option.biases,
        )
    }

    /// Incorporate one radar frame (9.8.2 sequence at t_m: extrapolate to t_m, W
    /// reinitialisation decision, then beta, theta, range, range rate processed
    /// sequentially, each with Q_EST and b recomputed from the updated state).
    ///
    /// `q_eci_to_body` is the navigated attitude at the measurement time. Invalid frames,
    /// missing, non-finite or out-of-range values, stale time tags, degenerate geometry and
    /// residual-test failures are rejected and counted, never incorporated.
    pub fn incorporate_radar(
        &mut self,
        m: &RadarMeasurement,
        mount: &RadarMount,
        q_eci_to_body: &UnitQuaternion<f64>,
    ) -> RadarOutcome {
        let cfg = self.config;
        let mut out = RadarOutcome {
            range: None,
            range_rate: None,
            beta: None,
            theta: None,
        };
        let frame_reject = if !m.status.is_valid() {
            Some(RejectReason::SensorInvalid)
        } else if !m.t_s.is_finite() || m.t_s < self.t_s - T_SAME_S {
            Some(RejectReason::BadTimeTag)
        } else if !q_eci_to_body.coords.iter().all(|c| c.is_finite()) {
            Some(RejectReason::NonFinite)
        } else {
            None
        };
        let range = check_value(m.range_m, 1e-3, cfg.max_range_m);
        let rate = check_value(
            m.range_rate_mps,
            -cfg.max_range_rate_mps,
            cfg.max_range_rate_mps,
        );
        let beta = check_value(m.beta_rad, -FRAC_PI_2, FRAC_PI_2);
        let theta = check_value(m.theta_rad, -FRAC_PI_2, FRAC_PI_2);
        let any_ok = (cfg.use_range && range.is_ok())
            || (cfg.use_range_rate && rate.is_ok())
            || (cfg.use_angles && beta.is_ok() && theta.is_ok());
        let frame_reject = frame_reject.or(if any_ok {
            None
        } else {
            Some(RejectReason::Missing)
        });
        if let Some(r) = frame_reject {
            // Count each component the configuration would have used; report the
            // component's own defect when the frame is merely empty.
            let pick = |c: Result<f64, RejectReason>| {
                if r == RejectReason::Missing {
                    c.err().unwrap_or(RejectReason::Missing)
                } else {
                    r
                }
            };
            if cfg.use_range {
                out.range = self.reject(pick(range));
            }
            if cfg.use_range_rate {
                out.range_rate = self.reject(pick(rate));
            }
            if cfg.use_angles {
                out.beta = self.reject(pick(beta));
                out.theta = self.reject(pick(theta));
            }
            return out;
        }
        if self.propagate_to(m.t_s).is_err() {
            let r = RejectReason::Geometry;
            if cfg.use_range {
                out.range = self.reject(r);
            }
            if cfg.use_range_rate {
                out.range_rate = self.reject(r);
            }
            if cfg.use_angles {
                out.beta = self.reject(r);
                out.theta = self.reject(r);
            }
            return out;
        }
        if self.reinit.decide(&cfg.reinit, m.t_s) {
            self.reinitialize_w();
        }
        let q_radar = mount.q_eci_to_sensor(q_eci_to_body);
        let antenna = q_eci_to_body.inverse() * mount.position_body_m;
        if self.predict(&q_radar, &antenna).range_m < 1e-3 {
            out.range = self.reject(RejectReason::Geometry);
            return out;
        }
        // Angles first: they fix the line of sight, which makes the range-rate
        // partials (which depend on it) accurate at acquisition [RECON: the seed fixes
        // no order, only "sequentially"].
        if cfg.use_angles {
            out.beta = match beta {
                Err(r) => self.reject(r),
                Ok(q) => {
                    let p = self.predict(&q_radar, &antenna);
                    if p.cos_theta < COS_THETA_MIN {
                        self.reject(RejectReason::Geometry)
                    } else {
                        let var = cfg.noise.var_angle(p.range_m);
                        Some(self.scalar(&p.b_beta, wrap_pi(q - p.beta_rad), var))
                    }
                }
            };
            out.theta = match theta {
                Err(r) => self.reject(r),
                Ok(q) => {
                    let p = self.predict(&q_radar, &antenna);
                    if p.cos_theta < COS_THETA_MIN {
                        self.reject(RejectReason::Geometry)
                    } else {
                        let var = cfg.noise.var_angle(p.range_m);
                        Some(self.scalar(&p.b_theta, q - p.theta_rad, var))
                    }
                }
            };
        }
        if cfg.use_range {
            out.range = match range {
                Err(r) => self.reject(r),
                Ok(q) => {
                    let p = self.predict(&q_radar, &antenna);
                    let var = cfg.noise.var_range(q);
                    Some(self.scalar(&p.b_range, q - p.range_m, var))
                }
            };
        }
        if cfg.use_range_rate {
            out.range_rate = match rate {
                Err(r) => self.reject(r),
                Ok(q) => {
                    let p = self.predict(&q_radar, &antenna);
                    let var = cfg.noise.var_range_rate(q);
                    Some(self.scalar(&p.b_range_rate, q - p.range_rate_mps, var))
                }
            };
        }
        out
    }
}

/// Target LVLH axes (columns x radial, y along-track, z orbit normal, in ECI) and the
/// two-body frame rate h / r^2 about z (the `sim::frames::Lvlh::new` convention).
#[must_use]
pub fn lvlh(r_eci: &Vector3<f64>, v_eci: &Vector3<f64>) -> (Matrix3<f64>, Vector3<f64>) {
    let h = r_eci.cross(v_eci);
    let r = r_eci.norm();
    let x = r_eci / r;
    let z = h / h.norm();
    let y = z.cross(&x);
    (Matrix3::from_columns(&[x, y, z]), z * (h.norm() / (r * r)))
}

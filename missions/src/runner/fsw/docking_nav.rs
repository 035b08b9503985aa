//! The docking-navigation channel of the orbiter's flight software: docking-sensor frames
//! (`vehicles::sensors::docking_sensor`, sampled by the harness every docking cycle) to
//! gnc's 9.10.1 `DockingNav` (part3 section 6), with the frame counters and the
//! `/gnc/<vehicle>/docking_nav` telemetry (module `docking_telemetry`).
//!
//! Each solution then goes to gnc's docking filter (`gnc::nav::docking::filter`: the
//! seed's planned Kalman filtering in place of the f-cycle differencing, attitude blended
//! with the gyros, the c.g. driven by the IMU's sensed velocity change); the law is fed the
//! filter's estimate, which also carries the state through rejected frames for at most
//! [`MAX_PREDICTION_S`].
//!
//! Invalid frames (no data outside the sensor's operating cone, fewer than three lights in
//! the field of view or in range, no admissible solution, outside the 30 deg operating cone
//! of the solution) are rejected and counted by reason; they never reach the law.
//!
//! What navigation knows of the hardware is stored data: the orbiter's sensor mount and
//! docking port, the target's light layout (rho, source 1, the T axes) and docking port.

use super::docking_telemetry::DockingNavMsg;
use super::report::MarkCounts;
use super::telemetry::reason_key;
use crate::error::MissionError;
use gnc::io::{DockingSensorFrame, DockingSensorMount};
use gnc::nav::RejectReason;
use gnc::nav::docking::filter::{
    DockingEstimate, DockingFilter, DockingFilterConfig, VelocityPrior,
};
use gnc::nav::docking::{DockingNav, DockingNavConfig, DockingSolution};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use vehicles::model::VehicleModel;

/// Longest the filter's prediction stands in for missing solutions, s \[ASSUMED\]: a few
/// seconds of lost lights at the end of the approach (the lights leave the field of view
/// inside the last few feet) are bridged; longer gaps give the law nothing.
pub const MAX_PREDICTION_S: f64 = 10.0;

/// Docking-navigation figures for `summary.json` (`rendezvous.docking.nav`).
#[derive(Debug, Clone, Copy, Default, Serialize, Deserialize, PartialEq)]
pub struct DockingNavSummary {
    /// Docking-sensor frames sampled.
    pub frames: u64,
    /// Frames solved by docking navigation.
    pub solved: u64,
    /// Solutions the docking filter incorporated (the others failed its innovation gate).
    pub filter_accepted: u64,
    /// Frames accepted and rejected by reason.
    pub counters: MarkCounts,
    /// Of the `geometry` rejections, the ambiguous three-light frames (two solutions
    /// distinct beyond noise that the filter's prediction did not resolve).
    #[serde(default)]
    pub ambiguous_rejected: u64,
    /// Three-light frames whose ambiguity the filter's prediction resolved.
    #[serde(default)]
    pub ambiguous_resolved: u64,
}

/// A docking-filter error at `t_s` as the mission's control error.
fn filter_err(t_s: f64) -> impl FnOnce(gnc::GncError) -> MissionError {
    move |source| MissionError::Control {
        t_s,
        what: "docking filter".into(),
        source,
    }
}

/// The channel: navigator, mount, counters and the last solution.
pub(crate) struct DockingNavChannel {
    nav: DockingNav,
    mount: DockingSensorMount,
    /// Frames sampled.
    pub frames: u64,
    /// Frames solved.
    pub solved: u64,
    /// Solutions the filter accepted (innovation gate).
    pub accepted: u64,
    /// Ambiguous three-light solutions the filter's prediction resolved.
    pub ambiguous_resolved: u64,
    /// This cycle's outcome: the solution or the rejection reason.
    pub last: Option<Result<DockingSolution, RejectReason>>,
    /// Sightings in the last frame.
    pub last_sightings: usize,
    filter: DockingFilter,
    last_solved_s: Option<f64>,
    last_raw: Option<DockingSolution>,
    /// The last filter estimate.
    pub estimate: Option<DockingEstimate>,
}

impl DockingNavChannel {
    /// The channel of the orbiter `chaser` (its docking port is the hatch reference point,
    /// its port axis the docking axis) against the lights and port of `target`.
    ///
    /// # Errors
    /// [`MissionError::Control`] when a vehicle lacks the hardware (the loader checks it)
    /// or the navigation configuration is invalid.
    pub fn new(
        chaser: &VehicleModel,
        target: &VehicleModel,
        mount: DockingSensorMount,
        rate_cycles: usize,
        ambiguity_gate: f64,
    ) -> Result<Self, MissionError> {
        let missing = |what: &'static str| MissionError::Control {
            t_s: 0.0,
            what: "docking navigation".into(),
            source: gnc::GncError::InvalidInput {
                routine: "docking_nav",
                name: what,
                value: f64::NAN,
                reason: "the vehicle file lacks it",
            },
        };
        let port = chaser
            .docking
            .as_ref()
            .ok_or(missing("orbiter [docking]"))?;
        let lights = target
            .docking_lights
            .as_ref()
            .ok_or(missing("target [docking_lights]"))?;
        let target_port = target.docking.as_ref().ok_or(missing("target [docking]"))?;
        let config = DockingNavConfig {
            rho_m: lights.rho_m,
            hatch_body_m: port.position_body_m,
            z_t_m: lights.from_source_1_t(&target_port.position_body_m),
            rate_cycles,
            ambiguity_gate,
            docking_axis_body: port.axis_body,
            ..DockingNavConfig::default()
        };
        let nav = DockingNav::try_new(config).map_err(|source| MissionError::Control {
            t_s: 0.0,
            what: "docking navigation".into(),
            source,
        })?;
        let filter =
            DockingFilter::try_new(DockingFilterConfig::default()).map_err(filter_err(0.0))?;
        Ok(Self {
            nav,
            mount,
            frames: 0,
            solved: 0,
            accepted: 0,
            ambiguous_resolved: 0,
            last: None,
            last_sightings: 0,
            filter,
            last_solved_s: None,
            last_raw: None,
            estimate: None,
        })
    }

    /// Whether the docking filter still waits for its first solution.
    pub fn awaiting_first_solution(&self) -> bool {
        !self.filter.initialized()
    }

    /// The velocity the docking filter starts from (see
    /// `gnc::nav::docking::filter::DockingFilter::set_velocity_prior`).
    ///
    /// # Errors
    /// [`MissionError::Control`] for a non-finite velocity or a bad sigma.
    pub fn set_velocity_prior(
        &mut self,
        t_s: f64,
        prior: VelocityPrior,
    ) -> Result<(), MissionError> {
        self.filter
            .set_velocity_prior(prior)
            .map_err(filter_err(t_s))
    }

    /// Solve one frame and run the filter (`omega_body`: gyro rate; `dv_body`: sensed
    /// velocity change since the last frame; `lever_body`: the port relative to the c.g.,
    /// body axes). The raw outcome is kept in [`Self::last`]; the return is the filtered
    /// estimate in the solution's form (rates present), or `None` (no filter state yet, or
    /// the last solution older than [`MAX_PREDICTION_S`]).
    ///
    /// # Errors
    /// [`MissionError::Control`] for a non-finite input to the filter.
    pub fn process(
        &mut self,
        frame: &DockingSensorFrame,
        omega_body: &Vector3<f64>,
        dv_body: &Vector3<f64>,
        lever_body: &Vector3<f64>,
    ) -> Result<Option<DockingSolution>, MissionError> {
        self.frames += 1;
        self.last_sightings = frame.sightings.len();
        // Source identification by prediction: the filter's estimate predicted to this
        // frame resolves an ambiguous three-light solution (only when exactly one candidate
        // fits it; otherwise the frame is rejected, `DockingNav::update_with_prior`). The
        // floors are the filter's measurement floor and the sensor's angular noise.
        let prior = self
            .filter
            .predict(frame.t_s, omega_body, dv_body, lever_body)
            .map_err(filter_err(frame.t_s))?
            .map(|e| {
                e.pose_prior(
                    self.filter.config().min_sigma_m,
                    self.nav.config.sigma_angle_rad,
                )
            });
        let out = self
            .nav
            .update_with_prior(frame, &self.mount, prior.as_ref());
        if let Ok(sol) = &out {
            self.solved += 1;
            self.ambiguous_resolved += u64::from(sol.ambiguous);
        }
        self.last = Some(out);
        let raw = out.ok();
        let est = self
            .filter
            .step(frame.t_s, omega_body, dv_body, lever_body, raw.as_ref())
            .map_err(filter_err(frame.t_s))?;
        self.estimate = est;
        if est.is_some_and(|e| e.measurement_accepted) {
            self.last_solved_s = Some(frame.t_s);
            self.accepted += 1;
        }
        let fresh = self
            .last_solved_s
            .is_some_and(|t| frame.t_s - t <= MAX_PREDICTION_S);
        let (Some(e), true) = (est, fresh) else {
            return Ok(None);
        };
        if raw.is_some() {
            self.last_raw = raw;
        }
        let Some(template) = self.last_raw else {
            return Ok(None);
        };
        Ok(Some(DockingSolution {
            t_s: frame.t_s,
            r_hatch_body_m: e.r_hatch_body_m,
            v_hatch_body_mps: Some(e.v_hatch_body_mps),
            m_body_to_target: e.m_body_to_target,
            q_body_to_target: nalgebra::UnitQuaternion::from_matrix(&e.m_body_to_target),
            ..template
        }))
    }

    /// Summary figures.
    pub fn summary(&self) -> DockingNavSummary {
        DockingNavSummary {
            frames: self.frames,
            solved: self.solved,
            filter_accepted: self.accepted,
            counters: self.nav.counters.into(),
            ambiguous_rejected: self.nav.ambiguous_rejected,
            ambiguous_resolved: self.ambiguous_resolved,
        }
    }

    /// The telemetry message of the last frame (`truth_hatch_body_m`: the true hatch
    /// vector, body axes, for the error; the flight software never reads it).
    pub fn message<'a>(
        &self,
        vehicle: &'a str,
        target: &'a str,
        met_s: f64,
        truth_hatch_body_m: Option<[f64; 3]>,
    ) -> DockingNavMsg<'a> {
        let nan3 = [f64::NAN; 3];
        let mut m = DockingNavMsg {
            vehicle,
            target,
            met_s,
            outcome: "none",
            reason: None,
            sightings: self.last_sightings as u64,
            identification: [-1; 4],
            r_hatch_body_m: nan3,
            v_hatch_body_m_s: nan3,
            gamma_rad: nan3,
            range_m: f64::NAN,
            cone_angle_rad: f64::NAN,
            residual_rms_rad: f64::NAN,
            ambiguous: false,
            true_r_hatch_body_m: truth_hatch_body_m.unwrap_or(nan3),
            error_r_hatch_body_m: nan3,
            filtered_r_hatch_body_m: nan3,
            filtered_v_cg_t_m_s: nan3,
            filtered_sigma_r_t_m: nan3,
            filtered_sigma_v_t_m_s: nan3,
            filtered_error_r_hatch_body_m: nan3,
            frames: self.frames,
            solved: self.solved,
            counters: self.nav.counters.into(),
        };
        if let Some(e) = &self.estimate {
            m.filtered_r_hatch_body_m = e.r_hatch_body_m.into();
            m.filtered_v_cg_t_m_s = e.v_cg_t_mps.into();
            m.filtered_sigma_r_t_m = e.sigma_r_t_m.into();
            m.filtered_sigma_v_t_m_s = e.sigma_v_t_mps.into();
            if let Some(t) = truth_hatch_body_m {
                m.filtered_error_r_hatch_body_m = [0, 1, 2].map(|k| e.r_hatch_body_m[k] - t[k]);
            }
        }
        match &self.last {
            Some(Ok(s)) => {
                m.outcome = "solved";
                m.identification = s
                    .identification
                    .map(|i| if i == usize::MAX { -1 } else { i as i64 });
                m.r_hatch_body_m = s.r_hatch_body_m.into();
                m.v_hatch_body_m_s = s.v_hatch_body_mps.map_or(nan3, Into::into);
                m.gamma_rad = s.gamma_rad.into();
                m.range_m = s.r_hatch_body_m.norm();
                m.cone_angle_rad = s.cone_angle_rad;
                m.residual_rms_rad = s.residual_rms_rad;
                m.ambiguous = s.ambiguous;
                if let Some(t) = truth_hatch_body_m {
                    m.error_r_hatch_body_m = [0, 1, 2].map(|k| s.r_hatch_body_m[k] - t[k]);
                }
            }
            Some(Err(r)) => {
                m.outcome = "rejected";
                m.reason = Some(reason_key(*r));
            }
            None => {}
        }
        m
    }
}

//! Relative navigation in the loop: when to use the radar, the first estimate of the target
//! (AIR or a-priori) and each radar frame through gnc's [`RelativeNav`].
//!
//! Radar scheduling: while the filter does not exist (AIR) the radar searches at every coast
//! cycle; once it exists the radar is used while the estimated range (plus three sigma) is
//! within the radar's reach. A valid frame means "tracking": marks then come every
//! `radar_interval` and the FSW runs at its short cycle; an invalid frame (the radar saw
//! nothing, the target is out of range or beyond the gimbal limits) ends tracking and the
//! radar searches again at the coast cycle.
//!
//! One onboard state per vehicle: with options C and D the filter's orbiter state *is* the
//! inertial navigation's while coasting (copied to it at each of the filter's cycles: a
//! radar mark, a record, a long cycle); when the orbiter thrusted since the filter's last
//! cycle the inertial navigation's average-g state (which saw the sensed delta-v) replaces
//! the filter's, and the maneuvers' execution errors reach the filter then as one summed
//! variance. With options A and B the filter does not estimate the orbiter: its orbiter
//! state is the inertial navigation's at each of its cycles.

use super::inertial::InertialNav;
use super::telemetry::{MarkEntry, MarksMsg, status_key};
use crate::error::MissionError;
use crate::model::{NavigationSettings, RelativeInit};
use gnc::io::{RadarMeasurement, RadarMount, SensorStatus};
use gnc::nav::relative::{
    AirFix, AirInput, EstimatedVehicles, RadarOutcome, RelativeNav, RelativeNavConfig, Vehicle,
    VehicleState, automatic_initialization, radar_prediction,
};
use gnc::nav::{MarkCounters, MarkOutcome, RejectReason};
use nalgebra::{Matrix6, UnitQuaternion, Vector3};
use sim::time::SimTime;

/// The relative-navigation channel of the flight software.
pub(crate) struct RelativeChannel {
    cfg: RelativeNavConfig,
    init: RelativeInit,
    radar_interval: SimTime,
    search_interval: SimTime,
    max_range_m: f64,
    attitude_sigma_rad: f64,
    attitude_drift_rad_s: f64,
    /// Time of the last IRU alignment (0: the initial attitude), s.
    attitude_epoch_s: f64,
    angle_noise_rad: f64,
    filter: Option<RelativeNav>,
    fix1: Option<AirFix>,
    /// Marks counted before the filter existed (screened by the harness with gnc's rules).
    pub pre_counters: MarkCounters,
    /// Radar frames taken.
    pub frames: u64,
    /// Radar frames whose status was valid.
    pub frames_valid: u64,
    /// Frames given to the filter.
    pub frames_incorporated: u64,
    /// AIR attempts that found no solution.
    pub air_failures: u64,
    /// When the filter was initialised, s.
    pub initialized_at_s: Option<f64>,
    tracking: bool,
    in_reach: bool,
    next_radar: SimTime,
    /// The orbiter maneuver in progress: (start time s, total sensed delta-v then, ECI m/s).
    maneuver: Option<(f64, Vector3<f64>)>,
    /// Maneuvers completed since the filter last ran, waiting for its next cycle.
    pending: Option<PendingManeuvers>,
}

/// Orbiter maneuvers completed between two cycles of the filter (the jet pulses of the
/// proximity phases come every few seconds; the filter takes them at its next cycle, a mark,
/// a record or a long cycle, instead of being extrapolated after each).
#[derive(Debug, Clone, Copy, PartialEq)]
struct PendingManeuvers {
    /// End of the last one, s.
    t_end_s: f64,
    /// Sum of their execution-error variances (`ManeuverError`, per axis), m^2/s^2.
    variance_mps2: f64,
}

/// The outcome of one radar frame as telemetry reports it.
pub(crate) type FrameReport = MarksMsg;

fn nav_err(t_s: f64, what: &'static str) -> impl Fn(gnc::GncError) -> MissionError {
    move |source| MissionError::Navigation { t_s, what, source }
}

impl RelativeChannel {
    /// A channel for a radar reaching `max_range_m`; with an a-priori initialisation the
    /// filter starts at t = 0 from `primary` and `target_apriori`.
    pub fn new(
        nav: &NavigationSettings,
        max_range_m: f64,
        primary: VehicleState,
        target_apriori: VehicleState,
    ) -> Result<RelativeChannel, MissionError> {
        let filter = match nav.initialization {
            RelativeInit::APriori => Some(
                RelativeNav::new(nav.relative, 0.0, primary, target_apriori).map_err(nav_err(
                    0.0,
                    "a-priori initialisation of the relative filter",
                ))?,
            ),
            RelativeInit::Air { .. } => None,
        };
        Ok(RelativeChannel {
            cfg: nav.relative,
            init: nav.initialization,
            radar_interval: nav.radar_interval,
            search_interval: nav.coast_cycle,
            max_range_m,
            attitude_sigma_rad: nav.initial_error.orbiter_attitude_rad,
            attitude_drift_rad_s: nav.attitude_drift_rad_s,
            attitude_epoch_s: 0.0,
            angle_noise_rad: nav.relative.noise.angle_rad,
            initialized_at_s: filter.as_ref().map(|_| 0.0),
            filter,
            fix1: None,
            pre_counters: MarkCounters::default(),
            frames: 0,
            frames_valid: 0,
            frames_incorporated: 0,
            air_failures: 0,
            tracking: false,
            in_reach: true,
            next_radar: SimTime::ZERO,
            maneuver: None,
            pending: None,
        }
        .with_reach())
    }

    /// The filter, once initialised.
    pub fn filter(&self) -> Option<&RelativeNav> {
        self.filter.as_ref()
    }

    /// Whether the filter exists and estimates the orbiter (options C and D): it then owns
    /// the orbiter's orbit while coasting.
    pub fn estimates_orbiter(&self) -> bool {
        self.filter
            .as_ref()
            .is_some_and(|f| f.config.option.vehicles == EstimatedVehicles::Both)
    }

    /// Whether the last radar frame was valid.
    pub fn tracking(&self) -> bool {
        self.tracking
    }

    /// All marks, before and after the filter existed.
    pub fn counters(&self) -> MarkCounters {
        let f = self.filter.as_ref().map(|f| f.counters).unwrap_or_default();
        let p = self.pre_counters;
        MarkCounters {
            accepted: p.accepted + f.accepted,
            sensor_invalid: p.sensor_invalid + f.sensor_invalid,
            missing: p.missing + f.missing,
            non_finite: p.non_finite + f.non_finite,
            out_of_range: p.out_of_range + f.out_of_range,
            bad_time_tag: p.bad_time_tag + f.bad_time_tag,
            residual_test: p.residual_test + f.residual_test,
            geometry: p.geometry + f.geometry,
            unknown: p.unknown + f.unknown,
        }
    }

    /// Whether the flight software uses the radar now: always while it searches for the
    /// AIR, else while the estimated range minus 3 sigma was within the radar's reach at
    /// the filter's last extrapolation.
    pub fn commanded(&self) -> bool {
        self.in_reach
    }

    /// Update the reach decision from the filter's estimate.
    fn with_reach(mut self) -> Self {
        self.update_reach();
        self
    }

    fn update_reach(&mut self) {
        self.in_reach = match &self.filter {
            None => true,
            Some(f) => {
                // |r_P - r_T| and the root of the trace of its covariance.
                let (x, w) = (f.x(), f.w());
                let range = (x.fixed_rows::<3>(0) - x.fixed_rows::<3>(6)).norm();
                let sigma = (w.fixed_rows::<3>(0) - w.fixed_rows::<3>(6)).norm();
                range - 3.0 * sigma <= self.max_range_m
            }
        };
    }

    /// Whether a radar frame is due at `t`.
    pub fn radar_due(&self, t: SimTime) -> bool {
        self.commanded() && t >= self.next_radar
    }

    /// The next radar time after `t`, if the radar is in use.
    pub fn next_radar_after(&self, t: SimTime) -> Option<SimTime> {
        (self.commanded() && self.next_radar > t).then_some(self.next_radar)
    }

    /// The orbiter's thrusting as the inertial navigation sensed it this cycle (every FSW
    /// cycle, before [`Self::needs_cycle`]): a maneuver starts at the first cycle with sensed
    /// delta-v and, at the first coast cycle after it (`maneuver_done`), its execution error
    /// ([`gnc::nav::relative::ManeuverError`] of its |delta-v| and duration) waits
    /// for the filter's next cycle.
    pub fn note_thrust(&mut self, t_s: f64, inertial: &InertialNav, maneuver_done: bool) {
        let Some(f) = self.filter.as_ref() else {
            return;
        };
        if inertial.used_delta_v && self.maneuver.is_none() {
            self.maneuver = Some((t_s, inertial.delta_v_total_eci()));
        }
        if maneuver_done {
            let p = self.pending.get_or_insert(PendingManeuvers {
                t_end_s: t_s,
                variance_mps2: 0.0,
            });
            p.t_end_s = t_s;
            if let Some((t0, dv0)) = self.maneuver.take() {
                let dv = (inertial.delta_v_total_eci() - dv0).norm();
                let sigma = f.config.maneuver_error.sigma_mps(dv, t_s - t0);
                if sigma.is_finite() && sigma > 0.0 {
                    p.variance_mps2 += sigma * sigma;
                }
            }
        }
    }

    /// Whether the cycle at `t` must bring the filter to its time: a radar frame is due,
    /// the estimate is recorded or the cycle is long. Between such cycles the inertial
    /// navigation carries the orbiter's state, burns and jet pulses included.
    pub fn needs_cycle(&self, t: SimTime, record: bool, long: bool) -> bool {
        self.filter.is_some() && (record || long || self.radar_due(t))
    }

    /// Bring the filter to `t_s` and keep one onboard orbiter state (see the module
    /// documentation): the inertial navigation's replaces the filter's while thrusting and
    /// after any maneuver since the filter's last cycle (it carried the sensed delta-v), the
    /// filter's replaces the inertial navigation's otherwise; the maneuvers completed since
    /// then are reported to the filter (their execution errors, and the last one's end for
    /// the W reinitialisation rules).
    pub fn on_cycle(&mut self, t_s: f64, inertial: &mut InertialNav) -> Result<(), MissionError> {
        let Some(f) = self.filter.as_mut() else {
            return Ok(());
        };
        f.propagate_to(t_s)
            .map_err(nav_err(t_s, "extrapolation of the relative filter"))?;
        let s = inertial.state();
        let own = VehicleState {
            r_eci_m: s.r_eci_m,
            v_eci_mps: s.v_eci_mps,
        };
        let both = f.config.option.vehicles == EstimatedVehicles::Both;
        let pending = self.pending.take();
        if inertial.used_delta_v || pending.is_some() || !both {
            f.set_vehicle(Vehicle::Primary, own);
        } else {
            let p = f.vehicle(Vehicle::Primary);
            inertial.set_orbit(p.r_eci_m, p.v_eci_mps);
        }
        if let Some(p) = pending {
            f.maneuver_completed(p.t_end_s, false);
            f.maneuvers_executed(p.variance_mps2);
        }
        self.update_reach();
        Ok(())
    }

    /// Process one radar frame at `t` with the navigated attitude and the mount as
    /// navigation uses it; returns its telemetry record.
    pub fn process(
        &mut self,
        t: SimTime,
        m: &RadarMeasurement,
        mount: &RadarMount,
        inertial: &mut InertialNav,
    ) -> Result<FrameReport, MissionError> {
        let q_nav = inertial.state().q_eci_to_body;
        self.frames += 1;
        let valid = m.status.is_valid();
        if valid {
            self.frames_valid += 1;
        }
        self.tracking = valid;
        self.next_radar = t + if valid {
            self.radar_interval
        } else {
            self.search_interval
        };
        let (usage, marks) = if self.filter.is_some() {
            ("filter", self.incorporate(m, mount, &q_nav, inertial))
        } else {
            self.air_step(m, mount, &q_nav, inertial)?
        };
        Ok(MarksMsg {
            met_s: t.secs(),
            status: status_key(m.status),
            usage,
            marks,
            counters: self.counters().into(),
            frames: self.frames,
            frames_valid: self.frames_valid,
            frames_incorporated: self.frames_incorporated,
        })
    }

    fn incorporate(
        &mut self,
        m: &RadarMeasurement,
        mount: &RadarMount,
        q_nav: &UnitQuaternion<f64>,
        inertial: &mut InertialNav,
    ) -> Vec<MarkEntry> {
        let att = self.attitude_sigma(m.t_s);
        let Some(f) = self.filter.as_mut() else {
            return Vec::new();
        };
        // The radar angles as navigation sees them include the attitude error.
        f.config.noise.angle_rad = self.angle_noise_rad.hypot(att);
        let cfg = f.config;
        // Pre-frame prediction of every quantity; the pre-frame residual sigma
        // sqrt(b^T P b + VAR) is computed for rejected marks only (accepted ones report the
        // sequential update's own residual and variance).
        let q_radar = mount.q_eci_to_sensor(q_nav);
        let antenna = q_nav.inverse() * mount.position_body_m;
        let p = radar_prediction(&f.x(), &q_radar, &antenna, cfg.option.biases);
        let w = f.w();
        let r_est = p.range_m.max(1.0);
        let pre = [
            (m.range_m, p.range_m, p.b_range, cfg.noise.var_range(r_est)),
            (
                m.range_rate_mps,
                p.range_rate_mps,
                p.b_range_rate,
                cfg.noise.var_range_rate(p.range_rate_mps),
            ),
            (m.beta_rad, p.beta_rad, p.b_beta, cfg.noise.var_angle(r_est)),
            (
                m.theta_rad,
                p.theta_rad,
                p.b_theta,
                cfg.noise.var_angle(r_est),
            ),
        ];
        let out: RadarOutcome = f.incorporate_radar(m, mount, q_nav);
        if out.accepted() > 0 {
            self.frames_incorporated += 1;
            if cfg.option.vehicles == EstimatedVehicles::Both {
                let p = f.vehicle(Vehicle::Primary);
                inertial.set_orbit(p.r_eci_m, p.v_eci_mps);
            }
            self.update_reach();
        }
        let outcomes = [out.range, out.range_rate, out.beta, out.theta];
        NAMES
            .iter()
            .zip(pre)
            .zip(outcomes)
            .map(|((name, (meas, pred, b, var)), o)| {
                let (residual, sigma) = match o {
                    Some(MarkOutcome::Accepted(po)) => (
                        Some(po.residual),
                        Some(po.residual_variance.max(0.0).sqrt()),
                    ),
                    _ => {
                        let residual = meas.filter(|x| x.is_finite()).map(|x| {
                            if *name == "beta" {
                                gnc::nav::relative::geometry::wrap_pi(x - pred)
                            } else {
                                x - pred
                            }
                        });
                        let sigma =
                            residual.map(|_| ((w.transpose() * b).norm_squared() + var).sqrt());
                        (residual, sigma)
                    }
                };
                MarkEntry::new(name, meas, Some(pred), residual, sigma, o)
            })
            .collect()
    }

    /// Before the filter exists: collect the AIR's two fixes.
    fn air_step(
        &mut self,
        m: &RadarMeasurement,
        mount: &RadarMount,
        q_nav: &UnitQuaternion<f64>,
        inertial: &mut InertialNav,
    ) -> Result<(&'static str, Vec<MarkEntry>), MissionError> {
        let RelativeInit::Air { spacing } = self.init else {
            return Ok(("none", Vec::new()));
        };
        let quantities = [m.range_m, m.range_rate_mps, m.beta_rad, m.theta_rad];
        let fix_ok = m.status.is_valid()
            && m.t_s.is_finite()
            && [m.range_m, m.beta_rad, m.theta_rad]
                .iter()
                .all(|q| q.is_some_and(f64::is_finite))
            && m.range_m.is_some_and(|r| r > 0.0);
        if !fix_ok {
            // Rejected and counted with gnc's rules; the AIR restarts.
            self.fix1 = None;
            let marks = NAMES
                .iter()
                .zip(quantities)
                .map(|(name, q)| {
                    let r = screen(m.status, q, *name == "range");
                    if let Some(r) = r {
                        self.pre_counters.record_reject(r);
                    }
                    MarkEntry::new(name, q, None, None, None, r.map(MarkOutcome::Rejected))
                })
                .collect();
            return Ok(("awaiting_initialization", marks));
        }
        let unused = |usage: &'static str| -> Result<(&'static str, Vec<MarkEntry>), MissionError> {
            let marks = NAMES
                .iter()
                .zip(quantities)
                .map(|(name, q)| MarkEntry::new(name, q, None, None, None, None))
                .collect();
            Ok((usage, marks))
        };
        let fix = AirFix {
            measurement: *m,
            q_eci_to_body: *q_nav,
        };
        let Some(fix1) = self.fix1 else {
            self.fix1 = Some(fix);
            return unused("air_fix_1");
        };
        if m.t_s - fix1.measurement.t_s < spacing.secs() {
            return unused("awaiting_initialization");
        }
        let s = inertial.state();
        let known_w = inertial.w_at(m.t_s)?;
        let r2 = m.range_m.unwrap_or(1.0).max(1.0);
        let n = &self.cfg.noise;
        let u = &self.cfg.initial;
        let input = AirInput {
            fix1,
            fix2: fix,
            mount: *mount,
            unknown: Vehicle::Target,
            known_t2: VehicleState {
                r_eci_m: s.r_eci_m,
                v_eci_mps: s.v_eci_mps,
            },
            known_w,
            sigma: Vector3::new(
                n.var_range(r2).sqrt(),
                n.var_angle(r2).sqrt(),
                n.var_angle(r2).sqrt(),
            ),
            eta: Vector3::new(u.bias_range_m, u.bias_angle_rad, u.bias_angle_rad),
            eps_t: Vector3::repeat(u.misalignment_rad),
            eps_p: Vector3::repeat(self.attitude_sigma(m.t_s)),
        };
        match automatic_initialization(&self.cfg, &input)
            .and_then(|air| RelativeNav::from_air(self.cfg, &air))
        {
            Ok(f) => {
                self.filter = Some(f);
                self.fix1 = None;
                self.initialized_at_s = Some(m.t_s);
                self.update_reach();
                unused("air_fix_2")
            }
            Err(_) => {
                self.air_failures += 1;
                self.fix1 = Some(fix);
                unused("air_failed")
            }
        }
    }

    /// The flight software's attitude sigma at `t_s`: the sigma at the last alignment (or
    /// the initial one) grown by the drift model since.
    fn attitude_sigma(&self, t_s: f64) -> f64 {
        self.attitude_sigma_rad
            .hypot(self.attitude_drift_rad_s * (t_s - self.attitude_epoch_s).max(0.0))
    }

    /// An IRU alignment at `t_s` left the attitude with 1-sigma `sigma_rad` per axis.
    pub fn aligned(&mut self, t_s: f64, sigma_rad: f64) {
        self.attitude_sigma_rad = sigma_rad;
        self.attitude_epoch_s = t_s;
    }

    /// The orbiter's W from the filter (options C and D), as a 6 x 6 square root.
    pub fn primary_w(&self) -> Option<Matrix6<f64>> {
        let f = self.filter.as_ref()?;
        if f.config.option.vehicles != EstimatedVehicles::Both {
            return None;
        }
        let rows = f.w().fixed_rows::<6>(0).into_owned();
        Some(gnc::nav::linalg::psd_cholesky(
            &(rows * rows.transpose()),
            1e-18,
        ))
    }
}

/// Radar quantities in telemetry order.
const NAMES: [&str; 4] = ["range", "range_rate", "beta", "theta"];

/// gnc's screening of one quantity of a frame that cannot be a fix: `None` for a quantity
/// that is itself fine (reported "not_used").
fn screen(status: SensorStatus, q: Option<f64>, is_range: bool) -> Option<RejectReason> {
    if !status.is_valid() {
        return Some(RejectReason::SensorInvalid);
    }
    match q {
        None => Some(RejectReason::Missing),
        Some(x) if !x.is_finite() => Some(RejectReason::NonFinite),
        Some(x) if is_range && x <= 0.0 => Some(RejectReason::OutOfRange),
        Some(_) => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use gnc::nav::powered::InertialState;

    fn states() -> (VehicleState, VehicleState) {
        let r = 6.813e6;
        let v = (gnc::constants::MU_EARTH / r).sqrt();
        let p = VehicleState {
            r_eci_m: Vector3::new(r, -20e3, 0.0),
            v_eci_mps: Vector3::new(0.0, v, 0.0),
        };
        let t = VehicleState {
            r_eci_m: Vector3::new(r, 0.0, 0.0),
            v_eci_mps: Vector3::new(0.0, v, 0.0),
        };
        (p, t)
    }

    fn setup(init: RelativeInit) -> (RelativeChannel, InertialNav) {
        let nav = NavigationSettings {
            initialization: init,
            ..NavigationSettings::default()
        };
        let (p, t) = states();
        let inertial = InertialNav::new(
            &nav,
            RadarMount::default(),
            InertialState {
                t_s: 0.0,
                r_eci_m: p.r_eci_m,
                v_eci_mps: p.v_eci_mps,
                q_eci_to_body: UnitQuaternion::identity(),
            },
            Matrix6::identity(),
        );
        let ch = match RelativeChannel::new(&nav, 22e3, p, t) {
            Ok(c) => c,
            Err(e) => panic!("{e}"),
        };
        (ch, inertial)
    }

    fn frame(q: [Option<f64>; 4], status: SensorStatus) -> RadarMeasurement {
        RadarMeasurement {
            t_s: 0.0,
            range_m: q[0],
            range_rate_mps: q[1],
            beta_rad: q[2],
            theta_rad: q[3],
            status,
        }
    }

    #[test]
    fn bad_frames_before_the_filter_are_rejected_counted_and_restart_the_air() {
        let (mut ch, mut inertial) = setup(RelativeInit::Air {
            spacing: SimTime::from_secs_f64(60.0),
        });
        let mount = RadarMount::default();
        let t = SimTime::ZERO;
        let z = Some(0.0);
        let ok = frame([Some(20e3), z, z, z], SensorStatus::Valid);
        let out = ch.process(t, &ok, &mount, &mut inertial);
        assert_eq!(out.map(|m| m.usage).ok(), Some("air_fix_1"));
        let nan = frame([Some(f64::NAN), z, z, z], SensorStatus::Valid);
        let out = ch.process(t, &nan, &mount, &mut inertial);
        let m = out.unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(m.usage, "awaiting_initialization");
        assert_eq!(m.marks[0].outcome, "rejected");
        assert_eq!(m.marks[0].reason, Some("non_finite"));
        assert!(m.marks[0].measured.is_none());
        let empty = frame([None; 4], SensorStatus::NoData);
        let m = ch
            .process(t, &empty, &mount, &mut inertial)
            .unwrap_or_else(|e| panic!("{e}"));
        assert!(m.marks.iter().all(|q| q.reason == Some("sensor_invalid")));
        let c = ch.counters();
        assert_eq!((c.non_finite, c.sensor_invalid, c.accepted), (1, 4, 0));
        assert!(ch.filter().is_none() && ch.fix1.is_none() && !ch.tracking());
    }

    #[test]
    fn bad_frames_never_reach_the_filter_state() {
        let (mut ch, mut inertial) = setup(RelativeInit::APriori);
        let mount = RadarMount::default();
        let x0 = ch.filter().map(|f| f.x());
        let (nan, inf) = (Some(f64::NAN), Some(f64::INFINITY));
        for m in [
            frame(
                [nan, inf, nan, Some(f64::NEG_INFINITY)],
                SensorStatus::Valid,
            ),
            frame(
                [Some(20e3), Some(0.0), Some(0.0), Some(0.0)],
                SensorStatus::Failed,
            ),
            frame([None; 4], SensorStatus::Valid),
            frame(
                [Some(-5.0), Some(1e4), Some(3.0), Some(-2.0)],
                SensorStatus::Valid,
            ),
        ] {
            let rep = ch
                .process(SimTime::ZERO, &m, &mount, &mut inertial)
                .unwrap_or_else(|e| panic!("{e}"));
            assert!(rep.marks.iter().all(|q| q.outcome != "accepted"), "{m:?}");
        }
        assert_eq!(ch.filter().map(|f| f.x()), x0);
        let c = ch.counters();
        assert_eq!(c.accepted, 0);
        assert_eq!(
            (c.non_finite, c.sensor_invalid, c.missing, c.out_of_range),
            (4, 4, 4, 4),
            "{c:?}"
        );
        assert_eq!(ch.frames_incorporated, 0);
    }
}

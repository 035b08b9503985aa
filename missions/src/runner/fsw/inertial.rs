//! The orbiter's onboard inertial state and attitude, advanced by IMU samples.
//!
//! Every FSW cycle takes one IMU sample over `(t_prev, t]`:
//!
//! * a cycle no longer than `PoweredNavConfig::max_dt_s` (the 1 s cycle of burns and radar
//!   tracking) goes to gnc's [`PoweredNav`]: average-g and strapdown attitude. With zero
//!   sensed delta-v, average-g is orbit propagation (its phase error grows as (n dt)^2 / 24
//!   per radian of orbit: about 30 m a day at 1 s);
//! * a longer coast cycle (the IMU-only cycle far from the target) would cost average-g
//!   about 100 km a day at 60 s, so the orbit is propagated by gnc's precision extrapolation
//!   (9.6.1.2, the same onboard gravity model) and the attitude by the same strapdown step
//!   as `PoweredNav`; a sensed delta-v above the threshold is added at mid-cycle.
//!
//! Outside the timeline's command windows a cycle-average sensed acceleration below
//! `accel_threshold` is accelerometer bias and noise and is not integrated (the Shuttle's
//! coasting navigation ignored the accelerometers below a threshold for the same reason:
//! 50 ug of bias is 1,800 km of position error after a day).
//!
//! The orbiter's own 6 x 6 W (its belief in this state, for the AIR and the telemetry) is
//! carried lazily: an anchor state and W at the last time it was needed, extrapolated along
//! the anchor's own precision trajectory (burn execution errors are not added).

use crate::error::MissionError;
use crate::model::NavigationSettings;
use gnc::GncError;
use gnc::io::{ImuMount, ImuSample};
use gnc::nav::MarkCounters;
use gnc::nav::RejectReason;
use gnc::nav::powered::{InertialState, PoweredNav};
use gnc::precision::{
    PrecisionConfig, ZonalGravity, precision_extrapolate, precision_extrapolate_w,
};
use nalgebra::{Matrix6, UnitQuaternion, Vector3};

/// How the last cycle advanced the state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum CycleKind {
    /// No cycle yet (the initial state).
    Start,
    /// gnc's average-g (`PoweredNav::step`).
    AverageG,
    /// Precision extrapolation of a long coast cycle.
    Precision,
    /// Mode "truth": the state was set to the truth.
    Truth,
}

impl CycleKind {
    /// Key word for telemetry.
    pub fn key(self) -> &'static str {
        match self {
            CycleKind::Start => "start",
            CycleKind::AverageG => "average_g",
            CycleKind::Precision => "precision",
            CycleKind::Truth => "truth",
        }
    }
}

/// Anchor of the lazily extrapolated W.
#[derive(Debug, Clone, Copy)]
struct Anchor {
    t_s: f64,
    r: Vector3<f64>,
    v: Vector3<f64>,
    w: Matrix6<f64>,
}

/// The onboard inertial navigation of the orbiter.
pub(crate) struct InertialNav {
    nav: PoweredNav,
    mu: f64,
    gravity: ZonalGravity,
    precision: PrecisionConfig,
    accel_threshold_m_s2: f64,
    anchor: Anchor,
    /// A burn ended since the anchor was last moved: the next [`Self::w_at`] moves it to
    /// the onboard state first.
    reanchor_pending: bool,
    /// IMU cycles accepted and rejected (by reason).
    pub counters: MarkCounters,
    /// How the last cycle advanced the state.
    pub last_cycle: CycleKind,
    /// Whether the last cycle integrated a sensed delta-v.
    pub used_delta_v: bool,
}

fn nav_err(t_s: f64, what: &'static str) -> impl Fn(GncError) -> MissionError {
    move |source| MissionError::Navigation { t_s, what, source }
}

impl InertialNav {
    /// The navigator at `init` with W = `w0` (E = W W^T, r then v, ECI).
    pub fn new(
        cfg: &NavigationSettings,
        mount: ImuMount,
        init: InertialState,
        w0: Matrix6<f64>,
    ) -> InertialNav {
        InertialNav {
            nav: PoweredNav::new(cfg.powered, mount, init),
            mu: cfg.relative.mu,
            gravity: cfg.relative.gravity,
            precision: cfg.relative.precision,
            accel_threshold_m_s2: cfg.accel_threshold_m_s2,
            anchor: Anchor {
                t_s: init.t_s,
                r: init.r_eci_m,
                v: init.v_eci_mps,
                w: w0,
            },
            reanchor_pending: false,
            counters: MarkCounters::default(),
            last_cycle: CycleKind::Start,
            used_delta_v: false,
        }
    }

    /// The onboard state.
    pub fn state(&self) -> InertialState {
        self.nav.state()
    }

    /// Sensed delta-v integrated so far, ECI, m/s.
    pub fn delta_v_total_eci(&self) -> Vector3<f64> {
        self.nav.delta_v_total_eci_mps
    }

    /// The body rate of an IMU sample (mean over its interval), body axes, rad/s.
    pub fn rate_body(&self, s: &ImuSample) -> Vector3<f64> {
        if s.dt_s.is_nan() || s.dt_s <= 0.0 || !s.status.is_valid() {
            return Vector3::zeros();
        }
        self.nav.mount.q_body_to_sensor.inverse() * s.delta_theta_imu_rad / s.dt_s
    }

    /// Replace the orbit (position and velocity) at the current time, keeping the attitude
    /// (the relative filter's estimate of the orbiter).
    pub fn set_orbit(&mut self, r_eci_m: Vector3<f64>, v_eci_mps: Vector3<f64>) {
        let s = self.nav.state();
        self.nav.set_state(InertialState {
            r_eci_m,
            v_eci_mps,
            ..s
        });
    }

    /// Replace the attitude at the current time (an IRU alignment's torqued attitude,
    /// 9.6.2.1), keeping the orbit.
    pub fn set_attitude(&mut self, q_eci_to_body: UnitQuaternion<f64>) {
        let s = self.nav.state();
        self.nav.set_state(InertialState { q_eci_to_body, ..s });
    }

    /// Mode "truth": the state is the given true state.
    pub fn set_truth(&mut self, truth: InertialState) {
        self.nav.set_state(truth);
        self.anchor = Anchor {
            t_s: truth.t_s,
            r: truth.r_eci_m,
            v: truth.v_eci_mps,
            w: Matrix6::zeros(),
        };
        self.last_cycle = CycleKind::Truth;
        self.used_delta_v = false;
    }

    /// Advance by one IMU sample; `powered` when the cycle overlaps a command window.
    /// `orbit_provided`: the relative filter estimates the orbiter and replaces its orbit at
    /// this cycle, so a long coast cycle without sensed delta-v need not extrapolate it.
    pub fn step(
        &mut self,
        s: &ImuSample,
        powered: bool,
        orbit_provided: bool,
    ) -> Result<(), MissionError> {
        let mut s = *s;
        let dv = s.delta_v_imu_mps.norm();
        if !powered && dv.is_finite() && s.dt_s > 0.0 && dv < self.accel_threshold_m_s2 * s.dt_s {
            s.delta_v_imu_mps = Vector3::zeros();
        }
        self.used_delta_v = s.status.is_valid() && s.delta_v_imu_mps.norm() > 0.0;
        if s.dt_s.is_finite() && s.dt_s <= self.nav.config.max_dt_s {
            self.last_cycle = CycleKind::AverageG;
            match self.nav.step(&s) {
                Ok(()) => self.counters.accepted += 1,
                Err(r) => {
                    self.used_delta_v = false;
                    self.counters.record_reject(r);
                }
            }
            return Ok(());
        }
        self.last_cycle = CycleKind::Precision;
        match self.nav.check_long_cycle(&s) {
            Ok(()) => {
                self.counters.accepted += 1;
                self.long_step(&s, orbit_provided)
            }
            Err(r) => {
                self.used_delta_v = false;
                self.counters.record_reject(r);
                if r == RejectReason::BadTimeTag || !(s.dt_s.is_finite() && s.dt_s > 0.0) {
                    return Ok(());
                }
                // Free fall with the attitude held, so the state keeps up with time.
                let mut free = s;
                free.delta_v_imu_mps = Vector3::zeros();
                free.delta_theta_imu_rad = Vector3::zeros();
                self.long_step(&free, orbit_provided)
            }
        }
    }

    /// Strapdown attitude and precision orbit over a long cycle (the orbit is left for the
    /// caller to replace when `orbit_provided` and no delta-v was sensed).
    fn long_step(&mut self, s: &ImuSample, orbit_provided: bool) -> Result<(), MissionError> {
        let st = self.nav.state();
        let q_imu_to_body = self.nav.mount.q_body_to_sensor.inverse();
        let dtheta_body = q_imu_to_body * s.delta_theta_imu_rad;
        let q_mid = UnitQuaternion::from_scaled_axis(-0.5 * dtheta_body) * st.q_eci_to_body;
        let q_new = UnitQuaternion::from_scaled_axis(-dtheta_body) * st.q_eci_to_body;
        let dv_eci = q_mid.inverse() * (q_imu_to_body * s.delta_v_imu_mps);
        let t0 = st.t_s;
        let t1 = t0 + s.dt_s;
        let err = nav_err(t1, "coast propagation of the orbiter's state");
        let (r, v) = if orbit_provided && dv_eci.norm() == 0.0 {
            (st.r_eci_m, st.v_eci_mps)
        } else if dv_eci.norm() > 0.0 {
            let tm = t0 + 0.5 * s.dt_s;
            let a = self
                .extrapolate(st.r_eci_m, st.v_eci_mps, t0, tm)
                .map_err(&err)?;
            let b = self.extrapolate(a.0, a.1 + dv_eci, tm, t1).map_err(&err)?;
            self.nav.delta_v_total_eci_mps += dv_eci;
            b
        } else {
            self.extrapolate(st.r_eci_m, st.v_eci_mps, t0, t1)
                .map_err(&err)?
        };
        self.nav.set_state(InertialState {
            t_s: t1,
            r_eci_m: r,
            v_eci_mps: v,
            q_eci_to_body: q_new,
        });
        Ok(())
    }

    fn extrapolate(
        &self,
        r: Vector3<f64>,
        v: Vector3<f64>,
        t0: f64,
        t1: f64,
    ) -> Result<(Vector3<f64>, Vector3<f64>), GncError> {
        let out = precision_extrapolate(self.mu, &self.gravity, &self.precision, r, v, t0, t1)?;
        Ok((out.r_eci, out.v_eci))
    }

    /// The orbiter's W at `t_s` (extrapolated from the anchor, which then moves to `t_s`).
    /// After a burn ([`Self::reanchor`]) the anchor first moves to the onboard state, its W
    /// extrapolated there along the anchor's coast.
    pub fn w_at(&mut self, t_s: f64) -> Result<Matrix6<f64>, MissionError> {
        if self.reanchor_pending {
            self.reanchor_pending = false;
            let s = self.nav.state();
            let w = self.extrapolate_anchor(s.t_s)?.w;
            self.anchor = Anchor {
                t_s: s.t_s,
                r: s.r_eci_m,
                v: s.v_eci_mps,
                w,
            };
        }
        self.anchor = self.extrapolate_anchor(t_s)?;
        Ok(self.anchor.w)
    }

    /// The anchor extrapolated to `t_s` along its coast (itself when already there).
    fn extrapolate_anchor(&self, t_s: f64) -> Result<Anchor, MissionError> {
        let a = self.anchor;
        if (t_s - a.t_s).abs() <= 1e-9 {
            return Ok(a);
        }
        let mut w = a.w;
        let out = precision_extrapolate_w(
            self.mu,
            &self.gravity,
            &self.precision,
            a.r,
            a.v,
            a.t_s,
            t_s,
            &mut w,
            0,
        )
        .map_err(nav_err(t_s, "extrapolation of the orbiter's W"))?;
        Ok(Anchor {
            t_s,
            r: out.r_eci,
            v: out.v_eci,
            w,
        })
    }

    /// After a burn: the anchor moves to the onboard state, keeping its W, at the next
    /// [`Self::w_at`] (the jet pulses of the proximity phases end every few seconds; W is
    /// only needed at a record or a navigation mark).
    pub fn reanchor(&mut self) {
        self.reanchor_pending = true;
    }

    /// Replace the W (from the relative filter's orbiter rows) at the current state.
    pub fn set_w(&mut self, w: Matrix6<f64>) {
        self.reanchor_pending = false;
        let s = self.nav.state();
        self.anchor = Anchor {
            t_s: s.t_s,
            r: s.r_eci_m,
            v: s.v_eci_mps,
            w,
        };
    }
}

//! Coast attitude control: a reaction-jet digital autopilot (DAP) in the manner of the
//! Space Shuttle on-orbit DAP.
//!
//! \[RECON\] The seed's coast attitude control (9.6.3, 9.8.4) is TBD; this design follows the
//! public description of the Shuttle orbiter's on-orbit (RCS) DAP: a fixed-rate cycle, a
//! per-axis phase plane with attitude deadbands and rate limits, automatic eigenaxis
//! maneuvers at a selected maneuver rate, and table-driven jet selection (primary or vernier
//! jets), with translation commands flown with attitude hold.
//!
//! # Design
//!
//! **Reference.** Every cycle the DAP forms a reference attitude `q_eci_to_ref` and rate
//! `omega_ref` (reference axes) from its mode:
//! * [`DapMode::AttitudeHold`]: a fixed inertial attitude, zero rate;
//! * [`DapMode::LvlhHold`]: a fixed attitude relative to LVLH, rotating at the orbital rate
//!   (target tracking, local-vertical flight): `q_ref = q_lvlh_to_body * q_eci_to_lvlh(r, v)`,
//!   `omega_ref = q_lvlh_to_body * (0, 0, |r x v|/r^2)`;
//! * [`DapMode::Maneuver`]: a list of waypoint attitudes (one for an eigenaxis maneuver, two
//!   for a memo roll-pitch, see `attitude::memo::plan_pointing`), each reached by an
//!   eigenaxis slew, the last one held;
//! * [`DapMode::Track`]: an externally supplied reference (updated by the caller);
//! * [`DapMode::InertialRateHold`]: a commanded body rate, attitude ignored (rate-only
//!   phase plane);
//! * [`DapMode::FreeDrift`]: no rotation firings (translation still flown).
//!
//! When the error from the mode's target exceeds `auto_maneuver_threshold_rad` (and on entry
//! to `Maneuver`), the DAP plans an [`EigenaxisSlew`] from the current attitude at
//! `maneuver_rate_rad_s`, with ramps at `maneuver_accel_fraction` of the weakest axis's jet
//! acceleration, and tracks it; so the body rate stays within the maneuver rate plus the rate
//! deadband. A slew ends when its profile is done and every axis is inside its deadbands.
//!
//! **Phase plane** ([`phase_plane_axis`], per body axis, on the attitude error `e` and rate
//! error `w` relative to the reference): the plane is divided by the deadband lines
//! `e = +-DB` (moved inward by one cycle of travel `w T` and by the stopping distance
//! `w|w|/(2a)` of outward motion, the parabolic switch curves) into three zones, each with an
//! allowed rate band:
//! * beyond `+DB`: `[-RL, -w_drift]` (come back at the drift rate),
//! * beyond `-DB`: `[w_drift, RL]`,
//! * inside: `[-RL, RL]` (the rate limit lines).
//!
//! If `w` is outside the band, a firing toward the zone's target rate (`-w_drift`, `+w_drift`
//! or `sgn(w) w_drift`; 0 in rate-only control) is timed as `|dw|/a` (`a` the on-axis acceleration of that sense's jet
//! set), raised to the minimum on-time and cut to the cycle, and fired only if it brings `w`
//! closer to the band (so a minimum impulse bigger than the band does not chatter). The
//! resulting limit cycle drifts between the deadbands at about `w_drift`, bounced by single
//! minimum impulses.
//!
//! **Translation with attitude hold.** The translation requests (from `control::translation`)
//! fire their jet sets, whose torques are known from the jet table: the phase plane is fed
//! the rate error *predicted at the end of the cycle* including the translation jets'
//! angular acceleration times their on-times (feed-forward), so the rotation jets fire
//! against that torque in the same cycle instead of a cycle later. Attitude hold has
//! priority: if the translation jets would change an axis's rate by more than
//! `translation_authority_fraction` of what that axis's rotation jets can remove in one
//! cycle, all translation on-times of the cycle are scaled down in proportion; a scaled
//! piece below the jets' minimum on-time is accumulated and fired as one minimum-impulse
//! piece when the accumulated time reaches it (deterministic duty cycling). The translation
//! law asks again next cycle from the remaining delta-v.
//!
//! **Jets.** Per-axis (sense, on-time) rotation requests and the translation requests are
//! merged by [`JetSelector::combine`].
//!
//! # Recommended values (for the vehicle/mission TOML; public Shuttle on-orbit DAP figures as
//! given in the project brief, to be checked against the Shuttle Crew Operations Manual DAP
//! tables)
//!
//! | field | primary (DAP B) | vernier | note |
//! |---|---|---|---|
//! | `cycle_s` | 0.08 s | 0.08 s | 12.5 Hz on-orbit DAP cycle |
//! | `attitude_deadband_rad` | 1 deg (DAP A: 5 deg) | 0.5 deg (down to 0.1) | deadbands 0.5-5 deg |
//! | `rate_deadband_rad_s` | 0.1 deg/s (0.2 for DAP A) | 0.01 deg/s | rate limits 0.01-0.2 deg/s |
//! | `maneuver_rate_rad_s` | 0.5 deg/s | 0.2 deg/s | |
//! | jets min on-time | 80 ms | 40 ms | from the jet table |
//! | `drift_rate_fraction` | 0.5 | 0.5 | \[RECON\] |
//! | `maneuver_accel_fraction` | 0.25 | 0.25 | \[RECON\] margin for cross-coupling |
//! | `auto_maneuver_threshold_rad` | 2 x deadband | 2 x deadband | \[RECON\] |
//! | `translation_authority_fraction` | 0.5 | 0.5 | \[RECON\] |

use super::check_positive;
use super::jet_select::{AxisFiring, JetCommands, JetGroup, JetSelector};
use crate::GncError;
use crate::attitude::quat::{
    attitude_error_body, omega_lvlh_in_lvlh, q_eci_to_lvlh, rate_error_body,
};
use crate::attitude::slew::EigenaxisSlew;
use nalgebra::{UnitQuaternion, Vector3};

/// Per-axis phase-plane parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxisLaw {
    /// Attitude deadband DB, rad (`f64::INFINITY` for rate-only control).
    pub deadband_rad: f64,
    /// Rate limit RL about the reference rate, rad/s.
    pub rate_limit_rad_s: f64,
    /// Drift rate back toward the centre after a deadband firing, rad/s (<= RL).
    pub drift_rate_rad_s: f64,
    /// On-axis angular acceleration of the positive-sense jet set, rad/s^2.
    pub accel_pos: f64,
    /// On-axis angular acceleration magnitude of the negative-sense jet set, rad/s^2.
    pub accel_neg: f64,
    /// Minimum on-time of the jets, s.
    pub min_on_time_s: f64,
    /// Cycle, s.
    pub cycle_s: f64,
}

fn distance_to_band(w: f64, lo: f64, hi: f64) -> f64 {
    if w < lo {
        lo - w
    } else if w > hi {
        w - hi
    } else {
        0.0
    }
}

/// The DAP phase plane of one axis (see the module documentation): attitude error `e` (rad)
/// and rate error `w` (rad/s) relative to the reference. Returns the torque sense and on-time.
/// Pure; cannot fail (non-finite inputs or a zero acceleration give no firing).
#[must_use]
pub fn phase_plane_axis(e: f64, w: f64, law: &AxisLaw) -> AxisFiring {
    if e.is_nan() || !w.is_finite() {
        return AxisFiring::OFF;
    }
    let rl = law.rate_limit_rad_s.max(0.0);
    let wd = law.drift_rate_rad_s.clamp(0.0, rl);
    let db = law.deadband_rad;
    // Attitude at the next sample (a crossing is seen one cycle late otherwise), plus the
    // distance an outward motion needs to stop under full braking.
    let e_next = e + w * law.cycle_s.max(0.0);
    let e_stop_pos = if w > 0.0 && law.accel_neg > 0.0 {
        e_next + w * w / (2.0 * law.accel_neg)
    } else {
        e_next
    };
    let e_stop_neg = if w < 0.0 && law.accel_pos > 0.0 {
        e_next - w * w / (2.0 * law.accel_pos)
    } else {
        e_next
    };
    let (lo, hi, target) = if e.is_finite() && e_stop_pos > db {
        (-rl, -wd, -wd)
    } else if e.is_finite() && e_stop_neg < -db {
        (wd, rl, wd)
    } else if db.is_finite() {
        (-rl, rl, wd * w.signum())
    } else {
        // Rate-only control: back to the commanded rate itself.
        (-rl, rl, 0.0)
    };
    let d0 = distance_to_band(w, lo, hi);
    if d0 <= 0.0 {
        return AxisFiring::OFF;
    }
    let u: i8 = if w > hi { -1 } else { 1 };
    let a = if u > 0 { law.accel_pos } else { law.accel_neg };
    if !(a > 0.0 && law.cycle_s > 0.0) {
        return AxisFiring::OFF;
    }
    let on = ((w - target).abs() / a)
        .max(law.min_on_time_s)
        .min(law.cycle_s);
    let w_after = w + f64::from(u) * a * on;
    if distance_to_band(w_after, lo, hi) >= d0 {
        return AxisFiring::OFF;
    }
    AxisFiring { u, on_time_s: on }
}

/// DAP configuration (see the module table for recommended values and sources).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CoastDapConfig {
    /// DAP cycle, s.
    pub cycle_s: f64,
    /// Jet group used for rotation and translation.
    pub jet_group: JetGroup,
    /// Attitude deadband per body axis (roll, pitch, yaw), rad.
    pub attitude_deadband_rad: Vector3<f64>,
    /// Rate limit (rate deadband) per body axis about the reference rate, rad/s.
    pub rate_deadband_rad_s: Vector3<f64>,
    /// Drift rate after a deadband firing, as a fraction of the rate deadband (0..1].
    pub drift_rate_fraction: f64,
    /// Eigenaxis maneuver rate, rad/s.
    pub maneuver_rate_rad_s: f64,
    /// Maneuver ramp acceleration as a fraction of the weakest axis's jet acceleration.
    pub maneuver_accel_fraction: f64,
    /// Hold-mode error (norm, rad) above which an automatic maneuver is planned.
    pub auto_maneuver_threshold_rad: f64,
    /// Largest share (0..1] of an axis's one-cycle rotation authority that the translation
    /// jets' torque may use before the translation is throttled.
    pub translation_authority_fraction: f64,
}

impl CoastDapConfig {
    /// Primary-jet DAP (Shuttle "DAP B"-like): 0.08 s cycle, 1 deg deadband, 0.1 deg/s rate
    /// limit, 0.5 deg/s maneuvers.
    #[must_use]
    pub fn primary() -> Self {
        Self {
            cycle_s: 0.08,
            jet_group: JetGroup::Primary,
            attitude_deadband_rad: Vector3::repeat(1f64.to_radians()),
            rate_deadband_rad_s: Vector3::repeat(0.1f64.to_radians()),
            drift_rate_fraction: 0.5,
            maneuver_rate_rad_s: 0.5f64.to_radians(),
            maneuver_accel_fraction: 0.25,
            auto_maneuver_threshold_rad: 2f64.to_radians(),
            translation_authority_fraction: 0.5,
        }
    }

    /// Vernier-jet DAP: 0.08 s cycle, 0.5 deg deadband, 0.01 deg/s rate limit, 0.2 deg/s
    /// maneuvers.
    #[must_use]
    pub fn vernier() -> Self {
        Self {
            cycle_s: 0.08,
            jet_group: JetGroup::Vernier,
            attitude_deadband_rad: Vector3::repeat(0.5f64.to_radians()),
            rate_deadband_rad_s: Vector3::repeat(0.01f64.to_radians()),
            drift_rate_fraction: 0.5,
            maneuver_rate_rad_s: 0.2f64.to_radians(),
            maneuver_accel_fraction: 0.25,
            auto_maneuver_threshold_rad: 1f64.to_radians(),
            translation_authority_fraction: 0.5,
        }
    }

    /// Check every value's domain.
    ///
    /// # Errors
    /// [`GncError::InvalidConfig`] naming the first bad field.
    pub fn validate(&self) -> Result<(), GncError> {
        const L: &str = "coast_dap";
        check_positive(L, "cycle_s", self.cycle_s)?;
        for k in 0..3 {
            check_positive(L, "attitude_deadband_rad", self.attitude_deadband_rad[k])?;
            check_positive(L, "rate_deadband_rad_s", self.rate_deadband_rad_s[k])?;
        }
        check_positive(L, "drift_rate_fraction", self.drift_rate_fraction)?;
        if self.drift_rate_fraction > 1.0 {
            return Err(GncError::InvalidConfig {
                law: L,
                field: "drift_rate_fraction",
                value: self.drift_rate_fraction,
                reason: "must not exceed 1",
            });
        }
        check_positive(L, "maneuver_rate_rad_s", self.maneuver_rate_rad_s)?;
        check_positive(L, "maneuver_accel_fraction", self.maneuver_accel_fraction)?;
        check_positive(
            L,
            "auto_maneuver_threshold_rad",
            self.auto_maneuver_threshold_rad,
        )?;
        check_positive(
            L,
            "translation_authority_fraction",
            self.translation_authority_fraction,
        )
    }
}

/// DAP mode.
#[derive(Debug, Clone, PartialEq)]
pub enum DapMode {
    /// No rotation firings.
    FreeDrift,
    /// Hold an inertial attitude.
    AttitudeHold {
        /// Target attitude.
        q_eci_to_target: UnitQuaternion<f64>,
    },
    /// Hold an attitude relative to LVLH (rotating at the orbital rate).
    LvlhHold {
        /// Body attitude relative to LVLH, `v_body = q_lvlh_to_body * v_lvlh`.
        q_lvlh_to_body: UnitQuaternion<f64>,
    },
    /// Hold a body rate, attitude ignored.
    InertialRateHold {
        /// Commanded body rate, rad/s.
        omega_body: Vector3<f64>,
    },
    /// Fly eigenaxis slews through the waypoints, then hold the last.
    Maneuver {
        /// Waypoint attitudes, in order.
        waypoints: Vec<UnitQuaternion<f64>>,
    },
    /// Follow an external reference (the caller updates it each cycle).
    Track {
        /// Reference attitude.
        q_eci_to_ref: UnitQuaternion<f64>,
        /// Reference angular velocity, reference axes, rad/s.
        omega_ref_ref: Vector3<f64>,
    },
}

/// Navigated state and requests of one DAP cycle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DapInput {
    /// Mission time, s.
    pub t_s: f64,
    /// Navigated attitude.
    pub q_eci_to_body: UnitQuaternion<f64>,
    /// Navigated body rate (rate gyros), rad/s.
    pub omega_body: Vector3<f64>,
    /// Navigated position, ECI, m (used by LVLH hold).
    pub r_eci: Vector3<f64>,
    /// Navigated velocity, ECI, m/s (used by LVLH hold).
    pub v_eci: Vector3<f64>,
    /// Translation requests per body axis (from `control::translation`), or all OFF.
    pub translation: [AxisFiring; 3],
}

/// Output of one DAP cycle.
#[derive(Debug, Clone, PartialEq)]
pub struct DapOutput {
    /// Jet commands: (jet index, on-time from cycle start, s).
    pub jets: JetCommands,
    /// Rotation requests per axis.
    pub rotation: [AxisFiring; 3],
    /// Translation firings actually commanded (after throttling for attitude hold).
    pub translation: [AxisFiring; 3],
    /// Attitude error relative to the reference, body axes, rad.
    pub att_err_body: Vector3<f64>,
    /// Rate error relative to the reference, body axes, rad/s.
    pub rate_err_body: Vector3<f64>,
    /// True while a slew is in progress.
    pub maneuvering: bool,
}

/// The coast DAP: mode logic, maneuver planning and the per-axis phase planes.
#[derive(Debug, Clone)]
pub struct CoastDap {
    cfg: CoastDapConfig,
    selector: JetSelector,
    laws: [AxisLaw; 3],
    mode: DapMode,
    slew: Option<EigenaxisSlew>,
    waypoint: usize,
    plan_pending: bool,
    /// Throttled translation time carried over per axis (sense, s).
    translation_credit: [(i8, f64); 3],
}

impl CoastDap {
    /// A DAP in free drift.
    ///
    /// # Errors
    /// [`GncError::InvalidConfig`] if `cfg` fails [`CoastDapConfig::validate`].
    pub fn new(cfg: CoastDapConfig, selector: JetSelector) -> Result<Self, GncError> {
        cfg.validate()?;
        let laws = Self::laws(&cfg, &selector);
        Ok(Self {
            cfg,
            selector,
            laws,
            mode: DapMode::FreeDrift,
            slew: None,
            waypoint: 0,
            plan_pending: false,
            translation_credit: [(0, 0.0); 3],
        })
    }

    fn laws(cfg: &CoastDapConfig, sel: &JetSelector) -> [AxisLaw; 3] {
        [0usize, 1, 2].map(|k| {
            let g = cfg.jet_group;
            let set_min_on = |u: i8| sel.set_min_on_time(sel.rotation_set(g, k, u));
            AxisLaw {
                deadband_rad: cfg.attitude_deadband_rad[k],
                rate_limit_rad_s: cfg.rate_deadband_rad_s[k],
                drift_rate_rad_s: cfg.drift_rate_fraction * cfg.rate_deadband_rad_s[k],
                accel_pos: sel.control_accel(g, k, 1),
                accel_neg: sel.control_accel(g, k, -1),
                min_on_time_s: set_min_on(1).max(set_min_on(-1)),
                cycle_s: cfg.cycle_s,
            }
        })
    }

    /// Replace the per-axis attitude deadband (rad) and rate deadband (the phase plane's rate
    /// limit, rad/s) and rebuild the axis laws; the rest of the configuration is kept. The
    /// docking coast of 9.10.2 (part3 section 7.8: the last feet are coasted) holds the
    /// target's rate more tightly than the group's configured deadbands do.
    ///
    /// # Errors
    /// [`GncError::InvalidConfig`] if the new configuration fails [`CoastDapConfig::validate`]
    /// (the DAP is then unchanged).
    pub fn set_deadbands(
        &mut self,
        attitude_deadband_rad: Vector3<f64>,
        rate_deadband_rad_s: Vector3<f64>,
    ) -> Result<(), GncError> {
        let cfg = CoastDapConfig {
            attitude_deadband_rad,
            rate_deadband_rad_s,
            ..self.cfg
        };
        cfg.validate()?;
        self.laws = Self::laws(&cfg, &self.selector);
        self.cfg = cfg;
        Ok(())
    }

    /// Replace the slew rate of the maneuvers planned from now on (rad/s).
    ///
    /// # Errors
    /// [`GncError::InvalidConfig`] for a rate that is not finite and positive.
    pub fn set_maneuver_rate(&mut self, maneuver_rate_rad_s: f64) -> Result<(), GncError> {
        let cfg = CoastDapConfig {
            maneuver_rate_rad_s,
            ..self.cfg
        };
        cfg.validate()?;
        self.cfg = cfg;
        Ok(())
    }

    /// Replace the jet selector (after a mass-property update).
    pub fn set_selector(&mut self, selector: JetSelector) {
        self.laws = Self::laws(&self.cfg, &selector);
        self.selector = selector;
    }

    /// Configuration.
    #[must_use]
    pub fn config(&self) -> &CoastDapConfig {
        &self.cfg
    }

    /// The jet selector.
    #[must_use]
    pub fn selector(&self) -> &JetSelector {
        &self.selector
    }

    /// Per-axis phase-plane parameters in use.
    #[must_use]
    pub fn axis_laws(&self) -> &[AxisLaw; 3] {
        &self.laws
    }

    /// Current mode.
    #[must_use]
    pub fn mode(&self) -> &DapMode {
        &self.mode
    }

    /// The slew in progress, if any.
    #[must_use]
    pub fn slew(&self) -> Option<&EigenaxisSlew> {
        self.slew.as_ref()
    }

    /// Index of the maneuver waypoint being flown to.
    #[must_use]
    pub fn waypoint(&self) -> usize {
        self.waypoint
    }

    /// Change mode; takes effect at the next [`CoastDap::update`]. Entering `Maneuver` plans
    /// a slew to the first waypoint from the attitude at that update.
    pub fn set_mode(&mut self, mode: DapMode) {
        self.plan_pending = matches!(mode, DapMode::Maneuver { .. });
        self.mode = mode;
        self.slew = None;
        self.waypoint = 0;
    }

    /// The mode's target (attitude, rate in target axes) at this cycle, or `None` for the
    /// attitude-free modes.
    fn target(&self, input: &DapInput) -> Option<(UnitQuaternion<f64>, Vector3<f64>)> {
        match &self.mode {
            DapMode::FreeDrift | DapMode::InertialRateHold { .. } => None,
            DapMode::AttitudeHold { q_eci_to_target } => Some((*q_eci_to_target, Vector3::zeros())),
            DapMode::LvlhHold { q_lvlh_to_body } => {
                let q_lvlh = q_eci_to_lvlh(&input.r_eci, &input.v_eci);
                let w = omega_lvlh_in_lvlh(&input.r_eci, &input.v_eci);
                Some((q_lvlh_to_body * q_lvlh, q_lvlh_to_body * w))
            }
            DapMode::Maneuver { waypoints } => waypoints
                .get(self.waypoint.min(waypoints.len().saturating_sub(1)))
                .map(|q| (*q, Vector3::zeros())),
            DapMode::Track {
                q_eci_to_ref,
                omega_ref_ref,
            } => Some((*q_eci_to_ref, *omega_ref_ref)),
        }
    }

    fn plan(&mut self, input: &DapInput, q_target: &UnitQuaternion<f64>) {
        let a_min = (0..3)
            .map(|k| self.laws[k].accel_pos.min(self.laws[k].accel_neg))
            .fold(f64::INFINITY, f64::min);
        let accel = self.cfg.maneuver_accel_fraction * if a_min.is_finite() { a_min } else { 0.0 };
        self.slew = Some(EigenaxisSlew::new(
            &input.q_eci_to_body,
            q_target,
            self.cfg.maneuver_rate_rad_s,
            accel,
            input.t_s,
        ));
    }

    /// Body-rate change (rad/s) that translation firings will cause in one cycle.
    fn translation_rate_change(&self, translation: &[AxisFiring; 3]) -> Vector3<f64> {
        let mut dw = Vector3::zeros();
        for (k, f) in translation.iter().enumerate() {
            if f.u != 0 && f.on_time_s > 0.0 {
                let set = self.selector.translation_set(self.cfg.jet_group, k, f.u);
                dw += set.angular_accel * f.on_time_s.min(self.cfg.cycle_s);
            }
        }
        dw
    }

    /// Throttle the translation requests so their torque uses at most the configured share
    /// of each axis's one-cycle rotation authority (attitude hold has priority).
    fn limit_translation(&mut self, requested: &[AxisFiring; 3]) -> [AxisFiring; 3] {
        for (k, f) in requested.iter().enumerate() {
            if f.u != self.translation_credit[k].0 {
                self.translation_credit[k] = (f.u, 0.0);
            }
        }
        let dw = self.translation_rate_change(requested);
        let mut scale: f64 = 1.0;
        for k in 0..3 {
            let law = &self.laws[k];
            // The rotation jets must push against the translation's rate change.
            let a = if dw[k] > 0.0 {
                law.accel_neg
            } else {
                law.accel_pos
            };
            let authority = self.cfg.translation_authority_fraction * a * self.cfg.cycle_s;
            if dw[k].abs() > authority {
                scale = scale.min(authority / dw[k].abs());
            }
        }
        if scale >= 1.0 {
            return *requested;
        }
        let g = self.cfg.jet_group;
        let mut out = *requested;
        for (k, f) in out.iter_mut().enumerate() {
            if f.u == 0 {
                continue;
            }
            let t = f.on_time_s * scale;
            let min_on = self
                .selector
                .set_min_on_time(self.selector.translation_set(g, k, f.u));
            *f = if t >= min_on {
                AxisFiring {
                    u: f.u,
                    on_time_s: t,
                }
            } else {
                let credit = &mut self.translation_credit[k].1;
                *credit += t;
                if *credit >= min_on {
                    *credit -= min_on;
                    AxisFiring {
                        u: f.u,
                        on_time_s: min_on,
                    }
                } else {
                    AxisFiring::OFF
                }
            };
        }
        out
    }

    fn inside_deadbands(&self, e: &Vector3<f64>, w: &Vector3<f64>) -> bool {
        (0..3).all(|k| {
            e[k].abs() <= self.cfg.attitude_deadband_rad[k]
                && w[k].abs() <= self.cfg.rate_deadband_rad_s[k]
        })
    }

    /// One DAP cycle. Cannot fail.
    pub fn update(&mut self, input: &DapInput) -> DapOutput {
        let g = self.cfg.jet_group;
        let mut rotation = [AxisFiring::OFF; 3];
        let mut e = Vector3::zeros();
        let mut w = Vector3::zeros();
        let mut maneuvering = false;
        let translation = if matches!(self.mode, DapMode::FreeDrift) {
            input.translation
        } else {
            self.limit_translation(&input.translation)
        };
        if let DapMode::InertialRateHold { omega_body } = self.mode {
            w = input.omega_body - omega_body;
            let w_pred = w + self.translation_rate_change(&translation);
            for k in 0..3 {
                let law = AxisLaw {
                    deadband_rad: f64::INFINITY,
                    ..self.laws[k]
                };
                rotation[k] = phase_plane_axis(0.0, w_pred[k], &law);
            }
        } else if let Some((mut q_t, mut w_t)) = self.target(input) {
            if self.plan_pending {
                self.plan_pending = false;
                self.plan(input, &q_t);
            }
            if self.slew.is_none()
                && attitude_error_body(&input.q_eci_to_body, &q_t).norm()
                    > self.cfg.auto_maneuver_threshold_rad
            {
                self.plan(input, &q_t);
            }
            if let Some(slew) = self.slew {
                let r = slew.reference(input.t_s, &q_t, &w_t);
                let ee = attitude_error_body(&input.q_eci_to_body, &r.q_eci_to_ref);
                let ww = rate_error_body(
                    &input.omega_body,
                    &input.q_eci_to_body,
                    &r.q_eci_to_ref,
                    &r.omega_ref_ref,
                );
                if r.done && self.inside_deadbands(&ee, &ww) {
                    self.slew = None;
                    let next = match &self.mode {
                        DapMode::Maneuver { waypoints } if self.waypoint + 1 < waypoints.len() => {
                            Some(waypoints[self.waypoint + 1])
                        }
                        _ => None,
                    };
                    if let Some(next) = next {
                        self.waypoint += 1;
                        self.plan(input, &next);
                        q_t = next;
                        w_t = Vector3::zeros();
                    }
                }
            }
            if let Some(slew) = self.slew {
                let r = slew.reference(input.t_s, &q_t, &w_t);
                q_t = r.q_eci_to_ref;
                w_t = r.omega_ref_ref;
                maneuvering = true;
            }
            e = attitude_error_body(&input.q_eci_to_body, &q_t);
            w = rate_error_body(&input.omega_body, &input.q_eci_to_body, &q_t, &w_t);
            let w_pred = w + self.translation_rate_change(&translation);
            for k in 0..3 {
                rotation[k] = phase_plane_axis(e[k], w_pred[k], &self.laws[k]);
            }
        }
        let jets = self
            .selector
            .combine(g, &rotation, &translation, self.cfg.cycle_s);
        DapOutput {
            jets,
            rotation,
            translation,
            att_err_body: e,
            rate_err_body: w,
            maneuvering,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn law() -> AxisLaw {
        AxisLaw {
            deadband_rad: 0.01,
            rate_limit_rad_s: 0.002,
            drift_rate_rad_s: 0.001,
            accel_pos: 0.004,
            accel_neg: 0.004,
            min_on_time_s: 0.08,
            cycle_s: 0.08,
        }
    }

    #[test]
    fn phase_plane_zones() {
        let l = law();
        // Inside, slow: nothing.
        assert_eq!(phase_plane_axis(0.0, 0.0005, &l), AxisFiring::OFF);
        // Beyond +DB, drifting out: fire negative.
        let f = phase_plane_axis(0.012, 0.0005, &l);
        assert_eq!(f.u, -1);
        // Beyond +DB but already coming back at the drift rate: nothing.
        assert_eq!(phase_plane_axis(0.012, -0.0015, &l), AxisFiring::OFF);
        // Over the rate limit inside the deadband: fire against it.
        let f = phase_plane_axis(0.0, 0.01, &l);
        assert_eq!(f.u, -1);
        assert!((f.on_time_s - 0.08).abs() < 1e-15, "cut to the cycle");
        // Parabolic anticipation: 0.009 rad with 0.002 rad/s outward stops at 0.0095 < DB: no
        // fire; with a weaker acceleration the stop point is beyond DB: fire.
        assert_eq!(phase_plane_axis(0.009, 0.0019, &l), AxisFiring::OFF);
        let weak = AxisLaw {
            accel_neg: 0.001,
            ..l
        };
        assert_eq!(phase_plane_axis(0.009, 0.0019, &weak).u, -1);
        // A minimum impulse bigger than the band does not chatter.
        let coarse = AxisLaw {
            accel_pos: 0.1,
            accel_neg: 0.1,
            ..l
        };
        assert_eq!(phase_plane_axis(0.0, -0.0021, &coarse), AxisFiring::OFF);
        // Rate-only (infinite deadband).
        let ro = AxisLaw {
            deadband_rad: f64::INFINITY,
            ..l
        };
        assert_eq!(phase_plane_axis(0.0, 0.003, &ro).u, -1);
        assert_eq!(phase_plane_axis(0.0, 0.001, &ro), AxisFiring::OFF);
    }
}

//! 9.8.1.2 Terminal Phase Braking Sequencing Program (sec. 4.1; part3 digest 2.3, 2.5,
//! 2.7; Fig. 4 lost, logic \[RECON] from the text).
//!
//! One call per cycle Delta_t_m with the current relative parameters. Per cycle:
//!
//! 1. Bookkeeping: the first call skips gates already inside the range; the zone-entry
//!    event fires when rho first falls below rho_u.
//! 2. While a commanded burn is pending or in progress (`t < t_ig + burn_settle_s`, or the
//!    executive's `maneuver_active`), nothing else is decided.
//! 3. Termination test (digest 2.7): rho_l <= rho <= rho_u, inside the cone gamma about i_s,
//!    nu_l <= |v_rel| <= nu_u -> [`ProximityEvent::BrakingComplete`]; the sequencer then
//!    idles and the executive hands over to station keeping.
//! 4. LOS-control mode (s_LAM = 0), every k4 cycles the range-rate check: **gate i is
//!    reached** when the range predicted at ignition, `rho + rho_dot delta_t_B`, is inside
//!    rho_Bi \[RECON: so that the braking burn, due delta_t_B later, happens at the gate];
//!    the state is predicted to t_ig = t + delta_t_B and, if the closing rate there exceeds
//!    rho_dot_Bi, a burn along the LOS brings it to rho_dot_Bi. Between gates the closing
//!    rate is kept inside the segment's limits: below rho_dot_min -> raised to
//!    rho_dot_min + k3; above rho_dot_max + Delta-v_LIM -> braked to rho_dot_max. Every
//!    range-rate burn also carries the LOS-rate correction at t_ig, if one is needed ("a
//!    combination of both"). Every k2 cycles with no range-rate burn: the LOS check, a
//!    correction at t_ig = now (small RCS, s_GM = 2) when omega_LOS > omega_L, to the target
//!    rate `los_rate_target_rad_s`. After the last
//!    gate, the **terminal stop** \[RECON]: when the range predicted at ignition reaches the
//!    hold range |rho_off|, the relative velocity (target LVLH) is nulled at t + delta_t_B.
//! 5. Lambert mode (s_LAM = 1): when rho <= (1 + k1) rho_Bi, the Lambert braking correction
//!    to the aim point rho_off ([`super::targeting::lambert_braking`]); no separate LOS
//!    corrections; the minimum closing rate is enforced only before the first gate (after
//!    it every arc is an intercept). After the last gate the terminal stop is made on
//!    arrival at the aim point (t_A).
//! 6. After a terminal stop, if the termination test still fails: too fast -> another
//!    stop; otherwise (range or cone) a CW zone-positioning transfer to the hold point
//!    ([`super::targeting::zone_positioning`]) ended by a stop at its arrival.
//!
//! Corrections below Delta-v_LIM are skipped. Range-rate, Lambert and terminal burns are
//! due at least delta_t_B after the decision (attitude maneuver).

use super::targeting::{
    lambert_braking, los_correction_dv, range_rate_dv, velocity_null_dv, zone_positioning,
};
use super::{BrakingConfig, BrakingMode, LosRead, TargetState, raw_relative_parameters};
use crate::error::GncError;
use crate::proximity::command::{
    AimPoint, EngineSelect, GuidanceMode, ManeuverKind, TranslationCommand,
};
use crate::proximity::events::{Events, ProximityEvent};
use crate::proximity::relative::RelativeParameters;
use crate::proximity::zone::ZoneTest;
use nalgebra::Vector3;

/// Where the braking sequence stands.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BrakingPhase {
    /// Not yet called.
    NotStarted,
    /// Before the first gate.
    Approach,
    /// Between gates; the value is the next gate's index.
    Gates(usize),
    /// After the last gate: closing on the hold range / aim point, or stopping there.
    Terminal,
    /// The termination test passed; hand over to station keeping.
    Complete,
}

/// Output of one braking cycle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BrakingOutput {
    /// Phase after this cycle.
    pub phase: BrakingPhase,
    /// A new command, due at its `t_ig_s` (the executive stores it and flies it then).
    pub command: Option<TranslationCommand>,
    /// Events of this cycle.
    pub events: Events,
    /// The termination test on this cycle's state.
    pub zone: ZoneTest,
    /// True while the sequencer waits for a commanded burn (no decisions made).
    pub waiting_for_burn: bool,
}

/// The braking sequencing program: configuration plus the little state the seed keeps
/// between cycles (i_prev, the cycle count for k2/k4, the pending burn, the aim point).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BrakingSequencer {
    cfg: BrakingConfig,
    cycle: u64,
    next_gate: usize,
    started: bool,
    zone_entered: bool,
    complete: bool,
    terminal_done: bool,
    busy_until_s: f64,
    last_t_s: f64,
    aim: Option<AimPoint>,
    dv_commanded_mps: f64,
    burns: u32,
}

const ROUTINE: &str = "braking::sequencing";

impl BrakingSequencer {
    /// A sequencer for `cfg`.
    ///
    /// # Errors
    /// [`GncError::InvalidConfig`] from [`BrakingConfig::validate`].
    pub fn new(cfg: BrakingConfig) -> Result<Self, GncError> {
        cfg.validate()?;
        Ok(Self {
            cfg,
            cycle: 0,
            next_gate: 0,
            started: false,
            zone_entered: false,
            complete: false,
            terminal_done: false,
            busy_until_s: f64::NEG_INFINITY,
            last_t_s: f64::NEG_INFINITY,
            aim: None,
            dv_commanded_mps: 0.0,
            burns: 0,
        })
    }

    /// The configuration.
    #[must_use]
    pub fn config(&self) -> &BrakingConfig {
        &self.cfg
    }

    /// Index of the next gate (`gates.len()` after the last).
    #[must_use]
    pub fn next_gate(&self) -> usize {
        self.next_gate
    }

    /// True after the termination test passed.
    #[must_use]
    pub fn is_complete(&self) -> bool {
        self.complete
    }

    /// Sum of the commanded |Delta-v|, m/s.
    #[must_use]
    pub fn dv_commanded_mps(&self) -> f64 {
        self.dv_commanded_mps
    }

    /// Number of commands issued.
    #[must_use]
    pub fn burns(&self) -> u32 {
        self.burns
    }

    /// The current aim point (Lambert or positioning transfer), if any.
    #[must_use]
    pub fn aim(&self) -> Option<AimPoint> {
        self.aim
    }

    /// Current phase.
    #[must_use]
    pub fn phase(&self) -> BrakingPhase {
        if self.complete {
            BrakingPhase::Complete
        } else if !self.started {
            BrakingPhase::NotStarted
        } else if self.next_gate >= self.cfg.gates.len() {
            BrakingPhase::Terminal
        } else if self.next_gate == 0 {
            BrakingPhase::Approach
        } else {
            BrakingPhase::Gates(self.next_gate)
        }
    }

    /// The earliest time the sequencer can decide again after a commanded burn
    /// (t_ig + burn_settle_s), s; `None` when no burn is pending. The executive may wake
    /// the flight software then.
    #[must_use]
    pub fn busy_until_s(&self) -> Option<f64> {
        (self.busy_until_s > self.last_t_s).then_some(self.busy_until_s)
    }

    /// Raw-data path (s_nav = raw): [`raw_relative_parameters`] then [`Self::cycle`].
    ///
    /// # Errors
    /// As the two calls.
    pub fn cycle_raw(
        &mut self,
        prev: &LosRead,
        now: &LosRead,
        target: &TargetState,
        maneuver_active: bool,
    ) -> Result<BrakingOutput, GncError> {
        let p = raw_relative_parameters(prev, now, target, self.cfg.mu_m3_s2)?;
        self.cycle(&p, maneuver_active)
    }

    /// One sequencing cycle on the relative parameters `p` (module doc).
    /// `maneuver_active`: the executive is still flying a commanded burn (no decision is
    /// made while it is true). The sequencer's state changes only when the call succeeds.
    ///
    /// # Errors
    /// [`GncError::NonFiniteInput`] / [`GncError::InvalidInput`] for bad parameters;
    /// [`GncError::TimeReversal`] when `p.t_s` is before the previous call's;
    /// [`GncError::ProximityKernel`] when a prediction, Lambert or CW solution fails.
    pub fn cycle(
        &mut self,
        p: &RelativeParameters,
        maneuver_active: bool,
    ) -> Result<BrakingOutput, GncError> {
        let last_t_s = self.last_t_s;
        super::super::checked_step(self, p, last_t_s, ROUTINE, |s| s.step(p, maneuver_active))
    }

    fn step(
        &mut self,
        p: &RelativeParameters,
        maneuver_active: bool,
    ) -> Result<BrakingOutput, GncError> {
        let cfg = self.cfg;
        self.last_t_s = p.t_s;
        let zone = cfg.zone.test(p);
        let mut events = Events::default();
        let out = move |s: &Self, command, events, waiting| BrakingOutput {
            phase: s.phase(),
            command,
            events,
            zone,
            waiting_for_burn: waiting,
        };
        if self.complete {
            return Ok(out(self, None, events, false));
        }
        self.cycle += 1;
        if !self.started {
            self.started = true;
            events.push(ProximityEvent::BrakingStarted {
                t_s: p.t_s,
                range_m: p.range_m,
                closing_mps: p.closing_rate_mps(),
            });
            while self.next_gate < cfg.gates.len()
                && cfg.gates.gates()[self.next_gate].range_m >= p.range_m
            {
                events.push(ProximityEvent::GateSkipped {
                    gate: self.next_gate,
                });
                self.next_gate += 1;
            }
        }
        if !self.zone_entered && p.range_m <= cfg.zone.range_max_m {
            self.zone_entered = true;
            events.push(ProximityEvent::EnterStationKeepingZone {
                t_s: p.t_s,
                range_m: p.range_m,
            });
        }
        if maneuver_active || p.t_s < self.busy_until_s {
            return Ok(out(self, None, events, true));
        }
        if zone.inside() {
            self.complete = true;
            self.aim = None;
            events.push(ProximityEvent::BrakingComplete {
                t_s: p.t_s,
                range_m: p.range_m,
                speed_mps: p.speed_rel_lvlh_mps(),
            });
            return Ok(out(self, None, events, false));
        }
        let cmd = match cfg.mode {
            BrakingMode::LosControl => self.los_mode(p, &zone, &mut events)?,
            BrakingMode::Lambert => self.lambert_mode(p, &zone, &mut events)?,
        };
        if let Some(c) = &cmd {
            self.busy_until_s = c.t_ig_s + cfg.burn_settle_s;
            self.dv_commanded_mps += c.dv_mps();
            self.burns += 1;
        }
        Ok(out(self, cmd, events, false))
    }

    /// The terminal stop / zone positioning logic shared by both modes. `Ok(None)` when it
    /// does not apply this cycle.
    fn terminal(
        &mut self,
        p: &RelativeParameters,
        zone: &ZoneTest,
    ) -> Result<Option<Option<TranslationCommand>>, GncError> {
        let cfg = self.cfg;
        let lead = cfg.ignition_delay_s;
        if let Some(aim) = self.aim {
            if self.next_gate < cfg.gates.len() {
                // A Lambert arc of an intermediate gate: the next gate re-targets it.
                return Ok(None);
            }
            if p.t_s + lead >= aim.t_arrive_s {
                self.aim = None;
                self.terminal_done = true;
                return Ok(Some(self.null_at(p, aim.t_arrive_s.max(p.t_s))?));
            }
            // Coasting on the last arc to its aim point.
            return Ok(Some(None));
        }
        if !self.terminal_done {
            return Ok(None);
        }
        // A stop was made and the termination test still fails.
        if p.speed_rel_lvlh_mps() > cfg.zone.speed_max_mps {
            return Ok(Some(self.null_at(p, p.t_s + lead)?));
        }
        if zone.in_range && zone.in_cone {
            // Too slow for nu_l (> 0): nothing sensible to command; wait.
            return Ok(Some(None));
        }
        let at = p.predict(cfg.mu_m3_s2, p.t_s + lead)?;
        let c = zone_positioning(&at, &cfg.zone.offset_lvlh_m(), cfg.positioning_time_s)?;
        self.aim = c.aim;
        Ok(Some(Some(c)))
    }

    fn null_at(
        &self,
        p: &RelativeParameters,
        t_ig_s: f64,
    ) -> Result<Option<TranslationCommand>, GncError> {
        let at = p.predict(self.cfg.mu_m3_s2, t_ig_s)?;
        let dv = velocity_null_dv(&at);
        Ok((dv.norm() >= self.cfg.dv_min_mps).then(|| {
            TranslationCommand::new(
                ManeuverKind::TerminalNull,
                &at,
                dv,
                EngineSelect::Rcs,
                GuidanceMode::ModifiedDeltaV,
                None,
            )
        }))
    }

    /// A range-rate correction to `closing_target` at t + delta_t_B (with the LOS part if
    /// `with_los`).
    fn range_rate_burn(
        &self,
        p: &RelativeParameters,
        closing_target: impl Fn(f64) -> Option<f64>,
        kind: ManeuverKind,
        with_los: bool,
    ) -> Result<Option<TranslationCommand>, GncError> {
        let cfg = self.cfg;
        let at = p.predict(cfg.mu_m3_s2, p.t_s + cfg.ignition_delay_s)?;
        let mut dv = match closing_target(at.closing_rate_mps()) {
            Some(c) => range_rate_dv(&at, c),
            None => Vector3::zeros(),
        };
        if with_los
            && let Some(l) =
                los_correction_dv(&at, cfg.los_rate_limit_rad_s, cfg.los_rate_target_rad_s)
        {
            dv += l;
        }
        Ok((dv.norm() >= cfg.dv_min_mps).then(|| {
            TranslationCommand::new(
                kind,
                &at,
                dv,
                EngineSelect::Rcs,
                GuidanceMode::ModifiedDeltaV,
                None,
            )
        }))
    }

    /// Distance flown while braking from the closing rate `closing` to `target` (m/s) at
    /// [`BrakingConfig::braking_accel_mps2`] (0 when impulsive or no braking is needed).
    fn burn_travel_m(&self, closing: f64, target: f64) -> f64 {
        let a = self.cfg.braking_accel_mps2;
        if a <= 0.0 || closing <= target {
            return 0.0;
        }
        let target = target.max(0.0);
        (closing * closing - target * target) / (2.0 * a)
    }

    /// Set the braking acceleration the gate and terminal tests use
    /// ([`BrakingConfig::braking_accel_mps2`]): the executive's current estimate (the mass
    /// changes as propellant is used). Non-finite or negative values are ignored.
    pub fn set_braking_accel(&mut self, accel_mps2: f64) {
        if accel_mps2.is_finite() && accel_mps2 >= 0.0 {
            self.cfg.braking_accel_mps2 = accel_mps2;
        }
    }

    fn after_gate(&self) -> Option<usize> {
        self.next_gate.checked_sub(1)
    }

    fn los_mode(
        &mut self,
        p: &RelativeParameters,
        zone: &ZoneTest,
        events: &mut Events,
    ) -> Result<Option<TranslationCommand>, GncError> {
        let cfg = self.cfg;
        if let Some(c) = self.terminal(p, zone)? {
            return Ok(c);
        }
        let n = cfg.gates.len();
        let lead = cfg.ignition_delay_s;
        let rho_ig = p.range_m + p.range_rate_mps * lead;
        let closing = p.closing_rate_mps();
        if self.next_gate >= n && rho_ig - self.burn_travel_m(closing, 0.0) <= cfg.zone.hold_range_m
        {
            self.terminal_done = true;
            return self.null_at(p, p.t_s + lead);
        }
        if self
            .cycle
            .is_multiple_of(u64::from(cfg.k4_range_rate_cycles))
        {
            if self.next_gate < n
                && rho_ig
                    - self.burn_travel_m(closing, cfg.gates.gates()[self.next_gate].closing_max_mps)
                    <= cfg.gates.gates()[self.next_gate].range_m
            {
                let i = self.next_gate;
                let g = cfg.gates.gates()[i];
                self.next_gate += 1;
                let c = self.range_rate_burn(
                    p,
                    |closing| (closing > g.closing_max_mps).then_some(g.closing_max_mps),
                    ManeuverKind::GateBraking { gate: i },
                    true,
                )?;
                events.push(ProximityEvent::GatePassed {
                    gate: i,
                    t_s: p.t_s,
                    range_m: p.range_m,
                    closing_mps: p.closing_rate_mps(),
                    burn: c.is_some(),
                });
                return Ok(c);
            }
            let (lo, hi) = cfg.gates.segment_limits(self.next_gate);
            if closing < lo {
                let target = lo + cfg.k3_closing_margin_mps;
                return self.range_rate_burn(
                    p,
                    |_| Some(target),
                    ManeuverKind::ClosingBoost {
                        after_gate: self.after_gate(),
                    },
                    true,
                );
            }
            if let Some(hi) = hi
                && closing > hi + cfg.dv_min_mps
            {
                return self.range_rate_burn(
                    p,
                    |c| (c > hi).then_some(hi),
                    ManeuverKind::SegmentBraking {
                        after_gate: self.after_gate(),
                    },
                    true,
                );
            }
        }
        if self.cycle.is_multiple_of(u64::from(cfg.k2_los_cycles))
            && let Some(dv) =
                los_correction_dv(p, cfg.los_rate_limit_rad_s, cfg.los_rate_target_rad_s)
            && dv.norm() >= cfg.dv_min_mps
        {
            return Ok(Some(TranslationCommand::new(
                ManeuverKind::LosCorrection,
                p,
                dv,
                EngineSelect::SmallRcs,
                GuidanceMode::TwoAxis,
                None,
            )));
        }
        Ok(None)
    }

    fn lambert_mode(
        &mut self,
        p: &RelativeParameters,
        zone: &ZoneTest,
        events: &mut Events,
    ) -> Result<Option<TranslationCommand>, GncError> {
        let cfg = self.cfg;
        if let Some(c) = self.terminal(p, zone)? {
            return Ok(c);
        }
        let n = cfg.gates.len();
        if self.next_gate < n {
            let i = self.next_gate;
            let g = cfg.gates.gates()[i];
            if p.range_m <= (1.0 + cfg.k1_gate_search) * g.range_m {
                let lb = lambert_braking(
                    p,
                    i,
                    g.range_m,
                    g.closing_max_mps,
                    &cfg.zone.offset_lvlh_m(),
                    cfg.mu_m3_s2,
                    cfg.ignition_delay_s,
                )?;
                self.next_gate += 1;
                self.aim = lb.command.aim;
                let burn = lb.command.dv_mps() >= cfg.dv_min_mps;
                events.push(ProximityEvent::GatePassed {
                    gate: i,
                    t_s: p.t_s,
                    range_m: p.range_m,
                    closing_mps: p.closing_rate_mps(),
                    burn,
                });
                return Ok(burn.then_some(lb.command));
            }
        }
        if self.aim.is_none() {
            if self.next_gate >= n {
                // No arc was flown (every gate was already inside the range at the start):
                // stop at the hold range as in the LOS mode.
                let rho_ig = p.range_m + p.range_rate_mps * cfg.ignition_delay_s;
                if rho_ig <= cfg.zone.hold_range_m {
                    self.terminal_done = true;
                    return self.null_at(p, p.t_s + cfg.ignition_delay_s);
                }
            }
            let (lo, _) = cfg.gates.segment_limits(self.next_gate);
            if self
                .cycle
                .is_multiple_of(u64::from(cfg.k4_range_rate_cycles))
                && p.closing_rate_mps() < lo
            {
                let target = lo + cfg.k3_closing_margin_mps;
                return self.range_rate_burn(
                    p,
                    |_| Some(target),
                    ManeuverKind::ClosingBoost {
                        after_gate: self.after_gate(),
                    },
                    false,
                );
            }
        }
        Ok(None)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::constants::MU_EARTH;
    use crate::proximity::gates::{BrakingGate, GateSchedule};

    fn state(t: f64, r_rel: Vector3<f64>, v_rel: Vector3<f64>) -> RelativeParameters {
        let r = 6_778_137.0;
        let v = (MU_EARTH / r).sqrt();
        RelativeParameters::from_lvlh(
            t,
            &Vector3::new(r, 0.0, 0.0),
            &Vector3::new(0.0, v, 0.0),
            &r_rel,
            &v_rel,
        )
        .unwrap()
    }

    #[test]
    fn first_cycle_starts_and_skips_passed_gates() {
        let mut b = BrakingSequencer::new(BrakingConfig::default()).unwrap();
        assert_eq!(b.phase(), BrakingPhase::NotStarted);
        // 800 m: inside the 6000 ft and 3000 ft gates.
        let out = b
            .cycle(
                &state(
                    0.0,
                    Vector3::new(0.0, -800.0, 0.0),
                    Vector3::new(0.0, 3.0, 0.0),
                ),
                false,
            )
            .unwrap();
        assert_eq!(b.next_gate(), 2);
        assert_eq!(out.phase, BrakingPhase::Gates(2));
        let skipped = out
            .events
            .iter()
            .filter(|e| matches!(e, ProximityEvent::GateSkipped { .. }))
            .count();
        assert_eq!(skipped, 2);
    }

    #[test]
    fn gate_braking_is_due_after_the_ignition_delay() {
        let cfg = BrakingConfig::default();
        let mut b = BrakingSequencer::new(cfg).unwrap();
        // Closing at 12 m/s, 2100 m: the 6000 ft (1828.8 m) gate is reached at ignition.
        let p = state(
            10.0,
            Vector3::new(0.0, -2100.0, 0.0),
            Vector3::new(0.0, 12.0, 0.0),
        );
        let out = b.cycle(&p, false).unwrap();
        let c = out.command.expect("gate burn");
        assert_eq!(c.kind, ManeuverKind::GateBraking { gate: 0 });
        assert!((c.t_ig_s - 40.0).abs() < 1e-12);
        // The burn leaves the gate's closing rate at t_ig.
        let at = p.predict(MU_EARTH, c.t_ig_s).unwrap();
        let after = at.with_chaser_dv(&c.dv_eci_mps).unwrap();
        assert!((after.closing_rate_mps() - 30.0 * crate::constants::FT).abs() < 1e-9);
        // Busy until t_ig + settle.
        let out = b.cycle(&p.predict(MU_EARTH, 12.0).unwrap(), false).unwrap();
        assert!(out.waiting_for_burn && out.command.is_none());
    }

    #[test]
    fn finite_braking_burn_starts_early_enough_to_end_at_the_gate() {
        // Closing at 12 m/s, 2400 m: with an impulsive burn the 6000 ft gate is not reached at
        // ignition (2400 - 12 x 30 = 2040 m > 1828.8 m); braking to 30 ft/s at 0.03 m/s^2
        // flies (12^2 - 9.144^2)/(2 x 0.03) = 1006 m, so the finite-burn test fires now.
        let p = state(
            10.0,
            Vector3::new(0.0, -2400.0, 0.0),
            Vector3::new(0.0, 12.0, 0.0),
        );
        let mut impulsive = BrakingSequencer::new(BrakingConfig::default()).unwrap();
        assert!(impulsive.cycle(&p, false).unwrap().command.is_none());
        let mut finite = BrakingSequencer::new(BrakingConfig::default()).unwrap();
        finite.set_braking_accel(0.03);
        let c = finite.cycle(&p, false).unwrap().command.expect("gate burn");
        assert_eq!(c.kind, ManeuverKind::GateBraking { gate: 0 });
        // Bad values are ignored, never stored.
        finite.set_braking_accel(f64::NAN);
        finite.set_braking_accel(-1.0);
        assert!((finite.cfg.braking_accel_mps2 - 0.03).abs() < 1e-15);
        // The terminal stop: past the last gate at 2 m/s, 420 m, 0.01 m/s^2 flies 200 m:
        // 420 - 2 x 30 - 200 = 160 m < the 304.8 m hold range, so the stop is commanded.
        let mut t = BrakingSequencer::new(BrakingConfig::default()).unwrap();
        t.set_braking_accel(0.01);
        let q = state(
            0.0,
            Vector3::new(0.0, -420.0, 0.0),
            Vector3::new(0.0, 2.0, 0.0),
        );
        let c = t.cycle(&q, false).unwrap().command.expect("terminal stop");
        assert_eq!(c.kind, ManeuverKind::TerminalNull);
        let mut t0 = BrakingSequencer::new(BrakingConfig::default()).unwrap();
        assert!(t0.cycle(&q, false).unwrap().command.is_none());
    }

    #[test]
    fn bad_config_and_time_reversal_are_typed_errors() {
        let mut cfg = BrakingConfig {
            k2_los_cycles: 0,
            ..BrakingConfig::default()
        };
        assert!(matches!(
            BrakingSequencer::new(cfg),
            Err(GncError::InvalidConfig {
                field: "k2_los_cycles",
                ..
            })
        ));
        cfg = BrakingConfig::default();
        cfg.gates = GateSchedule::new(&[BrakingGate::from_ft(900.0, 2.0, 1.0)]).unwrap();
        assert!(matches!(
            BrakingSequencer::new(cfg),
            Err(GncError::InvalidConfig { field: "gates", .. })
        ));
        let mut b = BrakingSequencer::new(BrakingConfig::default()).unwrap();
        let p = state(
            5.0,
            Vector3::new(0.0, -5000.0, 0.0),
            Vector3::new(0.0, 9.0, 0.0),
        );
        b.cycle(&p, false).unwrap();
        let q = state(
            4.0,
            Vector3::new(0.0, -5000.0, 0.0),
            Vector3::new(0.0, 9.0, 0.0),
        );
        assert!(matches!(
            b.cycle(&q, false),
            Err(GncError::TimeReversal { .. })
        ));
    }
}

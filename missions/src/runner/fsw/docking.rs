//! The automatic docking phase of the rendezvous sequence ("docking", `[rendezvous.docking]`):
//! from the station-keeping point to the probe-and-drogue contact, closed loop on docking
//! navigation (9.10.1, part3 section 6) and the 9.10.2 docking control law (part3 section 7).
//!
//! Each control cycle (`cycle`): the harness samples the docking sensor and hands the
//! frame to docking navigation (`super::docking_nav`); a solution with a rate becomes a
//! `DockingLawInput` (with the gyro rate and the flight software's own c.g. and jet
//! authority from its mass model and jet table), `DockingLaw::update` decides, and its
//! rotation and translation firings go to the jets through `JetSelector::combine`
//! (`Control::fire_direct`): the law flies attitude (its Phase 1 5 deg deadband attitude
//! logic, its Phase 2 probe and roll logic) and translation itself, the coast DAP drifts. A
//! cycle without a solution (a rejected frame, no rate yet) fires nothing.
//!
//! Events: "docking_phase" at each switch of the law (alignment, Phase 1 translation,
//! station keeping at the standoff, Phase 2), "docking_coast" for the last d feet (7.8:
//! in the law's rate-limiting zone once the estimated closing speed is in its band, at the
//! latest at d, or when docking navigation is lost in the zone): the law fires nothing more
//! and the sensor is no longer read; the contact segment, `runner::contact`, takes over by
//! geometry (the event says whether the closing speed is in the band); during the coast the coast DAP holds the body rate at the target frame's
//! estimated rate with the `coast_jets` (no translation) until the contact predicted from the
//! hand-over is `coast_hold_margin` ahead, then free drift ("docking_coast_hold_end"); once
//! the probe head's contact indicator comes on (the mechanism's discrete, `runner::contact`)
//! and until the capture latches close, a `post_contact_pulse` of translation along the
//! probe axis every `post_contact_interval` (the Shuttle's post-contact thrust) keeps the
//! head pressed into the cone ("docking_post_contact_thrust" at the first);
//! "docking_phase1_late" when Phase 1 misses its time limit and "docking_timeout" when the
//! phase ends without contact.

use super::control::Control;
use super::docking_nav::DockingNavSummary;
use crate::error::MissionError;
use crate::model::rendezvous::DockingSettings;
use gnc::control::jet_select::AxisFiring;
use gnc::docking_control::{DockingLaw, DockingLawInput, DockingPhase, JetAuthority, PortFrame};
use gnc::nav::docking::DockingSolution;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use sim::time::SimTime;
use vehicles::model::VehicleModel;

/// What the flight software hands the docking phase each cycle (sensor data only).
#[derive(Debug, Clone, Copy)]
pub(crate) struct DockingInputs {
    /// This cycle's docking-navigation solution (`None`: the frame was rejected).
    pub solution: Option<DockingSolution>,
    /// Body rate from the gyros, rad/s.
    pub omega_body: Vector3<f64>,
    /// Docking navigation's estimate of the target frame's inertial rate, body axes,
    /// rad/s.
    pub target_rate_body: Vector3<f64>,
    /// The c.g.'s gravity-gradient acceleration relative to the target frame, body axes,
    /// m/s^2 (`DockingLawInput::tidal_accel_body_mps2`).
    pub tidal_accel_body: Vector3<f64>,
    /// The probe head's contact indicator: touching the drogue, not captured.
    pub probe_contact: bool,
}

/// The docking phase's figures for `summary.json` (`rendezvous.docking`).
#[derive(Debug, Clone, Default, Serialize, Deserialize, PartialEq)]
pub struct DockingReport {
    /// Phase start, s.
    pub start_s: f64,
    /// Law cycles run.
    pub cycles: u64,
    /// Cycles without a usable solution (rejected frame or no rate yet).
    pub cycles_without_solution: u64,
    /// Attitude alignment done (Phase 1 translation starts), s after the phase start.
    pub aligned_after_s: Option<f64>,
    /// Station keeping at the standoff reached, s after the phase start.
    pub phase1_s: Option<f64>,
    /// Phase 1 reached the station within its limit (`phase1_timeout`).
    pub phase1_within_limit: bool,
    /// Phase 2 start, s after the phase start.
    pub phase2_after_s: Option<f64>,
    /// The coast over the last `coast_distance` began, s after the phase start.
    pub coast_after_s: Option<f64>,
    /// Estimated probe distance when the coast began, m.
    pub coast_probe_distance_m: Option<f64>,
    /// Closing speed (> 0 closing) of the last solution before contact, as the flight
    /// software estimated it: the c.g.-based range rate, the one the coast carries (the
    /// probe's own rate adds the relative rotation, which the coast rate hold stops), m/s.
    pub closing_speed_estimate_m_s: Option<f64>,
    /// Estimated probe lateral offset (TCS y, z) of that solution, m.
    pub probe_lateral_estimate_m: Option<[f64; 2]>,
    /// Propellant the law's firings used (the flight software's mass model), kg.
    pub propellant_kg: f64,
    /// Velocity change the law commanded (sum of |dv| per axis), m/s.
    pub commanded_dv_m_s: f64,
    /// Post-contact thrust pulses fired.
    #[serde(default)]
    pub post_contact_pulses: u32,
    /// How the phase ended: "coast_to_contact" (handed over to the contact mechanism),
    /// "timeout" (no hand-over), "propellant_depleted" (a tank of the law's jets ran dry
    /// before the hand-over: the law stops firing, the vehicle drifts) or "in_progress" (the
    /// run ended before any).
    pub outcome: String,
    /// The phase's timeout fired (also after a hand-over when the run went on: the contact
    /// attempt did not end the run with a hard dock).
    pub timed_out: bool,
    /// Docking navigation's frame counts.
    pub nav: DockingNavSummary,
    /// Truth (harness): |estimated - true r_S| of the last solution, m.
    pub nav_error_last_m: Option<f64>,
    /// Truth (harness): estimated probe distance of that last solution, m.
    pub nav_range_last_m: Option<f64>,
}

/// State of the docking phase.
pub(crate) struct DockingRun {
    s: DockingSettings,
    law: DockingLaw,
    port: PortFrame,
    next_cycle_s: f64,
    phase: DockingPhase,
    coasting: bool,
    /// The coast rate hold has ended at the predicted contact (free drift).
    hold_ended: bool,
    ended: bool,
    late_reported: bool,
    /// Estimated probe distance of the last law cycle, m.
    last_probe_distance_m: f64,
    /// The law's margin beyond the coast distance where its rate-limiting zone begins, m.
    zone_margin_m: f64,
    /// Next post-contact thrust pulse allowed, s.
    next_pct_s: f64,
    /// Figures.
    pub report: DockingReport,
}

fn law_err(t_s: f64) -> impl Fn(gnc::GncError) -> MissionError {
    move |source| MissionError::Control {
        t_s,
        what: "docking control law".into(),
        source,
    }
}

fn phase_text(p: DockingPhase) -> &'static str {
    match p {
        DockingPhase::Align => "phase 1: attitude alignment to the line of sight",
        DockingPhase::Approach => "phase 1: translation to the station-keeping point",
        DockingPhase::StationKeep => "station keeping at the standoff",
        DockingPhase::Final => "phase 2: final approach (IP2FLG)",
        DockingPhase::Contact => "contact",
    }
}

impl DockingRun {
    /// Hand over to the contact mechanism: no more firings of the law, the coast DAP holds
    /// the body rate at the target frame's estimated rate `w_target_body` (no translation).
    fn start_coast(
        &mut self,
        t: SimTime,
        since: f64,
        ctl: &mut Control,
        model: &VehicleModel,
        w_target_body: Vector3<f64>,
        ev: &mut Vec<(&'static str, String)>,
    ) -> Result<(), MissionError> {
        self.coasting = true;
        self.report.coast_after_s = Some(since);
        self.report.coast_probe_distance_m = Some(self.last_probe_distance_m);
        self.report.outcome = "coast_to_contact".into();
        ctl.hold_rate(
            model,
            t,
            self.s.coast_jets,
            w_target_body,
            self.s.coast_rate_deadband_rad_s,
        )?;
        let closing = self.report.closing_speed_estimate_m_s.unwrap_or(f64::NAN);
        let in_band = (self.s.closing_low_mps..=self.s.closing_high_mps).contains(&closing);
        let lat = self
            .report
            .probe_lateral_estimate_m
            .unwrap_or([f64::NAN; 2]);
        ev.push((
            "docking_coast",
            format!(
                "docking: coasting the last {:.2} m at {:.4} m/s ({} the contact zone; probe lateral {:.3}, {:.3} m): handed to the contact mechanism",
                self.last_probe_distance_m,
                closing,
                if in_band { "inside" } else { "outside" },
                lat[0],
                lat[1]
            ),
        ));
        Ok(())
    }

    /// The phase starting at `t_s` for the orbiter `model`.
    ///
    /// # Errors
    /// [`MissionError::Control`] when the vehicle has no docking port or the law's
    /// configuration is invalid (the loader checks both).
    pub fn new(s: DockingSettings, model: &VehicleModel, t_s: f64) -> Result<Self, MissionError> {
        let p = model.docking.as_ref().ok_or(MissionError::Control {
            t_s,
            what: "docking phase".into(),
            source: gnc::GncError::InvalidInput {
                routine: "docking",
                name: "orbiter [docking]",
                value: f64::NAN,
                reason: "the orbiter has no docking port",
            },
        })?;
        let port =
            PortFrame::new(p.position_body_m, p.axis_body, p.up_body).map_err(law_err(t_s))?;
        let law = DockingLaw::new(s.law_config(port)).map_err(law_err(t_s))?;
        let zone_margin_m = law.config().phase2.zone_margin_m;
        Ok(Self {
            s,
            law,
            port,
            next_cycle_s: t_s,
            phase: DockingPhase::Align,
            coasting: false,
            hold_ended: false,
            ended: false,
            late_reported: false,
            last_probe_distance_m: f64::INFINITY,
            zone_margin_m,
            next_pct_s: f64::NEG_INFINITY,
            report: DockingReport {
                start_s: t_s,
                outcome: "in_progress".into(),
                ..DockingReport::default()
            },
        })
    }

    /// A translation pulse of `on_time_s` along the probe axis (the body axis nearest the
    /// port frame's `x_P`; the orbiter's port axis is body -z).
    fn probe_push(&self, on_time_s: f64) -> [AxisFiring; 3] {
        let a = self.port.r_body_to_port.row(0);
        let k = (0..3)
            .max_by(|&i, &j| a[i].abs().total_cmp(&a[j].abs()))
            .unwrap_or(0);
        let mut tr = [AxisFiring::OFF; 3];
        tr[k] = AxisFiring {
            u: if a[k] > 0.0 { 1 } else { -1 },
            on_time_s,
        };
        tr
    }

    /// The mechanism latched (the hard dock, signalled by the latch indicators): the phase
    /// ends.
    pub fn hard_docked(&mut self) {
        self.ended = true;
    }

    /// When the phase next needs a cycle.
    pub fn next_wake(&self) -> SimTime {
        if self.ended {
            return SimTime::from_ns(i64::MAX);
        }
        SimTime::from_secs_f64(self.next_cycle_s.max(0.0))
    }

    /// Whether a docking-sensor frame is due at `t` (the harness samples it before the
    /// cycle; not while coasting to contact: the law fires nothing more).
    pub fn frame_due(&self, t: SimTime) -> bool {
        !self.ended && !self.coasting && t >= self.next_wake()
    }

    /// One control cycle at `t`; returns true when the phase is over (coasting to contact
    /// is not over: the contact segment ends the run at the hard dock; the timeout is).
    ///
    /// # Errors
    /// [`MissionError::Control`] for a law or jet-selection failure.
    pub fn cycle(
        &mut self,
        t: SimTime,
        inputs: Option<&DockingInputs>,
        ctl: &mut Control,
        model: &VehicleModel,
        ev: &mut Vec<(&'static str, String)>,
    ) -> Result<bool, MissionError> {
        let t_s = t.secs();
        if self.ended || t_s < self.next_cycle_s - 1e-9 {
            return Ok(self.ended);
        }
        self.next_cycle_s = t_s + self.s.cycle_s;
        let since = t_s - self.report.start_s;
        if since >= self.s.timeout_s {
            self.ended = true;
            self.report.timed_out = true;
            if !self.coasting {
                self.report.outcome = "timeout".into();
            }
            ev.push((
                "docking_timeout",
                format!("docking: no contact after {since:.0} s, phase ends"),
            ));
            return Ok(true);
        }
        if !self.late_reported && self.report.phase1_s.is_none() && since > self.s.phase1_timeout_s
        {
            self.late_reported = true;
            ev.push((
                "docking_phase1_late",
                format!(
                    "docking: phase 1 has not reached the station-keeping point in {:.0} s",
                    self.s.phase1_timeout_s
                ),
            ));
        }
        if self.coasting {
            // Post-contact thrust (the Shuttle's PCT, Apollo's +X thrust held to capture):
            // while the head's contact indicator is on and the capture latches are open, a
            // translation pulse along the probe axis every `post_contact_interval` keeps the
            // head pressed into the cone, which guides it to the socket; coasting alone, the
            // attenuator gives back the closing speed it absorbed and the head leaves the
            // cone (bounced off). The coast rate hold is over by then.
            let pulse_s = self.s.post_contact_pulse_s;
            if pulse_s > 0.0 && inputs.is_some_and(|i| i.probe_contact) && t_s >= self.next_pct_s {
                self.next_pct_s = t_s + self.s.post_contact_interval_s;
                self.hold_ended = true;
                self.report.post_contact_pulses += 1;
                let off = [AxisFiring::OFF; 3];
                ctl.fire_direct(
                    model,
                    t,
                    self.s.jets,
                    &off,
                    &self.probe_push(pulse_s),
                    self.s.cycle_s,
                )?;
                if self.report.post_contact_pulses == 1 {
                    ev.push((
                        "docking_post_contact_thrust",
                        format!(
                            "docking: probe contact: translation pulses of {pulse_s:.2} s along the probe axis every {:.1} s until capture",
                            self.s.post_contact_interval_s
                        ),
                    ));
                }
                return Ok(false);
            }
            if self.hold_ended {
                return Ok(false);
            }
            // The coast rate hold ends `coast_hold_margin` before the contact predicted from
            // the hand-over (the probe distance then at the estimated closing speed): once
            // in contact the mechanism holds the vehicles together, and the hold's pulses
            // fired into it (primary roll pairs through capture and retraction, seeds 2, 3,
            // 6 of the sweep in the report of issue 6; a pitch pair pushing the probe out
            // of the drogue 2 s after a first contact that came 2 s before the prediction,
            // Skylab seed 21). The DAP is set to free drift.
            let since_handover = since - self.report.coast_after_s.unwrap_or(since);
            let closing = self
                .report
                .closing_speed_estimate_m_s
                .unwrap_or(0.0)
                .max(0.0);
            if self.last_probe_distance_m - closing * since_handover <= self.s.coast_hold_margin_m {
                self.hold_ended = true;
                let off = [AxisFiring::OFF; 3];
                ctl.fire_direct(model, t, self.s.coast_jets, &off, &off, self.s.cycle_s)?;
                ev.push((
                    "docking_coast_hold_end",
                    format!(
                        "docking: contact predicted ({:.2} m at {closing:.4} m/s from the hand-over): the coast rate hold ends, free drift",
                        self.last_probe_distance_m
                    ),
                ));
            }
            return Ok(false);
        }
        if let Some(tank) = ctl.dry_tank(model, self.s.jets) {
            // Jets of an empty tank give no thrust: the others would fire unbalanced sets
            // (translation without its torque balance, rotation without its couple) and
            // drive the vehicle off; stop and drift instead.
            self.ended = true;
            self.report.outcome = "propellant_depleted".into();
            let off = [AxisFiring::OFF; 3];
            ctl.fire_direct(model, t, self.s.jets, &off, &off, self.s.cycle_s)?;
            let at = if self.last_probe_distance_m.is_finite() {
                format!("{:.1} m from contact", self.last_probe_distance_m)
            } else {
                "before its first cycle".to_string()
            };
            ev.push((
                "docking_propellant_depleted",
                format!(
                    "docking: the {tank} tank is empty (the flight software's propellant bookkeeping): the law stops firing {at}; free drift"
                ),
            ));
            return Ok(true);
        }
        self.report.cycles += 1;
        let input = match inputs.and_then(|i| i.solution.map(|s| (s, i.omega_body))) {
            Some((sol, omega)) if sol.v_hatch_body_mps.is_some() => {
                let (trans, rot, min_on) = ctl.jet_authority(model, self.s.jets, t_s)?;
                let f = self.s.authority_fraction;
                let scale = |a: [[f64; 2]; 3]| a.map(|x| x.map(|v| v * f));
                let authority =
                    JetAuthority::from_body_axes(&self.port, &scale(trans), &scale(rot), min_on)
                        .map_err(law_err(t_s))?;
                let r_cg = ctl.com_body_m(model);
                let mut input = DockingLawInput::from_solution(
                    &sol,
                    self.s.cycle_s,
                    omega,
                    r_cg,
                    authority,
                    true,
                )
                .map_err(law_err(t_s))?;
                input.omega_target_body_radps =
                    inputs.map_or(Vector3::zeros(), |i| i.target_rate_body);
                input.tidal_accel_body_mps2 =
                    inputs.map_or(Vector3::zeros(), |i| i.tidal_accel_body);
                Some(input)
            }
            _ => None,
        };
        let Some(input) = input else {
            self.report.cycles_without_solution += 1;
            // Docking navigation lost inside the rate-limiting zone (the lights leave the
            // field of view close in): coast.
            if self.phase == DockingPhase::Final
                && self.last_probe_distance_m <= self.s.coast_distance_m + self.zone_margin_m
            {
                let w = inputs.map_or(Vector3::zeros(), |i| i.target_rate_body);
                self.start_coast(t, since, ctl, model, w, ev)?;
            }
            return Ok(false);
        };
        let cmd = self.law.update(&input).map_err(law_err(t_s))?;
        self.last_probe_distance_m = cmd.telemetry.phase2.probe_distance_m;
        let st = cmd.telemetry.phase2;
        if cmd.phase != self.phase {
            ev.push((
                "docking_phase",
                format!(
                    "docking: {} (probe distance {:.2} m, closing {:.4} m/s)",
                    phase_text(cmd.phase),
                    st.probe_distance_m,
                    -st.probe_distance_rate_mps
                ),
            ));
            match cmd.phase {
                DockingPhase::Approach if self.report.aligned_after_s.is_none() => {
                    self.report.aligned_after_s = Some(since);
                }
                DockingPhase::StationKeep if self.report.phase1_s.is_none() => {
                    self.report.phase1_s = Some(since);
                    self.report.phase1_within_limit = since <= self.s.phase1_timeout_s;
                }
                DockingPhase::Final if self.report.phase2_after_s.is_none() => {
                    self.report.phase2_after_s = Some(since);
                }
                _ => {}
            }
            self.phase = cmd.phase;
        }
        if matches!(cmd.phase, DockingPhase::Final | DockingPhase::Contact) {
            // The closing speed the coast carries: the c.g.'s (the relative rate is held at
            // zero over the coast; gnc::docking_control::phase2::range_decision).
            self.report.closing_speed_estimate_m_s = Some(-st.range_rate_mps);
            self.report.probe_lateral_estimate_m = Some(st.probe_m);
            if cmd.phase == DockingPhase::Contact
                || st.probe_distance_m <= self.s.handover_distance_m
            {
                let w = inputs.map_or(Vector3::zeros(), |i| i.target_rate_body);
                self.start_coast(t, since, ctl, model, w, ev)?;
                return Ok(false);
            }
        }
        let (rot, trans) = cmd.firings_body(&self.port).map_err(law_err(t_s))?;
        self.report.commanded_dv_m_s += cmd.dv_body_mps.abs().sum();
        self.report.propellant_kg +=
            ctl.fire_direct(model, t, self.s.jets, &rot, &trans, self.s.cycle_s)?;
        Ok(false)
    }
}

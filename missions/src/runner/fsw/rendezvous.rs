//! The rendezvous sequencer of the orbiter's flight software (`[rendezvous]`): the phases
//! from insertion to station keeping, each started by its trigger, flown through the
//! closed-loop executive (`super::control`).
//!
//! * insertion: the 9.8.1.1 plan (`gnc::rendezvous::plan_rendezvous`, Table 2) from the
//!   navigated orbiter state and the target state the software has (the relative filter's
//!   estimate once it runs, the uplinked state before).
//! * NC1, NC2, NCC, NSR, TPI, MC1.. : trigger "time" (the planned ignition less the OMPS
//!   alignment and `lead`); holds (relative navigation converged) with a timeout; the plan
//!   re-solved from the navigated state; the maneuver flown as an OMPS (|dv| >= omps_above)
//!   or ACPS delta-v burn of the re-solved impulsive dv (ECI) at its ignition time.
//! * braking: trigger "previous event" (the last midcourse completed, plus a delay); 9.8.1.2
//!   `BrakingSequencer` every proximity cycle, each `TranslationCommand` an ACPS burn.
//! * station_keeping: trigger "braking complete" (the station-keeping zone reached, a range
//!   and speed test); 9.9 `StationKeeper` for the configured time, then the sequence ends
//!   (the hand-off to docking: event "station_keeping").
//! * docking: the automatic docking phase (`super::docking`, `[rendezvous.docking]`).
//!
//! A sequence that starts after TPI (at braking, station keeping or docking) plans nothing:
//! its first phase starts at once.
//!
//! Between maneuvers the orbiter drifts free (the DAP does not wake): coasts of hours cost
//! no autopilot cycles. Events "phase_start"/"phase_end" name the phase in their text.

use super::control::Control;
use super::docking::{DockingInputs, DockingReport, DockingRun};
use crate::error::MissionError;
use crate::model::rendezvous::{DockedHold, PHASES, RendezvousSettings};
use crate::model::{BurnTarget, FlightCommand, PlannedCommand, Propulsion};
use gnc::attitude::quat::q_eci_to_lvlh;
use gnc::nav::powered::InertialState;
use gnc::proximity::{BrakingPhase, BrakingSequencer, RelativeParameters, StationKeeper};
use gnc::rendezvous::{
    ManeuverSpec, OrbitState, RendezvousPlan, Schedule, Search, TargetingCall, TargetingConfig,
    plan_rendezvous, skylab_table2,
};
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
use sim::time::SimTime;
use vehicles::model::VehicleModel;

/// One vehicle's share of a phase (truth, for the summary).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct PhaseVehicle {
    /// Vehicle name.
    pub name: String,
    /// Sensed delta-v in the phase, m/s.
    pub dv_m_s: f64,
    /// Propellant used in the phase, kg.
    pub propellant_kg: f64,
}

/// One phase of the sequence, for `summary.json` (`phases`).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct PhaseReport {
    /// Phase name.
    pub name: String,
    /// Start, s.
    pub start_s: f64,
    /// Duration, s.
    pub duration_s: f64,
    /// Per vehicle.
    pub vehicles: Vec<PhaseVehicle>,
    /// Delta-v the flight software planned for the phase (the re-solved maneuver, or the
    /// sum of the proximity laws' commands), m/s.
    pub planned_dv_m_s: f64,
    /// True range orbiter - target at the phase start, m.
    pub range_start_m: f64,
    /// True range at the phase end, m.
    pub range_end_m: f64,
    /// True relative speed (target LVLH) at the phase end, m/s.
    pub speed_end_m_s: f64,
    /// Error of the flight software's relative position (target LVLH) at the phase start,
    /// when the phase's maneuver is re-solved, m; `None` without a target estimate.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub nav_pos_error_start_m: Option<f64>,
    /// Error of its relative velocity there, m/s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub nav_vel_error_start_m_s: Option<f64>,
    /// Wall-clock time the run spent in the phase (integration, flight software, contact),
    /// s: the benchmark's per-phase figure, not deterministic (as the run's `wall_time_s`).
    #[serde(default)]
    pub wall_time_s: f64,
}

/// What the harness hands the sequencer of the truth, for the phase bookkeeping only
/// (the flight software never reads it).
#[derive(Debug, Clone, Copy)]
pub(crate) struct PhaseTruth {
    /// Sensed |dv| so far, orbiter then target.
    pub dv_m_s: [f64; 2],
    /// Propellant left in all tanks of (orbiter, target), kg (the total mass would jump
    /// at the hard dock, when the orbiter becomes the stack).
    pub propellant_left_kg: [f64; 2],
    /// True range, m.
    pub range_m: f64,
    /// True relative speed in the target LVLH, m/s.
    pub speed_m_s: f64,
    /// Errors of the software's relative position (m) and velocity (m/s) in the target LVLH
    /// against truth, when it has a target estimate.
    pub nav_error: Option<(f64, f64)>,
}

/// A value the harness computes only if the sequencer reads it (a target extrapolation
/// every DAP cycle would cost a precision-integration step each, mostly unread).
pub(crate) type Lazy<'a, T> = std::cell::LazyCell<T, Box<dyn FnOnce() -> T + 'a>>;

/// The relative filter's estimate: (r_rel_lvlh m, v_rel_lvlh m/s, RSS position sigma m).
pub(crate) type RelativeKnowledge = (Vector3<f64>, Vector3<f64>, f64);

/// What the software knows of the target and the relative state at `t`.
pub(crate) struct Knowledge<'a> {
    /// Target state at `t` (ECI).
    pub target: Lazy<'a, Option<(Vector3<f64>, Vector3<f64>)>>,
    /// The relative filter's estimate at `t`: (r_rel_lvlh, v_rel_lvlh, RSS position sigma).
    pub relative: Lazy<'a, Option<RelativeKnowledge>>,
    /// Docking navigation and the gyro rate this cycle (the docking phase).
    pub docking: Option<DockingInputs>,
}

/// Summary of the sequencer's work.
#[derive(Debug, Clone, Default, Serialize, Deserialize, PartialEq)]
pub struct RendezvousSummary {
    /// Calls of the targeting program (the insertion plan and each re-solve).
    pub plans: u32,
    /// The insertion plan: (name, t_ig s, |dv| m/s).
    pub insertion_plan: Vec<(String, f64, f64)>,
    /// The flown plan (each maneuver as re-solved before it): (name, t_ig s, |dv| m/s).
    pub flown_plan: Vec<(String, f64, f64)>,
    /// Phases reached, in order.
    pub phases_reached: Vec<String>,
    /// Whether station keeping was reached.
    pub station_keeping_reached: bool,
    /// Proximity translation commands (braking, station keeping).
    pub proximity_burns: u32,
    /// The docking phase's figures, if it ran.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub docking: Option<DockingReport>,
}

/// The sequencer.
pub(crate) struct Sequencer {
    s: RendezvousSettings,
    cfg: TargetingConfig,
    /// Position in `s.phases` of the active phase.
    cur: usize,
    /// The active phase's own work is done (its burn flown, braking complete...).
    done: bool,
    /// Time that work finished, s.
    done_at_s: f64,
    plan: Option<RendezvousPlan>,
    /// Command index of the active phase's burn, and its planned |dv|.
    commanded: Option<(usize, f64)>,
    hold_since_s: Option<f64>,
    next_index: usize,
    braking: BrakingSequencer,
    keeper: StationKeeper,
    burn_open: Option<usize>,
    phase_start: Option<(f64, PhaseTruth)>,
    /// Wall clock at the active phase's start.
    phase_wall: Option<std::time::Instant>,
    planned_dv_m_s: f64,
    next_proximity_s: f64,
    /// Finished phases.
    pub reports: Vec<PhaseReport>,
    /// Counters.
    pub summary: RendezvousSummary,
    ended: bool,
    /// The radar's boresight, body axes (unit; `None`: no radar, no pointing).
    boresight_body: Option<Vector3<f64>>,
    /// The radar pointing in force: the line of sight it was computed for (LVLH, unit);
    /// `None` while the orbiter drifts free or a burn owns the attitude.
    pointing: Option<Vector3<f64>>,
    /// Next check of the pointing conditions while not pointing, s.
    next_track_s: f64,
    /// The first phase has started.
    started: bool,
    /// The docking phase, once started.
    pub docking: Option<DockingRun>,
    /// The docked phase's attitude hold is set.
    stack_hold_set: bool,
    /// The mechanism latched (the phase "docked" follows docking only then).
    hard_dock: bool,
    /// The maneuver whose plan was re-solved once the relative filter converged during the
    /// coast before it (`refresh_on_convergence`).
    refreshed: Option<usize>,
}

fn err(t_s: f64, what: &str) -> impl Fn(gnc::GncError) -> MissionError + '_ {
    move |source| MissionError::Control {
        t_s,
        what: what.to_string(),
        source,
    }
}

/// The body attitude relative to LVLH (`v_body = q * v_lvlh`) that puts the body vector
/// `boresight_body` (unit) on `los_lvlh` (unit), with body +y as near the negative orbit
/// normal (LVLH -z; the positive one with `wing_plus_normal`) as the boresight allows, else
/// body +x as near the velocity direction (LVLH +y) (TRIAD). `None` for degenerate inputs.
fn pointing_attitude(
    boresight_body: &Vector3<f64>,
    los_lvlh: &Vector3<f64>,
    wing_plus_normal: bool,
) -> Option<UnitQuaternion<f64>> {
    let normal = if wing_plus_normal { 1.0 } else { -1.0 };
    let (body2, lvlh2) = if boresight_body.y.abs() < 0.9 && los_lvlh.z.abs() < 0.9 {
        (Vector3::y(), Vector3::z() * normal)
    } else {
        (Vector3::x(), Vector3::y())
    };
    let triad = |a: &Vector3<f64>, b: &Vector3<f64>| -> Option<Matrix3<f64>> {
        let t1 = a.try_normalize(0.0)?;
        let t2 = t1.cross(b).try_normalize(1e-9)?;
        Some(Matrix3::from_columns(&[t1, t2, t1.cross(&t2)]))
    };
    let m_body = triad(boresight_body, &body2)?;
    let m_lvlh = triad(los_lvlh, &lvlh2)?;
    // v_body = M_body M_lvlh^T v_lvlh
    let r = Rotation3::from_matrix_unchecked(m_body * m_lvlh.transpose());
    Some(UnitQuaternion::from_rotation_matrix(&r))
}

fn maneuver_number(name: &str) -> Option<usize> {
    match name {
        "NC1" => Some(1),
        "NC2" => Some(2),
        "NCC" => Some(3),
        "NSR" => Some(4),
        "TPI" => Some(5),
        _ => name
            .strip_prefix("MC")?
            .parse::<usize>()
            .ok()
            .map(|k| 5 + k),
    }
}

impl Sequencer {
    /// The sequencer of `s`; `first_index` is the first command index free of the file's
    /// `[[flight_plan]]` entries.
    /// `boresight_body` is the rendezvous radar's boresight in body axes (radar pointing,
    /// `track_range`).
    pub fn new(
        s: &RendezvousSettings,
        first_index: usize,
        boresight_body: Option<Vector3<f64>>,
    ) -> Result<Self, MissionError> {
        Ok(Sequencer {
            cfg: skylab_table2(&s.profile),
            braking: BrakingSequencer::new(s.braking).map_err(err(0.0, "braking"))?,
            keeper: StationKeeper::new(s.station_keeping).map_err(err(0.0, "station keeping"))?,
            s: s.clone(),
            cur: 0,
            done: false,
            done_at_s: 0.0,
            plan: None,
            commanded: None,
            hold_since_s: None,
            next_index: first_index,
            burn_open: None,
            phase_start: None,
            phase_wall: None,
            planned_dv_m_s: 0.0,
            next_proximity_s: 0.0,
            reports: Vec::new(),
            summary: RendezvousSummary::default(),
            ended: false,
            boresight_body: boresight_body.and_then(|b| b.try_normalize(0.0)),
            pointing: None,
            next_track_s: 0.0,
            started: false,
            docking: None,
            stack_hold_set: false,
            hard_dock: false,
            refreshed: None,
        })
    }

    fn name(&self, k: usize) -> &'static str {
        self.s.phases.get(k).map_or("end", |&i| PHASES[i])
    }

    /// The planned ignition of maneuver `number` in the last plan.
    fn t_ig(&self, number: usize) -> Option<f64> {
        self.plan.as_ref()?.schedule.t_ig(number)
    }

    /// When a maneuver phase's trigger fires: ignition less alignment and lead.
    fn trigger_s(&self, number: usize) -> Option<f64> {
        Some(self.t_ig(number)? - self.s.align.secs() - self.s.lead_s)
    }

    /// The next time the sequencer must run (at or before `t`: now).
    pub fn next_wake(&self, t: SimTime) -> SimTime {
        let own = self.next_wake_phases(t);
        if self.ended || self.s.track_range_m.is_none() || self.pointing.is_some() {
            return own;
        }
        own.min(SimTime::from_secs_f64(self.next_track_s.max(0.0)))
    }

    fn next_wake_phases(&self, t: SimTime) -> SimTime {
        if self.ended {
            return SimTime::from_ns(i64::MAX);
        }
        let name = self.name(self.cur);
        let next = self.name(self.cur + 1);
        // Raw trigger times (a time already past means "now"; the caller clamps).
        let at = |s: f64| {
            SimTime::from_secs_f64(s.max(0.0))
                .min(SimTime::from_ns(i64::MAX / 2))
                .max(SimTime::ZERO)
        };
        if !self.started {
            return t;
        }
        if name == "docking" && !self.done {
            return self.docking.as_ref().map_or(t, DockingRun::next_wake);
        }
        if matches!(name, "braking" | "station_keeping") {
            return at(self.next_proximity_s);
        }
        if let Some(h) = self.hold_since_s {
            // re-check a hold every 10 s from its start
            let k = ((t.secs() - h) / 10.0).ceil().max(0.0);
            return SimTime::from_secs_f64(h + 10.0 * k);
        }
        if !self.done {
            if self.commanded.is_none()
                && let Some(n) = maneuver_number(name)
                && let Some(s) = self.trigger_s(n)
            {
                return at(s);
            }
            // a burn in flight: the executive wakes the software; poll at the coast cycle
            return SimTime::from_ns(i64::MAX);
        }
        match maneuver_number(next) {
            Some(n) => self.trigger_s(n).map_or(SimTime::from_ns(i64::MAX), at),
            None if next == "braking" => at(self.done_at_s + self.s.braking_start_delay_s),
            None => t,
        }
    }

    fn start_phase(&mut self, t_s: f64, truth: &PhaseTruth, ev: &mut Vec<(&'static str, String)>) {
        let name = self.name(self.cur);
        self.phase_start = Some((t_s, *truth));
        self.phase_wall = Some(std::time::Instant::now());
        self.planned_dv_m_s = 0.0;
        self.done = false;
        self.commanded = None;
        self.hold_since_s = None;
        self.summary.phases_reached.push(name.to_string());
        ev.push((
            "phase_start",
            format!("{name}: start (range {:.0} m)", truth.range_m),
        ));
    }

    fn end_phase(
        &mut self,
        t_s: f64,
        truth: &PhaseTruth,
        names: &[String; 2],
        ev: &mut Vec<(&'static str, String)>,
    ) {
        let name = self.name(self.cur);
        if let Some((t0, s)) = self.phase_start.take() {
            self.reports.push(PhaseReport {
                name: name.to_string(),
                start_s: t0,
                duration_s: t_s - t0,
                vehicles: (0..2)
                    .map(|k| PhaseVehicle {
                        name: names[k].clone(),
                        dv_m_s: truth.dv_m_s[k] - s.dv_m_s[k],
                        propellant_kg: s.propellant_left_kg[k] - truth.propellant_left_kg[k],
                    })
                    .collect(),
                planned_dv_m_s: self.planned_dv_m_s,
                range_start_m: s.range_m,
                range_end_m: truth.range_m,
                speed_end_m_s: truth.speed_m_s,
                nav_pos_error_start_m: s.nav_error.map(|e| e.0),
                nav_vel_error_start_m_s: s.nav_error.map(|e| e.1),
                wall_time_s: self
                    .phase_wall
                    .take()
                    .map_or(0.0, |w| w.elapsed().as_secs_f64()),
            });
        }
        ev.push((
            "phase_end",
            format!(
                "{name}: end (range {:.0} m, relative speed {:.3} m/s)",
                truth.range_m, truth.speed_m_s
            ),
        ));
    }

    /// Plan (or re-solve from maneuver `next`) from the navigated states. With `pin_s`,
    /// maneuver `next` is solved at that time (s_search = -2, "update to time t_i") instead
    /// of its own search.
    fn solve(
        &mut self,
        t_s: f64,
        nav: &InertialState,
        know: &Knowledge,
        next: usize,
        pin_s: Option<f64>,
        ev: &mut Vec<(&'static str, String)>,
    ) -> Result<(), MissionError> {
        let (rt, vt) = (*know.target).ok_or(MissionError::Control {
            t_s,
            what: "rendezvous targeting".into(),
            source: gnc::GncError::InvalidInput {
                routine: "rendezvous",
                name: "target state",
                value: f64::NAN,
                reason: "the flight software has no target state",
            },
        })?;
        let chaser = OrbitState::new(t_s, nav.r_eci_m, nav.v_eci_mps)
            .map_err(err(t_s, "rendezvous targeting"))?;
        let target = OrbitState::new(t_s, rt, vt).map_err(err(t_s, "rendezvous targeting"))?;
        let mut call = match &self.plan {
            None => TargetingCall {
                next: 1,
                next_tig_s: self.s.nc1_s,
                schedule: Schedule::default(),
            },
            Some(p) => TargetingCall {
                next,
                next_tig_s: p.schedule.t_ig(next).unwrap_or(t_s),
                schedule: p.schedule.clone(),
            },
        };
        let first = self.plan.is_none();
        let mut cfg = None;
        if let Some(t_pin) = pin_s
            && let Some(spec) = next.checked_sub(1).and_then(|i| self.cfg.maneuvers.get(i))
        {
            let mut c = self.cfg.clone();
            c.maneuvers[next - 1] = ManeuverSpec {
                search: Search::ToManeuverTime,
                ..*spec
            };
            call.next_tig_s = t_pin;
            cfg = Some(c);
        }
        let plan = plan_rendezvous(cfg.as_ref().unwrap_or(&self.cfg), &chaser, &target, &call)
            .map_err(err(t_s, "rendezvous targeting"))?;
        self.summary.plans += 1;
        let list: Vec<String> = plan
            .maneuvers
            .iter()
            .map(|m| format!("{} {:.0} s {:.2} m/s", m.name, m.t_ig_s, m.dv_mps))
            .collect();
        if first {
            self.summary.insertion_plan = plan
                .maneuvers
                .iter()
                .map(|m| (m.name.to_string(), m.t_ig_s, m.dv_mps))
                .collect();
        }
        for a in &plan.alarms {
            ev.push(("rendezvous_alarm", format!("{a:?}")));
        }
        ev.push((
            if first {
                "rendezvous_plan"
            } else {
                "rendezvous_resolve"
            },
            format!("from maneuver {}: {}", call.next, list.join(", ")),
        ));
        self.plan = Some(plan);
        Ok(())
    }

    /// The `[[rendezvous.hold]]` of `phase`, if any, against the relative filter now: its
    /// timeout, the filter's position sigma (none before it runs) and whether that sigma
    /// meets the hold's `position_sigma`.
    fn hold_test(&self, phase: usize, know: &Knowledge) -> Option<(f64, Option<f64>, bool)> {
        let h = self.s.holds.iter().find(|h| h.phase == phase)?;
        let sigma = (*know.relative).map(|r| r.2);
        let ok = sigma.is_some_and(|s| s <= h.max_position_sigma_m);
        Some((h.timeout_s, sigma, ok))
    }

    /// During the coast before a maneuver that has a `[[rendezvous.hold]]`, re-solve the plan
    /// from that maneuver once, as soon as the relative filter meets the hold's sigma: the
    /// maneuver's time (TPI's elevation-angle search) then comes from the radar-based state
    /// while there is still time to fly it, not from the uplinked target state the last burn
    /// was planned on (seed 9: 1600 s early, found only at the TPI phase start).
    fn refresh_on_convergence(
        &mut self,
        t_s: f64,
        nav: &InertialState,
        know: &Knowledge,
        ev: &mut Vec<(&'static str, String)>,
    ) -> Result<(), MissionError> {
        if !self.done || self.plan.is_none() {
            return Ok(());
        }
        let next = self.s.phases.get(self.cur + 1).copied();
        let (Some(phase), Some(n)) = (next, maneuver_number(self.name(self.cur + 1))) else {
            return Ok(());
        };
        if self.refreshed == Some(n) {
            return Ok(());
        }
        let Some((_, Some(sigma), true)) = self.hold_test(phase, know) else {
            return Ok(());
        };
        self.refreshed = Some(n);
        let before = self.t_ig(n);
        self.solve(t_s, nav, know, n, None, ev)?;
        ev.push((
            "rendezvous_refresh",
            format!(
                "{}: relative navigation converged (sigma {sigma:.0} m) during the coast: re-solved, ignition {} -> {} s",
                self.name(self.cur + 1),
                before.map_or("none".into(), |t| format!("{t:.0}")),
                self.t_ig(n).map_or("none".into(), |t| format!("{t:.0}"))
            ),
        ));
        Ok(())
    }

    /// One sequencer step at `t` (before the executive's cycle); commands go to `ctl`.
    #[allow(clippy::too_many_arguments)]
    pub fn step(
        &mut self,
        t: SimTime,
        nav: &InertialState,
        know: &Knowledge,
        ctl: &mut Control,
        model: &VehicleModel,
        truth: &Lazy<'_, PhaseTruth>,
        names: &[String; 2],
        ev: &mut Vec<(&'static str, String)>,
    ) -> Result<(), MissionError> {
        let t_s = t.secs();
        if self.ended {
            return Ok(());
        }
        if !self.started {
            self.started = true;
            self.start_phase(t_s, truth, ev);
            if self.name(self.cur) == "insertion" {
                self.solve(t_s, nav, know, 1, None, ev)?;
                self.done = true;
                self.done_at_s = t_s;
            } else {
                self.next_proximity_s = t_s;
                self.entered(t_s, model, ev)?;
            }
        }
        // A burn of this phase finished?
        if let Some(i) = self.burn_open
            && ctl.reports.iter().any(|r| r.index == i)
        {
            self.burn_open = None;
            ctl.free_drift(model, t)?;
            let name = self.name(self.cur);
            if maneuver_number(name).is_some() {
                self.done = true;
                self.done_at_s = t_s;
                if let Some(r) = ctl.reports.iter().find(|r| r.index == i) {
                    ev.push((
                        "maneuver_complete",
                        format!(
                            "{name}: flown, |v_g| at ignition {:.3} m/s, residual {:.4} m/s",
                            Vector3::from(r.vg_ignition_eci_m_s).norm(),
                            r.residual_final_m_s
                        ),
                    ));
                }
            }
        }
        // Transition to the next phase when its trigger fires.
        for _ in 0..PHASES.len() {
            if !self.done {
                break;
            }
            let next = self.name(self.cur + 1);
            let fire = match maneuver_number(next) {
                Some(n) => self.trigger_s(n).is_some_and(|s| t_s >= s),
                None => match next {
                    "braking" => t_s >= self.done_at_s + self.s.braking_start_delay_s,
                    _ => true,
                },
            };
            if !fire {
                break;
            }
            self.end_phase(t_s, truth, names, ev);
            self.cur += 1;
            if self.name(self.cur) == "docked" && !self.hard_dock {
                // No hard dock: there is no stack to fly.
                self.cur += 1;
            }
            if self.name(self.cur) == "end" {
                self.ended = true;
                ev.push(("sequence_end", "rendezvous sequence complete".into()));
                return Ok(());
            }
            self.start_phase(t_s, truth, ev);
            self.next_proximity_s = t_s;
            self.entered(t_s, model, ev)?;
        }
        self.refresh_on_convergence(t_s, nav, know, ev)?;
        let name = self.name(self.cur);
        if let Some(n) = maneuver_number(name)
            && self.commanded.is_none()
            && !self.done
        {
            self.maneuver(t, n, nav, know, ctl, ev)?;
        } else if matches!(name, "braking" | "station_keeping") && t_s >= self.next_proximity_s {
            self.next_proximity_s = t_s + self.s.proximity_cycle_s;
            self.proximity(t, nav, know, ctl, model, ev)?;
        } else if let Some(run) = self.docking.as_mut().filter(|_| name == "docking")
            && run.cycle(t, know.docking.as_ref(), ctl, model, ev)?
        {
            self.done = true;
            self.done_at_s = t_s;
        } else if name == "docked" {
            self.docked(t, nav, ctl, model, ev)?;
        }
        self.track(t, nav, know, ctl, model, ev)
    }

    /// Radar pointing between maneuvers (`track_range`): the seed leaves the coast attitude
    /// to 9.8.4 (TBD); the Shuttle and Apollo flew rendezvous coasts with the tracking
    /// sensor on the target so the relative filter (9.8.2) keeps its marks. When no burn owns
    /// the attitude and the estimated range is below `track_range`, the DAP holds, in LVLH,
    /// the attitude that puts the radar boresight on the estimated line of sight (a
    /// fixed LVLH attitude rotates with the orbital rate, as the line of sight nearly does),
    /// with body +y (the wing) on the negative orbit normal (`track_wing`: or the positive
    /// one) as far as the boresight allows (in-plane pitch tracking); it is re-computed
    /// when the line of sight has moved `track_retarget` off the boresight, checked every
    /// `proximity_cycle` while pointing (the line of sight turns well under 0.1 deg per
    /// 2 s cycle outside the docking phase, which points by its own law; a check every DAP
    /// cycle cost a target extrapolation each) and every `proximity_cycle` but at least
    /// 10 s while not. The orbiter
    /// drifts free otherwise.
    fn track(
        &mut self,
        t: SimTime,
        nav: &InertialState,
        know: &Knowledge,
        ctl: &mut Control,
        model: &VehicleModel,
        ev: &mut Vec<(&'static str, String)>,
    ) -> Result<(), MissionError> {
        let t_s = t.secs();
        let (Some(max_range), Some(b)) = (self.s.track_range_m, self.boresight_body) else {
            return Ok(());
        };
        // The next check while not pointing (a wake of its own, see `next_wake`).
        let due = t_s >= self.next_track_s;
        if due {
            self.next_track_s = t_s
                + if self.pointing.is_some() {
                    self.s.proximity_cycle_s
                } else {
                    self.s.proximity_cycle_s.max(10.0)
                };
        }
        if ctl.burn_in_progress() || matches!(self.name(self.cur), "docking" | "docked") {
            // A burn owns the attitude (the docking law fires its own jets); point again
            // once it is done.
            self.pointing = None;
            return Ok(());
        }
        if self.ended || !due {
            return Ok(());
        }
        let Some((rt, _)) = *know.target else {
            return Ok(());
        };
        let q_lvlh = q_eci_to_lvlh(&nav.r_eci_m, &nav.v_eci_mps);
        let los_eci = rt - nav.r_eci_m;
        let range = los_eci.norm();
        let Some(los_lvlh) = (q_lvlh * los_eci).try_normalize(0.0) else {
            return Ok(());
        };
        if range > max_range {
            if self.pointing.take().is_some() {
                ctl.free_drift(model, t)?;
                ev.push((
                    "radar_pointing_end",
                    format!("target beyond the tracking range ({range:.0} m): free drift"),
                ));
            }
            return Ok(());
        }
        if let Some(p) = self.pointing
            && p.dot(&los_lvlh).clamp(-1.0, 1.0).acos() < self.s.track_retarget_rad
        {
            return Ok(());
        }
        let Some(q_lvlh_to_body) = pointing_attitude(&b, &los_lvlh, self.s.track_wing_plus_normal)
        else {
            return Ok(());
        };
        let first = self.pointing.is_none();
        self.pointing = Some(los_lvlh);
        ctl.lvlh_hold(
            model,
            t,
            self.s.track_jets,
            q_lvlh_to_body,
            self.s.track_rate_rad_s,
        )?;
        if first {
            ev.push((
                "radar_pointing",
                format!(
                    "radar boresight on the estimated line of sight (range {range:.0} m, LVLH {:.3}, {:.3}, {:.3})",
                    los_lvlh.x, los_lvlh.y, los_lvlh.z
                ),
            ));
        }
        Ok(())
    }

    /// The mechanism latched: the docking phase ends (the phase "docked" follows).
    pub fn hard_docked(&mut self, t_s: f64) {
        self.hard_dock = true;
        if let Some(run) = self.docking.as_mut() {
            run.hard_docked();
        }
        if self.name(self.cur) == "docking" && !self.done {
            self.done = true;
            self.done_at_s = t_s;
        }
    }

    /// The phase "docked": the stack's attitude hold from the hard dock on (the attitude
    /// the navigation has then, held in LVLH or ECI by the DAP on the stack's mass
    /// properties), for `[rendezvous.docked] duration`.
    fn docked(
        &mut self,
        t: SimTime,
        nav: &InertialState,
        ctl: &mut Control,
        model: &VehicleModel,
        ev: &mut Vec<(&'static str, String)>,
    ) -> Result<(), MissionError> {
        let t_s = t.secs();
        let Some(d) = self.s.docked else {
            return Ok(());
        };
        if !self.stack_hold_set {
            self.stack_hold_set = true;
            match d.hold {
                DockedHold::Lvlh => {
                    let q =
                        nav.q_eci_to_body * q_eci_to_lvlh(&nav.r_eci_m, &nav.v_eci_mps).inverse();
                    ctl.lvlh_hold(model, t, self.s.jets, q, None)?;
                }
                DockedHold::Inertial => {
                    ctl.attitude_hold(model, t, self.s.jets, nav.q_eci_to_body)?
                }
            }
            ev.push((
                "stack_hold",
                format!(
                    "docked: the DAP holds the stack ({}) in its {} attitude for {:.0} s",
                    model.name,
                    match d.hold {
                        DockedHold::Lvlh => "LVLH",
                        DockedHold::Inertial => "inertial",
                    },
                    d.duration_s
                ),
            ));
        }
        if t_s - self.phase_start.map_or(t_s, |s| s.0) >= d.duration_s {
            self.done = true;
            self.done_at_s = t_s;
        }
        Ok(())
    }

    /// A proximity phase was entered at `t_s`.
    fn entered(
        &mut self,
        t_s: f64,
        model: &VehicleModel,
        ev: &mut Vec<(&'static str, String)>,
    ) -> Result<(), MissionError> {
        match self.name(self.cur) {
            "station_keeping" => {
                self.summary.station_keeping_reached = true;
                ev.push((
                    "station_keeping",
                    format!(
                        "station keeping at the hold point {:.0} m on the approach axis (hand-off to docking)",
                        self.s.station_keeping.hold_point_lvlh_m.norm()
                    ),
                ));
            }
            "docking" => {
                let d = self.s.docking.ok_or(MissionError::Control {
                    t_s,
                    what: "docking phase".into(),
                    source: gnc::GncError::InvalidInput {
                        routine: "rendezvous",
                        name: "[rendezvous.docking]",
                        value: f64::NAN,
                        reason: "missing (the loader requires it)",
                    },
                })?;
                self.docking = Some(DockingRun::new(d, model, t_s)?);
            }
            _ => {}
        }
        Ok(())
    }

    /// The run ended at `t` inside a phase: close its report (the hard dock ends the run
    /// in the docking phase).
    pub fn close(&mut self, t: SimTime, truth: &PhaseTruth, names: &[String; 2]) {
        if self.ended || !self.started {
            return;
        }
        let mut ev = Vec::new();
        self.end_phase(t.secs(), truth, names, &mut ev);
        self.ended = true;
    }

    fn maneuver(
        &mut self,
        t: SimTime,
        number: usize,
        nav: &InertialState,
        know: &Knowledge,
        ctl: &mut Control,
        ev: &mut Vec<(&'static str, String)>,
    ) -> Result<(), MissionError> {
        let t_s = t.secs();
        let name = self.name(self.cur);
        if self.trigger_s(number).is_none_or(|s| t_s < s) {
            return Ok(());
        }
        // Holds: relative navigation converged.
        let phase = self.s.phases[self.cur];
        if let Some((timeout_s, sigma, ok)) = self.hold_test(phase, know) {
            if !ok {
                let since = *self.hold_since_s.get_or_insert_with(|| {
                    ev.push((
                        "hold",
                        format!(
                            "{name}: held, relative navigation not converged (sigma {})",
                            sigma.map_or("none".into(), |s| format!("{s:.0} m"))
                        ),
                    ));
                    t_s
                });
                if t_s - since < timeout_s {
                    return Ok(());
                }
                ev.push(("hold_timeout", format!("{name}: hold timed out, going on")));
            } else if self.hold_since_s.is_some() {
                ev.push((
                    "hold_released",
                    format!("{name}: relative navigation converged"),
                ));
            }
            self.hold_since_s = None;
        }
        self.solve(t_s, nav, know, number, None, ev)?;
        // A search (TPI's elevation angle) that lands before the maneuver can be flown: the
        // burn cannot happen then, and its dv was solved for that time and state. Solve it
        // again at the earliest time it can be flown (alignment included), as the crew would
        // fly TPI late: "update to time t_i".
        let earliest_omps = t_s + self.s.align.secs();
        let searched = self
            .plan
            .as_ref()
            .and_then(|p| p.maneuvers.iter().find(|m| m.number == number))
            .map(|m| m.t_ig_s);
        if let Some(t_ig) = searched
            && t_ig < earliest_omps - 1e-6
            && number <= self.cfg.maneuvers.len()
        {
            ev.push((
                "rendezvous_late",
                format!(
                    "{name}: the searched time {t_ig:.0} s is past the earliest burn time {earliest_omps:.0} s: solved again at that time"
                ),
            ));
            self.solve(t_s, nav, know, number, Some(earliest_omps), ev)?;
        }
        let plan = self.plan.as_ref().expect("solved above");
        let Some(m) = plan.maneuvers.iter().find(|m| m.number == number).cloned() else {
            return Err(MissionError::Control {
                t_s,
                what: format!("{name}: the re-solved plan has no maneuver {number}"),
                source: gnc::GncError::InvalidInput {
                    routine: "rendezvous",
                    name: "maneuver",
                    value: number as f64,
                    reason: "not in the plan",
                },
            });
        };
        let omps = m.dv_mps >= self.s.omps_min_dv_m_s;
        let earliest = t_s + if omps { self.s.align.secs() } else { 1.0 };
        let at = SimTime::from_secs_f64(m.t_ig_s.max(earliest));
        let propulsion = if omps {
            Propulsion::Omps {
                engines: self.s.engines.clone(),
                align: self.s.align,
            }
        } else {
            Propulsion::Acps
        };
        let index = self.next_index;
        self.next_index += 1;
        ctl.command(PlannedCommand {
            at,
            command: FlightCommand::Burn {
                propulsion,
                target: BurnTarget::DeltaVEci(m.dv_eci_mps),
                jets: self.s.jets,
            },
            index,
        });
        self.commanded = Some((index, m.dv_mps));
        self.burn_open = Some(index);
        self.planned_dv_m_s = m.dv_mps;
        self.summary
            .flown_plan
            .push((name.to_string(), at.secs(), m.dv_mps));
        ev.push((
            "maneuver_scheduled",
            format!(
                "{name}: {} burn of {:.3} m/s at t = {:.1} s (LVLH {:.3}, {:.3}, {:.3} m/s)",
                if omps { "OMPS" } else { "ACPS" },
                m.dv_mps,
                at.secs(),
                m.dv_lvlh_mps.x,
                m.dv_lvlh_mps.y,
                m.dv_lvlh_mps.z
            ),
        ));
        Ok(())
    }

    fn proximity(
        &mut self,
        t: SimTime,
        nav: &InertialState,
        know: &Knowledge,
        ctl: &mut Control,
        model: &VehicleModel,
        ev: &mut Vec<(&'static str, String)>,
    ) -> Result<(), MissionError> {
        let t_s = t.secs();
        let Some((rt, vt)) = *know.target else {
            return Ok(());
        };
        let p = match *know.relative {
            Some((r, v, _)) => RelativeParameters::from_lvlh(t_s, &rt, &vt, &r, &v),
            None => RelativeParameters::from_eci(t_s, &rt, &vt, &nav.r_eci_m, &nav.v_eci_mps),
        }
        .map_err(err(t_s, "relative parameters"))?;
        let active = self.burn_open.is_some() || ctl.busy();
        let name = self.name(self.cur);
        let (command, events) = if name == "braking" {
            self.braking
                .set_braking_accel(ctl.weakest_translation_accel(model, self.s.jets, t_s)?);
            let out = self
                .braking
                .cycle(&p, active)
                .map_err(err(t_s, "braking"))?;
            // A phase ends with no burn open or just commanded (the next phase's jets
            // would otherwise inherit it: a station-keeping correction commanded in the
            // last cycle ran on under the docking law and fired after its hand-over).
            if out.phase == BrakingPhase::Complete && !active && out.command.is_none() {
                self.done = true;
                self.done_at_s = t_s;
            }
            (out.command, out.events)
        } else {
            let out = self
                .keeper
                .cycle(&p, active)
                .map_err(err(t_s, "station keeping"))?;
            if t_s - self.phase_start.map_or(t_s, |s| s.0) >= self.s.station_keeping_s
                && !active
                && out.command.is_none()
            {
                self.done = true;
                self.done_at_s = t_s;
            }
            (out.command, out.events)
        };
        for e in events.iter() {
            ev.push(("proximity", format!("{name}: {e:?}")));
        }
        if let Some(c) = command {
            let index = self.next_index;
            self.next_index += 1;
            let at = SimTime::from_secs_f64(c.t_ig_s.max(t_s));
            ctl.command(PlannedCommand {
                at,
                command: FlightCommand::Burn {
                    propulsion: Propulsion::Acps,
                    target: BurnTarget::DeltaVEci(c.dv_eci_mps),
                    jets: self.s.jets,
                },
                index,
            });
            self.burn_open = Some(index);
            self.planned_dv_m_s += c.dv_mps();
            self.summary.proximity_burns += 1;
            ev.push((
                "translation",
                format!(
                    "{name}: {:?} ACPS translation of {:.3} m/s at t = {:.1} s (range {:.0} m, range rate {:.3} m/s)",
                    c.kind,
                    c.dv_mps(),
                    at.secs(),
                    p.range_m,
                    p.range_rate_mps
                ),
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pointing_attitude_puts_the_boresight_on_the_line_of_sight() {
        // The orbiter's radar: body -z.
        let b = -Vector3::z();
        for los in [
            Vector3::new(0.707, 0.701, 0.095),
            Vector3::new(0.0, -1.0, 0.0),
            Vector3::new(0.1, 0.0, 0.99),
            Vector3::new(-0.3, 0.2, -0.93),
        ] {
            let los = los.normalize();
            for (plus, normal) in [(false, -1.0), (true, 1.0)] {
                let q = pointing_attitude(&b, &los, plus).expect("regular geometry");
                assert!((q * los - b).norm() < 1e-12, "{los}");
                // In-plane lines of sight keep the wing on the chosen orbit normal.
                if los.z.abs() < 0.2 {
                    let wing_lvlh = q.inverse() * Vector3::y();
                    assert!(
                        wing_lvlh.dot(&(Vector3::z() * normal)) > 0.97,
                        "{wing_lvlh}"
                    );
                }
            }
        }
        assert!(pointing_attitude(&Vector3::zeros(), &Vector3::x(), false).is_none());
    }
}

//! The orbiter's guidance and control executive: flies the mission's `[[flight_plan]]`
//! from the navigated state and the IMU, commanding the actuators.
//!
//! It runs gnc's laws at their rates: the coast DAP (`gnc::control::coast_dap`, with jet
//! selection from the vehicle file's jet table) every DAP cycle while an attitude mode is
//! active, the gimballed TVC rate loop (`gnc::control::tvc_gimbal`, 9.7.4.2) every 0.1 s
//! during OMPS burns with its 2 s steering pass, and ACPS translation
//! (`gnc::control::translation`) for ACPS burns and residual nulling. Its outputs are
//! actuator actions at exact times (jets on for their on-time from the cycle start, engine
//! ignition and the cut-off at the predicted time inside a pass, gimbal commands).
//!
//! What it knows of the vehicle is stored data (the vehicle file's jets, engines, mass
//! properties) and its own bookkeeping of the propellant it commanded; never the truth.

mod burn;
pub(crate) mod hardware;
pub(crate) mod telemetry;

use super::super::Action;
use crate::error::MissionError;
use crate::model::{
    BurnTarget, ControlSettings, FlightCommand, Mission, PlanFrame, PlannedCommand, Propulsion,
};
use burn::{Burn, Onboard, Stage, TargetPredictor};
use gnc::attitude::quat::{attitude_error_body, q_eci_to_lvlh};
use gnc::control::coast_dap::{CoastDap, DapInput, DapMode};
use gnc::control::jet_select::{AxisFiring, JetGroup, JetTable};
use gnc::control::translation::{TranslationConfig, translation_command_for};
use gnc::nav::powered::InertialState;
use hardware::{MassEstimate, jet_table};
use nalgebra::{UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
use sim::time::SimTime;
use vehicles::model::{MAX_TANKS, VehicleModel};

/// A figure per body axis and sense (`[axis][0]` negative, `[axis][1]` positive).
pub(crate) type AxisSenses = [[f64; 2]; 3];

/// What the IMU (or, in mode "truth", the ideal IMU) sensed over the last cycle.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Sensed {
    /// Cycle length, s.
    pub dt_s: f64,
    /// Sensed (non-gravitational) delta-v, ECI, m/s.
    pub dv_eci: Vector3<f64>,
    /// Body rate, rad/s.
    pub omega_body: Vector3<f64>,
}

/// What one control cycle commands.
#[derive(Debug, Default)]
pub(crate) struct ControlOutput {
    /// Jet commands of this DAP cycle (jet index, on-time from now, s): `Some` replaces
    /// every jet's state; `None` leaves the jets as they are.
    pub jets: Option<Vec<(usize, f64)>>,
    /// Engine and gimbal actions at exact times (>= now).
    pub actions: Vec<(SimTime, Action)>,
    /// Telemetry events (kind, text).
    pub events: Vec<(&'static str, String)>,
}

/// One completed (or abandoned) burn, for the summary.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct BurnReport {
    /// `flight_plan[index]`.
    pub index: usize,
    /// "omps" or "acps".
    pub propulsion: String,
    /// "delta_v" or "lambert".
    pub mode: String,
    /// Ignition (OMPS) or start (ACPS) time, s.
    pub t_ignition_s: f64,
    /// Cut-off command time (OMPS), s.
    pub t_cutoff_s: Option<f64>,
    /// Completion time (after nulling), s.
    pub t_complete_s: f64,
    /// Velocity to be gained at ignition, ECI, m/s.
    pub vg_ignition_eci_m_s: [f64; 3],
    /// Guidance |v_g| when the cut-off was commanded (OMPS), m/s.
    pub vg_at_cutoff_m_s: Option<f64>,
    /// Guidance |v_g| after the tail-off, before residual nulling (OMPS), m/s.
    pub residual_after_tail_off_m_s: Option<f64>,
    /// Guidance |v_g| at completion (sensed), m/s.
    pub residual_final_m_s: f64,
    /// Whether it ended by timeout rather than inside the deadband.
    pub timed_out: bool,
    /// Truth (filled by the harness): |true non-gravitational delta-v - v_g at ignition|, m/s.
    pub true_dv_error_m_s: Option<f64>,
    /// Truth (Lambert burns): distance of the orbiter from the aim point at arrival, m.
    pub aim_miss_m: Option<f64>,
    /// Truth (Lambert burns): the miss in the target's LVLH, m.
    pub aim_miss_lvlh_m: Option<[f64; 3]>,
}

/// State of the executive.
pub(crate) struct Control {
    plan: Vec<PlannedCommand>,
    next: usize,
    settings: ControlSettings,
    table: JetTable,
    mass: MassEstimate,
    onboard: Onboard,
    daps: [Option<CoastDap>; 2],
    group: JetGroup,
    dap_active: bool,
    next_dap: SimTime,
    burn: Option<Burn>,
    /// OMPS burns wait for their alignment start; (time, plan index).
    pending_burn: Option<usize>,
    next_pass: SimTime,
    fired_until: SimTime,
    /// Finished burns.
    pub reports: Vec<BurnReport>,
    /// Jet on-time commanded per jet, s.
    pub jet_on_time_s: Vec<f64>,
    /// Autopilot statistics.
    pub stats: DapStats,
    hold_converged: bool,
    /// The last DAP cycle's (attitude error, rate error, maneuvering), body axes.
    last_dap: Option<(Vector3<f64>, Vector3<f64>, bool)>,
    /// Sensed delta-v and time since the last TVC pass (the FSW may wake in between).
    pass_dv_eci: Vector3<f64>,
    pass_dt_s: f64,
    /// Jet commands of a law that fires the jets itself (the docking law), for this cycle.
    direct_jets: Option<Vec<(usize, f64)>>,
}

fn gi(g: JetGroup) -> usize {
    match g {
        JetGroup::Primary => 0,
        JetGroup::Vernier => 1,
    }
}

/// Map a gnc kernel error of the executive to [`MissionError::Control`] at `t_s`.
fn control_err(t_s: f64, what: impl Into<String>) -> impl Fn(gnc::GncError) -> MissionError {
    let what = what.into();
    move |source| MissionError::Control {
        t_s,
        what: what.clone(),
        source,
    }
}

/// When an OMPS burn's prethrust is due.
fn prethrust_time(c: &PlannedCommand) -> SimTime {
    match &c.command {
        FlightCommand::Burn {
            propulsion: Propulsion::Omps { align, .. },
            ..
        } => c.at - *align,
        _ => c.at,
    }
}

impl Control {
    /// The executive of the mission's flight plan, or `None` for a mission without one.
    pub fn new(mission: &Mission, model: &VehicleModel, tanks: [f64; MAX_TANKS]) -> Option<Self> {
        if mission.flight_plan.is_empty() && mission.rendezvous.is_none() {
            return None;
        }
        let mut plan = mission.flight_plan.clone();
        plan.sort_by_key(|c| (prethrust_time(c), c.index));
        Some(Control {
            plan,
            next: 0,
            settings: mission.control,
            table: jet_table(model),
            mass: MassEstimate::new(tanks),
            onboard: Onboard {
                mu: mission.navigation.relative.mu,
                gravity: mission.navigation.relative.gravity,
                precision: mission.navigation.relative.precision,
            },
            daps: [None, None],
            group: JetGroup::Primary,
            dap_active: false,
            next_dap: SimTime::ZERO,
            burn: None,
            pending_burn: None,
            next_pass: SimTime::ZERO,
            fired_until: SimTime::ZERO,
            reports: Vec::new(),
            jet_on_time_s: vec![0.0; model.jets.len()],
            stats: DapStats::default(),
            hold_converged: false,
            last_dap: None,
            pass_dv_eci: Vector3::zeros(),
            pass_dt_s: 0.0,
            direct_jets: None,
        })
    }

    /// Schedule a command from the flight software's own sequencer (the rendezvous phases,
    /// `super::rendezvous`): it is flown exactly like a `[[flight_plan]]` entry of index
    /// `c.index` (which must not collide with the file's entries).
    pub fn command(&mut self, c: PlannedCommand) {
        let key = (prethrust_time(&c), c.index);
        let pos = self.plan[self.next..]
            .iter()
            .position(|p| (prethrust_time(p), p.index) > key)
            .map_or(self.plan.len(), |k| self.next + k);
        self.plan.insert(pos, c);
    }

    /// Whether a burn is in progress or a command is still to start.
    pub fn busy(&self) -> bool {
        self.burn.is_some() || self.next < self.plan.len()
    }

    /// Whether a burn owns the attitude now (from its prethrust alignment to its end);
    /// commands still to start do not.
    pub fn burn_in_progress(&self) -> bool {
        self.burn.is_some()
    }

    /// Free drift (the DAP stops waking): the sequencer's long coasts between maneuvers,
    /// where holding an attitude at the DAP rate would only cost propellant and wall time.
    ///
    /// # Errors
    /// Jet selection of the DAP.
    pub fn free_drift(&mut self, model: &VehicleModel, t: SimTime) -> Result<(), MissionError> {
        self.set_mode(model, t, self.group, DapMode::FreeDrift)
    }

    /// Hold an attitude relative to LVLH (the sequencer's radar pointing); only between
    /// burns (the caller checks [`Control::burn_in_progress`]).
    ///
    /// # Errors
    /// Jet selection of the DAP.
    pub fn lvlh_hold(
        &mut self,
        model: &VehicleModel,
        t: SimTime,
        jets: JetGroup,
        q_lvlh_to_body: UnitQuaternion<f64>,
        maneuver_rate_rad_s: Option<f64>,
    ) -> Result<(), MissionError> {
        self.set_mode_with(
            model,
            t,
            jets,
            DapMode::LvlhHold { q_lvlh_to_body },
            None,
            maneuver_rate_rad_s,
        )
    }

    /// Hold an inertial attitude (the docked stack's hold).
    ///
    /// # Errors
    /// Jet selection of the DAP.
    pub fn attitude_hold(
        &mut self,
        model: &VehicleModel,
        t: SimTime,
        jets: JetGroup,
        q_eci_to_target: UnitQuaternion<f64>,
    ) -> Result<(), MissionError> {
        self.set_mode(model, t, jets, DapMode::AttitudeHold { q_eci_to_target })
    }

    /// Jet authority of `group` from the jet table and the mass model: translation and
    /// angular acceleration per body axis and sense (`[axis][0]` negative, `[axis][1]`
    /// positive; m/s^2, rad/s^2) and the longest minimum on-time of the group's jets, s.
    ///
    /// # Errors
    /// Jet selection.
    pub fn jet_authority(
        &self,
        model: &VehicleModel,
        group: JetGroup,
        t_s: f64,
    ) -> Result<(AxisSenses, AxisSenses, f64), MissionError> {
        let sel = self
            .mass
            .selector(model, &self.table)
            .map_err(control_err(t_s, "jet selection"))?;
        let trans = std::array::from_fn(|k| [-1i8, 1].map(|u| sel.translation_accel(group, k, u)));
        let rot = std::array::from_fn(|k| [-1i8, 1].map(|u| sel.control_accel(group, k, u)));
        Ok((trans, rot, sel.group_min_on_time(group, true)))
    }

    /// The first tank feeding a jet of `group` that the flight software's propellant
    /// bookkeeping (the firings it commanded) has drained, by name: the RCS quantity
    /// monitor's "empty" (its jets then give no thrust).
    pub fn dry_tank<'m>(&self, model: &'m VehicleModel, group: JetGroup) -> Option<&'m str> {
        self.table
            .jets
            .iter()
            .zip(&model.jets)
            .filter(|(spec, _)| spec.group == group)
            .map(|(_, jet)| jet.tank)
            .find(|&tank| self.mass.tank_kg(tank) <= 0.0)
            .map(|tank| model.tanks[tank].name.as_str())
    }

    /// The flight software's centre-of-mass estimate, body axes, m.
    pub fn com_body_m(&self, model: &VehicleModel) -> Vector3<f64> {
        self.mass.properties(model).com_body_m
    }

    /// Fire a law's own rotation and translation firings (body axes, on-times from `t`)
    /// through `JetSelector::combine` for a cycle of `cycle_s`: the DAP drifts (it is set
    /// to free drift), the propellant is charged to the mass model. Returns the
    /// propellant, kg; the jets go out with this cycle's commands.
    ///
    /// # Errors
    /// Jet selection.
    pub fn fire_direct(
        &mut self,
        model: &VehicleModel,
        t: SimTime,
        group: JetGroup,
        rotation: &[AxisFiring; 3],
        translation: &[AxisFiring; 3],
        cycle_s: f64,
    ) -> Result<f64, MissionError> {
        if self.dap_active {
            self.set_mode(model, t, group, DapMode::FreeDrift)?;
        }
        let sel = self
            .mass
            .selector(model, &self.table)
            .map_err(control_err(t.secs(), "jet selection"))?;
        let jets = sel.combine(group, rotation, translation, cycle_s);
        let mut kg = 0.0;
        let mut until = t;
        for &(j, on) in &jets {
            kg += self.mass.jet_fired(model, j, on);
            self.jet_on_time_s[j] += on;
            until = until.max(t + SimTime::from_secs_f64(on));
        }
        self.fired_until = self.fired_until.max(until);
        self.direct_jets = Some(jets);
        Ok(kg)
    }

    /// Hold the body rate `omega_body` (rad/s) with the coast DAP and `group`'s jets
    /// (`DapMode::InertialRateHold`: attitude ignored); `rate_deadband_rad_s`, if given,
    /// replaces the group's rate deadband on every axis for this hold (the next mode is back
    /// on the configured one).
    ///
    /// # Errors
    /// Jet selection.
    pub fn hold_rate(
        &mut self,
        model: &VehicleModel,
        t: SimTime,
        group: JetGroup,
        omega_body: Vector3<f64>,
        rate_deadband_rad_s: Option<f64>,
    ) -> Result<(), MissionError> {
        let mode = DapMode::InertialRateHold { omega_body };
        self.set_mode_with(model, t, group, mode, rate_deadband_rad_s, None)
    }

    /// The direct firings of this cycle ([`Self::fire_direct`]), once.
    pub fn take_direct_jets(&mut self) -> Option<Vec<(usize, f64)>> {
        self.direct_jets.take()
    }

    /// The next time the executive must run.
    pub fn next_wake(&self) -> SimTime {
        let mut t = SimTime::from_ns(i64::MAX);
        if let Some(c) = self.plan.get(self.next) {
            t = t.min(prethrust_time(c));
        }
        if let Some(i) = self.pending_burn {
            t = t.min(self.plan[i].at);
        }
        if self.dap_active {
            t = t.min(self.next_dap);
        }
        if let Some(b) = &self.burn
            && matches!(b.stage, Stage::Burning | Stage::TailOff { .. })
        {
            t = t.min(self.next_pass);
        }
        t
    }

    /// Whether commanded thrust (an OMPS burn, an ACPS translation) may have acted in
    /// `(t0, t1]` (the navigation then integrates every sensed delta-v; attitude pulses
    /// alone do not count).
    pub fn thrusting(&self, t0: SimTime) -> bool {
        self.fired_until > t0
            || self
                .burn
                .as_ref()
                .is_some_and(|b| matches!(b.stage, Stage::Burning | Stage::TailOff { .. }))
    }

    /// Whether a burn has started and not finished (the harness records truth at start).
    pub fn burn_started(&self) -> bool {
        self.burn
            .as_ref()
            .is_some_and(|b| !matches!(b.stage, Stage::Align))
    }

    fn dap(&mut self, model: &VehicleModel, t_s: f64) -> Result<&mut CoastDap, MissionError> {
        let g = self.group;
        let selector = self
            .mass
            .selector(model, &self.table)
            .map_err(control_err(t_s, "jet selection"))?;
        let slot = &mut self.daps[gi(g)];
        match slot {
            Some(d) => d.set_selector(selector),
            None => {
                *slot = Some(
                    CoastDap::new(self.settings.dap(g), selector)
                        .map_err(control_err(t_s, "coast DAP"))?,
                );
            }
        }
        Ok(slot.as_mut().expect("set above"))
    }

    fn set_mode(
        &mut self,
        model: &VehicleModel,
        t: SimTime,
        group: JetGroup,
        mode: DapMode,
    ) -> Result<(), MissionError> {
        self.set_mode_with(model, t, group, mode, None, None)
    }

    /// [`Self::set_mode`] on the group's configured deadbands and maneuver rate, with the
    /// rate deadband of every axis replaced by `rate_deadband_rad_s` and the slew rate by
    /// `maneuver_rate_rad_s` if given (until the next mode change).
    fn set_mode_with(
        &mut self,
        model: &VehicleModel,
        t: SimTime,
        group: JetGroup,
        mode: DapMode,
        rate_deadband_rad_s: Option<f64>,
        maneuver_rate_rad_s: Option<f64>,
    ) -> Result<(), MissionError> {
        self.group = group;
        self.hold_converged = false;
        let drift = matches!(mode, DapMode::FreeDrift);
        let cfg = self.settings.dap(group);
        let rate = rate_deadband_rad_s.map_or(cfg.rate_deadband_rad_s, Vector3::repeat);
        let dap = self.dap(model, t.secs())?;
        if dap.config().rate_deadband_rad_s != rate
            || dap.config().attitude_deadband_rad != cfg.attitude_deadband_rad
        {
            dap.set_deadbands(cfg.attitude_deadband_rad, rate)
                .map_err(control_err(t.secs(), "coast DAP deadbands"))?;
        }
        let slew = maneuver_rate_rad_s.unwrap_or(cfg.maneuver_rate_rad_s);
        if dap.config().maneuver_rate_rad_s != slew {
            dap.set_maneuver_rate(slew)
                .map_err(control_err(t.secs(), "coast DAP maneuver rate"))?;
        }
        dap.set_mode(mode);
        if !self.dap_active {
            self.next_dap = t;
        }
        // Free drift fires nothing: the DAP need not wake.
        self.dap_active = !drift;
        Ok(())
    }

    fn attitude_mode(
        nav: &InertialState,
        frame: PlanFrame,
        q: Option<UnitQuaternion<f64>>,
    ) -> DapMode {
        let q_lvlh = q_eci_to_lvlh(&nav.r_eci_m, &nav.v_eci_mps);
        match (frame, q) {
            (PlanFrame::Eci, Some(q)) => DapMode::AttitudeHold { q_eci_to_target: q },
            (PlanFrame::Eci, None) => DapMode::AttitudeHold {
                q_eci_to_target: nav.q_eci_to_body,
            },
            (PlanFrame::Lvlh, Some(q)) => DapMode::LvlhHold { q_lvlh_to_body: q },
            (PlanFrame::Lvlh, None) => DapMode::LvlhHold {
                q_lvlh_to_body: nav.q_eci_to_body * q_lvlh.inverse(),
            },
        }
    }

    /// Start the flight-plan commands that are due at `t`.
    fn start_commands(
        &mut self,
        t: SimTime,
        nav: &InertialState,
        model: &VehicleModel,
        predict: &TargetPredictor<'_>,
        out: &mut ControlOutput,
    ) -> Result<(), MissionError> {
        while let Some(c) = self.plan.get(self.next).filter(|c| prethrust_time(c) <= t) {
            let c = c.clone();
            self.next += 1;
            let key = format!("flight_plan[{}]", c.index);
            match c.command {
                FlightCommand::AttitudeHold {
                    frame,
                    attitude,
                    jets,
                } => {
                    self.set_mode(model, t, jets, Self::attitude_mode(nav, frame, attitude))?;
                    out.events.push((
                        "attitude_hold",
                        format!("{key}: attitude hold ({frame:?}, {jets:?} jets)"),
                    ));
                }
                FlightCommand::AttitudeManeuver {
                    frame,
                    attitude,
                    jets,
                } => {
                    let mode = match frame {
                        PlanFrame::Eci => DapMode::Maneuver {
                            waypoints: vec![attitude],
                        },
                        PlanFrame::Lvlh => Self::attitude_mode(nav, frame, Some(attitude)),
                    };
                    let angle = attitude_error_body(
                        &nav.q_eci_to_body,
                        &match frame {
                            PlanFrame::Eci => attitude,
                            PlanFrame::Lvlh => {
                                attitude * q_eci_to_lvlh(&nav.r_eci_m, &nav.v_eci_mps)
                            }
                        },
                    )
                    .norm();
                    self.set_mode(model, t, jets, mode)?;
                    out.events.push((
                        "attitude_maneuver",
                        format!(
                            "{key}: maneuver of {:.2} deg ({frame:?}, {jets:?} jets)",
                            angle.to_degrees()
                        ),
                    ));
                }
                FlightCommand::Burn {
                    propulsion,
                    target,
                    jets,
                } => {
                    if let Some(b) = self.burn.take() {
                        out.events.push((
                            "burn_abandoned",
                            format!("flight_plan[{}] abandoned by {key}", b.index),
                        ));
                        self.report(b, t.secs(), true);
                    }
                    let engines = match &propulsion {
                        Propulsion::Omps { engines, .. } => Some(engines.as_slice()),
                        Propulsion::Acps => None,
                    };
                    let acps_accel = self.acps_accel(model, jets, t.secs())?;
                    let b = Burn::prethrust(
                        c.index,
                        c.at.secs(),
                        target,
                        engines,
                        model,
                        &self.mass,
                        nav,
                        &self.onboard,
                        &self.settings,
                        acps_accel,
                        predict,
                    )?;
                    let vg = b.vg_eci.norm();
                    if b.omps.is_some() {
                        self.set_mode(
                            model,
                            t,
                            jets,
                            DapMode::Maneuver {
                                waypoints: vec![b.q_burn],
                            },
                        )?;
                        self.pending_burn = Some(self.next - 1);
                        out.events.push((
                            "prethrust",
                            format!("{key}: OMPS burn of {vg:.4} m/s at t = {:.3} s; maneuver to burn attitude", c.at.secs()),
                        ));
                    } else {
                        self.set_mode(
                            model,
                            t,
                            jets,
                            DapMode::AttitudeHold {
                                q_eci_to_target: nav.q_eci_to_body,
                            },
                        )?;
                        out.events
                            .push(("burn_start", format!("{key}: ACPS burn of {vg:.4} m/s")));
                    }
                    self.burn = Some(b);
                }
            }
        }
        Ok(())
    }

    fn report(&mut self, b: Burn, t_s: f64, timed_out: bool) {
        self.reports.push(BurnReport {
            index: b.index,
            propulsion: if b.omps.is_some() { "omps" } else { "acps" }.to_string(),
            mode: match b.target {
                BurnTarget::DeltaVLvlh(_) | BurnTarget::DeltaVEci(_) => "delta_v",
                BurnTarget::Lambert { .. } => "lambert",
            }
            .to_string(),
            t_ignition_s: b.t_ign_s,
            t_cutoff_s: b.t_cut_s,
            t_complete_s: t_s,
            vg_ignition_eci_m_s: b.vg_ignition_eci.into(),
            vg_at_cutoff_m_s: b.vg_at_cutoff_m_s,
            residual_after_tail_off_m_s: b.residual_after_tail_off_m_s,
            residual_final_m_s: b.vg_eci.norm(),
            timed_out,
            true_dv_error_m_s: None,
            aim_miss_m: None,
            aim_miss_lvlh_m: None,
        });
    }

    /// The autopilot's telemetry sample, if an attitude mode is active.
    pub(crate) fn attitude_msg<'a>(
        &self,
        vehicle: &'a str,
        met_s: f64,
    ) -> Option<telemetry::AttitudeMsg<'a>> {
        let dap = self.daps[gi(self.group)].as_ref()?;
        let (e, w, maneuvering) = self.last_dap?;
        let mode = match dap.mode() {
            DapMode::FreeDrift => "free_drift",
            DapMode::AttitudeHold { .. } => "attitude_hold",
            DapMode::LvlhHold { .. } => "lvlh_hold",
            DapMode::InertialRateHold { .. } => "rate_hold",
            DapMode::Maneuver { .. } => "maneuver",
            DapMode::Track { .. } => "track",
        };
        let cfg = dap.config();
        Some(telemetry::AttitudeMsg {
            vehicle,
            met_s,
            mode: if self.dap_active { mode } else { "free_drift" },
            jets: match self.group {
                JetGroup::Primary => "primary",
                JetGroup::Vernier => "vernier",
            },
            maneuvering,
            attitude_error_rad: e.into(),
            rate_error_rad_s: w.into(),
            deadband_rad: cfg.attitude_deadband_rad.into(),
            rate_deadband_rad_s: cfg.rate_deadband_rad_s.into(),
        })
    }

    /// The six translation accelerations of jet group `g` (body +-x, +-y, +-z) the flight
    /// software expects from its jet table and mass estimate, those that exist, m/s^2.
    fn translation_accels(
        &self,
        model: &VehicleModel,
        g: JetGroup,
        t_s: f64,
    ) -> Result<Vec<f64>, MissionError> {
        let sel = self
            .mass
            .selector(model, &self.table)
            .map_err(control_err(t_s, "jet selection"))?;
        Ok((0..3)
            .flat_map(|k| [-1i8, 1].map(|u| sel.translation_accel(g, k, u)))
            .filter(|a| a.is_finite() && *a > 0.0)
            .collect())
    }

    /// Mean translation acceleration of a jet group's six translation sets, m/s^2 (the
    /// finite-burn estimate of an ACPS Lambert burn, whose direction is not known before it
    /// is targeted).
    fn acps_accel(&self, model: &VehicleModel, g: JetGroup, t_s: f64) -> Result<f64, MissionError> {
        let a = self.translation_accels(model, g, t_s)?;
        Ok(if a.is_empty() {
            0.0
        } else {
            a.iter().sum::<f64>() / a.len() as f64
        })
    }

    /// The weakest translation acceleration of jet group `g`, m/s^2 (0 without jets): the
    /// braking law's finite-burn lead (`gnc::proximity::BrakingConfig::braking_accel_mps2`).
    ///
    /// # Errors
    /// Jet selection.
    pub fn weakest_translation_accel(
        &self,
        model: &VehicleModel,
        g: JetGroup,
        t_s: f64,
    ) -> Result<f64, MissionError> {
        let a = self.translation_accels(model, g, t_s)?;
        Ok(a.into_iter().reduce(f64::min).unwrap_or(0.0))
    }

    /// One cycle at `t` with the navigated state and what the IMU sensed since the last.
    pub fn cycle(
        &mut self,
        t: SimTime,
        nav: &InertialState,
        sensed: &Sensed,
        model: &VehicleModel,
        predict: &TargetPredictor<'_>,
    ) -> Result<ControlOutput, MissionError> {
        let mut out = ControlOutput::default();
        // Burn bookkeeping with this cycle's sensed delta-v.
        if let Some(b) = self.burn.as_mut() {
            if b.stage == Stage::Burning {
                self.pass_dv_eci += sensed.dv_eci;
                self.pass_dt_s += sensed.dt_s;
            }
            match b.stage {
                Stage::TailOff { .. } | Stage::Translating => {
                    b.dv_sensed_eci += sensed.dv_eci;
                    b.vg_eci -= sensed.dv_eci;
                    if let Some(a) = b.acps.as_mut() {
                        a.add_sensed(&sensed.dv_eci);
                    }
                }
                _ => {}
            }
        }
        self.start_commands(t, nav, model, predict, &mut out)?;
        self.burn_step(t, nav, sensed, model, &mut out)?;
        if self.dap_active && t >= self.next_dap {
            self.dap_step(t, nav, sensed, model, &mut out)?;
        }
        Ok(out)
    }

    fn burn_step(
        &mut self,
        t: SimTime,
        nav: &InertialState,
        sensed: &Sensed,
        model: &VehicleModel,
        out: &mut ControlOutput,
    ) -> Result<(), MissionError> {
        let t_s = t.secs();
        let Some(mut b) = self.burn.take() else {
            return Ok(());
        };
        let key = format!("flight_plan[{}]", b.index);
        match b.stage {
            Stage::Align if self.pending_burn.is_some_and(|i| self.plan[i].at <= t) => {
                self.pending_burn = None;
                let cmds = b.ignite(nav, self.onboard.mu)?;
                for (e, p, y) in cmds {
                    out.actions.push((
                        t,
                        Action::Ignite {
                            engines: vec![e],
                            pitch_rad: p,
                            yaw_rad: y,
                        },
                    ));
                }
                // The gimbals steer; the DAP drifts during the burn.
                self.set_mode(model, t, self.group, DapMode::FreeDrift)?;
                let period = b.omps.as_ref().map_or(0.1, |o| o.tvc.cfg.rate_period_s);
                self.next_pass = t + SimTime::from_secs_f64(period);
                let err_deg = attitude_error_body(&nav.q_eci_to_body, &b.q_burn)
                    .norm()
                    .to_degrees();
                out.events.push((
                    "ignition",
                    format!(
                        "{key}: ignition, v_g {:.4} m/s, attitude error {err_deg:.3} deg",
                        b.vg_eci.norm()
                    ),
                ));
            }
            Stage::Burning if t >= self.next_pass => {
                let (dv, dt) = (self.pass_dv_eci, self.pass_dt_s);
                self.pass_dv_eci = Vector3::zeros();
                self.pass_dt_s = 0.0;
                let (cmds, cut) = b.rate_pass(
                    nav,
                    &dv,
                    &sensed.omega_body,
                    dt,
                    self.onboard.mu,
                    model,
                    &self.settings,
                )?;
                let o = b.omps.as_ref().expect("burning is OMPS");
                let period = SimTime::from_secs_f64(o.tvc.cfg.rate_period_s);
                for (e, p, y) in cmds {
                    if let Some(slot) = model.engines[e].gimbal_slot {
                        out.actions.push((
                            t,
                            Action::Gimbal {
                                slot,
                                pitch_rad: p,
                                yaw_rad: y,
                            },
                        ));
                    }
                }
                let burn_s = o.tvc.cfg.rate_period_s;
                for &e in &o.engines {
                    self.mass.engine_fired(model, e, burn_s);
                }
                if let Some(t_go) = cut {
                    let t_cut = t + SimTime::from_secs_f64(t_go);
                    out.actions.push((
                        t_cut,
                        Action::Cutoff {
                            engines: o.engines.clone(),
                        },
                    ));
                    b.vg_at_cutoff_m_s = Some(b.vg_eci.norm());
                    b.t_cut_s = Some(t_cut.secs());
                    b.stage = Stage::TailOff {
                        t_cut_s: t_cut.secs(),
                    };
                    self.next_pass = t_cut + SimTime::from_secs_f64(o.tail_off_s) + period;
                    out.events.push((
                        "cutoff",
                        format!("{key}: cut-off commanded at t = {:.6} s, v_g {:.5} m/s, t_go {t_go:.4} s", t_cut.secs(), b.vg_eci.norm()),
                    ));
                } else {
                    self.next_pass = t + period;
                }
            }
            Stage::TailOff { .. } if t >= self.next_pass => {
                let residual = b.vg_eci.norm();
                let nulling = b.after_tail_off(t_s, &self.settings);
                self.set_mode(
                    model,
                    t,
                    self.group,
                    DapMode::AttitudeHold {
                        q_eci_to_target: nav.q_eci_to_body,
                    },
                )?;
                if nulling {
                    out.events.push((
                        "residual_nulling",
                        format!("{key}: residual {residual:.5} m/s, nulling with ACPS"),
                    ));
                }
            }
            _ => {}
        }
        let mut timed_out = false;
        if b.stage == Stage::Translating {
            // Done when the translation law has nothing left to fire: every axis inside the
            // deadband or below half the smallest pulse the jets can give (a minimum
            // impulse larger than the deadband window would otherwise limit-cycle).
            let cycle = self.settings.dap(self.group).cycle_s;
            let done = self.daps[gi(self.group)].is_some()
                && self
                    .translation_firings(&b, nav, cycle)
                    .iter()
                    .all(|f| *f == AxisFiring::OFF);
            timed_out = t_s - b.t_translate_s > self.settings.translation_timeout_s;
            if done || timed_out {
                b.stage = Stage::Done;
                if timed_out {
                    out.events.push((
                        "burn_timeout",
                        format!(
                            "{key}: translation timed out, residual {:.5} m/s",
                            b.vg_eci.norm()
                        ),
                    ));
                }
            }
        }
        if b.stage == Stage::Done {
            out.events.push((
                "burn_complete",
                format!("{key}: complete, residual |v_g| {:.5} m/s", b.vg_eci.norm()),
            ));
            self.report(b, t_s, timed_out);
        } else {
            self.burn = Some(b);
        }
        Ok(())
    }

    /// The translation firings of an ACPS translation for the remaining delta-v
    /// (`gnc::control::translation`), with the largest minimum on-time of the group's
    /// translation jets.
    fn translation_firings(&self, b: &Burn, nav: &InertialState, cycle_s: f64) -> [AxisFiring; 3] {
        let g = self.group;
        let (Some(a), Some(dap)) = (b.acps.as_ref(), self.daps[gi(g)].as_ref()) else {
            return [AxisFiring::OFF; 3];
        };
        let remaining = a.remaining_body(&nav.q_eci_to_body);
        translation_command_for(
            dap.selector(),
            g,
            &remaining,
            dap.selector().group_min_on_time(g, false),
            cycle_s,
            &TranslationConfig {
                deadband_m_s: self.settings.translation_deadband_m_s,
            },
        )
    }

    fn dap_step(
        &mut self,
        t: SimTime,
        nav: &InertialState,
        sensed: &Sensed,
        model: &VehicleModel,
        out: &mut ControlOutput,
    ) -> Result<(), MissionError> {
        let t_s = t.secs();
        let g = self.group;
        let cycle = self.settings.dap(g).cycle_s;
        let translation = match self.burn.as_ref() {
            Some(b) if b.stage == Stage::Translating => self.translation_firings(b, nav, cycle),
            _ => [AxisFiring::OFF; 3],
        };
        let input = DapInput {
            t_s,
            q_eci_to_body: nav.q_eci_to_body,
            omega_body: sensed.omega_body,
            r_eci: nav.r_eci_m,
            v_eci: nav.v_eci_mps,
            translation,
        };
        let dap = self.daps[gi(g)].as_mut().expect("active DAP exists");
        let holding = !matches!(
            dap.mode(),
            DapMode::FreeDrift | DapMode::InertialRateHold { .. }
        ) && translation.iter().all(|f| f.u == 0);
        let o = dap.update(&input);
        self.last_dap = Some((o.att_err_body, o.rate_err_body, o.maneuvering));
        let db = self.settings.dap(g).attitude_deadband_rad;
        if !o.maneuvering && (0..3).all(|k| o.att_err_body[k].abs() <= db[k]) {
            self.hold_converged = true;
        }
        if o.maneuvering {
            self.hold_converged = false;
        }
        let mut until = t;
        let mut propellant_kg = 0.0;
        for &(j, on) in &o.jets {
            propellant_kg += self.mass.jet_fired(model, j, on);
            self.jet_on_time_s[j] += on;
            until = until.max(t + SimTime::from_secs_f64(on));
        }
        // Holding statistics only once a commanded maneuver has converged (the first cycles
        // of a hold may start outside the deadband).
        self.stats.add(
            t_s,
            cycle,
            &o,
            &sensed.omega_body,
            holding && self.hold_converged,
            propellant_kg,
        );
        // Translation firings make the navigation integrate every sensed delta-v; attitude
        // pulses alone (nominally couples) go through its accelerometer threshold test, as
        // the Shuttle's coasting navigation did: integrating every cycle of a long attitude
        // hold would integrate the accelerometer bias with them.
        if o.translation.iter().any(|f| f.u != 0) {
            self.fired_until = self.fired_until.max(until);
        }
        out.jets = Some(o.jets);
        self.next_dap = t + SimTime::from_secs_f64(cycle);
        Ok(())
    }
}

/// Autopilot statistics of a run (the DAP's own, navigated errors).
#[derive(Debug, Clone, Copy, Default, Serialize, Deserialize, PartialEq)]
pub struct DapStats {
    /// DAP cycles run.
    pub cycles: u64,
    /// Largest attitude error per body axis while holding (not maneuvering), deg.
    pub hold_max_attitude_error_deg: [f64; 3],
    /// Largest rate error per body axis while holding, deg/s.
    pub hold_max_rate_error_deg_s: [f64; 3],
    /// Largest body rate (norm) while maneuvering, deg/s.
    pub maneuver_max_rate_deg_s: f64,
    /// Time spent maneuvering, s.
    pub maneuver_time_s: f64,
    /// Mission time at which the last maneuver ended, s.
    pub last_maneuver_end_s: Option<f64>,
    /// Time spent holding (converged, not maneuvering, no translation), s.
    pub hold_time_s: f64,
    /// Propellant commanded while holding (the flight software's mass model), kg.
    pub hold_propellant_kg: f64,
}

impl DapStats {
    fn add(
        &mut self,
        t_s: f64,
        cycle_s: f64,
        o: &gnc::control::coast_dap::DapOutput,
        omega: &Vector3<f64>,
        holding: bool,
        propellant_kg: f64,
    ) {
        self.cycles += 1;
        if o.maneuvering {
            self.maneuver_max_rate_deg_s =
                self.maneuver_max_rate_deg_s.max(omega.norm().to_degrees());
            self.maneuver_time_s += cycle_s;
            self.last_maneuver_end_s = Some(t_s + cycle_s);
        } else if holding {
            self.hold_time_s += cycle_s;
            self.hold_propellant_kg += propellant_kg;
            for k in 0..3 {
                let e = &mut self.hold_max_attitude_error_deg[k];
                *e = e.max(o.att_err_body[k].abs().to_degrees());
                let w = &mut self.hold_max_rate_error_deg_s[k];
                *w = w.max(o.rate_err_body[k].abs().to_degrees());
            }
        }
    }
}

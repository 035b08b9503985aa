//! The mission runner: the executive that flies a [`Mission`] and records it.
//!
//! It schedules in integer nanoseconds ([`SimTime`]). Between two consecutive events (a
//! command start or end, a thrust ramp end, a telemetry sample, a wake-up of the orbiter's
//! flight software ([`fsw`]), the mission end) every vehicle is integrated on its own: with
//! the mission's *powered* integrator while an engine or jet is active or a gimbal is still
//! moving, with the *coast* integrator otherwise. Each arc ends exactly on the event time, so
//! jet off times and cut-offs are honoured to the nanosecond of the schedule.
//!
//! A run that fails (a non-finite state, an integrator that cannot meet its tolerance) is
//! stopped with a diagnostic; its telemetry file is finished and its summary says
//! `"outcome": "failed"` with the error.

mod contact;
pub mod fsw;
mod init;
mod queue;
mod record;
mod schedule;
mod stack;
mod vehicle_sim;

pub use contact::{ContactSettings, ContactSummary};
pub use record::Recorder;
pub use schedule::{Action, ScheduledEvent};
pub use stack::StackSummary;
pub use vehicle_sim::{Attachment, HoldStats, VehicleSim};

use crate::model::{Mission, Role};
use crate::summary::{IntegrationSummary, Outcome, Summary, VehicleSummary};
use sim::dynamics::Environment;
use sim::gravity::Gravity;
use sim::time::SimTime;
use std::path::{Path, PathBuf};
use std::time::Instant;
use thiserror::Error;

/// Errors that prevent a run from producing output at all (failures *during* a run are
/// recorded in its summary instead).
#[derive(Debug, Error)]
pub enum RunError {
    /// The output folder or a file in it could not be written.
    #[error("cannot write {path}: {source}")]
    Output {
        /// Path.
        path: PathBuf,
        /// Cause.
        source: std::io::Error,
    },
    /// The telemetry file could not be created or written.
    #[error(transparent)]
    Telemetry(#[from] sim::telemetry::TelemetryError),
    /// The initial conditions are not physical (e.g. a relative state that puts a vehicle
    /// inside the Earth).
    #[error("vehicle `{vehicle}`: {reason}")]
    InitialState {
        /// Vehicle name.
        vehicle: String,
        /// Why.
        reason: String,
    },
    /// The summary could not be encoded.
    #[error("cannot encode summary: {0}")]
    Summary(#[from] serde_json::Error),
}

/// Options of one run.
#[derive(Debug, Clone)]
pub struct RunOptions {
    /// Output folder (created if needed): `telemetry.mcap` and `summary.json` go there.
    pub out_dir: PathBuf,
}

/// What a run produced.
#[derive(Debug, Clone)]
pub struct RunReport {
    /// The summary (also written to `summary.json`).
    pub summary: Summary,
    /// Path of the telemetry file.
    pub telemetry_path: PathBuf,
    /// Path of the summary file.
    pub summary_path: PathBuf,
}

/// Fly a mission, writing `telemetry.mcap` and `summary.json` into `opts.out_dir`.
/// `progress` is called with the mission elapsed time (s) as the run advances.
pub fn run_mission(
    mission: &Mission,
    opts: &RunOptions,
    progress: &mut dyn FnMut(f64),
) -> Result<RunReport, RunError> {
    run_mission_observed(mission, opts, &mut |_, _| {}, progress)
}

/// Observer of a run's telemetry samples: called at every full sample time with every
/// vehicle, whether or not telemetry is written.
pub type SampleObserver<'a> = dyn FnMut(SimTime, &[VehicleSim<'_>]) + 'a;

/// [`run_mission`] with an observer of the telemetry samples (Monte Carlo trajectories).
pub fn run_mission_observed(
    mission: &Mission,
    opts: &RunOptions,
    on_sample: &mut SampleObserver<'_>,
    progress: &mut dyn FnMut(f64),
) -> Result<RunReport, RunError> {
    std::fs::create_dir_all(&opts.out_dir).map_err(|source| RunError::Output {
        path: opts.out_dir.clone(),
        source,
    })?;
    let telemetry_path = opts.out_dir.join("telemetry.mcap");
    let summary_path = opts.out_dir.join("summary.json");
    let summary = execute(mission, Some(&telemetry_path), on_sample, progress)?;
    write_atomically(
        &summary_path,
        serde_json::to_string_pretty(&summary)?.as_bytes(),
    )?;
    Ok(RunReport {
        summary,
        telemetry_path,
        summary_path,
    })
}

/// Fly a mission and write nothing: the summary only (`telemetry_file` empty, no messages).
/// The sample schedule is the one of [`run_mission`], so the run is bit-identical to a run
/// with telemetry (Monte Carlo batches rely on it to rerun a run with full telemetry).
pub fn run_mission_headless(
    mission: &Mission,
    on_sample: &mut SampleObserver<'_>,
    progress: &mut dyn FnMut(f64),
) -> Result<Summary, RunError> {
    execute(mission, None, on_sample, progress)
}

/// One run; telemetry goes to `telemetry_path` if given.
fn execute(
    mission: &Mission,
    telemetry_path: Option<&Path>,
    on_sample: &mut SampleObserver<'_>,
    progress: &mut dyn FnMut(f64),
) -> Result<Summary, RunError> {
    let wall = Instant::now();
    let env = Environment {
        gravity: Gravity::earth(mission.environment.gravity),
        gravity_gradient: mission.environment.gravity_gradient,
    };
    let rigid = init::initial_states(mission)?;
    // The docked stack's vehicle model, made at the hard dock (`stack::form_stack`).
    let stack_model = std::cell::OnceCell::new();
    let mut stack = None;
    let mut vehicles: Vec<VehicleSim> = mission
        .vehicles
        .iter()
        .zip(&rigid)
        .map(|(mv, s)| VehicleSim::new(mv, s, mission))
        .collect();
    let target = mission.vehicles.iter().position(|v| v.role == Role::Target);
    let mut recorder = match telemetry_path {
        Some(path) => Recorder::create(path, mission, target)?,
        None => Recorder::disabled(mission, target),
    };
    let events = schedule::build(mission, &vehicles);

    // The orbiter's flight software (navigation in the loop); a failure to set it up is a
    // run that fails at t = 0.
    let mut fsw = None;
    let mut contact = contact::Contact::new(&vehicles, ContactSettings::default());
    let result = match fsw::Fsw::new(mission, &vehicles) {
        Ok(f) => {
            fsw = f;
            fly(
                mission,
                &env,
                &mut vehicles,
                &events,
                &mut recorder,
                &mut fsw,
                &mut contact,
                (&stack_model, &mut stack),
                on_sample,
                progress,
            )
        }
        Err(e) => Err((SimTime::ZERO, e.into())),
    };
    let (outcome, t_end) = match result {
        Ok(t) => (Outcome::Completed, t),
        Err((t, err)) => {
            let text = format!("run stopped at t = {:.3} s: {err}", t.secs());
            // Best effort: the error itself must reach the summary even if telemetry fails.
            let _ = recorder.event(t, "error", None, &text);
            (Outcome::Failed { error: text }, t)
        }
    };
    if let Some(f) = fsw.as_mut() {
        f.close(t_end, &vehicles);
    }
    let messages = recorder.finish()?;

    Ok(Summary {
        mission: mission.name.clone(),
        mission_file: mission.source.display().to_string(),
        seed: mission.seed,
        navigation: mission.navigation.mode.describe().to_string(),
        outcome,
        epoch_utc: mission.epoch.to_string(),
        sim_time_s: t_end.secs(),
        wall_time_s: wall.elapsed().as_secs_f64(),
        fsw_wall_time_s: fsw.as_ref().map_or(0.0, |f| f.wall_time_s()),
        nav_wall_time_s: fsw.as_ref().map_or(0.0, |f| f.nav_wall_time_s()),
        sensor_wall_time_s: fsw.as_ref().map_or(0.0, |f| f.sensor_wall_time_s()),
        nav_telemetry_wall_time_s: fsw.as_ref().map_or(0.0, |f| f.telemetry_wall_time_s()),
        nav: fsw.as_ref().map(|f| f.summary(&vehicles)),
        control: fsw.as_ref().and_then(|f| {
            let dap = f.dap_stats()?;
            let model = vehicles[f.orbiter()].model;
            Some(crate::summary::ControlSummary {
                burns: f.burn_reports(),
                dap,
                jet_on_time_s: f
                    .jet_on_times()
                    .iter()
                    .enumerate()
                    .filter(|(_, t)| **t > 0.0)
                    .map(|(j, t)| (model.jets[j].name.clone(), *t))
                    .collect(),
            })
        }),
        contact: contact.and_then(|c| c.summary),
        stack: stack.map(|s: stack::StackMonitor| s.summary),
        phases: fsw
            .as_ref()
            .and_then(|f| f.rendezvous())
            .map_or(Vec::new(), |r| r.0),
        rendezvous: fsw.as_ref().and_then(|f| f.rendezvous()).map(|r| r.1),
        vehicles: vehicles.iter().map(VehicleSummary::from_sim).collect(),
        integration: IntegrationSummary::from_vehicles(&vehicles),
        telemetry_file: telemetry_path
            .map(|p| p.display().to_string())
            .unwrap_or_default(),
        telemetry_messages: messages,
    })
}

/// The event loop. Returns the final time, or the time and error at which the run stopped.
/// The next event time is the earliest of the next command event, the next telemetry
/// sample, the flight software's next wake-up and the mission end. A hard dock ends the run,
/// unless the rendezvous sequence has the phase "docked": then the stack (its model in
/// `stack.0`, its monitor in `stack.1`) flies on for `[rendezvous.docked] duration`.
#[allow(clippy::too_many_arguments)]
fn fly<'m>(
    mission: &Mission,
    env: &Environment,
    vehicles: &mut [VehicleSim<'m>],
    events: &[ScheduledEvent],
    recorder: &mut Recorder,
    fsw: &mut Option<fsw::Fsw>,
    contact: &mut Option<contact::Contact>,
    stack: (
        &'m std::cell::OnceCell<vehicles::model::VehicleModel>,
        &mut Option<stack::StackMonitor>,
    ),
    on_sample: &mut SampleObserver<'_>,
    progress: &mut dyn FnMut(f64),
) -> Result<SimTime, (SimTime, Box<dyn std::error::Error + Send + Sync>)> {
    let (stack_model, stack) = stack;
    let docked_settings = mission.rendezvous.as_ref().and_then(|r| r.docked);
    let mut end = mission.duration;
    let mut t = SimTime::ZERO;
    let mut next_event = 0usize;
    recorder
        .event(
            t,
            "mission_start",
            None,
            &format!("mission `{}` starts", mission.name),
        )
        .map_err(|e| (t, e.into()))?;
    // Commands scheduled at t = 0 act before the first sample.
    while next_event < events.len() && events[next_event].at == t {
        apply(&events[next_event], vehicles, recorder, t).map_err(|e| (t, e.into()))?;
        next_event += 1;
    }
    let mut queue = queue::ActionQueue::default();
    if let Some(f) = fsw.as_mut() {
        let c = f.run(t, mission, vehicles, recorder).map_err(|e| (t, e))?;
        command(c, f.orbiter(), t, vehicles, &mut queue, recorder).map_err(|e| (t, e.into()))?;
    }
    recorder.sample(t, vehicles).map_err(|e| (t, e.into()))?;
    on_sample(t, vehicles);
    let mut next_sample = t + recorder.interval(mission, vehicles);
    while t < end {
        let t_event = events.get(next_event).map(|e| e.at).unwrap_or(end);
        let t_fsw = fsw.as_ref().map_or(end, |f| f.next_wake());
        let t_queue = queue.next_time().unwrap_or(end);
        let t_next = t_event.min(next_sample).min(t_fsw).min(t_queue).min(end);
        match contact.as_mut().filter(|c| c.active()) {
            Some(c) => {
                // The mechanism flies the orbiter and the target; the others fly on their own.
                for (i, v) in vehicles.iter_mut().enumerate() {
                    if !c.flies(i) {
                        v.advance(env, t, t_next).map_err(|e| (t, e.into()))?;
                    }
                }
                for (kind, text) in c
                    .advance(env, t, t_next, vehicles, recorder)
                    .map_err(|e| (t, e))?
                {
                    recorder
                        .event(t_next, kind, None, &text)
                        .map_err(|e| (t_next, e.into()))?;
                }
            }
            None => {
                for v in vehicles.iter_mut() {
                    v.advance(env, t, t_next).map_err(|e| (t, e.into()))?;
                }
            }
        }
        t = t_next;
        follow_hosts(vehicles);
        for v in vehicles.iter_mut() {
            if let Some((kind, text)) = v.take_hold_event() {
                let name = v.name.clone();
                recorder
                    .event(t, kind, Some(&name), &text)
                    .map_err(|e| (t, e.into()))?;
            }
        }
        while next_event < events.len() && events[next_event].at == t {
            apply(&events[next_event], vehicles, recorder, t).map_err(|e| (t, e.into()))?;
            next_event += 1;
        }
        for ev in queue.take_due(t) {
            apply_quiet(&ev, vehicles, recorder, t).map_err(|e| (t, e.into()))?;
        }
        if let (Some(f), Some(c)) = (fsw.as_mut(), contact.as_ref()) {
            f.set_probe_contact(c.probe_contact());
        }
        if let Some(f) = fsw.as_mut().filter(|f| t >= f.next_wake()) {
            let c = f.run(t, mission, vehicles, recorder).map_err(|e| (t, e))?;
            command(c, f.orbiter(), t, vehicles, &mut queue, recorder)
                .map_err(|e| (t, e.into()))?;
        }
        if let Some(c) = contact.as_mut()
            && let Some(text) = c.check_arm(t, vehicles).map_err(|e| (t, e.into()))?
        {
            recorder
                .event(t, "contact_armed", None, &text)
                .map_err(|e| (t, e.into()))?;
        }
        let hard_dock = contact.as_ref().is_some_and(|c| c.docked()) && stack.is_none();
        if hard_dock
            && let (Some(d), Some(f), Some(c)) = (docked_settings, fsw.as_mut(), contact.as_ref())
        {
            // The stack flies on (`runner::stack`) under the orbiter's flight software.
            let (oi, ti) = c.pair();
            let (summary, text) =
                stack::form_stack(vehicles, oi, ti, stack_model, t.secs(), d.hold);
            *stack = Some(stack::StackMonitor::new(vehicles, oi, d.hold, summary));
            recorder
                .event(t, "stack_formed", None, &text)
                .map_err(|e| (t, e.into()))?;
            f.hard_docked(t);
            end = end.min(t + SimTime::from_secs_f64(d.duration_s));
        }
        if let Some(m) = stack.as_mut() {
            m.note(&vehicles[m.host], t.secs());
        }
        let docked_end = hard_dock && stack.is_none();
        if t >= next_sample || t == end || hard_dock {
            recorder.sample(t, vehicles).map_err(|e| (t, e.into()))?;
            on_sample(t, vehicles);
            next_sample = t + recorder.interval(mission, vehicles);
        }
        progress(t.secs());
        if docked_end {
            // Without a "docked" phase the run ends at the hard dock (runner::contact).
            break;
        }
    }
    recorder
        .event(
            t,
            "mission_end",
            None,
            &format!("mission `{}` ends", mission.name),
        )
        .map_err(|e| (t, e.into()))?;
    Ok(t)
}

/// Attached vehicles (the target of a docked stack) take their host's motion.
fn follow_hosts(vehicles: &mut [VehicleSim]) {
    for i in 0..vehicles.len() {
        if let Some(a) = vehicles[i].attached {
            let host = vehicles[a.host].rigid();
            let com = vehicles[a.host].mass_properties().com_body_m;
            vehicles[i].follow(&host, &com);
        }
    }
}

/// A timeline event: applied, recorded, and the vehicle sampled at once.
fn apply(
    ev: &ScheduledEvent,
    vehicles: &mut [VehicleSim],
    recorder: &mut Recorder,
    t: SimTime,
) -> Result<(), sim::telemetry::TelemetryError> {
    if apply_quiet(ev, vehicles, recorder, t)? {
        recorder.sample_one(t, vehicles, ev.vehicle)?;
    }
    Ok(())
}

/// An event commanded by the flight software: applied and recorded, without the extra
/// vehicle sample of a timeline command (a DAP fires jets many times a second). Returns
/// whether it made a telemetry event.
fn apply_quiet(
    ev: &ScheduledEvent,
    vehicles: &mut [VehicleSim],
    recorder: &mut Recorder,
    t: SimTime,
) -> Result<bool, sim::telemetry::TelemetryError> {
    let v = &mut vehicles[ev.vehicle];
    let Some((kind, text)) = v.apply(&ev.action, t) else {
        return Ok(false);
    };
    let name = v.name.clone();
    recorder.event(t, kind, Some(&name), &text)?;
    Ok(true)
}

/// Carry out the flight software's commands of one cycle at `t`: a DAP cycle's jet
/// commands decide every jet (on now, off after its on-time), engine and gimbal actions
/// happen now or join the queue.
fn command(
    c: fsw::FswCommands,
    vehicle: usize,
    t: SimTime,
    vehicles: &mut [VehicleSim],
    queue: &mut queue::ActionQueue,
    recorder: &mut Recorder,
) -> Result<(), sim::telemetry::TelemetryError> {
    let mut now = Vec::new();
    if let Some(jets) = c.jets {
        queue.drop_jet_offs(vehicle);
        let n = vehicles[vehicle].act.jets_on.len();
        let mut on_time = vec![0.0_f64; n];
        for (j, on) in jets {
            if j < n {
                on_time[j] = on_time[j].max(on);
            }
        }
        let on: Vec<usize> = (0..n)
            .filter(|&j| on_time[j] > 0.0 && !vehicles[vehicle].act.jets_on[j])
            .collect();
        let off: Vec<usize> = (0..n)
            .filter(|&j| on_time[j] <= 0.0 && vehicles[vehicle].act.jets_on[j])
            .collect();
        if !off.is_empty() {
            now.push(Action::JetsOff { jets: off });
        }
        if !on.is_empty() {
            now.push(Action::JetsOn { jets: on });
        }
        // Off times, grouped by instant.
        let mut offs: Vec<(SimTime, usize)> = (0..n)
            .filter(|&j| on_time[j] > 0.0)
            .map(|j| (t + SimTime::from_secs_f64(on_time[j]), j))
            .collect();
        offs.sort();
        for group in offs.chunk_by(|a, b| a.0 == b.0) {
            queue.push(
                group[0].0,
                vehicle,
                Action::JetsOff {
                    jets: group.iter().map(|g| g.1).collect(),
                },
            );
        }
    }
    for (at, action) in c.actions {
        if at <= t {
            now.push(action);
        } else {
            queue.push(at, vehicle, action);
        }
    }
    for action in now {
        let ev = ScheduledEvent {
            at: t,
            seq: 0,
            vehicle,
            action,
        };
        apply_quiet(&ev, vehicles, recorder, t)?;
    }
    Ok(())
}

/// Write a file through a temporary file and a rename, so a crash never leaves it half
/// written.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), RunError> {
    let tmp = path.with_extension("tmp");
    let err = |source| RunError::Output {
        path: path.to_path_buf(),
        source,
    };
    std::fs::write(&tmp, bytes).map_err(err)?;
    std::fs::rename(&tmp, path).map_err(err)
}

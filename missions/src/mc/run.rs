//! One run of a batch: derive its seed, draw and apply the dispersions to a clone of the
//! mission, fly it (headless or with telemetry) with panics caught, and build its row.

use super::apply::apply_all;
use super::csv::{Cell, encode};
use super::figures::Layout;
use super::io::{create_dir, write_atomic};
use super::observe::Observer;
use super::spec::{Dispersion, TelemetryMode};
use crate::error::MissionError;
use crate::model::{Mission, Role};
use crate::runner::{RunError, RunOptions, RunReport, run_mission_headless, run_mission_observed};
use crate::summary::{Outcome, Summary};
use sim::random::{Rng, stream};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The seed of run `index` of a batch with `master_seed`: the first word of the stream
/// `mc.run.<index>` (`sim::random::stream`). It depends on the master seed and the index
/// alone, so shards, resumed batches and reruns fly the same runs.
pub fn run_seed(master_seed: u64, index: u64) -> u64 {
    stream(master_seed, &format!("mc.run.{index}")).next_u64()
}

/// Everything a run needs from its batch.
pub(crate) struct Context<'a> {
    /// The nominal mission.
    pub mission: &'a Mission,
    /// Its dispersions.
    pub dispersions: &'a [Dispersion],
    /// The runs.csv columns.
    pub layout: &'a Layout,
    /// Master seed.
    pub master_seed: u64,
    /// Which runs write telemetry.
    pub telemetry: TelemetryMode,
    /// Batch folder.
    pub out_dir: &'a Path,
    /// Runs with an index below this keep their trajectory.
    pub trajectories: u64,
    /// Test hook: runs that panic on purpose.
    pub inject_panic: &'a [u64],
}

/// A finished run.
pub(crate) struct Finished {
    /// Run index.
    pub index: u64,
    /// Its runs.csv record, with the line end.
    pub line: String,
    /// Whether it succeeded.
    pub success: bool,
    /// Wall-clock time (s), for timing.csv only.
    pub wall_s: f64,
}

/// Folder of run `index`'s telemetry inside a batch folder.
pub fn run_dir(out_dir: &Path, index: u64) -> PathBuf {
    out_dir.join("runs").join(format!("{index:06}"))
}

/// Path of run `index`'s kept trajectory.
pub fn trajectory_path(out_dir: &Path, index: u64) -> PathBuf {
    out_dir
        .join("trajectories")
        .join(format!("run_{index:06}.csv"))
}

/// The failure reason of a runner outcome, from its message.
fn reason_of(error: &str) -> &'static str {
    if error.contains("non-finite") {
        "nonfinite"
    } else if error.contains("adaptive integrator") {
        "integrator"
    } else {
        "run_error"
    }
}

/// Whether a run that completed failed its docking: a mission whose `[rendezvous]` sequence
/// has a "docking" phase, or a run whose contact segment armed, succeeds only with a hard
/// dock. The reason is the contact outcome (`missed_capture`, `bounced_off`,
/// `structural_limit`, `timeout`, ... of `summary.contact`), or `no_contact` when the
/// docking phase never brought the probe to the drogue (the message then gives the docking
/// phase's own outcome).
fn docking_failure(mission: &Mission, s: &Summary) -> Option<(&'static str, String)> {
    let docking_phase = mission.rendezvous.as_ref().is_some_and(|r| {
        r.phases
            .iter()
            .any(|&i| crate::model::rendezvous::PHASES[i] == "docking")
    });
    match &s.contact {
        Some(c) if c.outcome == "docked" => None,
        Some(c) => {
            let reason = match c.outcome.as_str() {
                "missed_capture" => "missed_capture",
                "bounced_off" => "bounced_off",
                "structural_limit" => "structural_limit",
                "timeout" => "contact_timeout",
                "no_contact" => "no_contact",
                _ => "not_docked",
            };
            Some((reason, format!("docking contact ended {}", c.outcome)))
        }
        None if docking_phase => {
            let phase = s
                .rendezvous
                .as_ref()
                .and_then(|r| r.docking.as_ref())
                .map_or("did not start", |d| d.outcome.as_str());
            Some((
                "no_contact",
                format!("no docking contact: the docking phase {phase}"),
            ))
        }
        None => None,
    }
}

/// The result of flying a dispersed mission once.
pub(crate) struct Flight {
    pub summary: Option<Summary>,
    pub report: Option<RunReport>,
    pub observer: Observer,
    pub failure: Option<(&'static str, String)>,
}

fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "panic with a non-text payload".to_string())
}

/// Fly `mission` (already dispersed), with telemetry into `dir` if given, panics caught.
pub(crate) fn fly(
    mission: &Mission,
    dir: Option<&Path>,
    keep_trace: bool,
    inject_panic: bool,
) -> Flight {
    let roles: Vec<Role> = mission.vehicles.iter().map(|v| v.role).collect();
    let mut observer = Observer::new(&roles, keep_trace);
    let result = catch_unwind(AssertUnwindSafe(|| {
        if inject_panic {
            panic!("injected panic (test hook)");
        }
        let mut on_sample = |t, vs: &[crate::runner::VehicleSim<'_>]| observer.sample(t, vs);
        match dir {
            Some(d) => run_mission_observed(
                mission,
                &RunOptions {
                    out_dir: d.to_path_buf(),
                },
                &mut on_sample,
                &mut |_| {},
            )
            .map(|r| (r.summary.clone(), Some(r))),
            None => run_mission_headless(mission, &mut on_sample, &mut |_| {}).map(|s| (s, None)),
        }
    }));
    let (summary, report, failure) = match result {
        Err(payload) => (None, None, Some(("panic", panic_text(payload.as_ref())))),
        Ok(Err(e)) => {
            let reason = match e {
                RunError::InitialState { .. } => "initial_state",
                _ => "output",
            };
            (None, None, Some((reason, e.to_string())))
        }
        Ok(Ok((s, r))) => {
            let failure = match &s.outcome {
                Outcome::Completed => docking_failure(mission, &s),
                Outcome::Failed { error } => Some((reason_of(error), error.clone())),
            };
            (Some(s), r, failure)
        }
    };
    Flight {
        summary,
        report,
        observer,
        failure,
    }
}

/// The dispersed mission of run `index` and its recorded draws (and a problem, if a draw
/// made the mission unphysical).
pub(crate) fn dispersed(
    mission: &Mission,
    dispersions: &[Dispersion],
    master_seed: u64,
    index: u64,
) -> (Mission, u64, Vec<f64>, Option<String>) {
    let seed = run_seed(master_seed, index);
    let mut m = mission.clone();
    m.seed = seed;
    m.monte_carlo = None;
    let (draws, problem) = apply_all(&mut m, dispersions, seed);
    (m, seed, draws, problem)
}

/// Fly run `index` of a batch.
pub(crate) fn run_one(ctx: &Context<'_>, index: u64) -> Result<Finished, MissionError> {
    let wall = Instant::now();
    let (m, seed, draws, problem) = dispersed(ctx.mission, ctx.dispersions, ctx.master_seed, index);
    let keep = index < ctx.trajectories;
    let panic = ctx.inject_panic.contains(&index);
    let (row, success) = match problem {
        Some(p) => (
            ctx.layout
                .row(index, seed, None, Some(("invalid_dispersion", &p)), &draws),
            false,
        ),
        None => {
            let dir = run_dir(ctx.out_dir, index);
            let all = ctx.telemetry == TelemetryMode::All;
            let flight = fly(&m, all.then_some(dir.as_path()), keep, panic);
            if flight.failure.is_some() && ctx.telemetry == TelemetryMode::Failed {
                // Runs are deterministic: the second flight is the first one, recorded.
                let _ = fly(&m, Some(&dir), false, panic);
            }
            if keep {
                write_trace(ctx.out_dir, index, &flight.observer)?;
            }
            let failure = flight.failure.as_ref().map(|(r, e)| (*r, e.as_str()));
            let flown = flight.summary.as_ref().map(|s| (s, &flight.observer));
            (
                ctx.layout.row(index, seed, flown, failure, &draws),
                failure.is_none(),
            )
        }
    };
    Ok(Finished {
        index,
        line: encode(&row),
        success,
        wall_s: wall.elapsed().as_secs_f64(),
    })
}

/// Write a run's kept trajectory (if it has one): `t_s,x_m,y_m,z_m`, target LVLH.
fn write_trace(out_dir: &Path, index: u64, obs: &Observer) -> Result<(), MissionError> {
    let trace = obs.trace();
    if trace.is_empty() {
        return Ok(());
    }
    let path = trajectory_path(out_dir, index);
    if let Some(parent) = path.parent() {
        create_dir(parent)?;
    }
    let mut text = String::from("t_s,x_m,y_m,z_m\n");
    for p in trace {
        let cells: Vec<Cell> = p.iter().map(|&x| Cell::Num(x)).collect();
        text.push_str(&encode(&cells));
    }
    write_atomic(&path, text.as_bytes())
}

/// The runs.csv record (without its line end) of run `index` of `mission`'s batch with
/// `master_seed`: the run flown headless, nothing written. Reviews and tests use it to see
/// what one run gives without running a batch.
pub fn record(mission: &Mission, master_seed: u64, index: u64) -> String {
    let dispersions = mission
        .monte_carlo
        .as_ref()
        .map(|m| m.dispersions.clone())
        .unwrap_or_default();
    let layout = Layout::new(mission, &dispersions);
    let (m, seed, draws, problem) = dispersed(mission, &dispersions, master_seed, index);
    let row = match problem {
        Some(p) => layout.row(index, seed, None, Some(("invalid_dispersion", &p)), &draws),
        None => {
            let flight = fly(&m, None, false, false);
            let failure = flight.failure.as_ref().map(|(r, e)| (*r, e.as_str()));
            let flown = flight.summary.as_ref().map(|s| (s, &flight.observer));
            layout.row(index, seed, flown, failure, &draws)
        }
    };
    encode(&row).trim_end_matches('\n').to_string()
}

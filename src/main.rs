//! `rvd`: the command-line entry point. Thin: parses arguments, calls the library crates,
//! prints results. Exit status: 0 success, 1 a run or validation failed, 2 bad input.

mod mc_cmd;
mod render_cmd;
mod report_cmd;
mod study_cmd;
mod validate;
mod validate_cmd;

use anyhow::{Context, Result};
use clap::{Parser, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use missions::runner::{RunOptions, run_mission};
use missions::summary::Outcome;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "rvd",
    version,
    about = "Six-degree-of-freedom orbital rendezvous-and-docking simulator"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Fly a mission: writes DIR/telemetry.mcap and DIR/summary.json.
    Run {
        /// Mission file (TOML), e.g. missions/coast.toml.
        file: PathBuf,
        /// Output folder (default: the mission's [output] dir, else out/<mission name>/).
        #[arg(long)]
        out: Option<PathBuf>,
        /// No progress bar.
        #[arg(long)]
        quiet: bool,
        /// Also render the default video of the run (DIR/video.mp4).
        #[arg(long)]
        video: bool,
        /// Do not write the quick-look report (DIR/report/index.html).
        #[arg(long)]
        no_report: bool,
    },
    /// Quick-look report of a recorded run: DIR/report/index.html with SVG plots, from
    /// DIR/telemetry.mcap and DIR/summary.json.
    Report {
        /// Output folder of `rvd run`.
        dir: PathBuf,
    },
    /// Render a recorded run's telemetry to an MP4 video and/or PNG frames (off-screen).
    Render(render_cmd::RenderArgs),
    /// Validate a mission file (and the vehicle files it uses) without running it.
    Check {
        /// Mission file (TOML).
        file: PathBuf,
    },
    /// Print the JSON Schema of mission files, for editors.
    Schema,
    /// Monte Carlo batch of a mission's [monte_carlo] dispersions (`rvd mc merge`, `rvd mc rerun`).
    Mc(mc_cmd::McArgs),
    /// Studies that reproduce the seed documents' analyses.
    Study {
        #[command(subcommand)]
        study: Study,
    },
    /// Replay reference data (kepler.json, lambert.json, j2.json, cw.json) through the kernels.
    Validate {
        /// Folder holding any subset of the reference files (default: the copy shipped with rvd).
        #[arg(long)]
        data: Option<PathBuf>,
    },
}

#[derive(Subcommand)]
enum Study {
    /// The MIT SGA Memo #26 Monte Carlo of minimum-fuel sensor-pointing maneuvers: frequency
    /// of roll-only, roll-pitch, pitch-roll, yaw-roll, roll-yaw and fuel statistics, beside
    /// the memo's own figures.
    AttitudeManeuvers {
        /// Number of random cases (the memo used 100; try 100000 for the large run).
        #[arg(long, default_value_t = 100)]
        cases: usize,
        /// Seed of the case generator.
        #[arg(long, default_value_t = 1962)]
        seed: u64,
    },
    /// The IRU alignment test cases of seed 9.6.2.1 Appendix B: immediate-alignment rates
    /// and thruster-inhibit delays of the star selection along its six orbits, beside the
    /// seed's figures, with the heading bias that reproduces them estimated from them.
    IruAlignment {
        /// Limit-cycle phase draws per orbit (each draw is one 180-point orbit).
        #[arg(long, default_value_t = 100)]
        draws: usize,
        /// Seed of the phase draws.
        #[arg(long, default_value_t = 2029)]
        seed: u64,
        /// Fly this heading bias (deg, nose towards the orbit normal) instead of estimating it.
        #[arg(long, allow_hyphen_values = true)]
        heading_bias: Option<f64>,
        /// Also write report.txt, timelines (SVG, CSV) and the bias fit (SVG) to this folder.
        #[arg(long)]
        out: Option<PathBuf>,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Run {
            file,
            out,
            quiet,
            video,
            no_report,
        } => cmd_run(&file, out, quiet, video, !no_report),
        Command::Report { dir } => report_cmd::cmd_report(&dir),
        Command::Render(args) => render_cmd::cmd_render(&args),
        Command::Check { file } => cmd_check(&file),
        Command::Mc(args) => mc_cmd::cmd_mc(args),
        Command::Schema => {
            println!("{}", missions::schema::mission_json_schema());
            Ok(ExitCode::SUCCESS)
        }
        Command::Study {
            study: Study::AttitudeManeuvers { cases, seed },
        } => study_cmd::cmd_attitude_maneuvers(cases, seed),
        Command::Study {
            study:
                Study::IruAlignment {
                    draws,
                    seed,
                    heading_bias,
                    out,
                },
        } => study_cmd::cmd_iru_alignment(draws, seed, heading_bias, out.as_deref()),
        Command::Validate { data } => validate_cmd::cmd_validate(data.as_deref()),
    };
    match result {
        Ok(code) => code,
        Err(err) => {
            eprintln!("error: {err:#}");
            ExitCode::from(1)
        }
    }
}

/// Load a mission; bad input prints its diagnostic and maps to exit status 2.
fn load(file: &Path) -> Result<Result<missions::model::Mission, ExitCode>> {
    match missions::load::load_mission(file) {
        Ok(m) => Ok(Ok(m)),
        Err(err) => {
            eprintln!("error: {err}");
            Ok(Err(ExitCode::from(2)))
        }
    }
}

fn cmd_check(file: &Path) -> Result<ExitCode> {
    let mission = match load(file)? {
        Ok(m) => m,
        Err(code) => return Ok(code),
    };
    println!(
        "{}: mission `{}` is valid: {} vehicle(s), {} timeline command(s), {:.0} s from {}",
        file.display(),
        mission.name,
        mission.vehicles.len(),
        mission.timeline.len(),
        mission.duration.secs(),
        mission.epoch
    );
    Ok(ExitCode::SUCCESS)
}

fn cmd_run(
    file: &Path,
    out: Option<PathBuf>,
    quiet: bool,
    video: bool,
    write_report: bool,
) -> Result<ExitCode> {
    let mission = match load(file)? {
        Ok(m) => m,
        Err(code) => return Ok(code),
    };
    let out_dir = out
        .or_else(|| mission.output_dir.clone())
        .unwrap_or_else(|| PathBuf::from("out").join(&mission.name));
    let total = mission.duration.secs();
    let bar = if quiet {
        ProgressBar::hidden()
    } else {
        let b = ProgressBar::new(1000);
        b.set_style(
            ProgressStyle::with_template(
                "{spinner} {msg:<24} [{bar:40}] {percent:>3}% sim {prefix} eta {eta}",
            )
            .context("progress bar template")?
            .progress_chars("=> "),
        );
        b.set_message(mission.name.clone());
        b
    };
    let mut progress = |t: f64| {
        bar.set_position(((t / total).clamp(0.0, 1.0) * 1000.0) as u64);
        bar.set_prefix(format!("{t:.0}/{total:.0} s"));
    };
    let report = run_mission(
        &mission,
        &RunOptions {
            out_dir: out_dir.clone(),
        },
        &mut progress,
    )
    .with_context(|| format!("running {}", file.display()))?;
    bar.finish_and_clear();
    let s = &report.summary;
    println!(
        "mission `{}` ({}), seed {}",
        s.mission, s.mission_file, s.seed
    );
    println!(
        "  flew {:.1} s of mission time in {:.3} s wall ({:.0}x real time); navigation: {}",
        s.sim_time_s,
        s.wall_time_s,
        s.sim_time_s / s.wall_time_s.max(1e-9),
        s.navigation
    );
    for v in &s.vehicles {
        println!(
            "  {:<10} {:<8} propellant used {:>10.3} kg, sensed delta-v {:>9.4} m/s, final altitude {:>9.3} km",
            v.name,
            v.role,
            v.propellant_used_kg,
            v.dv_sensed_m_s,
            v.final_state.altitude_m / 1e3
        );
    }
    println!(
        "  telemetry: {} ({} messages)",
        report.telemetry_path.display(),
        s.telemetry_messages
    );
    println!("  summary:   {}", report.summary_path.display());
    if write_report {
        let (r, wall_s) = report_cmd::report_of_run(&out_dir)?;
        println!("  report:    {}", report_cmd::describe(&r, wall_s));
    }
    if video {
        render_cmd::video_of_run(&report.telemetry_path, quiet)?;
    }
    match &s.outcome {
        Outcome::Completed => {
            println!("  outcome: completed");
            Ok(ExitCode::SUCCESS)
        }
        Outcome::Failed { error } => {
            eprintln!("  outcome: FAILED: {error}");
            Ok(ExitCode::from(1))
        }
    }
}

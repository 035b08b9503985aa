//! `rvd study ...`: the studies that reproduce the seed documents' analyses
//! (`gnc::study`), printed as text reports; `rvd study iru-alignment --out DIR` also writes
//! the report, Fig. B-1..B-6 style timelines and the bias fit as SVG and CSV.

use anyhow::{Context, Result};
use gnc::nav::iru::StarTable;
use gnc::study::iru_appendix_b::{self, ORBITS, Outcome, SAMPLE_INTERVAL_S, StudyReport};
use indicatif::{ProgressBar, ProgressStyle};
use missions::plots::{Figure, Line, LineStyle, Panel, line_svg};
use std::fmt::Write as _;
use std::path::Path;
use std::process::ExitCode;
use std::time::Duration;

/// `rvd study attitude-maneuvers`.
pub fn cmd_attitude_maneuvers(cases: usize, seed: u64) -> Result<ExitCode> {
    if cases == 0 {
        eprintln!("error: --cases must be at least 1");
        return Ok(ExitCode::from(2));
    }
    print!("{}", gnc::study::run_study(cases, seed));
    Ok(ExitCode::SUCCESS)
}

/// `rvd study iru-alignment`.
pub fn cmd_iru_alignment(
    draws: usize,
    seed: u64,
    heading_bias_deg: Option<f64>,
    out: Option<&Path>,
) -> Result<ExitCode> {
    if draws == 0 {
        eprintln!("error: --draws must be at least 1");
        return Ok(ExitCode::from(2));
    }
    if let Some(b) = heading_bias_deg
        && !(b.is_finite() && b.abs() <= 90.0)
    {
        eprintln!("error: --heading-bias must be a finite angle within +-90 deg, got {b}");
        return Ok(ExitCode::from(2));
    }
    // The seed's program used the Appendix A catalogue as printed (mean of about 1965).
    let table = StarTable::from_csv_str(sim::stars::SEED_APPENDIX_A_CSV)
        .context("parsing the embedded Appendix A catalogue")?;
    let config = iru_appendix_b::StudyConfig {
        draws,
        seed,
        heading_bias_deg,
        ..Default::default()
    };
    let spinner = ProgressBar::new_spinner().with_style(
        ProgressStyle::with_template("{spinner} {msg} {elapsed}").expect("static template"),
    );
    spinner.set_message(format!(
        "Appendix B: {draws} draws x 6 orbits{}",
        if heading_bias_deg.is_none() {
            ", heading-bias fit"
        } else {
            ""
        }
    ));
    spinner.enable_steady_tick(Duration::from_millis(200));
    let report = iru_appendix_b::run_study(&table, &config);
    spinner.finish_and_clear();
    let text = report.to_string();
    print!("{text}");
    if let Some(dir) = out {
        write_outputs(dir, &report, &text)?;
        println!("\n  written: {}", dir.display());
    }
    Ok(ExitCode::SUCCESS)
}

fn write_outputs(dir: &Path, report: &StudyReport, text: &str) -> Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let write = |name: &str, body: &str| {
        let p = dir.join(name);
        std::fs::write(&p, body).with_context(|| format!("writing {}", p.display()))
    };
    write("report.txt", text)?;
    // timelines: one CSV row per orbit and time point, one SVG per orbit
    let mut csv = String::from("figure,orbit,t_min,immediate,delay_min,no_pair\n");
    for (run, o) in report.example_runs.iter().zip(&ORBITS) {
        let mut imm = Vec::new();
        let mut delay = Vec::new();
        for (k, out) in run.outcomes.iter().enumerate() {
            let t = k as f64 * SAMPLE_INTERVAL_S / 60.0;
            let (i, d, n) = match out {
                Outcome::Immediate => (1.0, 0.0, 0),
                Outcome::Delayed { delay_s } => (0.0, delay_s / 60.0, 0),
                Outcome::NotPossible => (0.0, f64::NAN, 1),
            };
            let _ = writeln!(csv, "{},{},{t:.1},{i},{d},{n}", o.figure, o.name);
            imm.push((t, i));
            // the lower curve of Figs. B-1..B-6: the delay where no immediate alignment
            if i == 0.0 {
                delay.push((t, d));
            }
        }
        let fig = Figure {
            title: format!(
                "Fig. {} analogue: {} orbit, heading bias {:.1} deg ({:.1} % immediate{})",
                o.figure,
                o.name,
                report.bias_deg,
                run.immediate_pct(),
                o.seed_pct
                    .map_or(String::new(), |p| format!("; seed {p:.1} %"))
            ),
            x_label: "orbital time [min]".into(),
            x_range: Some((0.0, 90.0)),
            panels: vec![
                Panel {
                    y_label: "immediate alignment".into(),
                    lines: vec![Line::new("", imm, (31, 119, 180), LineStyle::Solid)],
                    y_range: Some((-0.1, 1.1)),
                    ..Default::default()
                },
                Panel {
                    y_label: "thruster-inhibit delay [min]".into(),
                    lines: vec![Line::new("", delay, (214, 39, 40), LineStyle::Dots)],
                    y_range: Some((0.0, 10.5)),
                    ..Default::default()
                },
            ],
            ..Default::default()
        };
        let svg = line_svg(&fig).map_err(|e| anyhow::anyhow!("{e}"))?;
        write(&format!("timeline_{}.svg", o.figure.to_lowercase()), &svg)?;
    }
    write("timelines.csv", &csv)?;
    if let Some(fit) = &report.fit {
        let series = |f: &dyn Fn(&iru_appendix_b::BiasPoint) -> f64| -> Vec<(f64, f64)> {
            fit.curve.iter().map(|p| (p.bias_deg, f(p))).collect()
        };
        let share = |k: usize, n: usize| 100.0 * k as f64 / n.max(1) as f64;
        let (b0, b1) = (
            fit.curve.first().map_or(0.0, |p| p.bias_deg),
            fit.curve.last().map_or(0.0, |p| p.bias_deg),
        );
        let fig = Figure {
            title: format!(
                "Heading bias of the App. B runs: {:.1} deg (figures alone {:.1} deg)",
                fit.bias_deg, fit.figures_bias_deg
            ),
            x_label: "heading bias, nose towards the orbit normal [deg]".into(),
            panels: vec![
                Panel {
                    y_label: "chi-square of the five figures".into(),
                    lines: vec![
                        Line::new(
                            "chi-square",
                            series(&|p| p.chi2),
                            (31, 119, 180),
                            LineStyle::Solid,
                        ),
                        Line::new(
                            "95 % bound, 4 dof",
                            vec![
                                (b0, iru_appendix_b::CHI2_95_4DOF),
                                (b1, iru_appendix_b::CHI2_95_4DOF),
                            ],
                            (127, 127, 127),
                            LineStyle::Dashed,
                        ),
                    ],
                    y_scale: missions::plots::Scale::Log10,
                    ..Default::default()
                },
                Panel {
                    y_label: "B-1 runs showing the narrative [%]".into(),
                    lines: vec![
                        Line::new(
                            "Sun window <= 3 min",
                            series(&|p| share(p.narrative.sun_window, p.narrative.runs)),
                            (255, 127, 14),
                            LineStyle::Dashed,
                        ),
                        Line::new(
                            "25-35 min gap",
                            series(&|p| share(p.narrative.sparse_gap, p.narrative.runs)),
                            (44, 160, 44),
                            LineStyle::Dashed,
                        ),
                        Line::new(
                            "worst delay near 62 min",
                            series(&|p| share(p.narrative.worst_near_62, p.narrative.runs)),
                            (148, 103, 189),
                            LineStyle::Dashed,
                        ),
                        Line::new(
                            "all three",
                            series(&|p| share(p.narrative.all_three, p.narrative.runs)),
                            (214, 39, 40),
                            LineStyle::Solid,
                        ),
                    ],
                    ..Default::default()
                },
            ],
            ..Default::default()
        };
        let svg = line_svg(&fig).map_err(|e| anyhow::anyhow!("{e}"))?;
        write("bias_fit.svg", &svg)?;
    }
    Ok(())
}

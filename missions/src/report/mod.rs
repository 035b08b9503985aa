//! # The quick-look report of a run (`rvd report DIR`)
//!
//! [`write_run_report`] reads `DIR/telemetry.mcap` and `DIR/summary.json` only, and writes
//! `DIR/report/index.html` with one SVG file per plot beside it (drawn by [`crate::plots`])
//! and the summary as a table. The page loads nothing from the network: the plots are
//! relative `<img>` files and the style is inline.
//!
//! Every plot is drawn from what the telemetry holds. A plot whose channel a run did not
//! record (no target, no navigation, no burns, no contact) is a "no data: <why>" panel of the
//! same size, never an error. The plot groups, one file each:
//!
//! | group | file(s) | from |
//! |---|---|---|
//! | [`approach`] | `approach.svg`, `approach_far.svg`, `approach_near.svg` | `/vehicle/<chaser>/state` `rel_lvlh`, `/events` |
//! | [`range`] | `range_rate.svg` | `rel_lvlh.range_m`, `range_rate_m_s`; summary gates |
//! | [`nav`] | `nav_position.svg`, `nav_velocity.svg`, `nav_marks.svg`, `nav_attitude.svg` | `/nav/<vehicle>/*` |
//! | [`attitude`] | `attitude_<vehicle>.svg` (+ `rates_<vehicle>.svg`) | `/gnc/<vehicle>/attitude`, else body rates |
//! | [`jets`] | `jets_<vehicle>.svg` | `/events` `jets_on` / `jets_off` |
//! | [`budget`] | `propellant.svg`, `delta_v.svg`, `phases.svg` (+ `phases_propellant.svg`) | summary; burns in `/events` |
//! | [`contact`] | `contact_speed_lateral.svg`, `contact_angles.svg`, `contact_force.svg` | summary `contact`, `/contact` |
//!
//! Burns are labelled by the phase their event text or the latest phase event names (NC1,
//! NC2, NCC, NSR, TPI, midcourse, braking: 9.8.1), else by their own event text.

pub mod approach;
pub mod attitude;
pub mod budget;
pub mod contact;
pub mod data;
pub mod extras;
pub mod html;
pub mod jets;
pub mod labels;
pub mod nav;
pub mod range;

use crate::error::MissionError;
use crate::plots::{PlotError, no_data_svg};
use data::RunData;
use std::path::{Path, PathBuf};

/// Settings of the report (what the telemetry cannot say).
#[derive(Debug, Clone, PartialEq)]
pub struct ReportConfig {
    /// Radius of the first approach zoom (m): "the last kilometre" of issue 9.
    pub zoom_far_m: f64,
    /// Radius of the second approach zoom (m): "the last 50 m" of issue 9.
    pub zoom_near_m: f64,
    /// Half-angle of the approach corridor drawn about the docking axis (rad).
    /// [RECON] estimate: the seed gives no corridor; 10 deg is a typical cone for a
    /// sensor-guided final approach.
    pub corridor_half_angle_rad: f64,
    /// Most points drawn per series (longer series are thinned, keeping each bucket's
    /// extremes), so that a long mission gives small files.
    pub max_points: usize,
    /// Capture envelope at first contact.
    pub envelope: contact::CaptureEnvelope,
}

impl Default for ReportConfig {
    fn default() -> Self {
        ReportConfig {
            zoom_far_m: 1000.0,
            zoom_near_m: 50.0,
            corridor_half_angle_rad: 10f64.to_radians(),
            max_points: 3000,
            envelope: contact::CaptureEnvelope::default(),
        }
    }
}

/// One plot of the report.
#[derive(Debug, Clone, PartialEq)]
pub struct ReportPlot {
    /// File name in `DIR/report/`.
    pub file: String,
    /// Title (also the plot's caption heading).
    pub title: String,
    /// What it shows, and from which channel.
    pub caption: String,
    /// Why it has no data, if it is a "no data" panel.
    pub no_data: Option<String>,
}

/// A drawn plot: its entry and its SVG document.
#[derive(Debug, Clone)]
pub struct DrawnPlot {
    /// The entry.
    pub plot: ReportPlot,
    /// The SVG document.
    pub svg: String,
}

impl DrawnPlot {
    /// A plot drawn from data.
    pub fn drawn(
        file: &str,
        title: &str,
        caption: String,
        svg: Result<String, PlotError>,
    ) -> Result<DrawnPlot, PlotError> {
        Ok(DrawnPlot {
            plot: ReportPlot {
                file: file.to_string(),
                title: title.to_string(),
                caption,
                no_data: None,
            },
            svg: svg?,
        })
    }

    /// A "no data: `why`" panel in place of a plot.
    pub fn no_data(file: &str, title: &str, why: String) -> Result<DrawnPlot, PlotError> {
        Ok(DrawnPlot {
            svg: no_data_svg(title, &why)?,
            plot: ReportPlot {
                file: file.to_string(),
                title: title.to_string(),
                caption: format!("no data: {why}"),
                no_data: Some(why),
            },
        })
    }
}

/// The report that was written.
#[derive(Debug, Clone)]
pub struct RunReport {
    /// `DIR/report/index.html`.
    pub index: PathBuf,
    /// The plots, in page order.
    pub plots: Vec<ReportPlot>,
}

/// Every plot of the report, in page order.
pub fn draw_plots(data: &RunData, cfg: &ReportConfig) -> Result<Vec<DrawnPlot>, PlotError> {
    let mut out = Vec::new();
    out.extend(approach::plots(data, cfg)?);
    out.push(range::plot(data, cfg)?);
    out.extend(nav::plots(data, cfg)?);
    out.extend(attitude::plots(data, cfg)?);
    out.extend(jets::plots(data)?);
    out.extend(budget::plots(data)?);
    out.extend(contact::plots(data, cfg)?);
    Ok(out)
}

fn write_file(path: &Path, bytes: &[u8]) -> Result<(), MissionError> {
    let tmp = path.with_extension("tmp");
    let err = |source| MissionError::ReportIo {
        path: path.to_path_buf(),
        source,
    };
    std::fs::write(&tmp, bytes).map_err(err)?;
    std::fs::rename(&tmp, path).map_err(err)
}

/// Read `dir/telemetry.mcap` and `dir/summary.json` and write `dir/report/` (index.html and
/// the SVG plots). SVG files left in `dir/report/` by an earlier report are removed first.
pub fn write_run_report(dir: &Path, cfg: &ReportConfig) -> Result<RunReport, MissionError> {
    let data = RunData::read(dir)?;
    let rdir = dir.join("report");
    let io = |path: &Path| {
        let path = path.to_path_buf();
        move |source| MissionError::ReportIo { path, source }
    };
    std::fs::create_dir_all(&rdir).map_err(io(&rdir))?;
    for entry in std::fs::read_dir(&rdir).map_err(io(&rdir))? {
        let p = entry.map_err(io(&rdir))?.path();
        if p.extension().is_some_and(|e| e == "svg") {
            std::fs::remove_file(&p).map_err(io(&p))?;
        }
    }
    let plots = draw_plots(&data, cfg).map_err(|source| MissionError::ReportPlot {
        path: rdir.clone(),
        source,
    })?;
    for p in &plots {
        write_file(&rdir.join(&p.plot.file), p.svg.as_bytes())?;
    }
    let plots: Vec<ReportPlot> = plots.into_iter().map(|p| p.plot).collect();
    let index = rdir.join("index.html");
    write_file(&index, html::page(&data, &plots).as_bytes())?;
    Ok(RunReport { index, plots })
}

/// Thin a series to at most about `max` points: consecutive buckets, each keeping its
/// smallest and largest `y` (in their order), plus the last point. Extremes (a spike of a
/// navigation error) survive; the order of a trajectory is kept.
pub fn thin(points: &[(f64, f64)], max: usize) -> Vec<(f64, f64)> {
    let max = max.max(4);
    if points.len() <= max {
        return points.to_vec();
    }
    let bucket = points.len().div_ceil(max / 2);
    let mut out = Vec::with_capacity(max + 1);
    for chunk in points.chunks(bucket) {
        let lo = chunk
            .iter()
            .enumerate()
            .min_by(|a, b| a.1.1.total_cmp(&b.1.1))
            .map_or(0, |m| m.0);
        let hi = chunk
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.1.total_cmp(&b.1.1))
            .map_or(0, |m| m.0);
        let (a, b) = (lo.min(hi), lo.max(hi));
        out.push(chunk[a]);
        if b != a {
            out.push(chunk[b]);
        }
    }
    if let (Some(l), Some(o)) = (points.last(), out.last())
        && l != o
    {
        out.push(*l);
    }
    out
}

/// Colours used across the report (RGB).
pub mod colours {
    /// Truth, estimates, the main series.
    pub const BLUE: (u8, u8, u8) = (52, 101, 164);
    /// Bounds (3-sigma), the second series.
    pub const GREY: (u8, u8, u8) = (110, 110, 110);
    /// Burns, rejections, limits.
    pub const RED: (u8, u8, u8) = (204, 0, 0);
    /// Accepted measurements, the third series.
    pub const GREEN: (u8, u8, u8) = (78, 154, 6);
    /// The fourth series, phases.
    pub const ORANGE: (u8, u8, u8) = (206, 92, 0);
    /// The fifth series.
    pub const PURPLE: (u8, u8, u8) = (117, 80, 123);
    /// Series colours in order.
    pub const SERIES: [(u8, u8, u8); 5] = [BLUE, GREEN, ORANGE, PURPLE, GREY];
}

#[cfg(test)]
pub(crate) mod tests {
    pub(crate) use super::tests_fixture::approach_run;
    use super::*;

    #[test]
    fn every_plot_of_the_synthetic_approach_is_drawn_at_the_plot_size() {
        let data = approach_run();
        let plots = draw_plots(&data, &ReportConfig::default()).unwrap();
        let mut files: Vec<&str> = plots.iter().map(|p| p.plot.file.as_str()).collect();
        files.sort_unstable();
        let n = files.len();
        files.dedup();
        assert_eq!(files.len(), n, "file names are unique");
        for p in &plots {
            let size = format!(
                "width=\"{}\" height=\"{}\"",
                crate::plots::SIZE.0,
                crate::plots::SIZE.1
            );
            assert!(
                p.svg.starts_with("<svg") && p.svg.contains(&size),
                "{}",
                p.plot.file
            );
        }
        let empty: Vec<&str> = plots
            .iter()
            .filter(|p| p.plot.no_data.is_some())
            .map(|p| p.plot.file.as_str())
            .collect();
        assert_eq!(
            empty,
            [
                "nav_attitude.svg",
                "contact_speed_lateral.svg",
                "contact_angles.svg",
                "contact_force.svg"
            ]
        );
        assert_eq!(plots.len(), 17);
    }

    #[test]
    fn thinning_keeps_extremes_order_and_the_last_point() {
        let pts: Vec<(f64, f64)> = (0..10_000)
            .map(|k| (k as f64, if k == 4321 { 50.0 } else { (k as f64).sin() }))
            .collect();
        let t = thin(&pts, 500);
        assert!(t.len() <= 502, "{}", t.len());
        assert!(t.iter().any(|p| p.1 == 50.0), "the spike survives");
        assert!(t.windows(2).all(|w| w[0].0 < w[1].0), "order kept");
        assert_eq!(t.last(), pts.last());
        assert_eq!(thin(&pts[..10], 500), pts[..10].to_vec());
    }
}

/// A synthetic run for the unit tests of the plot groups: an orbiter closing on "skylab" along
/// V-bar from 2 km to 0.5 m in 300 s, a TPI burn and a braking burn, jets, navigation.
#[cfg(test)]
pub(crate) mod tests_fixture {
    use super::data::VehicleTrack;
    use super::data::{AttitudeKnowledgePoint, MarkPoint, NavData, RelNavPoint, RunData};
    use super::extras::SummaryExtras;
    use serde_json::json;
    use sim::telemetry::{Event, RelativeSample, RunMeta, VehicleSample};
    use std::collections::BTreeMap;

    fn sample(name: &str, t: f64, rel: Option<RelativeSample>, dv: f64) -> VehicleSample {
        VehicleSample {
            vehicle: name.into(),
            met_s: t,
            r_eci_m: [6.8e6, 0.0, 0.0],
            v_eci_m_s: [0.0, 7600.0, 0.0],
            q_eci_to_body_xyzw: [0.0, 0.0, 0.0, 1.0],
            omega_body_rad_s: [0.0, -0.0011, 1e-4 * t.sin()],
            mass_kg: 1e5,
            com_body_m: [0.0; 3],
            inertia_body_kg_m2: [1e6, 1e6, 1e6, 0.0, 0.0, 0.0],
            propellant_kg: vec![],
            engines: vec![],
            jets_on: vec![],
            dv_sensed_m_s: dv,
            altitude_m: 4.35e5,
            rel_lvlh: rel,
            attitude_hold: None,
        }
    }

    fn ev(t: f64, kind: &str, text: &str) -> Event {
        Event {
            met_s: t,
            kind: kind.into(),
            vehicle: Some("orbiter".into()),
            text: text.into(),
        }
    }

    /// The synthetic run.
    pub(crate) fn approach_run() -> RunData {
        let times: Vec<f64> = (0..=300).map(f64::from).collect();
        let dv = |t: f64| {
            if t <= 10.0 {
                0.0
            } else if t < 20.0 {
                0.5
            } else if t <= 110.0 {
                1.0
            } else {
                1.5
            }
        };
        let orbiter = times
            .iter()
            .map(|&t| {
                let y = -2000.0 * (1.0 - t / 300.0) - 0.5;
                let x = 5.0 * (1.0 - t / 300.0);
                let r = (x * x + y * y).sqrt();
                let rel = RelativeSample {
                    of: "skylab".into(),
                    r_lvlh_m: [x, y, 0.0],
                    v_lvlh_m_s: [-5.0 / 300.0, 2000.0 / 300.0, 0.0],
                    range_m: r,
                    range_rate_m_s: -2000.0 / 300.0,
                };
                sample("orbiter", t, Some(rel), dv(t))
            })
            .collect();
        let skylab = times
            .iter()
            .map(|&t| sample("skylab", t, None, 0.0))
            .collect();
        let events = vec![
            ev(0.0, "mission_start", "mission `approach` starts"),
            ev(10.0, "burn_start", "TPI: ignition: oms_left"),
            ev(20.0, "burn_end", "cut-off: oms_left"),
            ev(100.0, "phase_start", "braking: gate 1"),
            ev(110.0, "burn_start", "ignition: rcs"),
            ev(120.0, "burn_end", "cut-off: rcs"),
            ev(200.0, "jets_on", "jets on: F1F, F2F"),
            ev(201.0, "jets_off", "jets off: F1F, F2F"),
        ];
        let relative = times
            .iter()
            .map(|&t| RelNavPoint {
                met_s: t,
                error_r_m: [t.sin(), t.cos(), 0.1],
                sigma_r_m: [1.0, 1.0, 1.0],
                error_v_m_s: [0.01 * t.sin(), 0.0, 0.0],
                sigma_v_m_s: [0.01; 3],
            })
            .collect();
        let mark = |t: f64, q: &str, o: &str, r: f64| MarkPoint {
            met_s: t,
            quantity: q.into(),
            outcome: o.into(),
            normalized_residual: r,
        };
        let nav = NavData {
            relative,
            marks: vec![
                mark(30.0, "range", "accepted", 0.5),
                mark(30.0, "beta", "accepted", -1.0),
                mark(60.0, "range", "rejected", 7.0),
            ],
            inertial: Vec::<AttitudeKnowledgePoint>::new(),
            has_relative: true,
            has_marks: true,
            has_inertial: false,
        };
        let summary = json!({
            "mission": "approach",
            "seed": 1,
            "outcome": {"status": "completed"},
            "sim_time_s": 300.0,
            "vehicles": [
                {"name": "skylab", "role": "target", "propellant_used_kg": 0.0, "dv_sensed_m_s": 0.0},
                {"name": "orbiter", "role": "orbiter", "propellant_used_kg": 42.5, "dv_sensed_m_s": 1.5}
            ]
        });
        RunData {
            meta: RunMeta {
                mission: "approach".into(),
                seed: 1,
                navigation_mode: "navigated".into(),
                ..RunMeta::default()
            },
            vehicles: vec![
                VehicleTrack {
                    name: "skylab".into(),
                    role: "target".into(),
                    samples: skylab,
                },
                VehicleTrack {
                    name: "orbiter".into(),
                    role: "orbiter".into(),
                    samples: orbiter,
                },
            ],
            events,
            nav: BTreeMap::from([("orbiter".to_string(), nav)]),
            attitude_control: BTreeMap::new(),
            contact_force: Vec::new(),
            extras: SummaryExtras::from_summary(&summary),
            summary,
            end_s: 300.0,
        }
    }
}

//! `rvd study iru-alignment`: the App. B study run end to end and its text report (seed
//! 9.6.2.1 App. B).

use super::{
    BiasFit, CHI2_95_4DOF, CHI2_95_5DOF, ECLIPTIC_AS_PRINTED, FovScaling, NarrativeCheck,
    ORBIT_RATE_DEG_S, ORBITS, OrbitRun, OrbitStats, POINTS_PER_ORBIT, Setup, chi_square,
    chi2_survival_even, draw_phases, fig_b7, fit_heading_bias, fly_orbit, orbit_stats,
    seed_orbit_stats, seed_z_scores, survey,
};
use crate::nav::iru::StarTable;
use std::fmt;

/// What `rvd study iru-alignment` runs.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyConfig {
    /// Limit-cycle phase draws per orbit.
    pub draws: usize,
    /// Seed of the phase draws.
    pub seed: u64,
    /// Heading bias to fly, deg; `None`: estimate it (`fit_heading_bias`).
    pub heading_bias_deg: Option<f64>,
    /// Grid of the estimate, deg (ascending).
    pub bias_grid_deg: Vec<f64>,
    /// FOV radii of the FOV check at the bias flown, deg.
    pub fov_grid_deg: Vec<f64>,
}

impl Default for StudyConfig {
    fn default() -> Self {
        Self {
            draws: 100,
            seed: 2029,
            heading_bias_deg: None,
            bias_grid_deg: (0..=14).map(f64::from).collect(),
            fov_grid_deg: vec![7.5, 8.0, 8.5, 9.0, 9.5],
        }
    }
}

/// Everything the study found.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyReport {
    /// The configuration.
    pub config: StudyConfig,
    /// Every orbit with the limit cycle centred on Table B-4 (no bias).
    pub centred: Vec<OrbitStats>,
    /// The estimate (none when the bias was given).
    pub fit: Option<BiasFit>,
    /// The bias flown for the rest, deg.
    pub bias_deg: f64,
    /// Every orbit at that bias.
    pub biased: Vec<OrbitStats>,
    /// (FOV radius deg, chi-square of the five figures) at that bias.
    pub fov_curve: Vec<(f64, f64)>,
    /// The galactic narrative's facts, centred and at the bias.
    pub narrative: [NarrativeCheck; 2],
    /// Fig. B-7, centred and at the bias.
    pub fov_scaling: [FovScaling; 2],
    /// The ecliptic as printed (i = 33 deg) at the bias.
    pub ecliptic_as_printed: OrbitStats,
    /// One run of each orbit at the bias (the first draw), for Fig. B-1..B-6 style strips.
    pub example_runs: Vec<OrbitRun>,
}

impl StudyReport {
    /// Chi-square of the five figures, centred and at the bias.
    #[must_use]
    pub fn chi2(&self) -> (f64, f64) {
        (chi_square(&self.centred), chi_square(&self.biased))
    }

    /// Figures reproduced within 2 sigma of one run, centred and at the bias.
    #[must_use]
    pub fn within_2_sigma(&self) -> (usize, usize) {
        let count = |v: &[OrbitStats]| seed_z_scores(v).iter().filter(|z| z.abs() <= 2.0).count();
        (count(&self.centred), count(&self.biased))
    }

    /// The FOV radius of the smallest chi-square at the bias, deg.
    #[must_use]
    pub fn recovered_fov_deg(&self) -> f64 {
        self.fov_curve
            .iter()
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map_or(f64::NAN, |x| x.0)
    }
}

/// Run the study on `table` (the Appendix A catalogue as printed, mean of about 1965: the
/// seed's program used it as it stands).
#[must_use]
pub fn run_study(table: &StarTable, config: &StudyConfig) -> StudyReport {
    let phases = draw_phases(config.draws.max(1), config.seed);
    let base = Setup::default();
    let centred = survey(table, &base, &phases, ORBITS.len());
    let fit = match config.heading_bias_deg {
        Some(_) => None,
        None => Some(fit_heading_bias(
            table,
            &base,
            &config.bias_grid_deg,
            &phases,
        )),
    };
    let bias_deg = config
        .heading_bias_deg
        .or(fit.as_ref().map(|f| f.bias_deg))
        .unwrap_or(0.0);
    let biased_setup = base.with_heading_bias(bias_deg);
    let biased = survey(table, &biased_setup, &phases, ORBITS.len());
    let fov_curve = config
        .fov_grid_deg
        .iter()
        .map(|&r| {
            let st = seed_orbit_stats(table, &biased_setup.with_fov(r), &phases);
            (r, chi_square(&st))
        })
        .collect();
    let mounts = biased_setup.mounts();
    StudyReport {
        config: config.clone(),
        fov_scaling: [
            fig_b7(table, &base, &phases, centred.stats[1]),
            fig_b7(table, &biased_setup, &phases, biased.stats[1]),
        ],
        narrative: [centred.narrative, biased.narrative],
        centred: centred.stats,
        fit,
        bias_deg,
        biased: biased.stats,
        fov_curve,
        ecliptic_as_printed: orbit_stats(table, &biased_setup, &ECLIPTIC_AS_PRINTED, &phases),
        example_runs: ORBITS
            .iter()
            .map(|o| fly_orbit(table, &mounts, &biased_setup, o, phases[0]))
            .collect(),
    }
}

fn orbit_table(f: &mut fmt::Formatter<'_>, stats: &[OrbitStats]) -> fmt::Result {
    writeln!(
        f,
        "    fig.  orbit                          seed %   mean %  1-run sd      z   max delay  no pair"
    )?;
    for (s, o) in stats.iter().zip(&ORBITS) {
        let seed = o
            .seed_pct
            .map_or("    -".to_string(), |p| format!("{p:5.1}"));
        let z = s
            .z_vs(o.seed_pct)
            .map_or("    -".to_string(), |z| format!("{z:+5.1}"));
        writeln!(
            f,
            "    {:<5} {:<30} {seed}   {:6.1}     {:5.1}  {z}   {:4.1} min  {:>7}",
            o.figure,
            o.name,
            s.mean_pct,
            s.sd_pct,
            s.max_delay_s / 60.0,
            s.not_possible
        )?;
    }
    Ok(())
}

fn fit_section(f: &mut fmt::Formatter<'_>, fit: &BiasFit) -> fmt::Result {
    writeln!(
        f,
        "\n  Heading bias (nose towards the orbit normal) estimated from the seed: {fit}"
    )?;
    writeln!(
        f,
        "    bias deg   chi-square   narrative runs (Sun window / 25-35 gap / worst near 62 / all three)"
    )?;
    for p in &fit.curve {
        let n = &p.narrative;
        writeln!(
            f,
            "    {:8.1}   {:10.1}   {:3} / {:3} / {:3} / {:3} of {}",
            p.bias_deg, p.chi2, n.sun_window, n.sparse_gap, n.worst_near_62, n.all_three, n.runs
        )?;
    }
    Ok(())
}

impl fmt::Display for StudyReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let c = &self.config;
        writeln!(
            f,
            "Seed 9.6.2.1 Appendix B: IRU alignment test cases ({} limit-cycle phase draws x {} points per orbit, seed {})",
            c.draws, POINTS_PER_ORBIT, c.seed
        )?;
        writeln!(
            f,
            "  Tables B-1..B-4: MMOS at yaw 0/120/240 deg, FOV radius 8.5 deg, u-dot {ORBIT_RATE_DEG_S} deg/s, Sun/Moon +-(0, 0.906, 0.423),\n  roll -90 / pitch -90 / yaw 0 in a +-5 deg deadband at 0.012 / 0.008 / 0.170 deg/s"
        )?;
        let (c0, c1) = self.chi2();
        let (w0, w1) = self.within_2_sigma();
        writeln!(
            f,
            "\n  Limit cycle centred on Table B-4's attitude: {w0} of 5 figures within 2 sigma of one run, chi-square {c0:.1} (5 dof; 95 % bound {CHI2_95_5DOF})"
        )?;
        orbit_table(f, &self.centred)?;
        match &self.fit {
            Some(fit) => fit_section(f, fit)?,
            None => writeln!(f, "\n  Heading bias given: {:.1} deg", self.bias_deg)?,
        }
        writeln!(
            f,
            "\n  At a heading bias of {:.1} deg: {w1} of 5 figures within 2 sigma of one run, chi-square {c1:.1} (4 dof, P = {:.2}; 95 % bound {CHI2_95_4DOF})",
            self.bias_deg,
            chi2_survival_even(c1, 4)
        )?;
        orbit_table(f, &self.biased)?;
        writeln!(
            f,
            "    B-6's caption is lost; the figures' order puts it at 59.5 % or more. Ecliptic at i = 23 deg: {:.1} %, as printed (i = 33 deg): {:.1} %",
            self.biased[5].mean_pct, self.ecliptic_as_printed.mean_pct
        )?;
        let pts: Vec<String> = self
            .fov_curve
            .iter()
            .map(|(r, x)| format!("{r:.1}: {x:.1}"))
            .collect();
        writeln!(
            f,
            "    FOV radius recovered from the five figures at this bias: {:.1} deg (seed 8.5); chi-square by radius: {}",
            self.recovered_fov_deg(),
            pts.join(", ")
        )?;
        let [n0, n1] = &self.narrative;
        writeln!(
            f,
            "\n  B-1 galactic runs showing the seed's narrative               centred   bias {:.1}",
            self.bias_deg
        )?;
        for (what, a, b) in [
            (
                "Sun window 7-22 min aligned within 3 min",
                n0.sun_window,
                n1.sun_window,
            ),
            (
                "25-35 min: <= 2 immediate, inhibits <= 2 min",
                n0.sparse_gap,
                n1.sparse_gap,
            ),
            (
                "worst delay at 56-66 min, <= 7 min",
                n0.worst_near_62,
                n1.worst_near_62,
            ),
            ("all three", n0.all_three, n1.all_three),
        ] {
            writeln!(
                f,
                "    {what:<56} {a:4} / {:<4} {b:4} / {}",
                n0.runs, n1.runs
            )?;
        }
        let [s0, s1] = &self.fov_scaling;
        let area = s0.area_ratio(8.5);
        writeln!(
            f,
            "\n  Fig. B-7 (perpendicular to ecliptic, FOV 8.5 -> 5.0 deg; area ratio {area:.2}, inverse {:.2}):",
            1.0 / area
        )?;
        for (label, s) in [("centred", s0), ("bias", s1)] {
            writeln!(
                f,
                "    {label:<8} immediate {:5.1} % -> {:5.1} % (ratio {:.2}); mean delay {:4.2} -> {:4.2} min (ratio {:.2}, no pair counted at 10 min: {} points)",
                s.full.mean_pct,
                s.reduced.mean_pct,
                s.pct_ratio(),
                s.full.mean_delay_with_limit_s / 60.0,
                s.reduced.mean_delay_with_limit_s / 60.0,
                s.delay_ratio(),
                s.reduced.not_possible
            )?;
        }
        let worst = self.biased[..5]
            .iter()
            .map(|s| 100.0 - s.mean_pct)
            .fold(0.0f64, f64::max);
        writeln!(
            f,
            "    worst-case share of trials needing a thruster inhibit at the bias: {worst:.1} % (seed: about 67 %)"
        )?;
        writeln!(
            f,
            "\n  One run per orbit at the bias (first draw; ^ immediate, digit: inhibit minutes, ! no pair within 10 min; 30 min a line):"
        )?;
        for (run, o) in self.example_runs.iter().zip(&ORBITS) {
            writeln!(
                f,
                "    {} {} ({:.1} %)",
                o.figure,
                o.name,
                run.immediate_pct()
            )?;
            let strip = run.strip();
            for (k, chunk) in strip.as_bytes().chunks(60).enumerate() {
                writeln!(
                    f,
                    "      {:>2} min  {}",
                    30 * k,
                    String::from_utf8_lossy(chunk)
                )?;
            }
        }
        Ok(())
    }
}

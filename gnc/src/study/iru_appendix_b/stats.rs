//! Statistics of App. B orbits over limit-cycle phase draws and their chi-square against
//! the seed's five figures (seed 9.6.2.1 App. B).

use super::{NarrativeCheck, ORBITS, Orbit, OrbitRun, Setup, orbit_runs};
use crate::nav::iru::StarTable;

/// The orbits of [`ORBITS`] with a seed figure: the first five.
pub const SEED_ORBITS: usize = 5;

/// Statistics of one orbit over the draws.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrbitStats {
    /// Mean immediate-alignment percentage.
    pub mean_pct: f64,
    /// Standard deviation of one run's percentage (the statistical error of one run).
    pub sd_pct: f64,
    /// Number of runs.
    pub runs: usize,
    /// Longest delay over every run, s.
    pub max_delay_s: f64,
    /// Mean delay to complete an alignment over every point of every run, s
    /// (`OrbitRun::mean_delay_s` with the delay limit for a point without a pair).
    pub mean_delay_with_limit_s: f64,
    /// Points with no pair within the limit, over every run.
    pub not_possible: usize,
}

impl OrbitStats {
    /// Difference from the seed in units of one run's error plus the error of our mean; none
    /// without a seed figure.
    #[must_use]
    pub fn z_vs(&self, seed_pct: Option<f64>) -> Option<f64> {
        let sd = self.sd_pct.max(0.5);
        let err = (sd * sd * (1.0 + 1.0 / self.runs.max(1) as f64)).sqrt();
        seed_pct.map(|p| (self.mean_pct - p) / err)
    }
}

/// Fly `orbit` once per phase draw and summarise.
#[must_use]
pub fn orbit_stats(
    table: &StarTable,
    setup: &Setup,
    orbit: &Orbit,
    phases: &[[f64; 3]],
) -> OrbitStats {
    OrbitStats::of_runs(
        &orbit_runs(table, setup, orbit, phases),
        setup.selection.max_delay_s,
    )
}

impl OrbitStats {
    /// Summarise the runs of one orbit (`limit_s`: the delay limit a point without a pair
    /// counts at in the mean delay).
    #[must_use]
    pub fn of_runs(runs: &[OrbitRun], limit_s: f64) -> OrbitStats {
        let (mut s, mut s2, mut maxd, mut delay, mut np) = (0.0, 0.0, 0.0f64, 0.0, 0usize);
        for run in runs {
            let p = run.immediate_pct();
            s += p;
            s2 += p * p;
            maxd = maxd.max(run.worst_delay().map_or(0.0, |w| w.0));
            delay += run.mean_delay_s(limit_s);
            np += run.not_possible();
        }
        let n = runs.len().max(1) as f64;
        let mean = s / n;
        OrbitStats {
            mean_pct: mean,
            sd_pct: (s2 / n - mean * mean).max(0.0).sqrt(),
            runs: runs.len(),
            max_delay_s: maxd,
            mean_delay_with_limit_s: delay / n,
            not_possible: np,
        }
    }
}

/// A setup flown over the first orbits of [`ORBITS`]: their statistics, and the galactic
/// narrative's facts from the same B-1 runs (each orbit flown once).
#[derive(Debug, Clone, PartialEq)]
pub struct Survey {
    /// Statistics of `ORBITS[k]`, in order.
    pub stats: Vec<OrbitStats>,
    /// The narrative's facts over the B-1 runs.
    pub narrative: NarrativeCheck,
}

/// Fly `ORBITS[..n_orbits]` (`n_orbits >= 1`: B-1 is always flown) under `setup`.
#[must_use]
pub fn survey(table: &StarTable, setup: &Setup, phases: &[[f64; 3]], n_orbits: usize) -> Survey {
    let limit = setup.selection.max_delay_s;
    let galactic = orbit_runs(table, setup, &ORBITS[0], phases);
    let mut stats = vec![OrbitStats::of_runs(&galactic, limit)];
    stats.extend(
        ORBITS[1..n_orbits.clamp(1, ORBITS.len())]
            .iter()
            .map(|o| orbit_stats(table, setup, o, phases)),
    );
    Survey {
        stats,
        narrative: NarrativeCheck::of_runs(&galactic),
    }
}

/// Chi-square of our means against the seed's five figures, each in units of one run's
/// error (`OrbitStats::z_vs`); `stats[k]` belongs to `ORBITS[k]`.
#[must_use]
pub fn chi_square(stats: &[OrbitStats]) -> f64 {
    seed_z_scores(stats).iter().map(|z| z * z).sum()
}

/// The z of each orbit with a seed figure (`OrbitStats::z_vs`), in `ORBITS` order;
/// `stats[k]` belongs to `ORBITS[k]`.
#[must_use]
pub fn seed_z_scores(stats: &[OrbitStats]) -> Vec<f64> {
    stats
        .iter()
        .zip(&ORBITS)
        .filter_map(|(s, o)| s.z_vs(o.seed_pct))
        .collect()
}

/// Statistics of the five orbits with a seed figure (B-1 to B-5) under `setup`.
#[must_use]
pub fn seed_orbit_stats(table: &StarTable, setup: &Setup, phases: &[[f64; 3]]) -> Vec<OrbitStats> {
    survey(table, setup, phases, SEED_ORBITS).stats
}

/// Survival function of the chi-square distribution for an even number of degrees of
/// freedom: `exp(-x/2) sum_{j < dof/2} (x/2)^j / j!`.
#[must_use]
pub fn chi2_survival_even(x: f64, dof: u32) -> f64 {
    let h = 0.5 * x.max(0.0);
    let (mut term, mut sum) = (1.0, 1.0);
    for j in 1..(dof / 2).max(1) {
        term *= h / f64::from(j);
        sum += term;
    }
    (-h).exp() * sum
}

/// 95 % point of the chi-square distribution with 5 degrees of freedom.
pub const CHI2_95_5DOF: f64 = 11.07;
/// 95 % point of the chi-square distribution with 4 degrees of freedom.
pub const CHI2_95_4DOF: f64 = 9.488;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chi2_survival_matches_closed_forms() {
        // dof 2: exp(-x/2); dof 4 at its 95 % point 9.4877: 0.05
        assert!((chi2_survival_even(3.0, 2) - (-1.5f64).exp()).abs() < 1e-15);
        assert!((chi2_survival_even(9.4877, 4) - 0.05).abs() < 1e-4);
    }
}

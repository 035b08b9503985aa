//! Estimate of the heading bias of the seed's App. B runs from what the seed gives: its five
//! figures and its narrative of one galactic run (module docs of `iru_appendix_b`).

use super::{NarrativeCheck, SEED_ORBITS, Setup, chi_square, survey};
use crate::nav::iru::StarTable;
use std::fmt;

/// One grid value of the estimate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BiasPoint {
    /// Heading bias, deg.
    pub bias_deg: f64,
    /// Chi-square of the five figures.
    pub chi2: f64,
    /// The galactic narrative's facts over the draws.
    pub narrative: NarrativeCheck,
}

impl BiasPoint {
    /// Log-likelihood of what the seed reports, up to a constant: `-chi2 / 2` for the five
    /// figures plus the log of the share of runs showing each of the narrative's three facts,
    /// taken as independent (they concern separate parts of the orbit; the share of runs
    /// showing all three at once is too small to count on a few hundred draws). A fact no
    /// run shows counts as half a run, so that the log stays finite.
    #[must_use]
    pub fn log_likelihood(&self) -> f64 {
        let c = &self.narrative;
        let n = c.runs.max(1) as f64;
        let ln_share = |k: usize| ((k as f64).max(0.5) / n).ln();
        -0.5 * self.chi2
            + ln_share(c.sun_window)
            + ln_share(c.sparse_gap)
            + ln_share(c.worst_near_62)
    }
}

/// The estimate over a grid of biases (the same draws throughout).
#[derive(Debug, Clone, PartialEq)]
pub struct BiasFit {
    /// Every grid value.
    pub curve: Vec<BiasPoint>,
    /// Bias of the smallest chi-square of the five figures alone, deg (parabola through the
    /// grid minimum and its neighbours).
    pub figures_bias_deg: f64,
    /// Interval where that chi-square is within 1 of its minimum, deg.
    pub figures_interval_deg: (f64, f64),
    /// Bias of the largest combined likelihood (figures and narrative), deg: the estimate.
    pub bias_deg: f64,
    /// Interval where the combined log-likelihood is within 1/2 of its maximum, deg.
    pub interval_deg: (f64, f64),
}

impl fmt::Display for BiasFit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{:.1} deg with the galactic narrative (log-likelihood within 1/2 of its maximum: {:.1} to {:.1} deg); {:.1} deg from the five figures alone (chi-square within 1 of its minimum: {:.1} to {:.1} deg)",
            self.bias_deg,
            self.interval_deg.0,
            self.interval_deg.1,
            self.figures_bias_deg,
            self.figures_interval_deg.0,
            self.figures_interval_deg.1
        )
    }
}

/// The parabola vertex through the grid optimum `k` of `y` and its neighbours (the grid
/// value when `k` is at an end or the three points are not convex towards the optimum).
fn vertex(x: &[f64], y: &[f64], k: usize) -> f64 {
    if k == 0 || k + 1 >= x.len() {
        return x[k];
    }
    let (ym, y0, yp) = (y[k - 1], y[k], y[k + 1]);
    let h = 0.5 * (x[k + 1] - x[k - 1]);
    let den = ym - 2.0 * y0 + yp;
    if den > 0.0 && h > 0.0 {
        (x[k] + 0.5 * h * (ym - yp) / den).clamp(x[k - 1], x[k + 1])
    } else {
        x[k]
    }
}

/// Where `y` first rises above `level` on each side of its minimum at `k` (linear
/// interpolation; the grid end when it never does).
fn interval(x: &[f64], y: &[f64], k: usize, level: f64) -> (f64, f64) {
    let crossing = |steps: &mut dyn Iterator<Item = usize>| -> f64 {
        let mut inner = k;
        for j in steps {
            if y[j] > level {
                return x[inner] + (level - y[inner]) * (x[j] - x[inner]) / (y[j] - y[inner]);
            }
            inner = j;
        }
        x[inner]
    };
    (crossing(&mut (0..k).rev()), crossing(&mut (k + 1..x.len())))
}

/// Estimate the heading bias on `grid_deg` (ascending) with the phase draws `phases`.
#[must_use]
pub fn fit_heading_bias(
    table: &StarTable,
    setup: &Setup,
    grid_deg: &[f64],
    phases: &[[f64; 3]],
) -> BiasFit {
    let curve: Vec<BiasPoint> = grid_deg
        .iter()
        .map(|&b| {
            let sv = survey(table, &setup.with_heading_bias(b), phases, SEED_ORBITS);
            BiasPoint {
                bias_deg: b,
                chi2: chi_square(&sv.stats),
                narrative: sv.narrative,
            }
        })
        .collect();
    let x: Vec<f64> = curve.iter().map(|p| p.bias_deg).collect();
    let chi2: Vec<f64> = curve.iter().map(|p| p.chi2).collect();
    let nll: Vec<f64> = curve.iter().map(|p| -p.log_likelihood()).collect();
    let argmin = |y: &[f64]| {
        (0..y.len())
            .min_by(|&a, &b| y[a].total_cmp(&y[b]))
            .unwrap_or(0)
    };
    let (kc, kl) = (argmin(&chi2), argmin(&nll));
    if curve.is_empty() {
        return BiasFit {
            curve,
            figures_bias_deg: f64::NAN,
            figures_interval_deg: (f64::NAN, f64::NAN),
            bias_deg: f64::NAN,
            interval_deg: (f64::NAN, f64::NAN),
        };
    }
    BiasFit {
        figures_bias_deg: vertex(&x, &chi2, kc),
        figures_interval_deg: interval(&x, &chi2, kc, chi2[kc] + 1.0),
        bias_deg: vertex(&x, &nll, kl),
        interval_deg: interval(&x, &nll, kl, nll[kl] + 0.5),
        curve,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vertex_and_interval_of_a_parabola() {
        let x: Vec<f64> = (0..11).map(f64::from).collect();
        let y: Vec<f64> = x.iter().map(|v| (v - 4.3) * (v - 4.3)).collect();
        assert!((vertex(&x, &y, 4) - 4.3).abs() < 1e-12);
        let (lo, hi) = interval(&x, &y, 4, 1.0);
        // exact 3.3 and 5.3; linear interpolation between unit grid points: 3.43 and 5.21
        assert!(
            (lo - 3.3).abs() < 0.15 && (hi - 5.3).abs() < 0.15,
            "{lo} {hi}"
        );
        assert_eq!(vertex(&x, &y, 0), 0.0);
    }
}

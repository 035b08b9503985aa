//! One orbit of App. B flown: the star selection at each of its 180 points (seed 9.6.2.1
//! App. B [DOC]).

use super::{Orbit, OrbitGeometry, POINTS_PER_ORBIT, SAMPLE_INTERVAL_S, Setup};
use crate::io::StarTrackerMount;
use crate::nav::iru::{SightingPlan, StarTable, plan_sightings};
use crate::rng::SplitMix64;

/// The outcome of the star selection at one time point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Outcome {
    /// Two acceptable stars now.
    Immediate,
    /// A pair within the delay limit with the thrusters inhibited for `delay_s`.
    Delayed {
        /// Inhibit time, s.
        delay_s: f64,
    },
    /// No pair within the delay limit.
    NotPossible,
}

/// One orbit flown: the outcome at each of the 180 time points.
#[derive(Debug, Clone, PartialEq)]
pub struct OrbitRun {
    /// Outcome per time point, every [`SAMPLE_INTERVAL_S`] from t = 0.
    pub outcomes: Vec<Outcome>,
}

impl OrbitRun {
    /// Share of the points with an immediate alignment, percent.
    #[must_use]
    pub fn immediate_pct(&self) -> f64 {
        let n = self
            .outcomes
            .iter()
            .filter(|o| matches!(o, Outcome::Immediate))
            .count();
        100.0 * n as f64 / self.outcomes.len().max(1) as f64
    }

    /// The longest delay and the time it was predicted at, (delay s, t s); none without a
    /// delayed point.
    #[must_use]
    pub fn worst_delay(&self) -> Option<(f64, f64)> {
        let mut worst: Option<(f64, f64)> = None;
        for (i, o) in self.outcomes.iter().enumerate() {
            if let Outcome::Delayed { delay_s } = *o
                && worst.is_none_or(|w| delay_s > w.0)
            {
                worst = Some((delay_s, i as f64 * SAMPLE_INTERVAL_S));
            }
        }
        worst
    }

    /// Mean delay to complete an alignment over every point, s: 0 for an immediate one, a
    /// point with no pair within the limit counted at `limit_s` (a lower bound of its
    /// delay).
    #[must_use]
    pub fn mean_delay_s(&self, limit_s: f64) -> f64 {
        let sum: f64 = self
            .outcomes
            .iter()
            .map(|o| match o {
                Outcome::Immediate => 0.0,
                Outcome::Delayed { delay_s } => *delay_s,
                Outcome::NotPossible => limit_s,
            })
            .sum();
        sum / self.outcomes.len().max(1) as f64
    }

    /// Number of points with no pair within the delay limit.
    #[must_use]
    pub fn not_possible(&self) -> usize {
        self.outcomes
            .iter()
            .filter(|o| matches!(o, Outcome::NotPossible))
            .count()
    }

    /// Fig. B-1 style strip: `^` immediate, a digit the delay in minutes (`X` for 10),
    /// `!` no pair within the limit.
    #[must_use]
    pub fn strip(&self) -> String {
        self.outcomes
            .iter()
            .map(|o| match o {
                Outcome::Immediate => '^',
                Outcome::Delayed { delay_s } => {
                    let m = (delay_s / 60.0).round() as u32;
                    char::from_digit(m, 10).unwrap_or('X')
                }
                Outcome::NotPossible => '!',
            })
            .collect()
    }
}

/// Fly one orbit: at each of the 180 points the attitude is the nominal plus the heading
/// bias plus the limit cycle at `phases` (one per axis, in [0, 1)), propagated linearly at
/// the limit-cycle rates through the delay search (App. B [DOC]: the thrusters inhibited,
/// the rates at t0 held).
#[must_use]
pub fn fly_orbit(
    table: &StarTable,
    mounts: &[StarTrackerMount],
    setup: &Setup,
    orbit: &Orbit,
    phases: [f64; 3],
) -> OrbitRun {
    let geo = OrbitGeometry::new(orbit);
    let mut center = setup.nominal_deg;
    center[2] -= setup.heading_bias_deg;
    let outcomes = (0..POINTS_PER_ORBIT)
        .map(|k| {
            let t0 = SAMPLE_INTERVAL_S * k as f64;
            let lc: [(f64, f64); 3] = std::array::from_fn(|a| setup.limit_cycle(a, t0, phases[a]));
            let attitude = |t: f64| {
                let tau = t - t0;
                geo.attitude(
                    t,
                    std::array::from_fn(|a| center[a] + lc[a].0 + lc[a].1 * tau),
                )
            };
            match plan_sightings(
                table,
                mounts,
                t0,
                attitude,
                |t| geo.sky(t),
                &setup.selection,
            ) {
                SightingPlan::Immediate { .. } => Outcome::Immediate,
                SightingPlan::Delayed { delay_s, .. } => Outcome::Delayed { delay_s },
                SightingPlan::NotPossible => Outcome::NotPossible,
            }
        })
        .collect();
    OrbitRun { outcomes }
}

/// Fly `orbit` once per phase draw.
#[must_use]
pub fn orbit_runs(
    table: &StarTable,
    setup: &Setup,
    orbit: &Orbit,
    phases: &[[f64; 3]],
) -> Vec<OrbitRun> {
    let mounts = setup.mounts();
    phases
        .iter()
        .map(|ph| fly_orbit(table, &mounts, setup, orbit, *ph))
        .collect()
}

/// The limit-cycle phases of `draws` runs from `seed`: the same for every orbit and every
/// setup, so that setups are compared on the same draws.
#[must_use]
pub fn draw_phases(draws: usize, seed: u64) -> Vec<[f64; 3]> {
    let mut g = SplitMix64::new(seed);
    (0..draws)
        .map(|_| [g.uniform(), g.uniform(), g.uniform()])
        .collect()
}

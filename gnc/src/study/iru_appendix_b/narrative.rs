//! What App. B says in words besides its five figures: the narrative of one galactic run
//! (B-1) and the reduced field of Fig. B-7 (seed 9.6.2.1 App. B [DOC]), as checks of a
//! setup.

use super::{FIG_B7_FOV_DEG, ORBITS, OrbitRun, Outcome, SAMPLE_INTERVAL_S, Setup, orbit_runs};
use super::{orbit_stats, stats::OrbitStats};
use crate::nav::iru::StarTable;

/// The seed's narrative of its galactic run, tested on one run: three facts, each read
/// as a condition on the run's outcomes (the thresholds are this reading's).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct NarrativeFacts {
    /// "After about seven minutes, the forward-looking sensor experienced sun interference
    /// and was not usable again until about 22 minutes ... the other two sensors could have
    /// provided an alignment capability if the thrusters had been inhibited for as long as
    /// three minutes": every point of 7-22 min aligns within 3 min.
    pub sun_window_within_3_min: bool,
    /// "From about 25 minutes until about 35 minutes, the forward-looking sensor was
    /// passing through the sparsely-populated region ... the other sensors were capable of
    /// providing the alignment if an inhibit time of one or two minutes could be accepted":
    /// at most 2 of the 20 points of 25-35 min align immediately, and every one within
    /// 2 min.
    pub sparse_gap_25_35_min: bool,
    /// "The point of maximum delay time was reached at 62 minutes elapsed time. A delay of
    /// six minutes was predicted": the run's worst delay falls in 56-66 min (the Moon
    /// interference) and is at most 7 min.
    pub worst_delay_near_62_min: bool,
}

impl NarrativeFacts {
    /// Read the three facts off one galactic run.
    #[must_use]
    pub fn of_run(run: &OrbitRun) -> Self {
        let window = |t0_min: f64, t1_min: f64| {
            run.outcomes.iter().enumerate().filter_map(move |(i, o)| {
                let t = i as f64 * SAMPLE_INTERVAL_S / 60.0;
                (t >= t0_min && t < t1_min).then_some(*o)
            })
        };
        let within = |o: Outcome, min: f64| match o {
            Outcome::Immediate => true,
            Outcome::Delayed { delay_s } => delay_s <= min * 60.0 + 1e-9,
            Outcome::NotPossible => false,
        };
        let sun = window(7.0, 22.0).all(|o| within(o, 3.0));
        let immediate = window(25.0, 35.0)
            .filter(|o| matches!(o, Outcome::Immediate))
            .count();
        let sparse = immediate <= 2 && window(25.0, 35.0).all(|o| within(o, 2.0));
        let worst = run.worst_delay().is_some_and(|(d, t)| {
            (56.0 * 60.0..=66.0 * 60.0).contains(&t) && d <= 7.0 * 60.0 + 1e-9
        });
        Self {
            sun_window_within_3_min: sun,
            sparse_gap_25_35_min: sparse,
            worst_delay_near_62_min: worst,
        }
    }

    /// All three facts hold.
    #[must_use]
    pub fn all(&self) -> bool {
        self.sun_window_within_3_min && self.sparse_gap_25_35_min && self.worst_delay_near_62_min
    }
}

/// How often the galactic runs of a setup show the narrative's facts, over the draws.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NarrativeCheck {
    /// Runs.
    pub runs: usize,
    /// Runs with [`NarrativeFacts::sun_window_within_3_min`].
    pub sun_window: usize,
    /// Runs with [`NarrativeFacts::sparse_gap_25_35_min`].
    pub sparse_gap: usize,
    /// Runs with [`NarrativeFacts::worst_delay_near_62_min`].
    pub worst_near_62: usize,
    /// Runs with all three.
    pub all_three: usize,
}

impl NarrativeCheck {
    /// Count the narrative's facts over galactic (B-1) runs.
    #[must_use]
    pub fn of_runs(runs: &[OrbitRun]) -> NarrativeCheck {
        let mut c = NarrativeCheck {
            runs: runs.len(),
            sun_window: 0,
            sparse_gap: 0,
            worst_near_62: 0,
            all_three: 0,
        };
        for run in runs {
            let f = NarrativeFacts::of_run(run);
            c.sun_window += usize::from(f.sun_window_within_3_min);
            c.sparse_gap += usize::from(f.sparse_gap_25_35_min);
            c.worst_near_62 += usize::from(f.worst_delay_near_62_min);
            c.all_three += usize::from(f.all());
        }
        c
    }
}

/// Fly B-1 once per phase draw under `setup` and count the narrative's facts.
#[must_use]
pub fn galactic_narrative(table: &StarTable, setup: &Setup, phases: &[[f64; 3]]) -> NarrativeCheck {
    NarrativeCheck::of_runs(&orbit_runs(table, setup, &ORBITS[0], phases))
}

/// Fig. B-7: the FOV radius reduced from 8.5 to 5.0 deg on the orbit perpendicular to the
/// ecliptic. The seed: "the percentage of immediate alignments can be fairly accurately
/// estimated for any reasonable sensor field of view" from the FOV area, and "the average
/// delay time in completing the alignment increases more rapidly than the inverse square
/// relationship".
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FovScaling {
    /// B-2 at the full field.
    pub full: OrbitStats,
    /// B-2 at 5.0 deg.
    pub reduced: OrbitStats,
}

impl FovScaling {
    /// Area ratio (5.0 / full radius)^2.
    #[must_use]
    pub fn area_ratio(&self, full_fov_deg: f64) -> f64 {
        (FIG_B7_FOV_DEG / full_fov_deg).powi(2)
    }

    /// Ratio of the immediate percentages, reduced over full.
    #[must_use]
    pub fn pct_ratio(&self) -> f64 {
        self.reduced.mean_pct / self.full.mean_pct.max(1e-9)
    }

    /// Ratio of the mean delays to complete an alignment, reduced over full, a point with no
    /// pair within 10 min counted at 10 min (a lower bound of its delay).
    #[must_use]
    pub fn delay_ratio(&self) -> f64 {
        self.reduced.mean_delay_with_limit_s / self.full.mean_delay_with_limit_s.max(1e-9)
    }
}

/// Fly Fig. B-7's comparison under `setup` (its FOV is the full one), given B-2's
/// statistics at the full field under `setup` (flown once by the caller's survey).
#[must_use]
pub fn fig_b7(
    table: &StarTable,
    setup: &Setup,
    phases: &[[f64; 3]],
    full: OrbitStats,
) -> FovScaling {
    FovScaling {
        full,
        reduced: orbit_stats(table, &setup.with_fov(FIG_B7_FOV_DEG), &ORBITS[1], phases),
    }
}

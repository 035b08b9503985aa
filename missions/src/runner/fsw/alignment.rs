//! IRU fine alignment in the loop (9.6.2.1, part1 digest section 5): the star trackers
//! correct the attitude that the strapdown integration of the gyros lets drift.
//!
//! At each FSW coast cycle (never during a burn) the channel asks gnc's
//! [`should_align`]: has the attitude error predicted by the drift model
//! (`[navigation] attitude_drift` times the time since the last alignment) reached
//! `[navigation.alignment] tolerance`? If so, the flight software
//!
//! 1. lists the catalogue stars its trackers can use now, from its own navigated position
//!    and attitude and the onboard Sun and Moon ephemeris (gnc `available_stars`: field of
//!    view, magnitude, Earth occultation with the 2 deg margin, Sun 30 deg, Moon 5 deg);
//! 2. picks a pair with the 35-145 deg pair test (`select_pair`); with none, it tries again
//!    `retry_interval` later;
//! 3. commands each tracker to its star (auto-optics, `auto_optics_command`) and takes the
//!    marks (the star-tracker model on the true attitude: 1 arcmin noise, directed
//!    reacquisition);
//! 4. processes the marks (`measured_star_eci`), runs the two-star alignment with the
//!    star-angle check (0.072 deg) and the final reasonableness check (0.05 / 0.10 deg), and
//!    torques the navigated attitude when both pass; a rejected alignment is counted and
//!    retried.

use super::inertial::InertialNav;
use super::sensors::{Sensors, Truth, timed};
use crate::error::MissionError;
use crate::model::{AlignmentSettings, NavigationSettings};
use gnc::io::StarTrackerMount;
use gnc::nav::iru::alignment::{
    AlignmentConfig, FinalCheck, auto_optics_command, measured_star_eci, should_align,
    two_star_alignment,
};
use gnc::nav::iru::catalog::{CatalogStar, StarTable};
use gnc::nav::iru::selection::{SelectionConfig, SkyState, available_stars, select_pair};
use nalgebra::Vector3;
use sim::time::SimTime;
use vehicles::sensors::Sky;
use vehicles::sensors::star_tracker::TrackerCommand;

/// Alignment counters and the last result, for the summary.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct AlignmentCounts {
    /// Alignments applied.
    pub applied: u64,
    /// Tries that found no usable star pair.
    pub no_pair: u64,
    /// Tries whose marks failed (no star in the reacquisition raster), or whose solution
    /// failed the star-angle or the final check.
    pub rejected: u64,
    /// Time of the last applied alignment, s.
    pub last_t_s: Option<f64>,
    /// Torquing angles of the last applied alignment, rad.
    pub last_torquing_rad: Option<[f64; 3]>,
    /// True attitude error just before and just after the last applied alignment, rad
    /// (truth harness).
    pub last_error_rad: Option<(f64, f64)>,
}

/// The flight software's IRU alignment.
pub(crate) struct AlignmentChannel {
    table: StarTable,
    mounts: Vec<StarTrackerMount>,
    cfg: AlignmentConfig,
    selection: SelectionConfig,
    settings: AlignmentSettings,
    drift_rad_s: f64,
    t_last_s: f64,
    next_try: SimTime,
    /// Counters.
    pub counts: AlignmentCounts,
}

impl AlignmentChannel {
    /// The channel of `nav.alignment`, or `None` when it is off or the orbiter has no star
    /// tracker. `catalog`: the onboard star table (the seed's Appendix A, in the
    /// navigation's inertial frame).
    pub fn new(
        nav: &NavigationSettings,
        sensors: &Sensors,
        catalog: &sim::stars::StarCatalog,
    ) -> Option<AlignmentChannel> {
        if !nav.alignment.enabled {
            return None;
        }
        let tracker = sensors.star_tracker.as_ref()?;
        let table = StarTable {
            stars: catalog
                .iter()
                .map(|s| CatalogStar {
                    id: s.number,
                    vmag: s.vmag,
                    u_eci: s.u_j2000,
                })
                .collect(),
        };
        let spec = tracker.spec();
        let cfg = AlignmentConfig {
            drift_rate_radps: Vector3::repeat(nav.attitude_drift_rad_s),
            tol_on_rad: nav.alignment.tolerance_rad,
            ..AlignmentConfig::default()
        };
        let selection = SelectionConfig {
            fov_radius_rad: spec.fov_half_width_rad,
            mag_limit: spec.limiting_magnitude,
            sun_exclusion_rad: spec.sun_exclusion_rad,
            ..SelectionConfig::default()
        };
        Some(AlignmentChannel {
            table,
            mounts: spec.heads.iter().map(|h| h.mount).collect(),
            cfg,
            selection,
            settings: nav.alignment,
            drift_rad_s: nav.attitude_drift_rad_s,
            t_last_s: 0.0,
            next_try: SimTime::ZERO,
            counts: AlignmentCounts::default(),
        })
    }

    /// Whether an alignment is due at `t` (the drift test, and the retry spacing).
    pub fn due(&self, t: SimTime) -> bool {
        t >= self.next_try
            && should_align(
                self.drift_rad_s,
                t.secs(),
                self.t_last_s,
                None,
                self.settings.tolerance_rad,
            )
    }

    /// One alignment try at `t`; returns the time of an applied alignment and the attitude
    /// sigma right after it (for the relative filter's attitude model).
    pub fn cycle(
        &mut self,
        t: SimTime,
        truth: &Truth,
        sky: &Sky,
        sensors: &mut Sensors,
        inertial: &mut InertialNav,
    ) -> Result<Option<(f64, f64)>, MissionError> {
        let t_s = t.secs();
        self.next_try = t + self.settings.retry_interval;
        let st = inertial.state();
        let q_nav = st.q_eci_to_body;
        let sky_nav = SkyState {
            r_eci_m: st.r_eci_m,
            sun_eci: sky.sun_dir_eci,
            moon_eci: (sky.moon_eci_m - st.r_eci_m).normalize(),
        };
        let avail = available_stars(
            &self.table,
            &self.mounts,
            &q_nav,
            &sky_nav,
            t_s,
            &self.selection,
        );
        let Some((a, b)) = select_pair(&avail, &self.table, &self.selection) else {
            self.counts.no_pair += 1;
            return Ok(None);
        };
        let Some(tracker) = sensors.star_tracker.as_mut() else {
            return Ok(None);
        };
        let o = truth.orbiter;
        let mut marks = Vec::with_capacity(2);
        for s in [a, b] {
            let (Some(star), Some(mount)) = (self.table.get(s.star_id), self.mounts.get(s.tracker))
            else {
                self.counts.rejected += 1;
                return Ok(None);
            };
            let (alpha_rad, beta_rad) = auto_optics_command(&star.u_eci, mount, &q_nav);
            let command = TrackerCommand::Directed {
                alpha_rad,
                beta_rad,
                star_id: s.star_id,
            };
            let sighting = timed(&mut sensors.wall, || {
                tracker.sight(t_s, s.tracker, command, &o.r_eci, &o.q_eci_to_body, sky)
            });
            match sighting {
                Some(m) if m.status.is_valid() && m.star_id == Some(s.star_id) => {
                    marks.push((star.u_eci, measured_star_eci(&m, mount, &q_nav)));
                }
                _ => {
                    self.counts.rejected += 1;
                    return Ok(None);
                }
            }
        }
        let Some(res) = two_star_alignment(
            &marks[0].0,
            &marks[1].0,
            &marks[0].1,
            &marks[1].1,
            &q_nav,
            t_s,
            self.t_last_s,
            &self.cfg,
        ) else {
            self.counts.rejected += 1;
            return Ok(None);
        };
        if !res.star_check_passed || res.final_check == FinalCheck::Reject {
            self.counts.rejected += 1;
            return Ok(None);
        }
        let before = super::sensors::attitude_error(&q_nav, &o.q_eci_to_body).norm();
        let after =
            super::sensors::attitude_error(&res.q_eci_to_body_corrected, &o.q_eci_to_body).norm();
        inertial.set_attitude(res.q_eci_to_body_corrected);
        self.t_last_s = t_s;
        self.counts.applied += 1;
        self.counts.last_t_s = Some(t_s);
        let d = res.torquing_angles_rad;
        self.counts.last_torquing_rad = Some([d.x, d.y, d.z]);
        self.counts.last_error_rad = Some((before, after));
        Ok(Some((t_s, self.settings.aligned_sigma_rad)))
    }
}

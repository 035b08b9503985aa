//! The test cases of seed 9.6.2.1 Appendix B ("IRU alignment test results", digest part1
//! section 7): how often the star selection of 9.6.2.1 finds an immediate two-star
//! alignment, and how long a thruster inhibit the others need, along six orbits. Wired as
//! `rvd study iru-alignment` by the CLI; `gnc/tests/seed_iru_appendix_b.rs` checks it.
//!
//! Setup of Tables B-1 to B-4 [DOC]: three MMOS at yaw 0 / 120 / 240 deg in the body X-Y
//! plane, 8.5 deg FOV radius, orbital rate 0.067 deg/s (the radius follows from it:
//! ~251 km altitude; the Earth never enters the fields at this attitude), Sun and Moon fixed
//! at +-(0, 0.906, 0.423), attitude roll -90 / pitch -90 / yaw 0 relative to the
//! orbital-plane frame (wings level, heads up, +X along the velocity) held in a +-5 deg
//! deadband at 0.012 / 0.008 / 0.170 deg/s, star search every 0.5 min (180 points per
//! orbit), delayed sightings planned in 1-min steps up to 10 min with the rates held
//! (`nav::iru::plan_sightings`). The limit-cycle phases are not given: each draw takes
//! them uniform, and the spread of the percentage over draws is the statistical error of
//! one 180-point run, which is what each of the seed's figures is.
//!
//! **Heading bias** [RECON]. With the limit cycle centred on Table B-4's attitude the
//! study reproduces two of the five figures (B-3, B-4) and misses three by 4-6 sigma of one
//! run. All five are reproduced when the vehicle's mean heading sits some 7-10 deg off the
//! velocity, nose towards the orbit normal, a condition the seed does not state (at pitch
//! -90 deg roll and yaw turn about the same local vertical, so a roll of -82 deg, a yaw of
//! -8 deg, or roll and yaw limit cycles riding opposite edges of their deadbands are all
//! this bias). [`fit_heading_bias`] estimates it from what the seed gives: the five
//! figures (chi-square) and its narrative of one galactic run ([`NarrativeFacts`]: inhibits
//! of at most 3 min in the forward sensor's Sun window at 7-22 min; no alignment without
//! an inhibit from 25 to 35 min, where the forward sensor finds nothing, and inhibits of
//! 1-2 min; the worst delay, about 6 min, near 62 min). Why it is a property of the seed's
//! runs rather than a fit of noise: no other parameter is needed (among 3,000 random
//! orientations of the sensor triad, `diag_appendix_b_random_triad_orientations`, every
//! good fit of the five figures is this family: sensors some 80, 40 and 160 deg from the
//! orbit normal instead of 90, 30 and 150), fitting the FOV radius beside it returns the
//! seed's 8.5 deg, the centred limit cycle never gives the 25-35 min gap of the narrative,
//! and Fig. B-7's area scaling holds at the bias and not centred ([`FovScaling`]). What
//! does not come out: B-6, whose caption is lost, should by the figures' order be at
//! 59.5 % or more, and the ecliptic orbit gives about 49 % (55 % at the printed 33 deg);
//! Fig. B-7's "average delay grows faster than the inverse square" gives 2.7 against 2.9.

use crate::constants::MU_EARTH;
use crate::io::StarTrackerMount;
use crate::nav::iru::frames::{r1, r2, r3};
use crate::nav::iru::{SelectionConfig, SkyState, mmos_mount};
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};

mod fit;
mod narrative;
mod orbit_run;
mod report;
mod stats;

pub use fit::{BiasFit, BiasPoint, fit_heading_bias};
pub use narrative::{FovScaling, NarrativeCheck, NarrativeFacts, fig_b7, galactic_narrative};
pub use orbit_run::{OrbitRun, Outcome, draw_phases, fly_orbit, orbit_runs};
pub use report::{StudyConfig, StudyReport, run_study};
pub use stats::{
    CHI2_95_4DOF, CHI2_95_5DOF, OrbitStats, SEED_ORBITS, Survey, chi_square, chi2_survival_even,
    orbit_stats, seed_orbit_stats, seed_z_scores, survey,
};

/// Orbital central-angle rate u-dot, deg/s (App. B [DOC]).
pub const ORBIT_RATE_DEG_S: f64 = 0.067;
/// Interval of the star search along the orbit, s (App. B [DOC]: 0.5 min).
pub const SAMPLE_INTERVAL_S: f64 = 30.0;
/// Time points per orbit (App. B [DOC]).
pub const POINTS_PER_ORBIT: usize = 180;
/// Table B-3 Sun unit vector (the Moon is its opposite) [DOC].
pub const SUN_TABLE_B3: [f64; 3] = [0.0, 0.906, 0.423];
/// Table B-4 nominal attitude (roll, pitch, yaw) relative to the orbital-plane frame, deg.
pub const NOMINAL_ATTITUDE_DEG: [f64; 3] = [-90.0, -90.0, 0.0];
/// Table B-4 limit-cycle angular velocities (roll, pitch, yaw), deg/s [DOC].
pub const LIMIT_CYCLE_RATES_DEG_S: [f64; 3] = [0.012, 0.008, 0.170];
/// Attitude-hold deadband half-width, deg [DOC].
pub const DEADBAND_DEG: f64 = 5.0;
/// Table B-1 sensor yaw angles eta, deg [DOC].
pub const SENSOR_YAW_DEG: [f64; 3] = [0.0, 120.0, 240.0];
/// The heading bias that `rvd study iru-alignment` estimates with its defaults (100 draws,
/// seed 2029, the five figures and the narrative), deg [RECON]; the tests check that the
/// estimate still lands on it.
pub const ESTIMATED_HEADING_BIAS_DEG: f64 = 7.6;
/// FOV radius of Fig. B-7's reduced field, deg [DOC].
pub const FIG_B7_FOV_DEG: f64 = 5.0;

/// One orbit of Table B-2 and the seed's immediate-alignment percentage for it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Orbit {
    /// Figure of App. B that shows it.
    pub figure: &'static str,
    /// Name.
    pub name: &'static str,
    /// Longitude of the ascending node, deg.
    pub node_deg: f64,
    /// Inclination, deg.
    pub incl_deg: f64,
    /// The seed's immediate-alignment percentage (B-6's caption is lost).
    pub seed_pct: Option<f64>,
}

/// Table B-2 with the figures' percentages [DOC]. The ecliptic orbit is printed with
/// i = 33 deg; it is flown at 23 deg, the obliquity [FIXED-OCR: digest 7.2]. Its figure's
/// caption is lost (by the figures' order its percentage is at least 59.5).
pub const ORBITS: [Orbit; 6] = [
    Orbit {
        figure: "B-1",
        name: "galactic",
        node_deg: 281.0,
        incl_deg: 62.0,
        seed_pct: Some(33.2),
    },
    Orbit {
        figure: "B-2",
        name: "perpendicular to ecliptic",
        node_deg: 180.0,
        incl_deg: 67.0,
        seed_pct: Some(42.2),
    },
    Orbit {
        figure: "B-3",
        name: "perpendicular to galactic",
        node_deg: 101.0,
        incl_deg: 28.0,
        seed_pct: Some(49.4),
    },
    Orbit {
        figure: "B-4",
        name: "equatorial",
        node_deg: 0.0,
        incl_deg: 0.0,
        seed_pct: Some(52.7),
    },
    Orbit {
        figure: "B-5",
        name: "perpendicular to equatorial",
        node_deg: 0.0,
        incl_deg: 90.0,
        seed_pct: Some(59.5),
    },
    Orbit {
        figure: "B-6",
        name: "ecliptic (i = 23 deg)",
        node_deg: 0.0,
        incl_deg: 23.0,
        seed_pct: None,
    },
];

/// The ecliptic orbit as Table B-2 prints it (i = 33 deg), for comparison with the flown
/// 23 deg.
pub const ECLIPTIC_AS_PRINTED: Orbit = Orbit {
    figure: "B-6",
    name: "ecliptic as printed (i = 33 deg)",
    node_deg: 0.0,
    incl_deg: 33.0,
    seed_pct: None,
};

/// What is flown: the selection thresholds, the sensor layout, the attitude and its limit
/// cycle, and the heading bias (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Setup {
    /// Star-selection thresholds (FOV radius, exclusions, star-pair bounds, delay search).
    pub selection: SelectionConfig,
    /// Sensor yaw angles eta, deg (Table B-1).
    pub sensor_yaw_deg: [f64; 3],
    /// Nominal (roll, pitch, yaw) relative to the orbital-plane frame, deg (Table B-4).
    pub nominal_deg: [f64; 3],
    /// Limit-cycle rates (roll, pitch, yaw), deg/s (Table B-4).
    pub limit_cycle_rates_deg_s: [f64; 3],
    /// Deadband half-width, deg.
    pub deadband_deg: f64,
    /// Mean heading of the vehicle from the velocity, deg, positive with the nose towards
    /// the orbit normal (flown as a yaw of minus this), [RECON] (module docs).
    pub heading_bias_deg: f64,
}

impl Default for Setup {
    /// Tables B-1 to B-4 as printed, the limit cycle centred on the nominal attitude.
    fn default() -> Self {
        Self {
            selection: SelectionConfig::default(),
            sensor_yaw_deg: SENSOR_YAW_DEG,
            nominal_deg: NOMINAL_ATTITUDE_DEG,
            limit_cycle_rates_deg_s: LIMIT_CYCLE_RATES_DEG_S,
            deadband_deg: DEADBAND_DEG,
            heading_bias_deg: 0.0,
        }
    }
}

impl Setup {
    /// The same setup with another heading bias.
    #[must_use]
    pub fn with_heading_bias(mut self, deg: f64) -> Self {
        self.heading_bias_deg = deg;
        self
    }

    /// The same setup with another FOV radius.
    #[must_use]
    pub fn with_fov(mut self, deg: f64) -> Self {
        self.selection.fov_radius_rad = deg.to_radians();
        self
    }

    /// The three MMOS mounts of Table B-1.
    #[must_use]
    pub fn mounts(&self) -> Vec<StarTrackerMount> {
        self.sensor_yaw_deg
            .iter()
            .map(|e| mmos_mount(0.0, 0.0, e.to_radians()))
            .collect()
    }

    /// One axis of the limit cycle at `t_s`: a triangle wave in +-deadband at the axis
    /// rate, `phase` in [0, 1) of its period; (offset deg, rate deg/s).
    #[must_use]
    pub fn limit_cycle(&self, axis: usize, t_s: f64, phase: f64) -> (f64, f64) {
        let (a, rate) = (self.deadband_deg, self.limit_cycle_rates_deg_s[axis]);
        if a <= 0.0 || rate <= 0.0 {
            return (0.0, 0.0);
        }
        let x = (t_s * rate / (4.0 * a) + phase).rem_euclid(1.0);
        if x < 0.5 {
            (-a + 4.0 * a * x, rate)
        } else {
            (3.0 * a - 4.0 * a * x, -rate)
        }
    }
}

/// The circular orbit of one [`Orbit`] and the fixed Sun and Moon.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrbitGeometry {
    node_rad: f64,
    incl_rad: f64,
    radius_m: f64,
    sun: Vector3<f64>,
}

impl OrbitGeometry {
    /// The orbit with u = 0 (the ascending node) at t = 0 and the radius of the 0.067 deg/s
    /// rate.
    #[must_use]
    pub fn new(orbit: &Orbit) -> Self {
        let n = ORBIT_RATE_DEG_S.to_radians();
        Self {
            node_rad: orbit.node_deg.to_radians(),
            incl_rad: orbit.incl_deg.to_radians(),
            radius_m: (MU_EARTH / (n * n)).cbrt(),
            sun: Vector3::from(SUN_TABLE_B3).normalize(),
        }
    }

    /// I2O: inertial to orbital-plane frame, `R3(u) R1(i) R3(node)` (9.6.2.1 [DOC]; X along
    /// the position, Z along the orbit normal).
    #[must_use]
    pub fn i2o(&self, t_s: f64) -> Matrix3<f64> {
        r3((ORBIT_RATE_DEG_S * t_s).to_radians()) * r1(self.incl_rad) * r3(self.node_rad)
    }

    /// Where the vehicle, the Sun and the Moon are at `t_s`.
    #[must_use]
    pub fn sky(&self, t_s: f64) -> SkyState {
        SkyState {
            r_eci_m: self.i2o(t_s).transpose() * Vector3::x() * self.radius_m,
            sun_eci: self.sun,
            moon_eci: -self.sun,
        }
    }

    /// Inertial-to-body attitude with (roll, pitch, yaw) in deg relative to the
    /// orbital-plane frame: `O2B I2O`, `O2B = R3(yaw) R2(pitch) R1(roll)` (9.6.2.1 [DOC]).
    #[must_use]
    pub fn attitude(&self, t_s: f64, angles_deg: [f64; 3]) -> UnitQuaternion<f64> {
        let [roll, pitch, yaw] = angles_deg.map(f64::to_radians);
        let o2b = r3(yaw) * r2(pitch) * r1(roll);
        UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(o2b * self.i2o(t_s)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limit_cycle_is_a_triangle_inside_the_deadband() {
        let s = Setup::default();
        let period = 4.0 * DEADBAND_DEG / LIMIT_CYCLE_RATES_DEG_S[2];
        let (a, ra) = s.limit_cycle(2, 0.0, 0.0);
        assert!((a + 5.0).abs() < 1e-12 && ra > 0.0);
        let (b, rb) = s.limit_cycle(2, 0.5 * period, 0.0);
        assert!((b - 5.0).abs() < 1e-9 && rb < 0.0, "{b} {rb}");
        for k in 0..1000 {
            let (x, _) = s.limit_cycle(0, 7.3 * f64::from(k), 0.37);
            assert!(x.abs() <= 5.0 + 1e-12);
        }
    }

    #[test]
    fn nominal_attitude_points_x_along_the_velocity_and_z_to_nadir() {
        let geo = OrbitGeometry::new(&ORBITS[0]);
        let t = 1234.0;
        let q = geo.attitude(t, NOMINAL_ATTITUDE_DEG);
        let body_to_eci = q.inverse();
        let o2i = geo.i2o(t).transpose();
        let (r, v, h) = (o2i.column(0), o2i.column(1), o2i.column(2));
        assert!((body_to_eci * Vector3::x() - v).norm() < 1e-12);
        assert!((body_to_eci * Vector3::z() + r).norm() < 1e-12);
        assert!((body_to_eci * Vector3::y() + h).norm() < 1e-12);
        // the heading bias turns the nose towards +h about the local vertical
        let qb = geo.attitude(t, [-90.0, -90.0, -9.0]);
        let x = qb.inverse() * Vector3::x();
        assert!((x.dot(&h) - 9f64.to_radians().sin()).abs() < 1e-12);
        assert!(x.dot(&r).abs() < 1e-12);
    }
}

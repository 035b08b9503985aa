//! `[rendezvous]` as written (serde): the orbiter's rendezvous sequence from insertion to
//! station keeping. Checked in `crate::load` (module `rendezvous`); the format is
//! documented in `missions/README.md`, section "Rendezvous".

use super::flight_plan::JetGroupName;
use schemars::JsonSchema;
use serde::Deserialize;
use vehicles::located::Located;
use vehicles::units::{Angle, AngularRate, Length, Quantity, Speed, Time};

/// `track_wing`: where the radar pointing puts body +y (the wing), as far as the boresight
/// allows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum TrackWingName {
    /// On the negative orbit normal.
    MinusOrbitNormal,
    /// On the positive orbit normal (the approach rolled 180 deg about the line of sight).
    PlusOrbitNormal,
}

/// 9.8.1.2 braking scheme s_LAM.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum BrakingModeName {
    /// s_LAM = 0: line-of-sight-control braking.
    LosControl,
    /// s_LAM = 1: Lambert braking.
    Lambert,
}

/// A hold of one phase until relative navigation has converged.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct HoldSpec {
    /// The phase held (e.g. "TPI").
    pub phase: Located<String>,
    /// Converged: the relative filter's 1-sigma relative position (RSS) at most this.
    pub position_sigma: Located<Quantity<Length>>,
    /// Longest hold, then the phase goes on (event "hold_timeout").
    pub timeout: Located<Quantity<Time>>,
}

/// `[rendezvous]`.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RendezvousSection {
    /// The target vehicle's name.
    pub target: Located<String>,
    /// Phases in flight order; each must be a phase the sequencer knows, in its order
    /// (insertion, NC1, NC2, NCC, NSR, TPI, MC1, MC2, braking, station_keeping). The
    /// midcourses follow `midcourses`.
    pub phases: Located<Vec<Located<String>>>,
    /// t_i of NC1: the time of the first maneuver (required with the targeting phases).
    pub nc1: Option<Located<Quantity<Time>>>,
    /// t_TPI: the planned TPI time (the elevation search starts there; required with the
    /// targeting phases).
    pub tpi: Option<Located<Quantity<Time>>>,
    /// dh_NCC: height below the target at NCC.
    pub dh_ncc: Option<Located<Quantity<Length>>>,
    /// dh_TPI: coelliptic height at NSR and TPI.
    pub dh_tpi: Option<Located<Quantity<Length>>>,
    /// n_r NC1 -> NC2, revolutions.
    pub revolutions_nc1_nc2: Option<Located<f64>>,
    /// n_r NC2 -> NCC, revolutions.
    pub revolutions_nc2_ncc: Option<Located<f64>>,
    /// NCC -> NSR time.
    pub ncc_to_nsr: Option<Located<Quantity<Time>>>,
    /// e_L: the TPI elevation angle.
    pub elevation_angle: Option<Located<Quantity<Angle>>>,
    /// theta: the TPI -> intercept transfer angle.
    pub transfer_angle: Option<Located<Quantity<Angle>>>,
    /// Midcourse times as fractions of the TPI transfer (0 < f < 1, increasing).
    pub midcourses: Option<Located<Vec<Located<f64>>>>,
    /// Re-solve each maneuver this long before its ignition (before the OMPS alignment).
    pub lead: Located<Quantity<Time>>,
    /// Maneuvers of at least this |dv| on OMPS, smaller on ACPS.
    pub omps_above: Located<Quantity<Speed>>,
    /// OMPS engines.
    pub engines: Located<Vec<Located<String>>>,
    /// OMPS alignment time before ignition.
    pub align: Located<Quantity<Time>>,
    /// Jet group (attitude and ACPS translation).
    pub jets: Option<Located<JetGroupName>>,
    /// Holds on relative-navigation convergence.
    #[serde(default)]
    pub hold: Vec<HoldSpec>,
    /// Braking scheme (default los_control).
    pub braking: Option<Located<BrakingModeName>>,
    /// Braking starts this long after the last midcourse.
    pub braking_delay: Option<Located<Quantity<Time>>>,
    /// Station-keeping hold range on the approach axis (-V-bar).
    pub hold_range: Option<Located<Quantity<Length>>>,
    /// Half-angle gamma of the station-keeping zone's cone about the approach axis (the
    /// 9.8.1.2 termination test; default 10 deg).
    pub zone_cone: Option<Located<Quantity<Angle>>>,
    /// How long to keep station before the sequence ends (hand-off to docking).
    pub station_keeping: Located<Quantity<Time>>,
    /// Proximity flight-software cycle.
    pub proximity_cycle: Option<Located<Quantity<Time>>>,
    /// Point the rendezvous radar at the target between maneuvers whenever the estimated
    /// range is below this (absent: the orbiter drifts free between maneuvers).
    pub track_range: Option<Located<Quantity<Length>>>,
    /// While pointing, re-point when the line of sight has moved this far from the
    /// boresight (default 5 deg).
    pub track_retarget: Option<Located<Quantity<Angle>>>,
    /// Slew rate of the radar pointing's re-pointing (default: the jet group's
    /// `maneuver_rate`).
    pub track_rate: Option<Located<Quantity<AngularRate>>>,
    /// Jet group of the radar pointing (default: `jets`).
    pub track_jets: Option<Located<JetGroupName>>,
    /// Side of the orbit plane the body +y axis (the wing) faces while pointing (default
    /// `minus_orbit_normal`): the roll of the approach about the line of sight.
    pub track_wing: Option<Located<TrackWingName>>,
    /// The automatic docking phase (required when "docking" is a phase).
    pub docking: Option<Located<DockingSpec>>,
    /// The docked stack's flight (phase "docked").
    pub docked: Option<Located<DockedSpec>>,
}

/// `[rendezvous.docked]`: the stack flies on after the hard dock.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct DockedSpec {
    /// How long the stack flies after the hard dock (then the run ends).
    pub duration: Located<Quantity<Time>>,
    /// "lvlh" (default): the attitude at the hard dock held in LVLH; "inertial": in ECI.
    pub attitude_hold: Option<Located<DockedHoldName>>,
}

/// Stack attitude holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum DockedHoldName {
    /// Fixed in LVLH.
    Lvlh,
    /// Fixed in ECI.
    Inertial,
}

/// `[rendezvous.docking]`: the automatic docking phase (9.10.1 docking navigation, 9.10.2
/// docking control law). Omitted values are the seed's (part3 section 7).
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct DockingSpec {
    /// Control cycle: one docking-sensor frame and one law update per cycle.
    pub cycle: Located<Quantity<Time>>,
    /// Overall timeout of the phase (event "docking_timeout").
    pub timeout: Located<Quantity<Time>>,
    /// Station-keeping point, probe to port on the approach axis (seed 150 ft).
    pub standoff: Option<Located<Quantity<Length>>>,
    /// Phase 1 time limit to the station-keeping point (seed 300 s).
    pub phase1_timeout: Option<Located<Quantity<Time>>>,
    /// Station-keeping hold before Phase 2 (seed: "brief"; law default 30 s).
    pub station_hold: Option<Located<Quantity<Time>>>,
    /// Phase 2 rate-limiting zone, lower closing speed (seed 0.05 ft/s).
    pub closing_low: Option<Located<Quantity<Speed>>>,
    /// Upper closing speed (seed 0.1 ft/s).
    pub closing_high: Option<Located<Quantity<Speed>>>,
    /// Closing speed aimed at (seed 0.075 ft/s).
    pub closing_aim: Option<Located<Quantity<Speed>>>,
    /// Coast distance d before contact: the law's rate-limiting zone (seed 5 ft).
    pub coast_distance: Option<Located<Quantity<Length>>>,
    /// The flight software stops firing at this probe distance (default coast_distance).
    pub handover_distance: Option<Located<Quantity<Length>>>,
    /// Probe lateral deadband (seed 1 ft).
    pub probe_deadband: Option<Located<Quantity<Length>>>,
    /// Inner probe deadband (law default 0.1 ft).
    pub probe_inner_deadband: Option<Located<Quantity<Length>>>,
    /// Probe and c.g. lateral rate deadband (law default 0.05 ft/s).
    pub lateral_rate_deadband: Option<Located<Quantity<Speed>>>,
    /// Misalignment budget kept for the probe deadband (law default 1 ft).
    pub cg_deadband_reserve: Option<Located<Quantity<Length>>>,
    /// Relative-roll deadband in Phase 2 (seed 2 deg).
    pub roll_deadband: Option<Located<Quantity<Angle>>>,
    /// Docking-navigation rate differencing over this many cycles (f; default 5).
    pub rate_cycles: Option<Located<f64>>,
    /// Docking navigation: chi-square gate (6 degrees of freedom) within which one of the
    /// solutions of an ambiguous three-light frame must lie of the filter's prediction
    /// (default 22.46, the 0.999 quantile).
    pub ambiguity_gate: Option<Located<f64>>,
    /// Jet group of the law's firings (default primary).
    pub jets: Option<Located<JetGroupName>>,
    /// Fraction of the jet table's accelerations the law assumes, 0 < f <= 1 (default 1).
    pub authority_fraction: Option<Located<f64>>,
    /// Jet group of the rate hold during the coast (default vernier).
    pub coast_jets: Option<Located<JetGroupName>>,
    /// Rate deadband of that hold, every axis (default: the group's `[control]` one).
    pub coast_rate_deadband: Option<Located<Quantity<AngularRate>>>,
    /// The coast's rate hold ends when the contact predicted from the hand-over is this
    /// far ahead (probe distance at the estimated closing speed; default 0 m: at the
    /// predicted contact).
    pub coast_hold_margin: Option<Located<Quantity<Length>>>,
    /// Post-contact thrust: on-time of one translation pulse of the law's jets along the
    /// probe axis, fired while the probe head's contact indicator is on and the capture
    /// latches are open (at most one cycle; default 0 s: none).
    pub post_contact_pulse: Option<Located<Quantity<Time>>>,
    /// Time between post-contact pulses (default 2 s).
    pub post_contact_interval: Option<Located<Quantity<Time>>>,
}

//! The orbiter's rendezvous sequence (`[rendezvous]`), resolved to SI: the 9.8.1.1 targeting
//! profile (Table 2, Skylab), how each planned maneuver is flown, and the proximity phases
//! after TPI (9.8.1.2 braking, 9.9 station keeping).

use gnc::control::jet_select::JetGroup;
use gnc::proximity::{BrakingConfig, StationKeepingConfig};
use gnc::rendezvous::SkylabProfile;
use sim::time::SimTime;

/// The fixed phase sequence the sequencer flies, in order (the names of the `phase_start`
/// and `phase_end` events and of `summary.json`'s `phases`).
pub const PHASES: [&str; 11] = [
    "insertion",
    "NC1",
    "NC2",
    "NCC",
    "NSR",
    "TPI",
    "MC1",
    "MC2",
    "braking",
    "station_keeping",
    "end",
];

/// A trigger holding a phase: what must hold before its maneuver is flown.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NavHold {
    /// The phase held (one of [`PHASES`]).
    pub phase: usize,
    /// Relative navigation converged: the filter's 1-sigma relative position (RSS) at most
    /// this, m.
    pub max_position_sigma_m: f64,
    /// Longest hold; then the phase goes on with an event "hold_timeout", s.
    pub timeout_s: f64,
}

/// `[rendezvous]`: the sequencer of the flight software from insertion to station keeping.
#[derive(Debug, Clone, PartialEq)]
pub struct RendezvousSettings {
    /// The target vehicle (index in `Mission::vehicles`).
    pub target: usize,
    /// The Table 2 profile's values the seed lacks (gnc::rendezvous::SkylabProfile).
    pub profile: SkylabProfile,
    /// t_i of NC1 (the crew's entry: the first maneuver's time), s.
    pub nc1_s: f64,
    /// Each maneuver is re-solved this long before its ignition (before the OMPS
    /// alignment), s.
    pub lead_s: f64,
    /// Maneuvers of at least this |dv| are flown on OMPS, smaller ones on ACPS, m/s.
    pub omps_min_dv_m_s: f64,
    /// OMPS engines (indices in the orbiter's engine list).
    pub engines: Vec<usize>,
    /// OMPS alignment: maneuver to the burn attitude this long before ignition.
    pub align: SimTime,
    /// Jets of the attitude and ACPS translation commands.
    pub jets: JetGroup,
    /// Holds on relative-navigation convergence.
    pub holds: Vec<NavHold>,
    /// The phases flown, as indices in [`PHASES`], in order.
    pub phases: Vec<usize>,
    /// 9.8.1.2 braking (gnc::proximity::BrakingConfig).
    pub braking: BrakingConfig,
    /// Braking starts this long after the last midcourse completes (or at once), s.
    pub braking_start_delay_s: f64,
    /// 9.9 station keeping (gnc::proximity::StationKeepingConfig).
    pub station_keeping: StationKeepingConfig,
    /// How long station keeping runs before the phase sequence ends (the hand-off to
    /// docking), s.
    pub station_keeping_s: f64,
    /// Proximity flight-software cycle (braking and station keeping), s.
    pub proximity_cycle_s: f64,
    /// Radar pointing between maneuvers: below this estimated range the orbiter holds the
    /// radar boresight on the estimated line of sight (LVLH hold), m; `None`: free drift.
    pub track_range_m: Option<f64>,
    /// Re-point when the estimated line of sight is this far off the boresight, rad.
    pub track_retarget_rad: f64,
    /// Jets of the radar pointing.
    pub track_jets: JetGroup,
}

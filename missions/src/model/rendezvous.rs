//! The orbiter's rendezvous sequence (`[rendezvous]`), resolved to SI: the 9.8.1.1 targeting
//! profile (Table 2, Skylab), how each planned maneuver is flown, and the proximity phases
//! after TPI (9.8.1.2 braking, 9.9 station keeping) and the automatic docking phase (9.10.1
//! docking navigation, 9.10.2 docking control law).

use gnc::control::jet_select::JetGroup;
use gnc::docking_control::{DockingControlConfig, PortFrame};
use gnc::proximity::{BrakingConfig, StationKeepingConfig};
use gnc::rendezvous::SkylabProfile;
use sim::time::SimTime;

/// The fixed phase sequence the sequencer flies, in order (the names of the `phase_start`
/// and `phase_end` events and of `summary.json`'s `phases`).
pub const PHASES: [&str; 13] = [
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
    "docking",
    "docked",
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
    /// Slew rate of the re-pointing, rad/s; `None`: the jet group's maneuver rate.
    pub track_rate_rad_s: Option<f64>,
    /// Jets of the radar pointing.
    pub track_jets: JetGroup,
    /// The radar pointing puts body +y on the positive orbit normal (`track_wing =
    /// "plus_orbit_normal"`) instead of the negative one.
    pub track_wing_plus_normal: bool,
    /// The automatic docking phase (`[rendezvous.docking]`), when "docking" is a phase.
    pub docking: Option<DockingSettings>,
    /// The docked stack's flight (`[rendezvous.docked]`), when "docked" is a phase.
    pub docked: Option<DockedSettings>,
}

/// `[rendezvous.docked]`: after the hard dock the stack flies on as one vehicle (issue 6;
/// MSC-04217 9.10: the docked configuration) with merged mass properties, its attitude held
/// by the orbiter's DAP (primary jets, the stack's mass properties), for `duration_s`; then
/// the run ends.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DockedSettings {
    /// How long the stack flies after the hard dock, s.
    pub duration_s: f64,
    /// The attitude the DAP holds from the hard dock on.
    pub hold: DockedHold,
}

/// The stack's attitude hold.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DockedHold {
    /// The attitude at the hard dock, fixed in its LVLH frame (the target's attitude mode
    /// of the approach).
    Lvlh,
    /// The attitude at the hard dock, fixed in ECI.
    Inertial,
}

/// `[rendezvous.docking]`: the automatic docking phase (9.10.1 navigation, 9.10.2 control
/// law, part3 sections 6 and 7), SI. The law's configuration is the seed's
/// (`gnc::docking_control::DockingControlConfig::seed`) with the values below replacing its
/// fields.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DockingSettings {
    /// Control cycle: one docking-sensor frame, one navigation solution and one law update
    /// per cycle (the longest a firing lasts), s.
    pub cycle_s: f64,
    /// Station-keeping point on the approach axis, probe to port (seed 150 ft, 7.1), m.
    pub standoff_m: f64,
    /// Phase 1 must reach the station-keeping point within this (seed 300 s, 7.7), s;
    /// exceeding it is an event and a summary flag, not an abort.
    pub phase1_timeout_s: f64,
    /// Station-keeping hold before Phase 2 (seed: "brief", 7.1 (c)), s.
    pub station_hold_s: f64,
    /// Phase 2 rate-limiting zone: lower and upper closing speed and the aim (seed 0.05,
    /// 0.1, 0.075 ft/s, 7.8), m/s.
    pub closing_low_mps: f64,
    /// Upper closing speed of the zone, m/s.
    pub closing_high_mps: f64,
    /// Closing speed aimed at in the zone, m/s.
    pub closing_aim_mps: f64,
    /// Coast distance d: the law's rate-limiting zone over the last d before contact (seed
    /// 5 ft, 7.8), m.
    pub coast_distance_m: f64,
    /// Hand-over distance: the flight software stops firing when the estimated probe
    /// distance reaches this (at most `coast_distance`; the contact segment takes over by
    /// geometry), m.
    pub handover_distance_m: f64,
    /// The coast rate hold ends with the predicted contact this far ahead, m.
    pub coast_hold_margin_m: f64,
    /// Post-contact thrust pulse along the probe axis while the head is in contact and not
    /// captured (0: none), s.
    pub post_contact_pulse_s: f64,
    /// Time between post-contact pulses, s.
    pub post_contact_interval_s: f64,
    /// Phase 2 probe lateral deadband (seed 1 ft, 7.8), m.
    pub probe_deadband_m: f64,
    /// Inner (hysteresis) probe deadband, m.
    pub probe_inner_deadband_m: f64,
    /// Probe and c.g. lateral rate deadband, m/s.
    pub lateral_rate_deadband_mps: f64,
    /// Part of the misalignment budget kept for the probe deadband in the c.g. deadband
    /// (`gnc::docking_control::phase2::Phase2Config::cg_deadband_reserve_m`), m.
    pub cg_deadband_reserve_m: f64,
    /// Phase 2 relative-roll deadband (seed 2 deg, 7.8), rad.
    pub roll_deadband_rad: f64,
    /// Docking navigation: cycles spanned by the rate differencing f (9.10.1, 6.5 step 8).
    pub rate_cycles: usize,
    /// Docking navigation: the three-light ambiguity gate (chi-square, 6 degrees of
    /// freedom; gnc `DockingNavConfig::ambiguity_gate`).
    pub ambiguity_gate: f64,
    /// The phase ends (event "docking_timeout") if contact is not handed over by then, s.
    pub timeout_s: f64,
    /// Jet group of the law's firings.
    pub jets: JetGroup,
    /// Fraction of the jet table's accelerations the law is told it has (0 < f <= 1): a
    /// margin for the braking it plans on the time-optimal curve (the jets' cross-coupling
    /// and the sampled firing logic deliver less than the table).
    pub authority_fraction: f64,
    /// Jet group of the coast DAP's rate hold over the last `coast_distance`.
    pub coast_jets: JetGroup,
    /// Rate deadband of that hold on every axis, rad/s; `None`: the group's `[control]` one.
    pub coast_rate_deadband_rad_s: Option<f64>,
}

impl DockingSettings {
    /// The 9.10.2 law's configuration for the chaser port `port`: the seed's
    /// ([`DockingControlConfig::seed`]) with this table's values in place of its fields.
    #[must_use]
    pub fn law_config(&self, port: PortFrame) -> DockingControlConfig {
        let mut c = DockingControlConfig::seed(port);
        c.phase1.standoff_m = self.standoff_m;
        c.station_hold_s = self.station_hold_s;
        let p2 = &mut c.phase2;
        p2.rate_low_mps = self.closing_low_mps;
        p2.rate_high_mps = self.closing_high_mps;
        p2.rate_aim_mps = self.closing_aim_mps;
        p2.coast_distance_m = self.coast_distance_m;
        p2.probe.deadband_m = self.probe_deadband_m;
        p2.probe.inner_deadband_m = self.probe_inner_deadband_m;
        p2.probe.rate_deadband_mps = self.lateral_rate_deadband_mps;
        p2.cg_rate_deadband_mps = self.lateral_rate_deadband_mps;
        p2.cg_deadband_reserve_m = self.cg_deadband_reserve_m;
        p2.roll.deadband_rad = self.roll_deadband_rad;
        c
    }
}

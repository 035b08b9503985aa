//! 9.8.1.2 Rendezvous (Terminal Phase) Braking (Submittal 41, P. Kachmar, MIT No. 15, 23 Nov
//! 1971; part3 digest section 2).
//!
//! Brings the chaser from the end of the rendezvous targeting sequence (last midcourse,
//! "three to five miles", closing) into the station-keeping zone. Three parts, run every
//! cycle by [`BrakingSequencer`]:
//!
//! * [`state_update`]: the Relative State Parameter Updating Routine (raw-data mode,
//!   s_nav = raw): two sensor reads delta_t_m apart -> range, range rate, LOS, inertial LOS
//!   rate, and the primary state rebuilt from the target state. The filtered path
//!   (s_nav = filter) is [`crate::proximity::RelativeParameters::from_lvlh`] on the 9.8.2
//!   navigated states.
//! * [`targeting`]: the Terminal Phase Targeting Routine: LOS-rate nulling (s_LAM = 0),
//!   range-rate corrections along the LOS, Lambert braking (s_LAM = 1), and the terminal
//!   stop / zone positioning.
//! * [`sequencing`]: the Terminal Phase Braking Sequencing Program: gate bookkeeping, the
//!   k2/k4 cadences, ignition delays, the termination test.
//!
//! Every flow diagram of the submittal is lost (Figs 1, 4-6); the logic is the digest's
//! reconstruction, and each \[RECON] choice is stated where it is made. All thresholds are
//! fields of [`BrakingConfig`], with their source.

pub mod sequencing;
pub mod state_update;
pub mod targeting;

pub use sequencing::{BrakingOutput, BrakingPhase, BrakingSequencer};
pub use state_update::{LosRead, TargetState, raw_relative_parameters};

use super::gates::GateSchedule;
use super::zone::StationKeepingZone;
use crate::constants::{FT, MU_EARTH};
use crate::error::GncError;

const LAW: &str = "braking";

/// Targeting scheme s_LAM (9.8.1.2 inputs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BrakingMode {
    /// s_LAM = 0: automatic line-of-sight-control braking.
    LosControl,
    /// s_LAM = 1: automatic Lambert braking.
    Lambert,
}

/// Sensor-processing method s_nav (9.8.1.2 inputs; coding \[ASSUMED]: 0 = raw, 1 = filter).
/// The sequencer takes [`crate::proximity::RelativeParameters`] either way; the switch tells
/// the executive which constructor to feed it ([`raw_relative_parameters`] or
/// `RelativeParameters::from_lvlh` on the 9.8.2 estimate).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NavSource {
    /// Raw two-read differencing (sec. 4.2).
    Raw,
    /// The 9.8.2 Relative State Updating filter.
    Filtered,
}

/// Braking configuration: the seed's constants and switches (digest 2.2 table, 2.7
/// checklist). Values the seed lacks are \[ASSUMED] defaults from the part3 digest 14
/// config sketch `[braking]`, unless stated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BrakingConfig {
    /// s_LAM. Default LOS control (sketch `s_LAM = 0`).
    pub mode: BrakingMode,
    /// s_nav. Default filtered (sketch `s_nav = 1`).
    pub nav_source: NavSource,
    /// Gate schedule rho_Bi, rho_dot_Bi, rho_dot_min,i. Default [`GateSchedule::apollo`].
    pub gates: GateSchedule,
    /// Station-keeping zone (termination test, rho_off). Default [`StationKeepingZone`].
    pub zone: StationKeepingZone,
    /// Gravitational parameter for the conic predictions and Lambert, m^3/s^2. Default
    /// [`MU_EARTH`].
    pub mu_m3_s2: f64,
    /// Delta_t_m: basic sequencing cycle, s. Default 2 s (sketch `cycle_dt_s`). The
    /// sequencer counts calls for the k2/k4 cadences; this value bounds the delays below.
    pub cycle_s: f64,
    /// delta_t_m: time between the two sensor reads of the raw-data mode, s. Default 1 s
    /// \[ASSUMED; not in the sketch].
    pub read_interval_s: f64,
    /// k1: the gate search (Lambert mode) starts at (1 + k1) rho_Bi. Default 0.10.
    pub k1_gate_search: f64,
    /// k2: LOS check every k2 cycles. Default 2 (seed: "typically every two cycles").
    pub k2_los_cycles: u32,
    /// k3: closing rate added to the minimum when the closing rate is raised, m/s. Default
    /// 1 ft/s.
    pub k3_closing_margin_mps: f64,
    /// k4: range-rate check every k4 cycles. Default 1.
    pub k4_range_rate_cycles: u32,
    /// delta_t_B: delay from the decision to the ignition of a range-rate correction, s
    /// (attitude maneuver to bring the engines to bear). Default 30 s.
    pub ignition_delay_s: f64,
    /// Delta-v_LIM: corrections below this are skipped, m/s. Default 0.1 ft/s.
    pub dv_min_mps: f64,
    /// omega_L: inertial LOS-rate limit above which a LOS correction is made, rad/s. Default 1e-4 rad/s (seed "typically 0.1 m/sec", read as 0.1
    /// mrad/s; digest 2.2 \[AMBIGUOUS]).
    pub los_rate_limit_rad_s: f64,
    /// Inertial LOS rate a LOS correction leaves, rad/s (must not exceed the limit). The
    /// digest reads the seed's "drive the LOS rate to some level" as omega_L itself; that
    /// leaves the rate on the threshold and, with the natural drift of the LOS, repeats a
    /// correction at every k2 check. Default 0: the LOS rate is nulled (Apollo TPF
    /// practice), \[RECON].
    pub los_rate_target_rad_s: f64,
    /// Settling time after an ignition before the next decision (the burn itself, RCS
    /// transients, navigation settling), s \[ASSUMED: 2 cycles]. The executive can hold
    /// decisions longer with the `maneuver_active` flag of [`BrakingSequencer::cycle`].
    pub burn_settle_s: f64,
    /// Transfer time of a zone-positioning CW transfer, s \[ASSUMED]. Must avoid the CW
    /// singular times (T/P = 1, 1.4067, 2, ...).
    pub positioning_time_s: f64,
    /// Acceleration of the braking jets, m/s^2 \[RECON]: the seed's gate test treats the
    /// braking burn as an impulse at t + delta_t_B. A heavy vehicle on RCS brakes for tens of
    /// seconds and flies hundreds of metres meanwhile (past the next gate, or past the hold
    /// range); with a positive value a gate burn (LOS mode) and the terminal stop start early
    /// by the distance flown during the burn, so that they end at the gate / the hold range.
    /// Default 0: impulsive (the seed). The executive sets it from its jet table and mass
    /// estimate ([`super::BrakingSequencer::set_braking_accel`]).
    pub braking_accel_mps2: f64,
}

impl Default for BrakingConfig {
    fn default() -> Self {
        Self {
            mode: BrakingMode::LosControl,
            nav_source: NavSource::Filtered,
            gates: GateSchedule::apollo(),
            zone: StationKeepingZone::default(),
            mu_m3_s2: MU_EARTH,
            cycle_s: 2.0,
            read_interval_s: 1.0,
            k1_gate_search: 0.10,
            k2_los_cycles: 2,
            k3_closing_margin_mps: 1.0 * FT,
            k4_range_rate_cycles: 1,
            ignition_delay_s: 30.0,
            dv_min_mps: 0.1 * FT,
            los_rate_limit_rad_s: 1.0e-4,
            los_rate_target_rad_s: 0.0,
            burn_settle_s: 4.0,
            positioning_time_s: 1200.0,
            braking_accel_mps2: 0.0,
        }
    }
}

impl BrakingConfig {
    /// Validate every field (the gate schedule validates itself on construction).
    ///
    /// # Errors
    /// [`GncError::InvalidConfig`] naming the first bad field.
    pub fn validate(&self) -> Result<(), GncError> {
        let bad = |field, value: f64, reason| {
            Err(GncError::InvalidConfig {
                law: LAW,
                field,
                value,
                reason,
            })
        };
        self.zone.validate()?;
        let pos = [
            ("mu_m3_s2", self.mu_m3_s2),
            ("cycle_s", self.cycle_s),
            ("read_interval_s", self.read_interval_s),
            ("ignition_delay_s", self.ignition_delay_s),
            ("dv_min_mps", self.dv_min_mps),
            ("positioning_time_s", self.positioning_time_s),
        ];
        for (field, v) in pos {
            if !v.is_finite() || v <= 0.0 {
                return bad(field, v, "must be positive and finite");
            }
        }
        let non_neg = [
            ("k1_gate_search", self.k1_gate_search),
            ("k3_closing_margin_mps", self.k3_closing_margin_mps),
            ("los_rate_limit_rad_s", self.los_rate_limit_rad_s),
            ("burn_settle_s", self.burn_settle_s),
            ("braking_accel_mps2", self.braking_accel_mps2),
        ];
        for (field, v) in non_neg {
            if !v.is_finite() || v < 0.0 {
                return bad(field, v, "must be >= 0 and finite");
            }
        }
        if !self.los_rate_target_rad_s.is_finite()
            || self.los_rate_target_rad_s < 0.0
            || self.los_rate_target_rad_s > self.los_rate_limit_rad_s
        {
            return bad(
                "los_rate_target_rad_s",
                self.los_rate_target_rad_s,
                "must lie in [0, los_rate_limit_rad_s]",
            );
        }
        if self.k2_los_cycles == 0 {
            return bad("k2_los_cycles", 0.0, "must be >= 1");
        }
        if self.k4_range_rate_cycles == 0 {
            return bad("k4_range_rate_cycles", 0.0, "must be >= 1");
        }
        if self.read_interval_s > self.cycle_s {
            return bad(
                "read_interval_s",
                self.read_interval_s,
                "the two reads must fit in one cycle",
            );
        }
        if self.ignition_delay_s < self.cycle_s {
            return bad(
                "ignition_delay_s",
                self.ignition_delay_s,
                "must be at least one cycle (the command is issued before it is due)",
            );
        }
        let last = self.gates.gates()[self.gates.len() - 1];
        if last.range_m < self.zone.hold_range_m {
            return bad(
                "gates",
                last.range_m,
                "the last gate lies inside the station-keeping hold range",
            );
        }
        Ok(())
    }
}

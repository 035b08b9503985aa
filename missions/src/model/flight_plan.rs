//! The orbiter's closed-loop flight plan (`[[flight_plan]]`) and autopilot constants
//! (`[control]`), resolved to SI.

use gnc::control::coast_dap::CoastDapConfig;
use gnc::control::jet_select::JetGroup;
use nalgebra::{UnitQuaternion, Vector3};
use sim::time::SimTime;

/// Reference frame of a commanded attitude.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlanFrame {
    /// The orbiter's LVLH frame (held attitude rotates at the orbital rate).
    Lvlh,
    /// Inertial.
    Eci,
}

/// How a burn is propelled.
#[derive(Debug, Clone, PartialEq)]
pub enum Propulsion {
    /// OMPS engines (indices into the orbiter's engines), gimballed TVC.
    Omps {
        /// Engines.
        engines: Vec<usize>,
        /// The maneuver to the burn attitude starts this long before ignition.
        align: SimTime,
    },
    /// ACPS translation jets with attitude hold.
    Acps,
}

/// What a burn must achieve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BurnTarget {
    /// External delta-v in the orbiter's LVLH at ignition (x radial, y along-track, z normal),
    /// m/s (9.7.3 Delta-V mode).
    DeltaVLvlh(Vector3<f64>),
    /// A delta-v fixed in ECI, m/s (the rendezvous targeting program's impulsive dv at its
    /// time of ignition, 9.8.1.1; flown by the sequencer of `[rendezvous]`).
    DeltaVEci(Vector3<f64>),
    /// Lambert aim point (9.7.3 real-time required-velocity mode).
    Lambert {
        /// Index of the target vehicle whose predicted LVLH frame holds the aim point.
        vehicle: usize,
        /// Aim point in the target's LVLH at arrival, m.
        offset_lvlh_m: Vector3<f64>,
        /// Time of flight from ignition, s.
        transfer_time_s: f64,
    },
}

/// One flight-plan command.
#[derive(Debug, Clone, PartialEq)]
pub enum FlightCommand {
    /// Hold an attitude: `None` holds the navigated attitude at the command time.
    AttitudeHold {
        /// Frame.
        frame: PlanFrame,
        /// Body attitude in the frame (`v_body = q * v_frame`).
        attitude: Option<UnitQuaternion<f64>>,
        /// Jet group.
        jets: JetGroup,
    },
    /// Eigenaxis maneuver to an attitude, then hold it.
    AttitudeManeuver {
        /// Frame.
        frame: PlanFrame,
        /// Body attitude in the frame.
        attitude: UnitQuaternion<f64>,
        /// Jet group.
        jets: JetGroup,
    },
    /// A guided burn.
    Burn {
        /// How.
        propulsion: Propulsion,
        /// To what.
        target: BurnTarget,
        /// Jet group for attitude control (and the translation of ACPS burns).
        jets: JetGroup,
    },
}

/// A timed flight-plan command.
#[derive(Debug, Clone, PartialEq)]
pub struct PlannedCommand {
    /// Command time (a burn: ignition).
    pub at: SimTime,
    /// What.
    pub command: FlightCommand,
    /// Its position in the file (`flight_plan[i]`), for events.
    pub index: usize,
}

/// How OMPS burns steer (`control.tvc_steering`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OmpsSteering {
    /// 9.7.3 cross-product steering (digest 3.5): omega_c = k_steer (unit(thrust) x
    /// unit(v_g)), transformed to body axes and flown by the 9.7.4.2 rate loop, from
    /// `steer_start_s` after ignition until t_go < `steer_cutoff_s` (digest 3.8 steps 6, 8).
    /// Default.
    CrossProduct,
    /// 9.7.4.2's own External Delta-V steering loop (every 2 s).
    ExternalDeltaV,
}

/// Autopilot and burn constants (`[control]`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControlSettings {
    /// Primary-jet DAP.
    pub primary: CoastDapConfig,
    /// Vernier-jet DAP.
    pub vernier: CoastDapConfig,
    /// Translation deadband per body axis, m/s.
    pub translation_deadband_m_s: f64,
    /// Residual after an OMPS cut-off above which ACPS nulls it, m/s.
    pub residual_threshold_m_s: f64,
    /// Longest ACPS translation (burn or residual nulling), s.
    pub translation_timeout_s: f64,
    /// 9.7.1.2 offset-target iteration: convergence on the integrated miss, m (the seed's
    /// example: 1000 ft; "yet to be determined" in the source).
    pub precision_aim_convergence_m: f64,
    /// 9.7.1.2 offset-target iteration limit (no value in the seed).
    pub precision_aim_iterations: u32,
    /// OMPS burn steering law.
    pub tvc_steering: OmpsSteering,
    /// 9.7.3 k_steer, rad/s per unit sine of the thrust-direction error (no value in the
    /// seed).
    pub k_steer_rad_s: f64,
    /// 9.7.3 Delta t_t2: steering starts this long after ignition, s (no value in the seed).
    pub steer_start_s: f64,
    /// 9.7.3 Delta t_cut-off: steering stops when t_go falls below it, s (no value in the
    /// seed).
    pub steer_cutoff_s: f64,
    /// Cross-product steering: the mean offset of the sensed thrust direction from the one
    /// the commanded deflections predict is averaged from this long after ignition (after
    /// the ignition transient), s \[RECON].
    pub thrust_offset_start_s: f64,
}

impl Default for ControlSettings {
    /// The recommended values of `gnc::control` (coast DAP module table; translation
    /// deadband 0.003 m/s = 0.01 ft/s, the seed's 9.7.4.2 burn accuracy; nulling above the
    /// same figure; 10 min timeout \[RECON\]; the 9.7.1.2 offset target to 1000 ft, the seed's
    /// example, in at most 10 iterations \[RECON\]); OMPS burns with 9.7.3 cross-product
    /// steering, k_steer 0.2 rad/s, Delta t_t2 0 s, Delta t_cut-off 3 s, thrust offset
    /// averaged from 10 s \[RECON: the seed gives none of these; chosen from the oms_burn
    /// residuals, see missions/oms_burn.toml]).
    fn default() -> Self {
        Self {
            primary: CoastDapConfig::primary(),
            vernier: CoastDapConfig::vernier(),
            translation_deadband_m_s: 0.003,
            residual_threshold_m_s: 0.003,
            translation_timeout_s: 600.0,
            precision_aim_convergence_m: 1000.0 * 0.3048,
            precision_aim_iterations: 10,
            tvc_steering: OmpsSteering::CrossProduct,
            k_steer_rad_s: 0.2,
            steer_start_s: 0.0,
            steer_cutoff_s: 3.0,
            thrust_offset_start_s: 10.0,
        }
    }
}

impl ControlSettings {
    /// The DAP constants of a jet group.
    #[must_use]
    pub fn dap(&self, group: JetGroup) -> CoastDapConfig {
        match group {
            JetGroup::Primary => self.primary,
            JetGroup::Vernier => self.vernier,
        }
    }
}

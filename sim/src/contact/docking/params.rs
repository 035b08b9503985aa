//! [`DockingParams`]: the mechanism's parameters (capture envelope, attenuator, alignment
//! springs, sequencing thresholds) and the solver settings of its contact world.
//!
//! The seed (MSC-04217 9.10.2, digest part3 section 7.9) gives only the contact *conditions*
//! the control law delivers (closing 0.05-0.1 ft/s, lateral <= 1 ft, misalignment <= 2 deg per
//! axis, roll <= 2 deg); it describes no mechanism. The mechanism follows the Apollo
//! probe-and-drogue sequence (probe head guided by the drogue cone into its socket, three
//! capture latches = soft capture, probe attenuators absorb the closing energy, probe
//! retraction draws the vehicles together, twelve ring latches = hard dock: R. D. Langley,
//! "Apollo Experience Report: The Docking System", NASA TN D-6854, 1972). Every number below
//! is an estimate [RECON] chosen for vehicles of 50-150 t, not Apollo hardware data.

use super::super::{ContactError, ContactParams};

/// Parameters of the probe-and-drogue mechanism (all SI). [`DockingParams::default`] holds
/// estimates; a vehicle file may override them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DockingParams {
    /// Solver settings of the contact world (its `substep_dt_s` is the mechanism's sub-step
    /// while the head can touch the drogue).
    pub contact: ContactParams,
    /// Sub-step once the capture latches have closed (soft capture and retraction), s
    /// \[ASSUMED\] 0.02 s: the head is welded to the drogue, so nothing collides any more, and
    /// the capture joint's fastest mode (lateral: 1e5 N/m on a ~20 t reduced mass, time
    /// constant m/c = 0.2 s) gets 10 sub-steps per time constant.
    pub latched_substep_dt_s: f64,
    /// Mass of the probe head, a separate body on the attenuated shaft (kg) [RECON]. It is
    /// taken out of the probe vehicle's mass so that the two add up to the vehicle exactly.
    pub head_mass_kg: f64,
    /// Radial clearance of the head in the socket: socket radius = head radius + this (m).
    pub socket_clearance_m: f64,
    /// Depth of the socket bore below the cone (m) [RECON].
    pub socket_depth_m: f64,
    /// Drogue wall thickness (m).
    pub drogue_wall_m: f64,
    /// Number of flat segments the drogue cone is built from (>= 6).
    pub drogue_segments: usize,
    /// Head-on-cone friction coefficient [RECON: a low value, the Apollo-type receiving cone
    /// carried a solid-lubricant coating (Syromiatnikov, "Spacecraft Docking Devices", ch. 1)].
    pub friction: f64,
    /// Head-on-cone coefficient of restitution [RECON].
    pub restitution: f64,
    /// Capture envelope: largest distance of the head centre from the drogue axis (m).
    pub capture_radius_m: f64,
    /// Capture envelope: largest height of the head tip above the apex plane (m).
    pub capture_depth_m: f64,
    /// Capture envelope: largest angle between the probe axis and the reversed drogue axis
    /// (rad).
    pub capture_misalignment_rad: f64,
    /// Axial attenuator stiffness, towards full probe extension (N/m).
    pub attenuator_stiffness_n_m: f64,
    /// Axial attenuator damping (N s/m).
    pub attenuator_damping_n_s_m: f64,
    /// Largest axial attenuator (and retraction) force (N).
    pub attenuator_max_force_n: f64,
    /// Lateral stiffness of the probe at its head, each axis (N/m).
    pub lateral_stiffness_n_m: f64,
    /// Lateral damping of the probe at its head (N s/m).
    pub lateral_damping_n_s_m: f64,
    /// Largest lateral probe force, each axis (N).
    pub lateral_max_force_n: f64,
    /// Angular stiffness of the captured probe towards axial alignment, each axis (N m/rad).
    pub alignment_stiffness_n_m_rad: f64,
    /// Angular damping of the captured probe, each axis (N m s/rad).
    pub alignment_damping_n_m_s_rad: f64,
    /// Largest alignment torque, each axis (N m).
    pub alignment_max_torque_n_m: f64,
    /// Attenuation is over when the stroke rate stays below this (m/s) ...
    pub settle_rate_m_s: f64,
    /// ... for this long (s); then retraction starts.
    pub settle_time_s: f64,
    /// Damping ratio of the retraction (>= 0) \[RECON\]: the retraction's axial damping is
    /// the larger of the attenuator's and this ratio times critical damping `2 sqrt(k m)`
    /// for the attenuator stiffness `k` and the pair's reduced mass `m`. The Apollo probe's
    /// retraction is metered (gas pressure through the retract actuators; it "pulled the two
    /// craft together ... and straightened their axes as it did so"): at 1 the interface
    /// faces close without overshoot, so that they meet at a creep (under 1 mm/s for the
    /// 0.5 m stroke of the orbiter-Skylab pair) after the alignment springs have had time to
    /// straighten the axes. With the attenuator's own, under-critical damping (ratio 0.6
    /// for that pair) the faces met at 25-30 mm/s, and where the axes were still more than
    /// `hard_dock_misalignment_rad` apart the faces' rigid stop took the closing momentum
    /// in one sub-step: a load of about 230 kN, reported as a structural limit.
    pub retract_damping_ratio: f64,
    /// Hard dock (ring latches) when the interface faces are closer than this (m) ...
    pub hard_dock_gap_m: f64,
    /// ... and the axes are aligned within this angle (rad).
    pub hard_dock_misalignment_rad: f64,
    /// After contact without capture, "bounced off" once the head tip is this far out of the
    /// mouth plane and receding (m).
    pub separation_margin_m: f64,
    /// Contact-world time after which an unfinished docking is a timeout (s).
    pub timeout_s: f64,
}

impl Default for DockingParams {
    fn default() -> Self {
        Self {
            contact: ContactParams::default(),
            latched_substep_dt_s: 0.02,
            head_mass_kg: 5.0,
            socket_clearance_m: 0.01,
            socket_depth_m: 0.05,
            drogue_wall_m: 0.01,
            drogue_segments: 16,
            friction: 0.1,
            restitution: 0.0,
            capture_radius_m: 0.03,
            capture_depth_m: 0.01,
            capture_misalignment_rad: 5f64.to_radians(),
            // zeta ~ 0.6 for a 50 t reduced mass; 0.1 ft/s is stopped in ~ 3 cm at ~ 600 N.
            attenuator_stiffness_n_m: 5.0e3,
            attenuator_damping_n_s_m: 2.0e4,
            attenuator_max_force_n: 5.0e3,
            // 1e5 N/m, 1e5 N s/m: about critically damped for a 20 t lateral reduced mass.
            lateral_stiffness_n_m: 1.0e5,
            lateral_damping_n_s_m: 1.0e5,
            lateral_max_force_n: 1.0e4,
            alignment_stiffness_n_m_rad: 2.0e5,
            alignment_damping_n_m_s_rad: 2.0e6,
            alignment_max_torque_n_m: 2.0e4,
            settle_rate_m_s: 2.0e-3,
            settle_time_s: 2.0,
            retract_damping_ratio: 1.0,
            hard_dock_gap_m: 2.0e-3,
            hard_dock_misalignment_rad: 0.5f64.to_radians(),
            separation_margin_m: 0.05,
            timeout_s: 300.0,
        }
    }
}

impl DockingParams {
    pub(crate) fn validate(&self) -> Result<(), ContactError> {
        let bad = |what: &str, reason: &str| ContactError::InvalidParameter {
            what: format!("docking.{what}"),
            reason: reason.to_string(),
        };
        let pos = |x: f64| x.is_finite() && x > 0.0;
        let nonneg = |x: f64| x.is_finite() && x >= 0.0;
        for (what, x) in [
            ("latched_substep_dt_s", self.latched_substep_dt_s),
            ("head_mass_kg", self.head_mass_kg),
            ("socket_clearance_m", self.socket_clearance_m),
            ("socket_depth_m", self.socket_depth_m),
            ("drogue_wall_m", self.drogue_wall_m),
            ("capture_radius_m", self.capture_radius_m),
            ("capture_depth_m", self.capture_depth_m),
            ("capture_misalignment_rad", self.capture_misalignment_rad),
            ("attenuator_max_force_n", self.attenuator_max_force_n),
            ("alignment_max_torque_n_m", self.alignment_max_torque_n_m),
            ("lateral_max_force_n", self.lateral_max_force_n),
            ("settle_rate_m_s", self.settle_rate_m_s),
            ("hard_dock_gap_m", self.hard_dock_gap_m),
            (
                "hard_dock_misalignment_rad",
                self.hard_dock_misalignment_rad,
            ),
            ("separation_margin_m", self.separation_margin_m),
            ("timeout_s", self.timeout_s),
        ] {
            if !pos(x) {
                return Err(bad(what, "must be finite and > 0"));
            }
        }
        for (what, x) in [
            ("friction", self.friction),
            ("attenuator_stiffness_n_m", self.attenuator_stiffness_n_m),
            ("attenuator_damping_n_s_m", self.attenuator_damping_n_s_m),
            ("lateral_stiffness_n_m", self.lateral_stiffness_n_m),
            ("lateral_damping_n_s_m", self.lateral_damping_n_s_m),
            (
                "alignment_stiffness_n_m_rad",
                self.alignment_stiffness_n_m_rad,
            ),
            (
                "alignment_damping_n_m_s_rad",
                self.alignment_damping_n_m_s_rad,
            ),
            ("settle_time_s", self.settle_time_s),
            ("retract_damping_ratio", self.retract_damping_ratio),
        ] {
            if !nonneg(x) {
                return Err(bad(what, "must be finite and >= 0"));
            }
        }
        if !(self.restitution.is_finite() && (0.0..=1.0).contains(&self.restitution)) {
            return Err(bad("restitution", "must be in [0, 1]"));
        }
        if self.drogue_segments < 6 {
            return Err(bad("drogue_segments", "must be >= 6"));
        }
        Ok(())
    }
}

//! 9.10.2 Automatic Docking Control Law (Submittal 3, E. T. Kubiak, MSC/GCD, 26 Jan 1971;
//! part3 digest 7, with the phase overview of 9.10, digest 5): attitude and translation RCS
//! commands from about 1000 ft to contact, fed every cycle by docking navigation (9.10.1,
//! digest 6.4: `r_S`, its rate, the relative attitude M) and the gyros.
//!
//! * [`frames`]: the chaser's docking-port frame (the seed's body +X generalised to any port
//!   axis and up), the TCS and the LCS; the relative geometry of one cycle.
//! * [`phase_plane`]: the time-fuel double-integrator law (`u = +-a`, K/(K+4) coast zone) and
//!   its closure-time design equation.
//! * [`phase1`]: LOS/`Z_T` alignment and the LCS translation to the station point.
//! * [`phase2`]: range closure into the 0.05-0.1 ft/s zone, coordinated c.g./probe lateral
//!   control, relative roll, the contact report.
//! * [`roll`]: the attitude deadband law (Phase 1 three axes, Phase 2 roll).
//! * [`switching`]: Align -> Approach -> StationKeep -> Final (IP2FLG) -> Contact.
//!
//! [`DockingLaw::update`] is one cycle: [`DockingLawInput`] in, [`DockingCommand`] out
//! (timed translation and rotation firings per port axis, the same as body-axis velocity
//! increments, and an attitude reference for an executive that flies attitude with the coast
//! DAP). Orbital mechanics are neglected and the TCS is treated as inertial, as in the seed
//! (7.5). SI inside; the seed's English constants are converted in [`DockingControlConfig::seed`].

pub mod frames;
pub mod phase1;
pub mod phase2;
pub mod phase_plane;
pub mod roll;
pub mod switching;

pub use frames::{PortFrame, RelativeGeometry};
pub use phase_plane::{Region, TimeFuelAxis};
pub use switching::DockingPhase;

use crate::GncError;
use crate::control::jet_select::AxisFiring;
use crate::error::{check_finite, check_finite_vec};
use crate::nav::docking::DockingSolution;
use nalgebra::{Matrix3, UnitQuaternion, Vector3};
use phase_plane::{dv_of_firing, firing_for_dv, frame_accel, port_dv_for_cycle};
use phase1::{Phase1Config, Phase1Errors};
use phase2::{Phase2Config, Phase2State};
use roll::{AttitudeAxisConfig, attitude_axis_firing};
use switching::{PhaseSwitch, SwitchConfig, SwitchInputs};

const ROUTINE: &str = "docking_control";
const FT: f64 = 0.3048;

/// Configuration of the docking law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DockingControlConfig {
    /// The chaser's docking-port frame.
    pub port: PortFrame,
    /// Phase 1.
    pub phase1: Phase1Config,
    /// Phase 2.
    pub phase2: Phase2Config,
    /// Station-keeping hold before Phase 2, s \[ASSUMED\] (7.1 (c) "brief"; 30 s).
    pub station_hold_s: f64,
}

impl DockingControlConfig {
    /// The seed's values (7.7, 7.8, 7.9), converted to SI, for the given port. Values the
    /// seed lacks are marked \[ASSUMED\] on their fields.
    #[must_use]
    pub fn seed(port: PortFrame) -> Self {
        let axis = |k| TimeFuelAxis {
            k,
            deadband_m: 5.0 * FT,
            inner_deadband_m: 4.5 * FT,
            rate_deadband_mps: 0.25 * FT,
            region1_rate_mps: 0.125 * FT,
        };
        Self {
            port,
            phase1: Phase1Config {
                standoff_m: 150.0 * FT,
                range: axis(1.0),
                lateral: axis(0.594),
                attitude: AttitudeAxisConfig {
                    deadband_rad: 5f64.to_radians(),
                    // [ASSUMED] 0.5 deg/s, the primary-jet DAP maneuver rate (coast_dap).
                    rate_limit_rad_s: 0.5f64.to_radians(),
                    drift_rate_rad_s: 0.25f64.to_radians(),
                },
                attitude_sample_s: 1.0,
                translation_gate_factor: 2.0,
                station_lateral_tol_m: 10.0 * FT,
                station_rate_tol_mps: 0.5 * FT,
            },
            phase2: Phase2Config {
                range_k: 0.2734,
                coast_distance_m: 5.0 * FT,
                zone_margin_m: 0.1 * FT,
                rate_low_mps: 0.05 * FT,
                rate_high_mps: 0.1 * FT,
                rate_aim_mps: 0.075 * FT,
                cg_k: 0.594,
                misalignment_rad: 2f64.to_radians(),
                cg_deadband_reserve_m: FT,
                cg_inner_fraction: 0.9,
                cg_rate_deadband_mps: 0.05 * FT,
                cg_region1_rate_mps: 0.125 * FT,
                probe: TimeFuelAxis {
                    k: 0.0575,
                    deadband_m: FT,
                    inner_deadband_m: 0.1 * FT,
                    rate_deadband_mps: 0.05 * FT,
                    region1_rate_mps: 0.125 * FT,
                },
                roll: AttitudeAxisConfig {
                    deadband_rad: 2f64.to_radians(),
                    // [ASSUMED] 0.1 deg/s (the vernier-class rate limits of coast_dap).
                    rate_limit_rad_s: 0.1f64.to_radians(),
                    drift_rate_rad_s: 0.05f64.to_radians(),
                },
                contact_distance_m: 0.0,
                zone_rate_deadband_radps: 0.02f64.to_radians(),
            },
            station_hold_s: 30.0,
        }
    }

    /// Check every value's domain.
    ///
    /// # Errors
    /// [`GncError::InvalidConfig`] naming the first bad field.
    pub fn validate(&self) -> Result<(), GncError> {
        self.phase1.validate()?;
        self.phase2.validate()?;
        if !(self.station_hold_s.is_finite() && self.station_hold_s >= 0.0) {
            return Err(GncError::InvalidConfig {
                law: ROUTINE,
                field: "station_hold_s",
                value: self.station_hold_s,
                reason: "must be finite and not negative",
            });
        }
        let r = self.port.r_body_to_port;
        let orth = (r * r.transpose() - Matrix3::identity()).norm();
        if !(orth < 1e-9 && (r.determinant() - 1.0).abs() < 1e-9) {
            return Err(GncError::InvalidConfig {
                law: ROUTINE,
                field: "port.r_body_to_port",
                value: orth,
                reason: "must be a proper rotation (use PortFrame::new)",
            });
        }
        Ok(())
    }
}

/// Jet authority seen by the law (the seed's inputs a, u_Y, u_Z, u_theta, u_psi; 7.3), port
/// axes. Magnitudes: the smaller of the two senses.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JetAuthority {
    /// Translation acceleration along each port axis, m/s^2 (seed 0.2 ft/s^2, two jets).
    pub translation_mps2: Vector3<f64>,
    /// Angular acceleration about each port axis, rad/s^2 (seed: `l u_theta = 1 ft/s^2`).
    pub rotation_radps2: Vector3<f64>,
    /// Minimum on-time of the jets, s.
    pub min_on_time_s: f64,
}

impl JetAuthority {
    /// From body-axis figures `[axis][sense]` (sense 0 negative, 1 positive), e.g.
    /// `JetSelector::translation_accel` / `control_accel`, for a port frame that is a signed
    /// permutation of the body axes.
    ///
    /// # Errors
    /// [`GncError::InvalidInput`] when the port frame is not a signed axis permutation.
    pub fn from_body_axes(
        port: &PortFrame,
        translation_body: &[[f64; 2]; 3],
        rotation_body: &[[f64; 2]; 3],
        min_on_time_s: f64,
    ) -> Result<Self, GncError> {
        let perm = port.axis_permutation().ok_or(GncError::InvalidInput {
            routine: ROUTINE,
            name: "port",
            value: 0.0,
            reason: "port axes are not a signed permutation of the body axes",
        })?;
        let pick =
            |t: &[[f64; 2]; 3]| Vector3::from_fn(|k, _| t[perm[k].0][0].min(t[perm[k].0][1]));
        Ok(Self {
            translation_mps2: pick(translation_body),
            rotation_radps2: pick(rotation_body),
            min_on_time_s,
        })
    }

    fn validate(&self) -> Result<(), GncError> {
        check_finite_vec(ROUTINE, "translation_mps2", &self.translation_mps2)?;
        check_finite_vec(ROUTINE, "rotation_radps2", &self.rotation_radps2)?;
        check_finite(ROUTINE, &[("min_on_time_s", self.min_on_time_s)])?;
        for (name, v) in [
            ("translation_mps2", self.translation_mps2.min()),
            ("rotation_radps2", self.rotation_radps2.min()),
        ] {
            if v <= 0.0 {
                return Err(GncError::InvalidInput {
                    routine: ROUTINE,
                    name,
                    value: v,
                    reason: "every port axis needs jet authority",
                });
            }
        }
        if self.min_on_time_s < 0.0 {
            return Err(GncError::InvalidInput {
                routine: ROUTINE,
                name: "min_on_time_s",
                value: self.min_on_time_s,
                reason: "must not be negative",
            });
        }
        Ok(())
    }
}

/// One cycle's input: the docking-navigation estimate, gyros, c.g. and jet authority.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DockingLawInput {
    /// Mission time, s (increasing).
    pub t_s: f64,
    /// Control cycle (the longest a firing may last), s.
    pub cycle_s: f64,
    /// `r_S`: target port relative to the chaser port, body axes, m (9.10.1).
    pub r_hatch_body_m: Vector3<f64>,
    /// `d r_S/dt` as navigation gives it (the body-axes difference), m/s.
    pub v_hatch_body_mps: Vector3<f64>,
    /// M: body to target axes (`v_target = m * v_body`).
    pub m_body_to_target: Matrix3<f64>,
    /// Body rate relative to the target frame (gyros; the target holds attitude), rad/s.
    pub omega_body_radps: Vector3<f64>,
    /// c.g. position estimate, body axes, m.
    pub r_cg_body_m: Vector3<f64>,
    /// Jet authority this cycle.
    pub authority: JetAuthority,
    /// The executive allows Phase 2 after the station-keeping hold.
    pub proceed_to_contact: bool,
    /// The target frame's inertial rate, body axes, rad/s (docking navigation's estimate;
    /// zero treats the TCS as inertial, 7.5): the rate the coast over the last d feet holds,
    /// which the rate-limiting zone's rotation logic nulls the body rate to
    /// ([`phase2::zone_lateral_dv`]).
    pub omega_target_body_radps: Vector3<f64>,
    /// The c.g.'s gravity-gradient acceleration relative to the target frame, body axes,
    /// m/s^2 (from docking navigation's position: for a target holding an LVLH attitude
    /// the Clohessy-Wiltshire `(3 n^2 x, 0, -n^2 z)` of the target's LVLH frame; zero
    /// neglects it). With the Coriolis term of `omega_target_body_radps` it is the drift the
    /// rate-limiting zone aims the coast against ([`phase2::zone_lateral_dv`]) \[RECON\].
    pub tidal_accel_body_mps2: Vector3<f64>,
}

impl DockingLawInput {
    /// From a docking-navigation solution.
    ///
    /// # Errors
    /// [`GncError::NoSolution`] when the solution has no rate yet (its first cycle).
    pub fn from_solution(
        sol: &DockingSolution,
        cycle_s: f64,
        omega_body_radps: Vector3<f64>,
        r_cg_body_m: Vector3<f64>,
        authority: JetAuthority,
        proceed_to_contact: bool,
    ) -> Result<Self, GncError> {
        let v = sol.v_hatch_body_mps.ok_or(GncError::NoSolution {
            routine: ROUTINE,
            reason: "docking navigation has no rate estimate yet",
        })?;
        Ok(Self {
            t_s: sol.t_s,
            cycle_s,
            r_hatch_body_m: sol.r_hatch_body_m,
            v_hatch_body_mps: v,
            m_body_to_target: sol.m_body_to_target,
            omega_body_radps,
            r_cg_body_m,
            authority,
            proceed_to_contact,
            omega_target_body_radps: Vector3::zeros(),
            tidal_accel_body_mps2: Vector3::zeros(),
        })
    }
}

/// Attitude reference for an executive that flies attitude with the coast DAP (`Track`
/// mode): `q_eci_to_ref = q_body_to_ref * q_eci_to_body`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AttitudeReference {
    /// Current body axes to reference body axes.
    pub q_body_to_ref: UnitQuaternion<f64>,
    /// Reference angular velocity relative to the TCS, body axes, rad/s (the LOS rate in
    /// Phase 1, zero in Phase 2).
    pub omega_ref_body_radps: Vector3<f64>,
    /// Deadband of the phase's attitude law, rad (pitch and yaw are the probe law's in
    /// Phase 2: only roll is meant to be held there).
    pub deadband_rad: f64,
}

/// Telemetry of one cycle: the phase-plane states and regions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DockingTelemetry {
    /// Range R, probe to target port, m.
    pub range_m: f64,
    /// Phase 1 errors (also computed in Phase 2, for display).
    pub phase1: Phase1Errors,
    /// Phase 2 state (also computed in Phase 1).
    pub phase2: Phase2State,
    /// Translation regions: Phase 1 LCS x, y, z, or Phase 2 range, Y_cg, Z_cg.
    pub translation_regions: [Region; 3],
    /// Probe regions (Phase 2 Y_p, Z_p; `IV` otherwise).
    pub probe_regions: [Region; 2],
    /// Relative roll, rad.
    pub roll_rad: f64,
}

/// One cycle's command.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DockingCommand {
    /// Phase flown this cycle.
    pub phase: DockingPhase,
    /// Translation firings per port axis (sense, on-time from cycle start) (7.3 outputs).
    pub translation_port: [AxisFiring; 3],
    /// Rotation firings per port axis.
    pub rotation_port: [AxisFiring; 3],
    /// The translation firings as a velocity increment, body axes, m/s (for an executive
    /// with `control::translation`).
    pub dv_body_mps: Vector3<f64>,
    /// The rotation firings as a body-rate increment, body axes, rad/s.
    pub dw_body_radps: Vector3<f64>,
    /// Attitude reference of the phase.
    pub attitude_reference: AttitudeReference,
    /// Phase-plane states and regions.
    pub telemetry: DockingTelemetry,
}

impl DockingCommand {
    /// The firings on body axes `(rotation, translation)` for a port frame that is a signed
    /// permutation of the body axes (as the orbiter's), ready for `JetSelector::combine`.
    ///
    /// # Errors
    /// [`GncError::InvalidInput`] otherwise (use `dv_body_mps`, `dw_body_radps`).
    pub fn firings_body(
        &self,
        port: &PortFrame,
    ) -> Result<([AxisFiring; 3], [AxisFiring; 3]), GncError> {
        let perm = port.axis_permutation().ok_or(GncError::InvalidInput {
            routine: ROUTINE,
            name: "port",
            value: 0.0,
            reason: "port axes are not a signed permutation of the body axes",
        })?;
        let map = |f: &[AxisFiring; 3]| {
            let mut out = [AxisFiring::OFF; 3];
            for (k, &(j, s)) in perm.iter().enumerate() {
                out[j] = AxisFiring {
                    u: f[k].u * s,
                    on_time_s: f[k].on_time_s,
                };
            }
            out
        };
        Ok((map(&self.rotation_port), map(&self.translation_port)))
    }
}

/// The attitude sample-and-hold of 7.4: sampled every `attitude_sample_s`, propagated with
/// the gyro rate error in between.
#[derive(Debug, Clone, Copy, PartialEq)]
struct AttitudeSample {
    t_sample_s: f64,
    t_last_s: f64,
    e_port_rad: Vector3<f64>,
    phase: DockingPhase,
}

/// The docking law: configuration, phase switch, deadband flags and the attitude sample.
#[derive(Debug, Clone, PartialEq)]
pub struct DockingLaw {
    cfg: DockingControlConfig,
    switch: PhaseSwitch,
    inside1: [bool; 3],
    inside_cg: [bool; 2],
    inside_probe: [bool; 2],
    att: Option<AttitudeSample>,
}

impl DockingLaw {
    /// A law in Phase 1 alignment.
    ///
    /// # Errors
    /// [`GncError::InvalidConfig`] when the configuration fails validation.
    pub fn new(cfg: DockingControlConfig) -> Result<Self, GncError> {
        cfg.validate()?;
        Ok(Self {
            cfg,
            switch: PhaseSwitch::default(),
            inside1: [false; 3],
            inside_cg: [false; 2],
            inside_probe: [false; 2],
            att: None,
        })
    }

    /// Configuration.
    #[must_use]
    pub fn config(&self) -> &DockingControlConfig {
        &self.cfg
    }

    /// Phase switch state (phase, entry times).
    #[must_use]
    pub fn switch(&self) -> &PhaseSwitch {
        &self.switch
    }

    fn sample_attitude(
        &mut self,
        t: f64,
        e_meas: Vector3<f64>,
        w_err: Vector3<f64>,
    ) -> Vector3<f64> {
        let period = self.cfg.phase1.attitude_sample_s;
        let phase = self.switch.phase;
        let s = match self.att {
            Some(mut s) if s.phase == phase && t - s.t_sample_s < period - 1e-9 => {
                s.e_port_rad += w_err * (t - s.t_last_s);
                s.t_last_s = t;
                s
            }
            _ => AttitudeSample {
                t_sample_s: t,
                t_last_s: t,
                e_port_rad: e_meas,
                phase,
            },
        };
        self.att = Some(s);
        s.e_port_rad
    }

    /// One control cycle.
    ///
    /// # Errors
    /// [`GncError::NonFiniteInput`] for any NaN input; [`GncError::InvalidInput`] for a
    /// non-positive cycle, time going backwards, no jet authority, a relative attitude that
    /// is not a rotation, zero range, an undefined LOS frame or roll reference, or a probe
    /// not ahead of the c.g. The law's state is unchanged by a rejected input.
    pub fn update(&mut self, input: &DockingLawInput) -> Result<DockingCommand, GncError> {
        check_finite(ROUTINE, &[("t_s", input.t_s), ("cycle_s", input.cycle_s)])?;
        if input.cycle_s <= 0.0 {
            return Err(GncError::InvalidInput {
                routine: ROUTINE,
                name: "cycle_s",
                value: input.cycle_s,
                reason: "must be positive",
            });
        }
        if let Some(s) = self.att
            && input.t_s < s.t_last_s
        {
            return Err(GncError::InvalidInput {
                routine: ROUTINE,
                name: "t_s",
                value: input.t_s,
                reason: "time went backwards",
            });
        }
        input.authority.validate()?;
        check_finite_vec(
            ROUTINE,
            "omega_target_body_radps",
            &input.omega_target_body_radps,
        )?;
        check_finite_vec(
            ROUTINE,
            "tidal_accel_body_mps2",
            &input.tidal_accel_body_mps2,
        )?;
        let cfg = self.cfg;
        let geom = RelativeGeometry::new(
            &cfg.port,
            &input.r_hatch_body_m,
            &input.v_hatch_body_mps,
            &input.m_body_to_target,
            &input.omega_body_radps,
            &input.r_cg_body_m,
        )?;
        let err1 = phase1::phase1_errors(&geom, cfg.phase1.standoff_m)?;
        let st2 = phase2::phase2_state(&geom)?;
        let roll = roll::relative_roll_rad(&geom.m_port_to_target)?;
        let cg_axis = cfg.phase2.cg_axis(st2.lever_axial_m);
        if let (Err(e), DockingPhase::StationKeep | DockingPhase::Final) =
            (&cg_axis, self.switch.phase)
        {
            return Err(e.clone());
        }
        let auth = input.authority;
        let min_on = auth.min_on_time_s;
        let cyc = input.cycle_s;

        let att_ratio = (0..3)
            .map(|k| err1.att_err_port_rad[k].abs() / cfg.phase1.attitude.deadband_rad)
            .fold(0.0, f64::max);
        let phase = self.switch.step(
            &SwitchInputs {
                t_s: input.t_s,
                att_ratio,
                on_station: phase1::on_station(&err1, &cfg.phase1),
                probe_distance_m: st2.probe_distance_m,
                proceed: input.proceed_to_contact,
            },
            &SwitchConfig {
                translation_gate_factor: cfg.phase1.translation_gate_factor,
                station_hold_s: cfg.station_hold_s,
                contact_distance_m: cfg.phase2.contact_distance_m,
            },
        );

        let mut trans = [AxisFiring::OFF; 3];
        let mut rot = [AxisFiring::OFF; 3];
        let mut t_regions = [Region::IV; 3];
        let mut p_regions = [Region::IV; 2];
        let r_pb = cfg.port.r_port_to_body();
        let m_p = geom.m_port_to_target;
        let mut reference = AttitudeReference {
            q_body_to_ref: UnitQuaternion::identity(),
            omega_ref_body_radps: Vector3::zeros(),
            deadband_rad: cfg.phase1.attitude.deadband_rad,
        };
        match phase {
            DockingPhase::Align | DockingPhase::Approach | DockingPhase::StationKeep => {
                let w_err = geom.omega_port_radps - err1.omega_ref_port_radps;
                let e = self.sample_attitude(input.t_s, err1.att_err_port_rad, w_err);
                for k in 0..3 {
                    rot[k] = attitude_axis_firing(
                        e[k],
                        w_err[k],
                        auth.rotation_radps2[k],
                        &cfg.phase1.attitude,
                        min_on,
                        cyc,
                    );
                }
                reference.q_body_to_ref =
                    UnitQuaternion::from_scaled_axis(r_pb * err1.att_err_port_rad);
                reference.omega_ref_body_radps = r_pb * err1.omega_ref_port_radps;
                if phase != DockingPhase::Align {
                    // LCS accelerations: the port-axis authority seen along each LCS axis.
                    let a_l = frame_accel(&err1.r_port_to_lcs, &auth.translation_mps2);
                    let (regions, dv_l) =
                        phase1::phase1_translation(&err1, &a_l, &cfg.phase1, &mut self.inside1);
                    t_regions = regions;
                    // The error is position minus goal: the velocity change acts on the c.g.
                    let dv_p =
                        port_dv_for_cycle(&err1.r_port_to_lcs, &dv_l, &auth.translation_mps2, cyc);
                    for k in 0..3 {
                        trans[k] = firing_for_dv(dv_p[k], auth.translation_mps2[k], min_on, cyc);
                    }
                } else {
                    self.inside1 = [false; 3];
                }
            }
            DockingPhase::Final => {
                let l = st2.lever_axial_m;
                // Range (TCS x) and c.g. lateral (TCS y, z) velocity changes, TCS axes.
                // The zone's rate is the c.g.'s: the coast holds the relative rate at zero,
                // so the contact closing speed is the c.g.'s (range_decision's doc).
                let (r_range, dv_x) = phase2::range_decision(
                    st2.range_m,
                    st2.range_rate_mps,
                    st2.range_rate_mps,
                    auth.translation_mps2.x,
                    &cfg.phase2,
                );
                t_regions[0] = r_range;
                let mut dv_t = Vector3::new(-dv_x, 0.0, 0.0);
                let cg_axis = cg_axis?;
                // Probe acceleration of the rotation jets: pitch (port y) moves the probe
                // along -z by l u_theta, yaw (port z) along +y by l u_psi (7.8).
                let a_probe = [l * auth.rotation_radps2.z, l * auth.rotation_radps2.y];
                let a_lat = [auth.translation_mps2.y, auth.translation_mps2.z];
                let in_zone = st2.range_m <= cfg.phase2.coast_distance_m + cfg.phase2.zone_margin_m;
                // The coast's acceleration relative to the TCS: the Coriolis term of the
                // target frame's rotation (the filter's estimate) and the gravity gradient
                // (the executive's), TCS y and z.
                let to_t = |v_body: &Vector3<f64>| m_p * (cfg.port.r_body_to_port * v_body);
                let w_t = to_t(&input.omega_target_body_radps);
                let a_t = -2.0 * w_t.cross(&geom.v_cg_t_mps) + to_t(&input.tidal_accel_body_mps2);
                let a_coast = [a_t.y, a_t.z];
                for j in 0..2 {
                    if in_zone {
                        // Rate-limiting zone: translation aims the probe's coast at the axis.
                        let dv = phase2::zone_lateral_dv(&st2, j, &a_coast, &cfg.phase2);
                        t_regions[j + 1] = if dv == 0.0 { Region::IV } else { Region::III };
                        dv_t[j + 1] = dv;
                        continue;
                    }
                    let (r, dv, ins) = cg_axis.decide(
                        st2.cg_m[j],
                        st2.cg_rate_mps[j],
                        a_lat[j],
                        self.inside_cg[j],
                    );
                    self.inside_cg[j] = ins;
                    t_regions[j + 1] = r;
                    dv_t[j + 1] = dv;
                }
                let dv_p = port_dv_for_cycle(&m_p, &dv_t, &auth.translation_mps2, cyc);
                for k in 0..3 {
                    // Lateral c.g. minimum impulse raised to the probe's (7.8: "x5").
                    let ratio = if k == 0 {
                        1.0
                    } else {
                        (a_probe[k - 1] / a_lat[k - 1]).max(1.0)
                    };
                    trans[k] =
                        firing_for_dv(dv_p[k], auth.translation_mps2[k], min_on * ratio, cyc);
                }
                let delivered_t = m_p
                    * Vector3::from_fn(|k, _| dv_of_firing(&trans[k], auth.translation_mps2[k]));
                // Body rate relative to the target frame, port axes.
                let w_rel_port =
                    geom.omega_port_radps - cfg.port.r_body_to_port * input.omega_target_body_radps;
                for j in 0..2 {
                    let axis = if j == 0 { 2 } else { 1 };
                    if in_zone {
                        // Rate-limiting zone: pitch and yaw hold the target frame's rate, as
                        // the coast will (phase2::zone_lateral_dv).
                        p_regions[j] = Region::Coast;
                        let w = w_rel_port[axis];
                        rot[axis] = if w.abs() > cfg.phase2.zone_rate_deadband_radps {
                            firing_for_dv(-w, auth.rotation_radps2[axis], min_on, cyc)
                        } else {
                            AxisFiring::OFF
                        };
                        continue;
                    }
                    let (r, dv_law, ins) = cfg.phase2.probe.decide(
                        st2.probe_m[j],
                        st2.probe_rate_mps[j],
                        a_probe[j],
                        self.inside_probe[j],
                    );
                    self.inside_probe[j] = ins;
                    p_regions[j] = r;
                    let dv_rot = phase2::probe_rotation_dv(
                        r,
                        dv_law,
                        delivered_t[j + 1],
                        st2.probe_rate_mps[j],
                    );
                    // y (j = 0): yaw, dv_y = +l dw_z; z (j = 1): pitch, dv_z = -l dw_y.
                    let (axis, dw) = if j == 0 {
                        (2, dv_rot / l)
                    } else {
                        (1, -dv_rot / l)
                    };
                    let ratio = (a_lat[j] / a_probe[j]).max(1.0);
                    rot[axis] = firing_for_dv(dw, auth.rotation_radps2[axis], min_on * ratio, cyc);
                }
                let e = self.sample_attitude(
                    input.t_s,
                    Vector3::new(roll, 0.0, 0.0),
                    Vector3::new(geom.omega_port_radps.x, 0.0, 0.0),
                );
                rot[0] = attitude_axis_firing(
                    e.x,
                    geom.omega_port_radps.x,
                    auth.rotation_radps2.x,
                    &cfg.phase2.roll,
                    min_on,
                    cyc,
                );
                reference.q_body_to_ref =
                    UnitQuaternion::from_scaled_axis(r_pb * Vector3::new(roll, 0.0, 0.0));
                reference.deadband_rad = cfg.phase2.roll.deadband_rad;
            }
            DockingPhase::Contact => {}
        }
        let dv_port = Vector3::from_fn(|k, _| dv_of_firing(&trans[k], auth.translation_mps2[k]));
        let dw_port = Vector3::from_fn(|k, _| dv_of_firing(&rot[k], auth.rotation_radps2[k]));
        Ok(DockingCommand {
            phase,
            translation_port: trans,
            rotation_port: rot,
            dv_body_mps: r_pb * dv_port,
            dw_body_radps: r_pb * dw_port,
            attitude_reference: reference,
            telemetry: DockingTelemetry {
                range_m: geom.range_m(),
                phase1: err1,
                phase2: st2,
                translation_regions: t_regions,
                probe_regions: p_regions,
                roll_rad: roll,
            },
        })
    }
}

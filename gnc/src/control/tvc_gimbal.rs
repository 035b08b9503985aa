//! 9.7.4.2 Thrust-vector control with the OMPS engines gimballed: the TRW preliminary
//! design for NR 161-C (T. Lee, TRW, Submittal No. 32, 24 Aug 1971; digest part2 section 5).
//!
//! The autopilot nulls the accumulated cross-axis velocity with the engine gimbals alone,
//! for External Delta-V guidance: `V_G` is set before the burn and decremented by the sensed
//! delta-v. Three parts run in the flight computer:
//! * the **rate loop** (every 0.1 s, pitch and yaw): a first-order lag filter
//!   `dd_n = K_B E_n + K_C dd_(n-1)` on the rate error `E = rate - rate command` (DC gain
//!   `K_B/(1 - K_C)` = 21.5 s = K_F, pole at 2.48 rad/s \[DERIVED\]), a trim integrator
//!   `trim += K_D dd` (K' = K_D/0.1 s = 0.2 /s), and the command `delta_C = trim + dd`;
//! * a **roll rate damper** by differential pitch of the two engines, `dd_R = K_E p`, with its
//!   own trim integrator; left/right mixing `delta_PL = delta_PC - delta_RC`,
//!   `delta_PR = delta_PC + delta_RC`, `delta_YL = delta_YR = delta_YC`;
//! * the **steering loop** (every 2 s): `V_G -= dV`, `A = dV/2 s`,
//!   `E_A = U_VGO x (K_S V_G - A)`, `RATE = K_A [SMB] E_A`, pitch and yaw components limited
//!   to `K_RL`.
//!
//! **Steering from guidance** ([`TvcSteering::Commanded`]): instead of its own 2-s loop the
//! rate loop may fly pitch and yaw rate commands set every pass by the caller
//! ([`GimbalTvc::command_rates`], limited to `K_RL`), e.g. the 9.7.3 cross-product steering
//! command omega_c (digest part2 3.5) resolved into body axes, the 9.7.3 checklist's "frame
//! transformation of omega_c to the autopilot". The External Delta-V loop's velocity
//! dynamics, `s^2 + K_A |A| s + K_A |A| K_S = 0` (about 0.072 rad/s, zeta 0.36 for this
//! vehicle's 0.6 m/s^2), are slower than a 50-s burn, which leaves millimetres per second
//! across the thrust at cut-off; the 9.7.3 law points the thrust along `v_g`.
//!
//! **The A_S sign** (digest section 5.7, flagged \[AMBIGUOUS, important\]): the OCR prints
//! `A_S = A x U_VGO`, `E_A = A_C - A_S`, which feeds the sensed acceleration back with the
//! wrong sign (positive feedback: the stated law is `theta'_C = K_A (K_S V_z - A_z)`, i.e.
//! `theta'_C/A_zm = -K_A (s + K_S)/s`). The fix used here is `A_S = U_VGO x A`, so
//! `E_A = U_VGO x (K_S V_G - A)` ([`AccelFeedbackSign::Corrected`], default). The printed
//! sign is kept as [`AccelFeedbackSign::AsPrinted`] to show, in the tests, that it is
//! unstable.
//!
//! Sign conventions (seed: "positive command -> negative pitch/yaw on vehicle",
//! `theta'/delta = -0.06/s`): a positive pitch deflection turns the engine's thrust about
//! body +y, a positive yaw deflection about body +z; with the engines aft of the cg both give
//! negative body angular acceleration. Roll mixing assumes the left engine at body -y: a
//! positive `delta_RC` then gives a negative roll moment. Body axes x forward, y right, z
//! down; rates are body rates (roll p = x, pitch q = y, yaw r = z).
//!
//! Units: SI. The seed's constants (deg, ft, s) are converted at [`GimbalTvcConfig::seed`]:
//! `K_A = 1.5 deg-sec/ft = 0.0859 rad s/m`, `K_RL = 1 deg/s`, the gains `K_B`, `K_E` (s),
//! `K_C`, `K_D` (dimensionless) and `K_S` (1/s) are unit-free in rad.

use super::jet_select::AxisFiring;
use super::phase_plane::{PhasePlaneAxis, PhasePlaneConstants};
use crate::constants::FT;
use nalgebra::{Matrix3, Vector3};

/// Gimbal actuator parameters (seed 9.7.4.2 section 5.3, the selected design).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GimbalActuatorParams {
    /// Servo gain K, 1/s^2 (seed: 100; omega_N = 10 rad/s).
    pub k: f64,
    /// Tach (rate) feedback K_R, s (seed: 0.1; zeta = 0.5).
    pub k_r: f64,
    /// Position limit, rad (seed: 4 deg).
    pub position_limit_rad: f64,
    /// Rate limit, rad/s (seed: 7 deg/s).
    pub rate_limit_rad_s: f64,
    /// Acceleration limit, rad/s^2 (seed: 35 deg/s^2).
    pub accel_limit_rad_s2: f64,
}

impl Default for GimbalActuatorParams {
    /// The seed's values (K = 100, K_R = 0.1, 4 deg, 7 deg/s, 35 deg/s^2).
    fn default() -> Self {
        Self {
            k: 100.0,
            k_r: 0.1,
            position_limit_rad: 4f64.to_radians(),
            rate_limit_rad_s: 7f64.to_radians(),
            accel_limit_rad_s2: 35f64.to_radians(),
        }
    }
}

/// The gimbal actuator model `delta/delta_C = K/(s^2 + K_R K s + K)` with its limits, in the
/// implementation form of the seed's Fig. 7 analysis \[RECON\]:
/// `delta'' = sat_35(K (delta_C - (delta + K_R delta')))`, `delta' = sat_7(int delta'')`,
/// `delta = sat_4(int delta')`. For the flight software's own analysis and for tests; the
/// truth actuator lives in `vehicles`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GimbalActuator {
    /// Parameters.
    pub params: GimbalActuatorParams,
    /// Deflection, rad.
    pub delta: f64,
    /// Deflection rate, rad/s.
    pub delta_dot: f64,
    /// Deflection acceleration of the last sub-step, rad/s^2.
    pub delta_ddot: f64,
}

impl GimbalActuator {
    /// Actuator at rest at deflection `delta` (clamped to the position limit).
    #[must_use]
    pub fn new(params: GimbalActuatorParams, delta: f64) -> Self {
        Self {
            params,
            delta: delta.clamp(-params.position_limit_rad, params.position_limit_rad),
            delta_dot: 0.0,
            delta_ddot: 0.0,
        }
    }

    /// Advance by `dt` seconds with the command `delta_c` held (semi-implicit Euler in
    /// sub-steps of at most 1 ms). Limits always hold.
    pub fn step(&mut self, delta_c: f64, dt: f64) {
        let p = self.params;
        let n = (dt / 1e-3).ceil().max(1.0) as usize;
        let h = dt / n as f64;
        for _ in 0..n {
            let acc = (p.k * (delta_c - (self.delta + p.k_r * self.delta_dot)))
                .clamp(-p.accel_limit_rad_s2, p.accel_limit_rad_s2);
            self.delta_ddot = acc;
            self.delta_dot =
                (self.delta_dot + acc * h).clamp(-p.rate_limit_rad_s, p.rate_limit_rad_s);
            self.delta += self.delta_dot * h;
            if self.delta.abs() >= p.position_limit_rad {
                self.delta = self
                    .delta
                    .clamp(-p.position_limit_rad, p.position_limit_rad);
                if self.delta * self.delta_dot > 0.0 {
                    self.delta_dot = 0.0;
                }
            }
        }
    }
}

/// Sign of the sensed-acceleration term of the steering error (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AccelFeedbackSign {
    /// `A_S = U_VGO x A`, `E_A = U_VGO x (K_S V_G - A)`: the fixed sign. Default.
    Corrected,
    /// `A_S = A x U_VGO` as printed: positive feedback, unstable. For tests only.
    AsPrinted,
}

/// Where the rate loop's pitch and yaw rate commands come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TvcSteering {
    /// The seed's 9.7.4.2 steering loop (every 2 s, External Delta-V):
    /// `E_A = U_VGO x (K_S V_G - A)`, `RATE = K_A [SMB] E_A`. Default.
    ExternalDeltaV,
    /// Rate commands set by the caller every pass ([`GimbalTvc::command_rates`]): the 9.7.3
    /// guidance's omega_c transformed to body axes (9.7.3 checklist: "frame transformation
    /// of omega_c to the autopilot"). The internal steering pass does not run.
    Commanded,
}

/// Which OMPS engines burn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EngineSet {
    /// Both engines: pitch, yaw and roll by the gimbals.
    Both,
    /// Left engine only: pitch and yaw by its gimbal, roll by ACPS ([`SingleEngineRoll`]).
    LeftOnly,
    /// Right engine only.
    RightOnly,
}

/// Constants of the 9.7.4.2 software equations (seed section 8, "Constants").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GimbalTvcConfig {
    /// K_S, steering gain, 1/s (seed: 0.1 /sec).
    pub k_s: f64,
    /// K_A, acceleration-to-rate gain, rad s/m (seed: 1.5 deg-sec/ft).
    pub k_a: f64,
    /// K_BP, pitch rate-filter gain, s (seed: 4.73 sec).
    pub k_b_pitch: f64,
    /// K_BY, yaw rate-filter gain, s (seed: 4.73 sec).
    pub k_b_yaw: f64,
    /// K_CP, pitch filter memory (seed: 0.78).
    pub k_c_pitch: f64,
    /// K_CY, yaw filter memory (seed: 0.78).
    pub k_c_yaw: f64,
    /// K_D, trim integrator gain per rate-loop pass (seed: 0.02).
    pub k_d: f64,
    /// K_E, roll damper gain, s (seed: 5. sec).
    pub k_e: f64,
    /// K_RL, steering rate-command limit, rad/s (seed: 1. deg/sec).
    pub k_rl: f64,
    /// Rate-loop period, s (seed: 10 samples/s).
    pub rate_period_s: f64,
    /// Steering period, s (seed: TSTEER = 2.0).
    pub steer_period_s: f64,
    /// First rate command at ignition = `ignition_rate_gain` x ACPS error, 1/s (seed: 1/2).
    pub ignition_rate_gain: f64,
    /// Deflection-command limit, rad (the actuator's 4 deg position limit) [RECON: the seed
    /// does not clamp; the actuator saturates there anyway].
    pub command_limit_rad: f64,
    /// Sign of the A_S term.
    pub accel_feedback: AccelFeedbackSign,
    /// Source of the rate commands (seed: its own steering loop).
    pub steering: TvcSteering,
    /// Engines burning.
    pub engines: EngineSet,
}

impl GimbalTvcConfig {
    /// The seed's constants, converted to SI, with the corrected A_S sign and both engines.
    #[must_use]
    pub fn seed() -> Self {
        Self {
            k_s: 0.1,
            k_a: 1.5f64.to_radians() / FT,
            k_b_pitch: 4.73,
            k_b_yaw: 4.73,
            k_c_pitch: 0.78,
            k_c_yaw: 0.78,
            k_d: 0.02,
            k_e: 5.0,
            k_rl: 1f64.to_radians(),
            rate_period_s: 0.1,
            steer_period_s: 2.0,
            ignition_rate_gain: 0.5,
            command_limit_rad: 4f64.to_radians(),
            accel_feedback: AccelFeedbackSign::Corrected,
            steering: TvcSteering::ExternalDeltaV,
            engines: EngineSet::Both,
        }
    }
}

impl Default for GimbalTvcConfig {
    fn default() -> Self {
        Self::seed()
    }
}

/// Deflection commands to the four actuators, rad.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct GimbalCommands {
    /// Left engine pitch.
    pub pitch_left: f64,
    /// Right engine pitch.
    pub pitch_right: f64,
    /// Left engine yaw.
    pub yaw_left: f64,
    /// Right engine yaw.
    pub yaw_right: f64,
}

/// Trim estimates input about 5 s before ignition (delta_PEST, delta_YEST, delta_REST), rad.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TrimEstimate {
    /// Pitch trim, rad.
    pub pitch: f64,
    /// Yaw trim, rad.
    pub yaw: f64,
    /// Roll (differential pitch) trim, rad.
    pub roll: f64,
}

/// Burn phase of the sequencer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TvcPhase {
    /// Not initialised.
    Idle,
    /// INITIALIZATION done (V_GO and trim estimates loaded).
    Initialized,
    /// ENGINE TRIM commanded (about 5 s before ignition).
    Trimmed,
    /// Engine on: rate and steering loops running.
    Burning,
}

/// State of the gimballed TVC (public for analysis and telemetry).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GimbalTvcState {
    /// Sequencer phase.
    pub phase: TvcPhase,
    /// Pitch filter output dd_P, rad.
    pub dd_p: f64,
    /// Yaw filter output dd_Y, rad.
    pub dd_y: f64,
    /// Roll damper output dd_R, rad.
    pub dd_r: f64,
    /// Pitch trim, rad.
    pub trim_p: f64,
    /// Yaw trim, rad.
    pub trim_y: f64,
    /// Roll trim, rad.
    pub trim_r: f64,
    /// Pitch rate command, rad/s.
    pub rate_cmd_p: f64,
    /// Yaw rate command, rad/s.
    pub rate_cmd_y: f64,
    /// Unit vector of V_GO (stable member).
    pub u_vgo: Vector3<f64>,
    /// Velocity to be gained, stable member, m/s.
    pub v_g: Vector3<f64>,
    /// Sensed delta-v accumulated since the last steering pass, stable member, m/s.
    pub dv_accum: Vector3<f64>,
    /// Time to the next steering pass, s.
    pub t_steer: f64,
}

/// The gimballed-engine TVC autopilot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GimbalTvc {
    /// Constants.
    pub cfg: GimbalTvcConfig,
    /// State.
    pub state: GimbalTvcState,
}

impl GimbalTvc {
    /// A new, idle autopilot.
    #[must_use]
    pub fn new(cfg: GimbalTvcConfig) -> Self {
        Self {
            cfg,
            state: GimbalTvcState {
                phase: TvcPhase::Idle,
                dd_p: 0.0,
                dd_y: 0.0,
                dd_r: 0.0,
                trim_p: 0.0,
                trim_y: 0.0,
                trim_r: 0.0,
                rate_cmd_p: 0.0,
                rate_cmd_y: 0.0,
                u_vgo: Vector3::x(),
                v_g: Vector3::zeros(),
                dv_accum: Vector3::zeros(),
                t_steer: cfg.steer_period_s,
            },
        }
    }

    /// INITIALIZATION: load V_GO (stable member, m/s) and the trim estimates.
    /// `dd_P = dd_Y = 0`, trims = estimates, `U_VGO = V_GO/|V_GO|`, `V_G = V_GO`.
    /// A zero V_GO keeps the previous unit vector (the steering then commands no rate).
    pub fn initialize(&mut self, v_go_sm: &Vector3<f64>, trim: &TrimEstimate) {
        let s = &mut self.state;
        s.dd_p = 0.0;
        s.dd_y = 0.0;
        s.dd_r = 0.0;
        s.trim_p = trim.pitch;
        s.trim_y = trim.yaw;
        s.trim_r = trim.roll;
        if let Some(u) = v_go_sm.try_normalize(0.0) {
            s.u_vgo = u;
        }
        s.v_g = *v_go_sm;
        s.dv_accum = Vector3::zeros();
        s.rate_cmd_p = 0.0;
        s.rate_cmd_y = 0.0;
        s.t_steer = self.cfg.steer_period_s;
        s.phase = TvcPhase::Initialized;
    }

    fn mix(&self, pc: f64, yc: f64, rc: f64) -> GimbalCommands {
        let lim = self.cfg.command_limit_rad;
        let c = |x: f64| x.clamp(-lim, lim);
        match self.cfg.engines {
            EngineSet::Both => GimbalCommands {
                pitch_left: c(pc - rc),
                pitch_right: c(pc + rc),
                yaw_left: c(yc),
                yaw_right: c(yc),
            },
            EngineSet::LeftOnly => GimbalCommands {
                pitch_left: c(pc),
                yaw_left: c(yc),
                ..Default::default()
            },
            EngineSet::RightOnly => GimbalCommands {
                pitch_right: c(pc),
                yaw_right: c(yc),
                ..Default::default()
            },
        }
    }

    /// ENGINE TRIM (about 5 s before ignition): the trim deflections
    /// `delta_PL = delta_PTRIM - delta_RTRIM`, `delta_PR = delta_PTRIM + delta_RTRIM`,
    /// `delta_YL = delta_YR = delta_YTRIM`.
    pub fn engine_trim(&mut self) -> GimbalCommands {
        self.state.phase = TvcPhase::Trimmed;
        let s = self.state;
        self.mix(s.trim_p, s.trim_y, s.trim_r)
    }

    /// IGNITION (after the engine is on): `TSTEER = 2 s`, first rate commands from the ACPS
    /// attitude errors, `theta'_C = Theta/2`, `psi'_C = Psi/2`, limited to `K_RL`.
    ///
    /// `att_err_body` is the body attitude relative to the commanded burn attitude (rad,
    /// `attitude::attitude_error_body`), so the seed's Theta (commanded minus actual) is
    /// `-att_err_body.y` and Psi is `-att_err_body.z`: the commands remove the error in 2 s.
    pub fn ignite(&mut self, att_err_body: &Vector3<f64>) {
        let k = self.cfg.ignition_rate_gain;
        let rl = self.cfg.k_rl;
        let s = &mut self.state;
        s.t_steer = self.cfg.steer_period_s;
        s.rate_cmd_p = (-k * att_err_body.y).clamp(-rl, rl);
        s.rate_cmd_y = (-k * att_err_body.z).clamp(-rl, rl);
        s.dv_accum = Vector3::zeros();
        s.phase = TvcPhase::Burning;
    }

    /// The deflection commands at the current trims (`delta_TRIM` of each channel, mixed
    /// as in ENGINE TRIM): where the engines point when the rate loop is at rest, i.e. the
    /// thrust direction that balances the moment about the centre of mass.
    #[must_use]
    pub fn trim_commands(&self) -> GimbalCommands {
        let s = self.state;
        self.mix(s.trim_p, s.trim_y, s.trim_r)
    }

    /// Rate commands from outside ([`TvcSteering::Commanded`]): body rates (rad/s), of which
    /// the pitch (y) and yaw (z) components become `theta'_C` and `psi'_C`, limited to
    /// `K_RL` (the seed's limit on its own steering commands, 9.7.4.2 section 5.4).
    pub fn command_rates(&mut self, rate_body: &Vector3<f64>) {
        let rl = self.cfg.k_rl;
        self.state.rate_cmd_p = rate_body.y.clamp(-rl, rl);
        self.state.rate_cmd_y = rate_body.z.clamp(-rl, rl);
    }

    /// STEERING (every 2 s during the burn), with the delta-v sensed over the last steering
    /// period `dv_sm` (stable member, m/s) and the stable-member-to-body matrix `smb`:
    /// `V_G -= dV`, `A = dV/T`, `E_A = U_VGO x (K_S V_G - A)` (corrected sign),
    /// `RATE = K_A [SMB] E_A`, `theta'_C = RATE_y`, `psi'_C = RATE_z`, limited to K_RL.
    pub fn steering(&mut self, dv_sm: &Vector3<f64>, smb: &Matrix3<f64>) {
        let c = self.cfg;
        let s = &mut self.state;
        s.v_g -= dv_sm;
        let a = dv_sm / c.steer_period_s;
        let a_c = c.k_s * s.u_vgo.cross(&s.v_g);
        let a_s = match c.accel_feedback {
            AccelFeedbackSign::Corrected => s.u_vgo.cross(&a),
            AccelFeedbackSign::AsPrinted => a.cross(&s.u_vgo),
        };
        let rate = c.k_a * (smb * (a_c - a_s));
        s.rate_cmd_p = rate.y.clamp(-c.k_rl, c.k_rl);
        s.rate_cmd_y = rate.z.clamp(-c.k_rl, c.k_rl);
    }

    /// RATE LOOP (every 0.1 s while burning): body rates from the rate gyros (rad/s, body
    /// axes), the delta-v sensed since the previous pass (stable member, m/s), and `smb`.
    /// Performs STEERING when TSTEER runs out (at `<= 0` with a 1e-9 s tolerance, for an
    /// exact 2-s cycle). Returns the actuator commands. Before ignition it returns the trim.
    pub fn rate_loop(
        &mut self,
        rates_body: &Vector3<f64>,
        dv_sm: &Vector3<f64>,
        smb: &Matrix3<f64>,
    ) -> GimbalCommands {
        if self.state.phase != TvcPhase::Burning {
            let s = self.state;
            return self.mix(s.trim_p, s.trim_y, s.trim_r);
        }
        let c = self.cfg;
        let (roll, pitch, yaw) = (rates_body.x, rates_body.y, rates_body.z);
        let s = &mut self.state;
        let e_p = pitch - s.rate_cmd_p;
        s.dd_p = c.k_b_pitch * e_p + c.k_c_pitch * s.dd_p;
        s.trim_p += c.k_d * s.dd_p;
        let pc = s.trim_p + s.dd_p;
        let e_y = yaw - s.rate_cmd_y;
        s.dd_y = c.k_b_yaw * e_y + c.k_c_yaw * s.dd_y;
        s.trim_y += c.k_d * s.dd_y;
        let yc = s.trim_y + s.dd_y;
        let rc = if c.engines == EngineSet::Both {
            s.dd_r = c.k_e * roll;
            s.trim_r += c.k_d * s.dd_r;
            s.trim_r + s.dd_r
        } else {
            0.0
        };
        s.dv_accum += dv_sm;
        s.t_steer -= c.rate_period_s;
        if s.t_steer <= 1e-9 && c.steering == TvcSteering::ExternalDeltaV {
            s.t_steer = c.steer_period_s;
            let dv = s.dv_accum;
            s.dv_accum = Vector3::zeros();
            self.steering(&dv, smb);
        }
        self.mix(pc, yc, rc)
    }

    /// Velocity to be gained, stable member, m/s (as of the last steering pass).
    #[must_use]
    pub fn velocity_to_be_gained(&self) -> Vector3<f64> {
        self.state.v_g
    }
}

/// Roll control by ACPS during single-engine burns (seed 9.7 intro, control item 2: a
/// single engine cannot roll the vehicle): the 9.7.4.1 phase-plane axis on roll, at the
/// 0.1 s rate-loop period, with the roll jets' control acceleration `V` (rad/s^2). It also
/// absorbs the roll disturbance torque of the single engine (its disturbance estimate).
#[derive(Debug, Clone, PartialEq)]
pub struct SingleEngineRoll {
    axis: PhasePlaneAxis,
    v: f64,
}

impl SingleEngineRoll {
    /// Roll channel with Table I constants (sample period = rate-loop period) and roll
    /// control acceleration `v_rad_s2` (non-positive values are replaced by a tiny one).
    #[must_use]
    pub fn new(constants: PhasePlaneConstants, v_rad_s2: f64) -> Self {
        Self {
            axis: PhasePlaneAxis::new(constants),
            v: if v_rad_s2.is_finite() && v_rad_s2 > 0.0 {
                v_rad_s2
            } else {
                1e-12
            },
        }
    }

    /// One sample: roll attitude error (rad) and roll rate error (rad/s). Returns the roll
    /// torque sense and on-time for `JetSelector::combine`.
    pub fn update(&mut self, roll_err: f64, roll_rate_err: f64) -> AxisFiring {
        self.axis.update(roll_err / self.v, roll_rate_err / self.v)
    }

    /// The phase-plane axis.
    #[must_use]
    pub fn axis(&self) -> &PhasePlaneAxis {
        &self.axis
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn actuator_limits_hold_and_small_signal_is_second_order() {
        let mut a = GimbalActuator::new(GimbalActuatorParams::default(), 0.0);
        let p = a.params;
        // Large step: all three limits bind, none is exceeded.
        for _ in 0..300 {
            a.step(10f64.to_radians(), 0.01);
            assert!(a.delta.abs() <= p.position_limit_rad + 1e-15);
            assert!(a.delta_dot.abs() <= p.rate_limit_rad_s + 1e-15);
            assert!(a.delta_ddot.abs() <= p.accel_limit_rad_s2 + 1e-15);
        }
        assert!((a.delta - p.position_limit_rad).abs() < 1e-12);
        // Small step (0.01 deg < 35/K deg: linear): settles to the command.
        let mut a = GimbalActuator::new(p, 0.0);
        let cmd = 0.01f64.to_radians();
        for _ in 0..400 {
            a.step(cmd, 0.01);
        }
        assert!((a.delta - cmd).abs() < 1e-4 * cmd, "{} {cmd}", a.delta);
    }

    #[test]
    fn steering_sign_reduces_cross_velocity() {
        // V_G wants velocity along +z (down) in addition to +x: rotate the thrust toward +z,
        // i.e. a negative pitch rate (rotation about -y takes x toward +z).
        let mut tvc = GimbalTvc::new(GimbalTvcConfig::seed());
        tvc.initialize(&Vector3::new(100.0, 0.0, 0.0), &TrimEstimate::default());
        tvc.state.v_g = Vector3::new(100.0, 0.0, 0.05);
        tvc.ignite(&Vector3::zeros());
        tvc.steering(&Vector3::zeros(), &Matrix3::identity());
        assert!(tvc.state.rate_cmd_p < 0.0);
        // A sensed acceleration already along +z commands a positive pitch rate.
        let mut tvc2 = tvc;
        tvc2.state.v_g = Vector3::new(100.0, 0.0, 0.0);
        tvc2.steering(&Vector3::new(0.0, 0.0, 0.02), &Matrix3::identity());
        assert!(tvc2.state.rate_cmd_p > 0.0);
        // As printed, the acceleration term has the other sign.
        let mut tvc3 = tvc;
        tvc3.cfg.accel_feedback = AccelFeedbackSign::AsPrinted;
        tvc3.state.v_g = Vector3::new(100.0, 0.0, 0.0);
        tvc3.steering(&Vector3::new(0.0, 0.0, 0.02), &Matrix3::identity());
        assert!(tvc3.state.rate_cmd_p < 0.0);
    }

    #[test]
    fn commanded_rates_are_limited_and_replace_the_steering_pass() {
        let mut cfg = GimbalTvcConfig::seed();
        cfg.steering = TvcSteering::Commanded;
        let mut tvc = GimbalTvc::new(cfg);
        tvc.initialize(&Vector3::new(100.0, 0.0, 0.0), &TrimEstimate::default());
        tvc.ignite(&Vector3::zeros());
        tvc.command_rates(&Vector3::new(0.3, 1e-3, -1.0));
        assert_eq!(tvc.state.rate_cmd_p, 1e-3);
        assert_eq!(tvc.state.rate_cmd_y, -cfg.k_rl);
        // A whole 2-s steering period with a cross velocity the seed loop would steer on:
        // the commands stay the caller's.
        tvc.state.v_g = Vector3::new(100.0, 0.0, 1.0);
        for _ in 0..25 {
            tvc.rate_loop(
                &Vector3::zeros(),
                &Vector3::new(0.06, 0.0, 0.0),
                &Matrix3::identity(),
            );
        }
        assert_eq!(tvc.state.rate_cmd_p, 1e-3);
        assert_eq!(tvc.state.rate_cmd_y, -cfg.k_rl);
        // The seed loop on the same input replaces them.
        let mut seed = tvc;
        seed.cfg.steering = TvcSteering::ExternalDeltaV;
        for _ in 0..25 {
            seed.rate_loop(
                &Vector3::zeros(),
                &Vector3::new(0.06, 0.0, 0.0),
                &Matrix3::identity(),
            );
        }
        assert!(seed.state.rate_cmd_p < 0.0, "{}", seed.state.rate_cmd_p);
        // The trim commands mix the trims only.
        tvc.state.trim_p = 0.01;
        tvc.state.trim_r = 0.002;
        tvc.state.dd_p = 0.5;
        let t = tvc.trim_commands();
        assert!((t.pitch_left - 0.008).abs() < 1e-15 && (t.pitch_right - 0.012).abs() < 1e-15);
    }

    #[test]
    fn rate_filter_dc_gain_and_sequencing() {
        let mut tvc = GimbalTvc::new(GimbalTvcConfig::seed());
        tvc.initialize(
            &Vector3::new(50.0, 0.0, 0.0),
            &TrimEstimate {
                pitch: 0.01,
                yaw: -0.005,
                roll: 0.001,
            },
        );
        let trim = tvc.engine_trim();
        assert!(
            (trim.pitch_left - 0.009).abs() < 1e-15 && (trim.pitch_right - 0.011).abs() < 1e-15
        );
        assert_eq!(trim.yaw_left, -0.005);
        tvc.ignite(&Vector3::new(0.0, 0.004, -0.002));
        assert!((tvc.state.rate_cmd_p + 0.002).abs() < 1e-15);
        assert!((tvc.state.rate_cmd_y - 0.001).abs() < 1e-15);
        // Constant rate error with the trim integrator frozen: dd -> K_B/(1-K_C) E = 21.5 E.
        tvc.cfg.k_d = 0.0;
        tvc.state.rate_cmd_p = 0.0;
        let mut cmd = GimbalCommands::default();
        for _ in 0..19 {
            cmd = tvc.rate_loop(
                &Vector3::new(0.0, 1e-4, 0.0),
                &Vector3::zeros(),
                &Matrix3::identity(),
            );
        }
        let dc = 4.73 / (1.0 - 0.78);
        assert!(
            (tvc.state.dd_p - dc * 1e-4).abs() < 0.02 * dc * 1e-4,
            "{}",
            tvc.state.dd_p
        );
        assert!((cmd.pitch_left - (0.01 + tvc.state.dd_p - tvc.state.trim_r)).abs() < 1e-12);
    }
}

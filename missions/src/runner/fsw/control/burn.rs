//! One guided burn of the flight plan: prethrust, alignment, ignition, gimballed TVC with
//! cut-off at the predicted time (OMPS), and ACPS translation (ACPS burns and residual
//! nulling after an OMPS cut-off).
//!
//! Sequence of events (9.7.3 "sequence of events", 9.7.4.2 "sequencing"), OMPS:
//! 1. **Prethrust** at `at - align`: the velocity to be gained `v_g` (Delta-V mode: the
//!    commanded LVLH delta-v in the LVLH frame of the navigated state predicted to
//!    ignition; Lambert mode: the required velocity of the Lambert arc from the predicted
//!    ignition point to the aim point, minus the predicted velocity), the engine trim through
//!    the estimated centre of mass, and the burn attitude that puts the trimmed thrust along
//!    `v_g` with the least rotation; the coast DAP maneuvers there.
//! 2. **Ignition** at `at`: `v_g` recomputed from the navigated state, the TVC initialised
//!    with it and the trim, the engines ignited at their trim deflections; the DAP drifts
//!    (the gimbals steer pitch and yaw and damp roll).
//! 3. **Steering** every rate-loop pass (0.1 s): `v_g -= dv_sensed`; in Lambert mode `v_g`
//!    is re-solved from the navigated state every steering pass (2 s) (the real-time
//!    required-velocity mode). With `[control] tvc_steering = "cross_product"` (default) the
//!    pass's pitch and yaw rate commands are the 9.7.3 cross-product steering command
//!    `omega_c = k_steer unit(thrust) x unit(v_g)` (digest 3.5) in body axes (the 9.7.3
//!    checklist's "frame transformation of omega_c to the autopilot"), from `steer_start`
//!    (Delta t_t2) after ignition, zero once `t_go < steer_cutoff` (Delta t_cut-off, digest
//!    3.8 step 8); the thrust direction is the trimmed thrust axis through the navigated
//!    attitude plus the sensed direction's mean offset from it. With `"external_delta_v"`
//!    the 9.7.4.2 steering loop of the TVC commands them every 2 s. The TVC rate loop
//!    commands the gimbals.
//! 4. **Cut-off**: when the time to go `t_go = (v_g' - dv_tail)/a` (cross-product steering:
//!    `v_g'` the part of `v_g` along the pass's sensed delta-v, as 9.7.3's `v_g . Dv / |Dv|`,
//!    the part across the thrust is not gained by burning longer; External Delta-V steering:
//!    `v_g' = |v_g|`, 9.7.4.2 gives no t_go; a: the sensed acceleration fitted over the
//!    last passes; `dv_tail = a t_tail / 2`, the impulse of the linear tail-off ramp) falls
//!    inside the next pass, the cut-off is commanded at exactly `t + t_go`, inside the pass.
//! 5. **Residual nulling** after the tail-off: a residual `|v_g|` above the threshold is
//!    flown off by ACPS translation with attitude hold.

use super::control_err;
use super::hardware::{MassEstimate, burn_trim, thrust_direction_body};
use crate::error::MissionError;
use crate::model::{BurnTarget, ControlSettings, OmpsSteering};
use gnc::attitude::quat::{attitude_error_body, q_eci_to_lvlh};
use gnc::control::translation::AcpsDeltaV;
use gnc::control::tvc_gimbal::{
    EngineSet, GimbalCommands, GimbalTvc, GimbalTvcConfig, TrimEstimate, TvcSteering,
};
use gnc::guidance::steering::omega_c;
use gnc::nav::powered::InertialState;
use gnc::precision::{PrecisionConfig, ZonalGravity};
use gnc::targeting::lambert::{LambertProblem, lambert};
use gnc::targeting::{PrecisionRvProblem, precision_required_velocity};
use nalgebra::{Unit, UnitQuaternion, Vector3};
use vehicles::model::VehicleModel;

/// Where the burn is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Stage {
    /// Maneuvering to the burn attitude (OMPS), waiting for ignition.
    Align,
    /// Engines on (OMPS).
    Burning,
    /// Cut-off commanded at `t_cut_s`; waiting for the tail-off to end.
    TailOff {
        /// Cut-off command time, s.
        t_cut_s: f64,
    },
    /// ACPS translation (ACPS burns, residual nulling).
    Translating,
    /// Complete.
    Done,
}

/// OMPS part of a burn.
#[derive(Debug, Clone)]
pub struct Omps {
    /// Engines (indices into the vehicle's engines).
    pub engines: Vec<usize>,
    /// The left engine (negative body y), for the TVC's roll mixing.
    pub left: Option<usize>,
    /// The TVC autopilot.
    pub tvc: GimbalTvc,
    /// Trim (pitch, yaw, roll) rad.
    pub trim: (f64, f64, f64),
    /// Unit resultant thrust at trim, body axes.
    pub thrust_body: Vector3<f64>,
    /// Longest tail-off of the burn's engines, s.
    pub tail_off_s: f64,
    /// Recent sensed accelerations (m/s^2), newest last.
    accel: Vec<f64>,
    /// Cross-product steering stopped (t_go < Delta t_cut-off; digest 3.8 step 8).
    steering_stopped: bool,
    /// The deflections commanded for the pass now ending (per engine, rad).
    last_defl: Vec<(f64, f64)>,
    /// Mean offset of the sensed thrust direction from the one the commanded deflections
    /// predict, body axes (cross-product steering).
    offset_body: Vector3<f64>,
    /// Passes in `offset_body`.
    offset_n: f64,
}

impl Omps {
    /// The TVC's four actuator commands as (engine, pitch, yaw) for the burn's engines: the
    /// left engine (or the only one, when it is the left) takes the left commands.
    fn per_engine(&self, c: &GimbalCommands) -> Vec<(usize, f64, f64)> {
        self.engines
            .iter()
            .map(|&e| {
                if Some(e) == self.left || self.tvc.cfg.engines == EngineSet::LeftOnly {
                    (e, c.pitch_left, c.yaw_left)
                } else {
                    (e, c.pitch_right, c.yaw_right)
                }
            })
            .collect()
    }
}

/// A guided burn in progress.
#[derive(Debug, Clone)]
pub struct Burn {
    /// Index of the command in the flight plan.
    pub index: usize,
    /// Ignition time, s.
    pub t_ign_s: f64,
    /// What to achieve.
    pub target: BurnTarget,
    /// Where it is.
    pub stage: Stage,
    /// Velocity to be gained, ECI, m/s.
    pub vg_eci: Vector3<f64>,
    /// Velocity to be gained at ignition, ECI, m/s.
    pub vg_ignition_eci: Vector3<f64>,
    /// Sensed delta-v since ignition, ECI, m/s.
    pub dv_sensed_eci: Vector3<f64>,
    /// Burn attitude.
    pub q_burn: UnitQuaternion<f64>,
    /// OMPS data (None: an ACPS burn).
    pub omps: Option<Omps>,
    /// ACPS translation (ACPS burns, residual nulling).
    pub acps: Option<AcpsDeltaV>,
    /// When the translation started, s.
    pub t_translate_s: f64,
    /// |v_g| when the cut-off was commanded (OMPS), m/s.
    pub vg_at_cutoff_m_s: Option<f64>,
    /// |v_g| after the tail-off, before nulling (OMPS), m/s.
    pub residual_after_tail_off_m_s: Option<f64>,
    /// Cut-off command time (OMPS), s.
    pub t_cut_s: Option<f64>,
    /// Lambert mode: the offset target (ECI) and arrival time the conic aim uses.
    pub aim: Option<(Vector3<f64>, f64)>,
    /// Last steering pass time (Lambert re-solve), s.
    t_steer_s: f64,
    /// The previous Lambert solution's iteration variable.
    gamma: Option<f64>,
}

/// Gimbal commands per engine (engine, pitch rad, yaw rad) and, when due within the next
/// pass, the time from now to the cut-off (s).
pub type PassCommands = (Vec<(usize, f64, f64)>, Option<f64>);

/// The predicted target state at a time, for Lambert aim points (from the flight
/// software's own estimate of the target).
pub type TargetPredictor<'a> =
    dyn Fn(f64) -> Result<(Vector3<f64>, Vector3<f64>), gnc::GncError> + 'a;

/// The flight software's onboard gravity model (the navigation's), for targeting.
#[derive(Debug, Clone, Copy)]
pub struct Onboard {
    /// mu, m^3/s^2.
    pub mu: f64,
    /// Zonal harmonics.
    pub gravity: ZonalGravity,
    /// Precision integrator settings.
    pub precision: PrecisionConfig,
}

/// The aim point (ECI) and arrival time of a Lambert burn, from the predicted target.
fn aim_point(
    target: &BurnTarget,
    t_ign_s: f64,
    t_s: f64,
    predict: &TargetPredictor<'_>,
) -> Result<Option<(Vector3<f64>, f64)>, MissionError> {
    let BurnTarget::Lambert {
        offset_lvlh_m,
        transfer_time_s,
        ..
    } = *target
    else {
        return Ok(None);
    };
    let t_arr = t_ign_s + transfer_time_s;
    let (rt, vt) =
        predict(t_arr).map_err(control_err(t_s, "target prediction to the aim point"))?;
    Ok(Some((
        rt + q_eci_to_lvlh(&rt, &vt).inverse() * offset_lvlh_m,
        t_arr,
    )))
}

/// 9.7.1.2 precision required velocity at prethrust: the offset target `r1c` that a conic
/// Lambert aim must use so that the finite burn and the coast in the onboard (zonal) gravity
/// field reach the aim point (the real-time mode then aims its conic Lambert at `r1c`).
fn offset_target(
    at_ign: &InertialState,
    r_aim: Vector3<f64>,
    t_arr: f64,
    thrust_accel_mps2: f64,
    onboard: &Onboard,
    cfg: &ControlSettings,
) -> Result<Vector3<f64>, MissionError> {
    let p = PrecisionRvProblem {
        mu: onboard.mu,
        t0_s: at_ign.t_s,
        r0_eci: at_ign.r_eci_m,
        v0_eci: at_ign.v_eci_mps,
        t1_s: t_arr,
        r1_eci: r_aim,
        thrust_accel_mps2,
        n_rev: 0,
        branch: gnc::targeting::LambertBranch::SmallerGamma,
        eps_conv_m: cfg.precision_aim_convergence_m,
        n_max: cfg.precision_aim_iterations,
        eps_theta_t: 0.01,
        precision: onboard.precision,
    };
    let s = precision_required_velocity(&p, Some(&onboard.gravity)).map_err(control_err(
        at_ign.t_s,
        "precision required velocity (offset target)",
    ))?;
    Ok(s.r1_offset_target_eci)
}

/// The velocity to be gained at `nav` (state at its own time) for `target`: Delta-V mode,
/// the LVLH delta-v in the LVLH frame of `nav`; Lambert mode, the conic required velocity
/// to `aim` (the offset target) at `t_arr` minus the velocity.
///
/// # Errors
/// [`MissionError::Control`] when the Lambert problem fails.
pub fn velocity_to_be_gained(
    nav: &InertialState,
    target: &BurnTarget,
    aim: Option<(Vector3<f64>, f64)>,
    mu: f64,
    gamma: &mut Option<f64>,
) -> Result<Vector3<f64>, MissionError> {
    match (*target, aim) {
        (BurnTarget::DeltaVEci(dv), _) => Ok(dv),
        (BurnTarget::DeltaVLvlh(dv), _) => {
            let q = q_eci_to_lvlh(&nav.r_eci_m, &nav.v_eci_mps);
            Ok(q.inverse() * dv)
        }
        (BurnTarget::Lambert { .. }, None) => Err(MissionError::Control {
            t_s: nav.t_s,
            what: "Lambert burn without an aim point".to_string(),
            source: gnc::GncError::InvalidInput {
                routine: "lambert_burn",
                name: "aim",
                value: f64::NAN,
                reason: "no aim point",
            },
        }),
        (BurnTarget::Lambert { .. }, Some((r_aim, t_arr))) => {
            let err = control_err(nav.t_s, "Lambert required velocity");
            let mut p = LambertProblem::new(
                mu,
                nav.r_eci_m,
                r_aim,
                t_arr - nav.t_s,
                nav.r_eci_m.cross(&nav.v_eci_mps),
            );
            p.gamma_guess = *gamma;
            let sol = lambert(&p).map_err(&err)?;
            *gamma = Some(sol.gamma0);
            Ok(sol.v0_eci - nav.v_eci_mps)
        }
    }
}

/// The attitude nearest `q_now` that points `thrust_body` along `u_eci`.
#[must_use]
pub fn burn_attitude(
    q_now: &UnitQuaternion<f64>,
    thrust_body: &Vector3<f64>,
    u_eci: &Vector3<f64>,
) -> UnitQuaternion<f64> {
    let t_eci = q_now.inverse() * thrust_body;
    let r = UnitQuaternion::rotation_between(&t_eci, u_eci).unwrap_or_else(|| {
        // Anti-parallel: half a turn about any axis normal to the thrust.
        let n = t_eci.cross(&Vector3::x());
        let n = if n.norm() > 1e-6 {
            n
        } else {
            t_eci.cross(&Vector3::y())
        };
        UnitQuaternion::from_axis_angle(&Unit::new_normalize(n), std::f64::consts::PI)
    });
    *q_now * r.inverse()
}

impl Burn {
    /// Prethrust of an OMPS burn at `nav` (before ignition), or the start of an ACPS burn.
    ///
    /// # Errors
    /// [`MissionError::Control`] when the velocity to be gained cannot be computed.
    #[allow(clippy::too_many_arguments)]
    pub fn prethrust(
        index: usize,
        t_ign_s: f64,
        target: BurnTarget,
        engines: Option<&[usize]>,
        model: &VehicleModel,
        mass: &MassEstimate,
        nav: &InertialState,
        onboard: &Onboard,
        cfg: &ControlSettings,
        acps_accel_mps2: f64,
        predict: &TargetPredictor<'_>,
    ) -> Result<Burn, MissionError> {
        let mu = onboard.mu;
        let mut gamma = None;
        // The navigated state predicted to ignition in the onboard gravity field (a conic
        // prediction is off by metres per second after minutes of J2).
        let at_ign = if t_ign_s > nav.t_s {
            let k = gnc::precision::precision_extrapolate(
                mu,
                &onboard.gravity,
                &onboard.precision,
                nav.r_eci_m,
                nav.v_eci_mps,
                nav.t_s,
                t_ign_s,
            )
            .map_err(control_err(nav.t_s, "prethrust prediction to ignition"))?;
            InertialState {
                t_s: t_ign_s,
                r_eci_m: k.r_eci,
                v_eci_mps: k.v_eci,
                ..*nav
            }
        } else {
            *nav
        };
        let thrust_accel = match engines {
            Some(es) => {
                es.iter().map(|&e| model.engines[e].thrust_n).sum::<f64>()
                    / mass.properties(model).mass_kg
            }
            None => acps_accel_mps2,
        };
        let aim = match aim_point(&target, t_ign_s, nav.t_s, predict)? {
            Some((r_aim, t_arr)) => Some((
                offset_target(&at_ign, r_aim, t_arr, thrust_accel, onboard, cfg)?,
                t_arr,
            )),
            None => None,
        };
        let vg = velocity_to_be_gained(&at_ign, &target, aim, mu, &mut gamma)?;
        let omps = engines.map(|engines| {
            let left = engines
                .iter()
                .copied()
                .filter(|_| engines.len() == 2)
                .min_by(|&a, &b| {
                    model.engines[a]
                        .position_body_m
                        .y
                        .total_cmp(&model.engines[b].position_body_m.y)
                });
            let cg = mass.properties(model).com_body_m;
            let (trim, thrust_body) = burn_trim(model, engines, left, &cg);
            let mut tvc_cfg = GimbalTvcConfig::seed();
            if engines.len() == 1 {
                tvc_cfg.engines = if model.engines[engines[0]].position_body_m.y < 0.0 {
                    EngineSet::LeftOnly
                } else {
                    EngineSet::RightOnly
                };
            }
            tvc_cfg.steering = match cfg.tvc_steering {
                OmpsSteering::CrossProduct => TvcSteering::Commanded,
                OmpsSteering::ExternalDeltaV => TvcSteering::ExternalDeltaV,
            };
            Omps {
                engines: engines.to_vec(),
                left,
                tvc: GimbalTvc::new(tvc_cfg),
                trim,
                thrust_body,
                tail_off_s: engines
                    .iter()
                    .map(|&e| model.engines[e].transients.tail_off_s)
                    .fold(0.0, f64::max),
                accel: Vec::new(),
                steering_stopped: false,
                last_defl: Vec::new(),
                offset_body: Vector3::zeros(),
                offset_n: 0.0,
            }
        });
        let q_burn = match &omps {
            Some(o) => burn_attitude(
                &nav.q_eci_to_body,
                &o.thrust_body,
                &vg.try_normalize(0.0).unwrap_or_else(Vector3::x),
            ),
            None => nav.q_eci_to_body,
        };
        Ok(Burn {
            index,
            t_ign_s,
            target,
            stage: if omps.is_some() {
                Stage::Align
            } else {
                Stage::Translating
            },
            vg_eci: vg,
            vg_ignition_eci: vg,
            dv_sensed_eci: Vector3::zeros(),
            q_burn,
            acps: omps.is_none().then(|| AcpsDeltaV::new(vg)),
            omps,
            t_translate_s: nav.t_s,
            vg_at_cutoff_m_s: None,
            residual_after_tail_off_m_s: None,
            t_cut_s: None,
            aim,
            t_steer_s: nav.t_s,
            gamma,
        })
    }

    /// Ignition (OMPS): recompute `v_g` from the navigated state, initialise the TVC.
    /// Returns each engine's (pitch, yaw) trim deflection.
    ///
    /// # Errors
    /// As [`velocity_to_be_gained`].
    pub fn ignite(
        &mut self,
        nav: &InertialState,
        mu: f64,
    ) -> Result<Vec<(usize, f64, f64)>, MissionError> {
        self.vg_eci = velocity_to_be_gained(nav, &self.target, self.aim, mu, &mut self.gamma)?;
        self.vg_ignition_eci = self.vg_eci;
        self.t_steer_s = nav.t_s;
        self.stage = Stage::Burning;
        let att_err = attitude_error_body(&nav.q_eci_to_body, &self.q_burn);
        let Some(o) = self.omps.as_mut() else {
            return Ok(Vec::new());
        };
        let (p, y, r) = o.trim;
        o.tvc.initialize(
            &self.vg_eci,
            &TrimEstimate {
                pitch: p,
                yaw: y,
                roll: r,
            },
        );
        let cmds = o.tvc.engine_trim();
        o.tvc.ignite(&att_err);
        let per = o.per_engine(&cmds);
        o.last_defl = per.iter().map(|&(_, p, y)| (p, y)).collect();
        Ok(per)
    }

    /// One TVC rate-loop pass while burning: returns the gimbal commands per engine and,
    /// when the cut-off falls inside the next pass, its time from now (s).
    ///
    /// With cross-product steering (`cfg.tvc_steering`), the rate commands of the pass are
    /// the 9.7.3 omega_c of the thrust direction (the prethrust trimmed thrust axis through
    /// the navigated attitude, plus the sensed direction's mean offset from the direction
    /// the commanded deflections predict) against `v_g`, in body axes; zero once `t_go`
    /// falls below Delta t_cut-off (see the module docs).
    ///
    /// # Errors
    /// As [`velocity_to_be_gained`] (Lambert mode re-solves `v_g`).
    #[allow(clippy::too_many_arguments)]
    pub fn rate_pass(
        &mut self,
        nav: &InertialState,
        dv_eci: &Vector3<f64>,
        omega_body: &Vector3<f64>,
        dt_s: f64,
        mu: f64,
        model: &VehicleModel,
        cfg: &ControlSettings,
    ) -> Result<PassCommands, MissionError> {
        self.dv_sensed_eci += dv_eci;
        self.vg_eci -= dv_eci;
        let Some(period) = self.omps.as_ref().map(|o| o.tvc.cfg.rate_period_s) else {
            return Ok((Vec::new(), None));
        };
        let steer = self.omps.as_ref().map_or(2.0, |o| o.tvc.cfg.steer_period_s);
        if matches!(self.target, BurnTarget::Lambert { .. })
            && nav.t_s - self.t_steer_s >= steer - 1e-9
        {
            self.t_steer_s = nav.t_s;
            self.vg_eci = velocity_to_be_gained(nav, &self.target, self.aim, mu, &mut self.gamma)?;
        }
        let o = self.omps.as_mut().expect("checked above");
        if dt_s > 0.0 {
            o.accel.push(dv_eci.norm() / dt_s);
            if o.accel.len() > 5 {
                o.accel.remove(0);
            }
        }
        // Acceleration: a least-squares line through the recent passes' sensed accelerations
        // (each the mean over its pass, so centred half a pass back), evaluated at the middle
        // of the remaining burn: the mass loss makes the acceleration grow, and a plain
        // average lags it (9.7.3's acceleration filter, \[RECON] form).
        let n = o.accel.len();
        let centre = |i: usize| -(((n - 1 - i) as f64) + 0.5) * period;
        let (mut sx, mut sy, mut sxx, mut sxy) = (0.0, 0.0, 0.0, 0.0);
        for (i, &y) in o.accel.iter().enumerate() {
            let x = centre(i);
            sx += x;
            sy += y;
            sxx += x * x;
            sxy += x * y;
        }
        let nf = n as f64;
        let den = nf * sxx - sx * sx;
        let slope = if n >= 3 && den > 0.0 {
            (nf * sxy - sx * sy) / den
        } else {
            0.0
        };
        let mean = if n == 0 { 0.0 } else { sy / nf };
        let x_mean = if n == 0 { 0.0 } else { sx / nf };
        let accel_at = |dt_ahead: f64| mean + slope * (dt_ahead - x_mean);
        // Cross-product steering: the velocity still to gain along the thrust (9.7.3's t_go
        // takes v_g . Dv / |Dv|; the part of v_g across the thrust is not gained by burning
        // longer). External Delta-V steering: |v_g| (the 9.7.4.2 design gives no t_go).
        let vg = if o.tvc.cfg.steering == TvcSteering::Commanded {
            let u_thrust = dv_eci
                .try_normalize(0.0)
                .or_else(|| self.vg_eci.try_normalize(0.0))
                .unwrap_or_else(Vector3::x);
            self.vg_eci.dot(&u_thrust).max(0.0)
        } else {
            self.vg_eci.norm()
        };
        let mut cut = None;
        let mut t_go_now = None;
        if mean > 0.0 && n >= 3 {
            let mut t_go = vg / mean;
            for _ in 0..2 {
                let a = accel_at(0.5 * t_go).max(0.5 * mean);
                let tail_dv = 0.5 * a * o.tail_off_s;
                t_go = ((vg - tail_dv) / a).max(0.0);
            }
            t_go_now = Some(t_go);
            // Velocity to be gained pointing backwards: the burn is done.
            let behind = self.vg_eci.dot(&self.vg_ignition_eci) <= 0.0
                || (vg <= 0.0 && o.tvc.cfg.steering == TvcSteering::Commanded);
            if t_go <= period + 1e-9 || behind {
                cut = Some(if behind { 0.0 } else { t_go });
            }
        }
        let smb = nav.q_eci_to_body.to_rotation_matrix().into_inner();
        if o.tvc.cfg.steering == TvcSteering::Commanded {
            let since_ign = nav.t_s - self.t_ign_s;
            // The sensed thrust direction's mean offset from the one the deflections of the
            // ending pass predict (accelerometer bias, trim and geometry errors), body axes:
            // a running mean after the ignition transient.
            if since_ign >= cfg.thrust_offset_start_s - 1e-9
                && let (Some(m), Some(p)) = (
                    (smb * dv_eci).try_normalize(0.0),
                    thrust_direction_body(model, &o.engines, &o.last_defl),
                )
            {
                o.offset_n += 1.0;
                o.offset_body += ((m - p) - o.offset_body) / o.offset_n;
            }
            // 9.7.3 3.8 step 8: steering stops once t_go < Delta t_cut-off.
            if t_go_now.is_some_and(|t| t < cfg.steer_cutoff_s) {
                o.steering_stopped = true;
            }
            // Until Delta t_t2 the rate commands are the 9.7.4.2 IGNITION ones.
            if since_ign >= cfg.steer_start_s - 1e-9 {
                let rate_body = if o.steering_stopped {
                    Vector3::zeros()
                } else {
                    // The thrust direction: the trimmed thrust axis (prethrust) with the
                    // sensed offset, through the navigated attitude. Not the pass's sensed
                    // delta-v: that carries the gimbal's control deflections, whose
                    // thrust-angle response to a rate command has zeros at +-sqrt(T l/I)
                    // (~0.25 rad/s, 9.7.4.2 5.2), unstable in this loop.
                    let d_eci = nav.q_eci_to_body.inverse() * (o.thrust_body + o.offset_body);
                    smb * omega_c(&d_eci, &self.vg_eci, cfg.k_steer_rad_s)
                };
                o.tvc.command_rates(&rate_body);
            }
        }
        // The TVC subtracts its accumulated delta-v at its steering pass: hand it the same
        // v_g as the guidance holds.
        o.tvc.state.v_g = self.vg_eci + o.tvc.state.dv_accum + dv_eci;
        let c = o.tvc.rate_loop(omega_body, dv_eci, &smb);
        let cmds = o.per_engine(&c);
        o.last_defl = cmds.iter().map(|&(_, p, y)| (p, y)).collect();
        Ok((cmds, cut))
    }

    /// After the tail-off: the residual, and the start of ACPS nulling if it exceeds the
    /// threshold (then `true`).
    pub fn after_tail_off(&mut self, t_s: f64, cfg: &ControlSettings) -> bool {
        let residual = self.vg_eci.norm();
        self.residual_after_tail_off_m_s = Some(residual);
        if residual > cfg.residual_threshold_m_s {
            self.acps = Some(AcpsDeltaV::new(self.vg_eci));
            self.stage = Stage::Translating;
            self.t_translate_s = t_s;
            true
        } else {
            self.stage = Stage::Done;
            false
        }
    }
}

//! One vehicle in flight: its hardware, packed state, actuators and integrators.

use super::Action;
use crate::model::{AttitudeHoldMode, IntegratorChoice, Mission, MissionVehicle, Role};
use nalgebra::{UnitQuaternion, Vector3};
use sim::SimError;
use sim::body::{MassProperties, RigidState};
use sim::dynamics::{Environment, Loads};
use sim::integrate::{DenseTrack, Dop853, Dop853Stats, rk4_integrate};
use sim::time::SimTime;
use vehicles::attitude_control::{AttitudeHold, HoldReference, attitude_error_angle, cmg_output};
use vehicles::dynamics::{
    CORE_STATE_LEN, CoreOde, IDX_DV_MAG, VEHICLE_STATE_LEN, VehicleOde, VehicleState, cmg_momentum,
    core_state, gimbals_settled, initial_state, mass_properties, rigid_state, settle_gimbals,
    tank_masses, tidy,
};
use vehicles::model::{MAX_TANKS, VehicleModel};
use vehicles::propulsion::{Actuators, EngineTiming};

/// A vehicle being flown.
pub struct VehicleSim<'m> {
    /// Mission name of the vehicle.
    pub name: String,
    /// Role in the mission.
    pub role: Role,
    /// Hardware (after a hard dock, the orbiter's is the docked stack's).
    pub model: &'m VehicleModel,
    /// The vehicle's own hardware (its vehicle file), stack or not.
    pub own_model: &'m VehicleModel,
    /// Packed state (see `vehicles::dynamics`).
    pub y: VehicleState,
    /// Actuator state.
    pub act: Actuators,
    /// Propellant at the start (kg per tank).
    pub initial_tanks: [f64; MAX_TANKS],
    /// Mass at the start (kg).
    pub initial_mass_kg: f64,
    coast_choice: IntegratorChoice,
    powered_choice: IntegratorChoice,
    coast: Dop853,
    powered: Dop853,
    /// RK4 steps taken.
    pub rk4_steps: usize,
    /// Integration arcs flown powered.
    pub powered_arcs: usize,
    /// Integration arcs flown coasting.
    pub coast_arcs: usize,
    drag_cda_m2: Option<f64>,
    /// The vehicle's own attitude hold (`attitude_hold` of its mission entry), if any.
    pub hold: Option<AttitudeHold>,
    /// What the hold did so far (with `hold`).
    pub hold_stats: Option<HoldStats>,
    hold_event: Option<(&'static str, String)>,
    /// Rigidly attached to another vehicle (the target after a hard dock): not integrated,
    /// its state follows the host's ([`VehicleSim::follow`]).
    pub attached: Option<Attachment>,
    /// The coast trajectory carried across events (DOP853 coast only), while nothing it
    /// was built from has changed.
    track: Option<CoastTrack<'m>>,
    /// Coast tracks started (each a fresh DOP853 start: the others were continued).
    pub coast_tracks: usize,
}

/// A DOP853 coast trajectory carried across the executive's events with its dense output
/// (`sim::integrate::dense`): a flight-software wake-up every 0.08 s that commands nothing
/// costs an interpolation, not a 12-stage step. Valid while the right-hand side is the one
/// it was built with (the same hardware, actuator state and attitude hold) and the vehicle's
/// state is the one it last gave at the time it gave it (no stack merge, contact hand-back
/// or attachment edited it); anything else starts a new track from the state now.
struct CoastTrack<'m> {
    track: Track,
    model: &'m VehicleModel,
    act: Actuators,
    hold: Option<AttitudeHold>,
    /// Time (s) and state of its last answer, as tidied into the vehicle's state.
    t_s: f64,
    y: VehicleState,
}

enum Track {
    /// With an attitude hold: the full state (the CMG momentum changes).
    Full(Box<DenseTrack<VEHICLE_STATE_LEN>>),
    /// Without one: the core state, the momentum held (see `CoreOde`).
    Core(Box<DenseTrack<CORE_STATE_LEN>>, Vector3<f64>),
}

impl CoastTrack<'_> {
    fn continues(
        &self,
        model: &VehicleModel,
        act: &Actuators,
        hold: &Option<AttitudeHold>,
        t_s: f64,
        y: &VehicleState,
    ) -> bool {
        self.t_s == t_s
            && self.y == *y
            && std::ptr::eq(self.model, model)
            && self.act == *act
            && self.hold == *hold
    }
}

/// Where an attached vehicle sits on its host (the docked stack, issue 6).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Attachment {
    /// Index of the host vehicle.
    pub host: usize,
    /// The attached vehicle's centre of mass from the host's structural reference point,
    /// host body axes, m.
    pub com_host_body_m: Vector3<f64>,
    /// Rotation from host body axes to the attached vehicle's body axes.
    pub q_host_to_body: UnitQuaternion<f64>,
}

/// Figures of a vehicle's own attitude hold, taken at the end of every integration arc (the
/// executive's events: at least every telemetry sample and flight-software wake-up).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HoldStats {
    /// The held frame.
    pub mode: AttitudeHoldMode,
    /// Largest angle between the body and the held attitude (rad).
    pub max_error_rad: f64,
    /// Angle between the body and the held attitude at the last arc end (rad).
    pub error_rad: f64,
    /// Largest stored momentum magnitude (N m s).
    pub peak_momentum_nms: f64,
    /// First arc end at which the stored momentum was at the capacity and the law's torque
    /// cut back (s).
    pub first_saturation_s: Option<f64>,
    /// Time flown in arcs that began and ended at capacity (s): the time the gyros could not
    /// load further, to the arcs' resolution.
    pub saturated_s: f64,
    saturated_now: bool,
}

fn dop(choice: &IntegratorChoice) -> Dop853 {
    match *choice {
        IntegratorChoice::Dop853 { tol, max_step_s } => Dop853::new(tol, max_step_s),
        IntegratorChoice::Rk4 { step_s } => Dop853::new(Default::default(), step_s),
    }
}

impl<'m> VehicleSim<'m> {
    /// Mass of the vehicle itself (without an attached stack partner), kg.
    pub fn own_mass_kg(&self) -> f64 {
        mass_properties(self.own_model, &tank_masses(&self.y)).mass_kg
    }

    /// Propellant left in all tanks, kg.
    pub fn propellant_kg(&self) -> f64 {
        tank_masses(&self.y).iter().sum()
    }

    /// An attached vehicle's state from its host's (`host`: the host's rigid state and
    /// centre of mass, host body frame): the rigid motion of the stack.
    pub fn follow(&mut self, host: &RigidState, host_com_body_m: &Vector3<f64>) {
        let Some(a) = self.attached else {
            return;
        };
        let arm_body = a.com_host_body_m - host_com_body_m;
        let q_host_to_eci = host.q_eci_to_body.inverse();
        let rigid = RigidState {
            r_eci: host.r_eci + q_host_to_eci * arm_body,
            v_eci: host.v_eci + q_host_to_eci * host.omega_body.cross(&arm_body),
            q_eci_to_body: a.q_host_to_body * host.q_eci_to_body,
            omega_body: a.q_host_to_body * host.omega_body,
        };
        sim::dynamics::pack_rigid(&rigid, &mut self.y);
    }

    /// A vehicle at its initial state with everything off.
    pub fn new(mv: &'m MissionVehicle, rigid: &RigidState, mission: &Mission) -> VehicleSim<'m> {
        let model = &mv.model;
        let y = initial_state(model, rigid);
        let initial_tanks = tank_masses(&y);
        let hold = match (mv.attitude_hold, model.attitude_control) {
            (Some(mode), Some(control)) => Some(AttitudeHold::new(
                control,
                HoldReference::from_current(
                    mode == AttitudeHoldMode::Lvlh,
                    &rigid.q_eci_to_body,
                    &rigid.r_eci,
                    &rigid.v_eci,
                ),
            )),
            _ => None,
        };
        VehicleSim {
            name: mv.name.clone(),
            role: mv.role,
            model,
            own_model: model,
            y,
            act: Actuators::new(model),
            initial_tanks,
            initial_mass_kg: mass_properties(model, &initial_tanks).mass_kg,
            coast_choice: mission.integrator.coast,
            powered_choice: mission.integrator.powered,
            coast: dop(&mission.integrator.coast),
            powered: dop(&mission.integrator.powered),
            rk4_steps: 0,
            powered_arcs: 0,
            coast_arcs: 0,
            drag_cda_m2: mission
                .environment
                .drag
                .then_some(model.drag.cd * model.drag.area_m2),
            hold,
            hold_event: None,
            attached: None,
            track: None,
            coast_tracks: 0,
            hold_stats: mv
                .attitude_hold
                .filter(|_| hold.is_some())
                .map(|mode| HoldStats {
                    mode,
                    max_error_rad: 0.0,
                    error_rad: 0.0,
                    peak_momentum_nms: 0.0,
                    first_saturation_s: None,
                    saturated_s: 0.0,
                    saturated_now: false,
                }),
        }
    }

    /// Update the hold's figures at the end of an arc `s0` to `s1` (s).
    fn note_hold(&mut self, s0: f64, s1: f64) {
        let (Some(hold), Some(st)) = (self.hold.as_mut(), self.hold_stats.as_mut()) else {
            return;
        };
        let s = rigid_state(&self.y);
        let (q_ref, w_ref) = hold.reference.target(&s.r_eci, &s.v_eci);
        st.error_rad = attitude_error_angle(&s.q_eci_to_body, &q_ref);
        st.max_error_rad = st.max_error_rad.max(st.error_rad);
        let h_body = cmg_momentum(&self.y);
        let h = h_body.norm();
        st.peak_momentum_nms = st.peak_momentum_nms.max(h);
        // Full for the next arc (a mode switch between arcs); saturated: the law's torque is
        // being cut back now.
        let law = cmg_output(
            &hold.control,
            &mass_properties(self.model, &tank_masses(&self.y)).inertia_body_kg_m2,
            &s.q_eci_to_body,
            &s.omega_body,
            &q_ref,
            &w_ref,
            &h_body,
            false,
        );
        let saturated =
            hold.update_full(&h_body, &law.demand_body_nm) && law.demand_body_nm.dot(&h_body) < 0.0;
        if saturated != st.saturated_now {
            self.hold_event = Some(if saturated {
                (
                    "cmg_saturated",
                    format!(
                        "CMG momentum at its capacity ({h:.0} N m s): no torque that loads the \
                         gyros; attitude error {:.3} deg",
                        st.error_rad.to_degrees()
                    ),
                )
            } else {
                (
                    "cmg_unsaturated",
                    format!("CMG momentum below its capacity again ({h:.0} N m s)"),
                )
            });
        }
        if saturated {
            st.first_saturation_s.get_or_insert(s1);
            if st.saturated_now {
                st.saturated_s += s1 - s0;
            }
        }
        st.saturated_now = saturated;
    }

    /// The telemetry event (kind, text) of the hold's last change of saturation, once.
    pub fn take_hold_event(&mut self) -> Option<(&'static str, String)> {
        self.hold_event.take()
    }

    /// Stored CMG momentum magnitude now (N m s; zero without a hold).
    pub fn cmg_momentum_nms(&self) -> f64 {
        cmg_momentum(&self.y).norm()
    }

    /// Rigid-body state now.
    pub fn rigid(&self) -> RigidState {
        rigid_state(&self.y)
    }

    /// Mass properties now.
    pub fn mass_properties(&self) -> MassProperties {
        mass_properties(self.model, &tank_masses(&self.y))
    }

    /// Sensed delta-v magnitude accumulated since the start (m/s).
    pub fn dv_sensed_m_s(&self) -> f64 {
        self.y[IDX_DV_MAG]
    }

    /// Integrator counters: (coast DOP853, powered DOP853).
    pub fn dop_stats(&self) -> (Dop853Stats, Dop853Stats) {
        (self.coast.stats, self.powered.stats)
    }

    /// Integrate from `t0` to exactly `t1` with the actuators held.
    pub fn advance(&mut self, env: &Environment, t0: SimTime, t1: SimTime) -> Result<(), SimError> {
        if t1 <= t0 || self.attached.is_some() {
            return Ok(());
        }
        let (s0, s1) = (t0.secs(), t1.secs());
        let powered =
            self.act.any_thrust(self.model, s0) || !gimbals_settled(self.model, &self.act, &self.y);
        let mut ode = VehicleOde {
            model: self.model,
            env,
            act: &self.act,
            drag_cd_area_m2: self.drag_cda_m2,
            extra: Loads::default(),
            hold: self.hold.as_ref(),
        };
        let (choice, integrator) = if powered {
            self.powered_arcs += 1;
            (self.powered_choice, &mut self.powered)
        } else {
            self.coast_arcs += 1;
            (self.coast_choice, &mut self.coast)
        };
        let dense = !powered && matches!(choice, IntegratorChoice::Dop853 { .. });
        if dense {
            settle_gimbals(self.model, &self.act, &mut self.y);
        } else {
            self.track = None;
        }
        let mut y = if dense {
            let valid = self
                .track
                .as_ref()
                .is_some_and(|c| c.continues(self.model, &self.act, &self.hold, s0, &self.y));
            if !valid {
                self.coast_tracks += 1;
                let track = if self.hold.is_some() {
                    Track::Full(Box::new(DenseTrack::start(
                        integrator, &mut ode, s0, &self.y,
                    )?))
                } else {
                    let h_body_nms = cmg_momentum(&self.y);
                    let mut core = CoreOde {
                        ode: &mut ode,
                        h_body_nms,
                    };
                    let y0 = core_state(&self.y);
                    Track::Core(
                        Box::new(DenseTrack::start(integrator, &mut core, s0, &y0)?),
                        h_body_nms,
                    )
                };
                self.track = Some(CoastTrack {
                    track,
                    model: self.model,
                    act: self.act.clone(),
                    hold: self.hold,
                    t_s: s0,
                    y: self.y,
                });
            }
            match &mut self.track.as_mut().expect("set above").track {
                Track::Full(tr) => tr.state_at(integrator, &mut ode, s1)?,
                Track::Core(tr, h_body_nms) => {
                    let mut core = CoreOde {
                        ode: &mut ode,
                        h_body_nms: *h_body_nms,
                    };
                    let y1 = tr.state_at(integrator, &mut core, s1)?;
                    core.full(&y1)
                }
            }
        } else if self.hold.is_some() {
            match choice {
                IntegratorChoice::Rk4 { step_s } => {
                    let (y, n) = rk4_integrate(&mut ode, s0, &self.y, s1, step_s)?;
                    self.rk4_steps += n;
                    y
                }
                IntegratorChoice::Dop853 { .. } => {
                    integrator.integrate(&mut ode, s0, &self.y, s1)?
                }
            }
        } else {
            // No hold: the momentum states never change; integrate the others alone (so the
            // step control is the one of a vehicle without them, `CoreOde`).
            let mut core = CoreOde {
                ode: &mut ode,
                h_body_nms: cmg_momentum(&self.y),
            };
            let y0 = core_state(&self.y);
            let y1 = match choice {
                IntegratorChoice::Rk4 { step_s } => {
                    let (y, n) = rk4_integrate(&mut core, s0, &y0, s1, step_s)?;
                    self.rk4_steps += n;
                    y
                }
                IntegratorChoice::Dop853 { .. } => integrator.integrate(&mut core, s0, &y0, s1)?,
            };
            core.full(&y1)
        };
        tidy(self.model, &mut y);
        if y.iter().any(|v| !v.is_finite()) {
            return Err(SimError::NonFinite {
                what: format!("state of `{}`", self.name),
                t_s: s1,
                detail: format!("{:?}", y.as_slice()),
            });
        }
        self.y = y;
        if let Some(c) = self.track.as_mut() {
            c.t_s = s1;
            c.y = y;
        }
        self.note_hold(s0, s1);
        Ok(())
    }

    /// Apply an actuator event at `t`; returns the telemetry event (kind, text) it causes.
    pub fn apply(&mut self, action: &Action, t: SimTime) -> Option<(&'static str, String)> {
        let ts = t.secs();
        let names = |idx: &[usize], f: &dyn Fn(usize) -> String| {
            idx.iter().map(|&i| f(i)).collect::<Vec<_>>().join(", ")
        };
        match action {
            Action::Ignite {
                engines,
                pitch_rad,
                yaw_rad,
            } => {
                for &e in engines {
                    self.act.engines[e] = EngineTiming {
                        ignition_s: Some(ts),
                        cutoff_s: None,
                    };
                    if let Some(slot) = self.model.engines[e].gimbal_slot {
                        self.act.gimbal_cmd_rad[slot] = (*pitch_rad, *yaw_rad);
                    }
                }
                Some((
                    "burn_start",
                    format!(
                        "ignition: {}",
                        names(engines, &|i| self.model.engines[i].name.clone())
                    ),
                ))
            }
            Action::Cutoff { engines } => {
                for &e in engines {
                    self.act.engines[e].cutoff_s = Some(ts);
                }
                Some((
                    "burn_end",
                    format!(
                        "cut-off: {} (sensed delta-v so far {:.4} m/s)",
                        names(engines, &|i| self.model.engines[i].name.clone()),
                        self.dv_sensed_m_s()
                    ),
                ))
            }
            Action::JetsOn { jets } => {
                for &j in jets {
                    self.act.jets_on[j] = true;
                }
                Some((
                    "jets_on",
                    format!(
                        "jets on: {}",
                        names(jets, &|i| self.model.jets[i].name.clone())
                    ),
                ))
            }
            Action::JetsOff { jets } => {
                for &j in jets {
                    self.act.jets_on[j] = false;
                }
                Some((
                    "jets_off",
                    format!(
                        "jets off: {}",
                        names(jets, &|i| self.model.jets[i].name.clone())
                    ),
                ))
            }
            Action::Gimbal {
                slot,
                pitch_rad,
                yaw_rad,
            } => {
                if let Some(c) = self.act.gimbal_cmd_rad.get_mut(*slot) {
                    *c = (*pitch_rad, *yaw_rad);
                }
                None
            }
            Action::Kink => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use sim::gravity::Gravity;

    fn coast_mission() -> Mission {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../missions/coast.toml");
        match crate::load::load_mission(&path) {
            Ok(m) => m,
            Err(e) => panic!("{e}"),
        }
    }

    fn env(m: &Mission) -> Environment {
        Environment {
            gravity: Gravity::earth(m.environment.gravity),
            gravity_gradient: m.environment.gravity_gradient,
        }
    }

    fn at(s: f64) -> SimTime {
        SimTime::from_secs_f64(s)
    }

    /// The coast track read every 0.08 s (a DAP's wake-ups) for 3000 s gives the state of one
    /// 3000 s DOP853 arc to well under a millimetre, with the steps of the error control
    /// rather than one per wake-up; an actuator command starts a new track.
    #[test]
    fn regress_coast_track_read_at_dap_rate_matches_one_arc() {
        let m = coast_mission();
        let env = env(&m);
        let rigid = super::super::init::initial_states(&m).expect("initial states");
        for (i, mv) in m.vehicles.iter().enumerate() {
            let mut read = VehicleSim::new(mv, &rigid[i], &m);
            let mut once = VehicleSim::new(mv, &rigid[i], &m);
            let n = 37_500; // 3000 s
            for k in 0..n {
                read.advance(&env, at(k as f64 * 0.08), at((k + 1) as f64 * 0.08))
                    .expect("read");
            }
            once.advance(&env, at(0.0), at(3000.0)).expect("one arc");
            let (a, b) = (read.rigid(), once.rigid());
            assert!(
                (a.r_eci - b.r_eci).norm() < 1e-4,
                "{}",
                (a.r_eci - b.r_eci).norm()
            );
            assert!((a.v_eci - b.v_eci).norm() < 1e-7);
            assert!(a.q_eci_to_body.angle_to(&b.q_eci_to_body) < 1e-9);
            assert!((a.omega_body - b.omega_body).norm() < 1e-12);
            assert_eq!(read.coast_tracks, 1, "{}", mv.name);
            let steps = read.dop_stats().0.accepted;
            assert!(steps < 2_000, "{} steps for {n} reads", steps);
        }
        // Jets on and off: each command restarts the coast from the state then.
        let orbiter = m.vehicles.iter().position(|v| v.role == Role::Orbiter);
        let Some(o) = orbiter else {
            panic!("coast.toml has an orbiter")
        };
        let mut v = VehicleSim::new(&m.vehicles[o], &rigid[o], &m);
        assert!(!v.model.jets.is_empty(), "the orbiter has its ACPS jets");
        v.advance(&env, at(0.0), at(10.0)).expect("coast");
        v.apply(&Action::JetsOn { jets: vec![0] }, at(10.0));
        v.advance(&env, at(10.0), at(10.08)).expect("firing");
        v.apply(&Action::JetsOff { jets: vec![0] }, at(10.08));
        v.advance(&env, at(10.08), at(20.0)).expect("coast");
        assert_eq!(v.coast_tracks, 2);
        assert_eq!(v.powered_arcs, 1);
    }
}

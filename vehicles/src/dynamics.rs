//! The vehicle's equations of motion: the rigid body of `sim::dynamics` with propellant
//! tanks that drain, engines and jets that push, and gimbal actuators that move.
//!
//! State vector (length [`VEHICLE_STATE_LEN`]):
//! `[r_eci (3), v_eci (3), q_eci_to_body (4: i, j, k, w), omega_body (3),
//!   tank propellant (MAX_TANKS), gimbal (MAX_GIMBALLED x [pitch, pitch rate, yaw, yaw rate]),
//!   sensed delta-v vector ECI (3), sensed delta-v magnitude (1),
//!   stored control-moment-gyro momentum, body axes (3)]`.
//!
//! The CMG momentum states stay zero unless the ODE has an attitude hold
//! ([`VehicleOde::hold`], `crate::attitude_control`): then the controller's torque acts on
//! the body and dh/dt = -tau - omega x h.
//!
//! The sensed delta-v states integrate the non-gravitational acceleration (what an ideal
//! accelerometer measures); the magnitude state integrates |a|, which equals
//! Isp g0 ln(m0/m1) for any thrust history (the rocket equation).
//!
//! Mass properties follow the propellant: the dry body plus each tank's propellant as a point
//! mass at the tank centre. The inertia about the moving centre of mass and its time
//! derivative are computed analytically: with J_O the inertia about the structural origin,
//! J = J_O - M P(c), dJ/dt = sum(mdot_i P(p_i)) - Mdot P(c) - M dP(c)/dt, where
//! P(x) = |x|^2 I - x x^T and c the centre of mass.

use crate::attitude_control::{AttitudeHold, cmg_output};
use crate::model::{MAX_GIMBALLED, MAX_TANKS, VehicleModel};
use crate::propulsion::{Actuators, gimbal_axis_rates, gimballed_direction, mass_flow};
use nalgebra::{Matrix3, Quaternion, SVector, UnitQuaternion, Vector3};
use sim::body::{MassProperties, RigidState, parallel_axis};
use sim::dynamics::{
    Environment, IDX_Q, InertialProperties, Loads, kinematics, pack_rates, pack_rigid,
    rigid_body_rates, unpack_rigid,
};
use sim::integrate::Ode;

/// Index of the first tank mass.
pub const IDX_TANKS: usize = 13;
/// Index of the first gimbal state.
pub const IDX_GIMBAL: usize = IDX_TANKS + MAX_TANKS;
/// Index of the sensed delta-v vector.
pub const IDX_DV: usize = IDX_GIMBAL + 4 * MAX_GIMBALLED;
/// Index of the sensed delta-v magnitude.
pub const IDX_DV_MAG: usize = IDX_DV + 3;
/// Index of the stored CMG momentum, body axes (N m s).
pub const IDX_CMG_H: usize = IDX_DV_MAG + 1;
/// Length of the vehicle state vector.
pub const VEHICLE_STATE_LEN: usize = IDX_CMG_H + 3;

/// A packed vehicle state.
pub type VehicleState = SVector<f64, VEHICLE_STATE_LEN>;

/// Length of the state without the CMG momentum: a vehicle without an attitude hold is
/// integrated on it ([`CoreOde`]). DOP853's error norm is an RMS over the components, so three
/// more (constant) components would change every other vehicle's step sizes, and with them
/// results that are sensitive at the 1e-12 level (the skylab mission's braking).
pub const CORE_STATE_LEN: usize = IDX_CMG_H;

/// The state without the CMG momentum.
pub type CoreState = SVector<f64, CORE_STATE_LEN>;

/// The vehicle ODE on [`CoreState`], the CMG momentum held at `h_body_nms`: for a vehicle
/// without an attitude hold (`ode.hold` is `None`), whose momentum states never change.
pub struct CoreOde<'o, 'a> {
    /// The full ODE.
    pub ode: &'o mut VehicleOde<'a>,
    /// The stored momentum, held (N m s, body axes).
    pub h_body_nms: Vector3<f64>,
}

impl CoreOde<'_, '_> {
    /// The full state of a core state.
    pub fn full(&self, y: &CoreState) -> VehicleState {
        let mut full = VehicleState::zeros();
        full.fixed_rows_mut::<CORE_STATE_LEN>(0).copy_from(y);
        full.fixed_rows_mut::<3>(IDX_CMG_H)
            .copy_from(&self.h_body_nms);
        full
    }
}

/// The core part of a full state.
pub fn core_state(y: &VehicleState) -> CoreState {
    y.fixed_rows::<CORE_STATE_LEN>(0).into_owned()
}

impl Ode<CORE_STATE_LEN> for CoreOde<'_, '_> {
    fn derivative(&mut self, t: f64, y: &CoreState) -> CoreState {
        let full = self.full(y);
        core_state(&self.ode.derivative(t, &full))
    }
}

/// Pack an initial state: rigid state, full tanks, gimbals at rest at zero.
pub fn initial_state(model: &VehicleModel, rigid: &RigidState) -> VehicleState {
    let mut y = VehicleState::zeros();
    pack_rigid(rigid, &mut y);
    let tanks = model.initial_tank_masses();
    y.fixed_rows_mut::<MAX_TANKS>(IDX_TANKS)
        .copy_from_slice(&tanks);
    y
}

/// Rigid-body part of a packed state.
pub fn rigid_state(y: &VehicleState) -> RigidState {
    unpack_rigid(y)
}

/// Propellant left in each tank (kg).
pub fn tank_masses(y: &VehicleState) -> [f64; MAX_TANKS] {
    let mut m = [0.0; MAX_TANKS];
    m.copy_from_slice(y.fixed_rows::<MAX_TANKS>(IDX_TANKS).as_slice());
    m
}

/// Gimbal deflections (pitch, yaw) of a slot (rad).
pub fn gimbal_angles(y: &VehicleState, slot: usize) -> (f64, f64) {
    let b = IDX_GIMBAL + 4 * slot;
    (y[b], y[b + 2])
}

/// Stored CMG momentum, body axes (N m s).
pub fn cmg_momentum(y: &VehicleState) -> Vector3<f64> {
    y.fixed_rows::<3>(IDX_CMG_H).into_owned()
}

/// Renormalise the quaternion, clamp gimbal states onto their stops, empty tanks onto zero
/// and the stored CMG momentum onto its capacity after an integration arc (integration error
/// can leave them a hair outside).
pub fn tidy(model: &VehicleModel, y: &mut VehicleState) {
    let q = Quaternion::new(y[IDX_Q + 3], y[IDX_Q], y[IDX_Q + 1], y[IDX_Q + 2]).normalize();
    y.fixed_rows_mut::<4>(IDX_Q).copy_from(&q.coords);
    for k in 0..MAX_TANKS {
        y[IDX_TANKS + k] = y[IDX_TANKS + k].max(0.0);
    }
    if let Some(c) = model.attitude_control {
        let h = cmg_momentum(y);
        if h.norm() > c.momentum_capacity_nms {
            let clamped = h * (c.momentum_capacity_nms / h.norm());
            y.fixed_rows_mut::<3>(IDX_CMG_H).copy_from(&clamped);
        }
    }
    for e in &model.engines {
        if let (Some(g), Some(slot)) = (e.gimbal, e.gimbal_slot) {
            let b = IDX_GIMBAL + 4 * slot;
            for axis in [b, b + 2] {
                y[axis] = y[axis].clamp(-g.limit_rad, g.limit_rad);
                y[axis + 1] = y[axis + 1].clamp(-g.rate_limit_rad_s, g.rate_limit_rad_s);
            }
        }
    }
}

/// Mass properties and the inertia about the structural origin for given tank masses.
pub fn mass_properties(model: &VehicleModel, tanks: &[f64; MAX_TANKS]) -> MassProperties {
    let mut mass = model.dry.mass_kg;
    let mut first = model.dry.com_body_m * model.dry.mass_kg;
    for (t, m) in model.tanks.iter().zip(tanks) {
        mass += m;
        first += t.position_body_m * *m;
    }
    let com = first / mass;
    let mut j = model.dry.inertia_body_kg_m2
        + parallel_axis(model.dry.mass_kg, &(model.dry.com_body_m - com));
    for (t, m) in model.tanks.iter().zip(tanks) {
        j += parallel_axis(*m, &(t.position_body_m - com));
    }
    MassProperties {
        mass_kg: mass,
        com_body_m: com,
        inertia_body_kg_m2: j,
    }
}

fn p_matrix(x: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::identity() * x.norm_squared() - x * x.transpose()
}

/// Forces, torques and flows of the propulsion system at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PropulsionOutput {
    /// Total thrust, body axes (N).
    pub force_body_n: Vector3<f64>,
    /// Torque about the centre of mass, body axes (N m).
    pub torque_body_nm: Vector3<f64>,
    /// Propellant flow out of each tank (kg/s, positive = draining).
    pub flow_kg_s: [f64; MAX_TANKS],
}

/// Evaluate the engines and jets at time `t_s` for state `y` with centre of mass `com`.
pub fn propulsion(
    model: &VehicleModel,
    act: &Actuators,
    t_s: f64,
    y: &VehicleState,
    com_body_m: &Vector3<f64>,
) -> PropulsionOutput {
    let mut f = Vector3::zeros();
    let mut tau = Vector3::zeros();
    let mut flow = [0.0; MAX_TANKS];
    let tanks = tank_masses(y);
    for (e, timing) in model.engines.iter().zip(&act.engines) {
        let level = timing.level(e, t_s);
        if level <= 0.0 || tanks[e.tank] <= 0.0 {
            continue;
        }
        let thrust = e.thrust_n * level;
        let dir = match (e.gimbal, e.gimbal_slot) {
            (Some(g), Some(slot)) => {
                let (p, w) = gimbal_angles(y, slot);
                gimballed_direction(&g, &e.direction_body, p, w)
            }
            _ => e.direction_body,
        };
        let fe = dir * thrust;
        f += fe;
        tau += (e.position_body_m - com_body_m).cross(&fe);
        flow[e.tank] += mass_flow(thrust, e.isp_s);
    }
    for (j, &on) in model.jets.iter().zip(&act.jets_on) {
        if !on || tanks[j.tank] <= 0.0 {
            continue;
        }
        let fj = j.direction_body * j.thrust_n;
        f += fj;
        tau += (j.position_body_m - com_body_m).cross(&fj);
        flow[j.tank] += mass_flow(j.thrust_n, j.isp_s);
    }
    PropulsionOutput {
        force_body_n: f,
        torque_body_nm: tau,
        flow_kg_s: flow,
    }
}

/// The vehicle ODE for one integration arc: model, environment, actuator state held fixed,
/// an optional extra load (e.g. contact) constant over the arc, and the vehicle's own
/// attitude hold if it flies one.
pub struct VehicleOde<'a> {
    /// Hardware.
    pub model: &'a VehicleModel,
    /// Environment.
    pub env: &'a Environment,
    /// Actuators (held over the arc).
    pub act: &'a Actuators,
    /// Drag ballistic coefficient Cd A (m^2), if drag is on.
    pub drag_cd_area_m2: Option<f64>,
    /// Additional constant loads.
    pub extra: Loads,
    /// The vehicle's own attitude controller on the true state (a target's CMGs), if it
    /// holds an attitude; `None`: no control torque, the momentum states stay constant.
    pub hold: Option<&'a AttitudeHold>,
}

impl Ode<VEHICLE_STATE_LEN> for VehicleOde<'_> {
    fn derivative(&mut self, t: f64, y: &VehicleState) -> VehicleState {
        let model = self.model;
        let tanks = tank_masses(y);
        let mp = mass_properties(model, &tanks);
        let prop = propulsion(model, self.act, t, y, &mp.com_body_m);

        // Rate of change of the inertia about the moving centre of mass.
        let mut m_dot = 0.0;
        let mut first_dot = Vector3::zeros();
        let mut j_o_dot = Matrix3::zeros();
        for (k, tank) in model.tanks.iter().enumerate() {
            let md = -prop.flow_kg_s[k];
            if md != 0.0 {
                m_dot += md;
                first_dot += tank.position_body_m * md;
                j_o_dot += p_matrix(&tank.position_body_m) * md;
            }
        }
        let inertia_dot = if m_dot != 0.0 {
            let c = mp.com_body_m;
            let c_dot = (first_dot - c * m_dot) / mp.mass_kg;
            let p_c_dot = Matrix3::identity() * (2.0 * c.dot(&c_dot))
                - (c_dot * c.transpose() + c * c_dot.transpose());
            j_o_dot - p_matrix(&c) * m_dot - p_c_dot * mp.mass_kg
        } else {
            Matrix3::zeros()
        };

        let k = kinematics(y);
        // Runge-Kutta stage states carry slightly non-unit quaternions (|q| - 1 ~ w^2 h^2):
        // rotate with the normalised one, or thrust magnitudes would be scaled by |q|^2.
        let uq = UnitQuaternion::from_quaternion(k.q_eci_to_body);
        let mut force_eci =
            uq.inverse_transform_vector(&prop.force_body_n) + self.extra.force_eci_n;
        if let Some(cda) = self.drag_cd_area_m2 {
            // With Cd A in place of Cd A / m the drag "acceleration" is the drag force (N).
            force_eci += sim::atmosphere::drag_acceleration(&k.r_eci, &k.v_eci, cda);
        }
        let h_body = cmg_momentum(y);
        let cmg = self.hold.map(|hold| {
            let (q_ref, w_ref) = hold.reference.target(&k.r_eci, &k.v_eci);
            cmg_output(
                &hold.control,
                &mp.inertia_body_kg_m2,
                &uq,
                &k.omega_body,
                &q_ref,
                &w_ref,
                &h_body,
                hold.full,
            )
        });
        let loads = Loads {
            force_eci_n: force_eci,
            torque_body_nm: prop.torque_body_nm
                + self.extra.torque_body_nm
                + cmg.map_or(Vector3::zeros(), |c| c.torque_body_nm),
        };
        let ip = InertialProperties {
            inertia_inv: mp
                .inertia_body_kg_m2
                .try_inverse()
                .unwrap_or_else(|| Matrix3::from_element(f64::NAN)),
            mp,
            inertia_dot,
        };
        let rates = rigid_body_rates(self.env, &k, &ip, &loads);
        let mut d = VehicleState::zeros();
        pack_rates(&rates, &mut d);
        for k in 0..MAX_TANKS {
            d[IDX_TANKS + k] = -prop.flow_kg_s[k];
        }
        for e in &model.engines {
            if let (Some(g), Some(slot)) = (e.gimbal, e.gimbal_slot) {
                let b = IDX_GIMBAL + 4 * slot;
                let (cp, cy) = self.act.gimbal_cmd_rad[slot];
                let (r1, a1) = gimbal_axis_rates(&g, cp, y[b], y[b + 1]);
                let (r2, a2) = gimbal_axis_rates(&g, cy, y[b + 2], y[b + 3]);
                d[b] = r1;
                d[b + 1] = a1;
                d[b + 2] = r2;
                d[b + 3] = a2;
            }
        }
        d.fixed_rows_mut::<3>(IDX_DV).copy_from(&rates.a_sensed_eci);
        d[IDX_DV_MAG] = rates.a_sensed_eci.norm();
        if let Some(c) = cmg {
            d.fixed_rows_mut::<3>(IDX_CMG_H).copy_from(&c.h_dot_body_nm);
        }
        d
    }
}

/// Puts gimbals that [`gimbals_settled`] calls settled exactly onto their (clamped) commands,
/// at rest. The executive calls it when a coast begins: the gimbal servo is stiff, and a
/// long coast step (`sim::integrate::dense`) would otherwise chase its last 1e-9 rad with
/// rejected steps and an interpolant that wanders back out of the settled band.
pub fn settle_gimbals(model: &VehicleModel, act: &Actuators, y: &mut VehicleState) {
    if !gimbals_settled(model, act, y) {
        return;
    }
    for e in &model.engines {
        if let (Some(g), Some(slot)) = (e.gimbal, e.gimbal_slot) {
            let b = IDX_GIMBAL + 4 * slot;
            let (cp, cy) = act.gimbal_cmd_rad[slot];
            y[b] = cp.clamp(-g.limit_rad, g.limit_rad);
            y[b + 1] = 0.0;
            y[b + 2] = cy.clamp(-g.limit_rad, g.limit_rad);
            y[b + 3] = 0.0;
        }
    }
}

/// Whether the gimbal actuators are still moving or away from their commands (the executive
/// then keeps integrating with the fixed-step method).
pub fn gimbals_settled(model: &VehicleModel, act: &Actuators, y: &VehicleState) -> bool {
    model
        .engines
        .iter()
        .all(|e| match (e.gimbal, e.gimbal_slot) {
            (Some(g), Some(slot)) => {
                let b = IDX_GIMBAL + 4 * slot;
                let (cp, cy) = act.gimbal_cmd_rad[slot];
                let (cp, cy) = (
                    cp.clamp(-g.limit_rad, g.limit_rad),
                    cy.clamp(-g.limit_rad, g.limit_rad),
                );
                (y[b] - cp).abs() < 1e-9
                    && (y[b + 2] - cy).abs() < 1e-9
                    && y[b + 1].abs() < 1e-9
                    && y[b + 3].abs() < 1e-9
            }
            _ => true,
        })
}

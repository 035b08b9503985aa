//! A vehicle's own attitude controller acting on its true state: the target's control moment
//! gyros (Skylab's three double-gimbal CMGs). The seed's docking law assumes "the target is
//! under attitude control ... (CMG)" (digest part3 section 7.1); the seed gives no target
//! hardware, so this is an ideal torque controller with the hardware's limits [RECON]:
//!
//! - reference: a fixed attitude in the vehicle's own LVLH frame (rotating at the orbital
//!   rate h/r^2 about the orbit normal, `sim::frames::Lvlh::new`) or a fixed inertial
//!   attitude, and its angular velocity;
//! - error: q_e = q_eci_to_body * q_eci_to_ref^-1 (reference axes to body axes); for a body
//!   turned by the angle a about the unit axis n from the reference, vec(q_e) = -sin(a/2) n
//!   and scal(q_e) = cos(a/2). The proportional term uses theta = -2 scal(q_e) vec(q_e) =
//!   sin(a) n: the rotation vector for small angles, the same for q_e and -q_e and continuous
//!   through a = 180 deg (a sign-switched -2 vec(q_e) jumps there, which stalls the adaptive
//!   integrator when a body tumbles);
//! - law: tau = -J (wn^2 theta + 2 zeta wn (omega - omega_ref)), J the current inertia about
//!   the centre of mass, omega_ref the reference rate in body axes: each principal axis closes
//!   as s^2 + 2 zeta wn s + wn^2 for small errors; each component then clamped to the
//!   per-axis torque limit;
//! - momentum: the gyros store h (body axes). The torque on the body is internal, so the total
//!   J omega + h only changes by the external torques: dh/dt = -tau - omega x h (exact for an
//!   ideal torquer; omega x h keeps |h| unchanged);
//! - saturation: while the gyros are full ([`AttitudeHold::full`]), the component of tau that
//!   would grow |h| (tau . h < 0) is removed: they can still unload, not load further. Being
//!   full is a mode held over an integration arc and decided between arcs
//!   ([`AttitudeHold::update_full`]), like any actuator event, so no step straddles the switch
//!   (a switch inside the ODE at |h| = capacity chatters and stalls the adaptive integrator).
//!   Within the arc in which they fill, |h| can pass the capacity by that arc's loading; the
//!   integrator's tidy step (`crate::dynamics::tidy`) then clamps |h| onto the capacity.

use crate::model::AttitudeControl;
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};
use sim::frames::Lvlh;

/// What attitude a controlled vehicle holds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum HoldReference {
    /// A fixed attitude in the vehicle's own LVLH frame (rotating with it).
    Lvlh {
        /// `v_body = q_lvlh_to_body * v_lvlh` of the held attitude.
        q_lvlh_to_body: UnitQuaternion<f64>,
    },
    /// A fixed inertial attitude.
    Inertial {
        /// `v_body = q_eci_to_body * v_eci` of the held attitude.
        q_eci_to_body: UnitQuaternion<f64>,
    },
}

impl HoldReference {
    /// The reference now, for a vehicle at `r_eci`, `v_eci`: the reference attitude
    /// `q_eci_to_ref` and its angular velocity in ECI (rad/s).
    pub fn target(
        &self,
        r_eci: &Vector3<f64>,
        v_eci: &Vector3<f64>,
    ) -> (UnitQuaternion<f64>, Vector3<f64>) {
        match *self {
            HoldReference::Inertial { q_eci_to_body } => (q_eci_to_body, Vector3::zeros()),
            HoldReference::Lvlh { q_lvlh_to_body } => {
                let lvlh = Lvlh::new(*r_eci, *v_eci);
                (q_lvlh_to_body * q_eci_to_lvlh(&lvlh), lvlh.omega_eci)
            }
        }
    }

    /// The hold that keeps `q_eci_to_body` where it is now: in the LVLH frame of `r_eci`,
    /// `v_eci` (`lvlh`) or inertially.
    pub fn from_current(
        lvlh: bool,
        q_eci_to_body: &UnitQuaternion<f64>,
        r_eci: &Vector3<f64>,
        v_eci: &Vector3<f64>,
    ) -> HoldReference {
        if lvlh {
            let frame = Lvlh::new(*r_eci, *v_eci);
            HoldReference::Lvlh {
                q_lvlh_to_body: q_eci_to_body * q_eci_to_lvlh(&frame).inverse(),
            }
        } else {
            HoldReference::Inertial {
                q_eci_to_body: *q_eci_to_body,
            }
        }
    }
}

/// The LVLH frame's attitude `q_eci_to_lvlh`: the closed-form (Shepperd) quaternion of the
/// frame's rotation matrix, whose columns `Lvlh::new` builds orthonormal to rounding.
/// (nalgebra's iterative `from_matrix`, some 30 iterations each with a sine and a cosine, took
/// 38 % of the Skylab mission's wall time here, evaluated at every derivative of the CMG
/// hold.)
fn q_eci_to_lvlh(lvlh: &Lvlh) -> UnitQuaternion<f64> {
    UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(
        lvlh.c_lvlh_to_eci.transpose(),
    ))
}

/// A vehicle's attitude hold: its hardware, what it holds, and whether its gyros are full.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AttitudeHold {
    /// The controller hardware (`[attitude_control]`).
    pub control: AttitudeControl,
    /// The held attitude.
    pub reference: HoldReference,
    /// The gyros are full: held over an integration arc, set between arcs by
    /// [`AttitudeHold::update_full`].
    pub full: bool,
}

impl AttitudeHold {
    /// A hold with empty gyros.
    pub fn new(control: AttitudeControl, reference: HoldReference) -> AttitudeHold {
        AttitudeHold {
            control,
            reference,
            full: false,
        }
    }

    /// Decide between two arcs whether the gyros are full for the next one: the stored
    /// momentum `h_body` (N m s) is at the capacity (within 1e-9), or they were full and the
    /// law still asks to load them (`demand_body_nm . h < 0`, the law's torque before the
    /// saturation cut). Returns the new state.
    pub fn update_full(&mut self, h_body: &Vector3<f64>, demand_body_nm: &Vector3<f64>) -> bool {
        let at_capacity = h_body.norm() >= self.control.momentum_capacity_nms * (1.0 - 1e-9);
        let loading = demand_body_nm.dot(h_body) < 0.0;
        self.full = at_capacity || (self.full && loading);
        self.full
    }
}

/// The controller's output at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CmgOutput {
    /// Control torque on the body, body axes (N m).
    pub torque_body_nm: Vector3<f64>,
    /// The law's torque before the saturation cut (torque-limited), body axes (N m).
    pub demand_body_nm: Vector3<f64>,
    /// Rate of change of the stored momentum, body axes (N m s / s).
    pub h_dot_body_nm: Vector3<f64>,
    /// The gyros are full and the law asked to load them further: that part removed.
    pub saturated: bool,
}

/// The law's attitude error (body axes): -2 scal(q_e) vec(q_e) = sin(a) n for a body turned
/// by a about n from the reference, q_e = q_eci_to_body * q_eci_to_ref^-1 (module doc).
pub fn attitude_error_vector(
    q_eci_to_body: &UnitQuaternion<f64>,
    q_eci_to_ref: &UnitQuaternion<f64>,
) -> Vector3<f64> {
    let qe = q_eci_to_body * q_eci_to_ref.inverse();
    qe.imag() * (-2.0 * qe.w)
}

/// Angle between the body and the reference attitude (rad, 0 to pi).
pub fn attitude_error_angle(
    q_eci_to_body: &UnitQuaternion<f64>,
    q_eci_to_ref: &UnitQuaternion<f64>,
) -> f64 {
    q_eci_to_body.angle_to(q_eci_to_ref)
}

/// The control law (module doc): torque and momentum rate for the body at `q_eci_to_body`,
/// `omega_body` (rad/s) with inertia `inertia_body` (kg m^2) and stored momentum `h_body`
/// (N m s), holding `q_eci_to_ref` rotating at `omega_ref_eci` (rad/s), the gyros `full` or
/// not.
#[allow(clippy::too_many_arguments)]
pub fn cmg_output(
    control: &AttitudeControl,
    inertia_body: &Matrix3<f64>,
    q_eci_to_body: &UnitQuaternion<f64>,
    omega_body: &Vector3<f64>,
    q_eci_to_ref: &UnitQuaternion<f64>,
    omega_ref_eci: &Vector3<f64>,
    h_body: &Vector3<f64>,
    full: bool,
) -> CmgOutput {
    let theta = attitude_error_vector(q_eci_to_body, q_eci_to_ref);
    let d_omega = omega_body - q_eci_to_body * omega_ref_eci;
    let wn = control.bandwidth_rad_s;
    let demand =
        -(inertia_body * (theta * (wn * wn) + d_omega * (2.0 * control.damping_ratio * wn)));
    let lim = control.max_torque_nm;
    let demand = demand.map(|c| c.clamp(-lim, lim));
    let mut tau = demand;
    let h = h_body.norm();
    let mut saturated = false;
    if full && h > 0.0 {
        let u = h_body / h;
        let along = tau.dot(&u);
        if along < 0.0 {
            // dh/dt . h = -tau . h > 0 would load the full gyros further.
            tau -= u * along;
            saturated = true;
        }
    }
    CmgOutput {
        torque_body_nm: tau,
        demand_body_nm: demand,
        h_dot_body_nm: -tau - omega_body.cross(h_body),
        saturated,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::AttitudeControlKind;

    fn control(max_torque_nm: f64, capacity_nms: f64) -> AttitudeControl {
        AttitudeControl {
            kind: AttitudeControlKind::Cmg,
            max_torque_nm,
            momentum_capacity_nms: capacity_nms,
            bandwidth_rad_s: 0.02,
            damping_ratio: 0.7,
        }
    }

    /// One sample of a flight: (t, error angle, |h|, saturated).
    type Sample = (f64, f64, f64, bool);

    /// Integrate Euler's equation with the law about a fixed inertial reference (no external
    /// torque), RK4 at 0.5 s for omega and h, the exponential map for q; the full flag and the
    /// clamp of |h| between steps as the executive does between arcs.
    fn fly(
        c: &AttitudeControl,
        j: &Matrix3<f64>,
        q0: UnitQuaternion<f64>,
        t_end: f64,
    ) -> Vec<Sample> {
        let q_ref = UnitQuaternion::identity();
        let j_inv = j.try_inverse().unwrap_or_else(Matrix3::zeros);
        let mut hold = AttitudeHold::new(
            *c,
            HoldReference::Inertial {
                q_eci_to_body: q_ref,
            },
        );
        let out_at = |q: &UnitQuaternion<f64>, w: &Vector3<f64>, h: &Vector3<f64>, full: bool| {
            cmg_output(c, j, q, w, &q_ref, &Vector3::zeros(), h, full)
        };
        let rates = |q: &UnitQuaternion<f64>, w: &Vector3<f64>, h: &Vector3<f64>, full: bool| {
            let out = out_at(q, w, h, full);
            let w_dot = j_inv * (out.torque_body_nm - w.cross(&(j * w)));
            (w_dot, out.h_dot_body_nm)
        };
        let (mut q, mut w, mut h) = (q0, Vector3::zeros(), Vector3::zeros());
        let dt = 0.5;
        let mut t = 0.0;
        let mut out = vec![(0.0, attitude_error_angle(&q, &q_ref), 0.0, false)];
        while t < t_end {
            let f = hold.full;
            let (a1, b1) = rates(&q, &w, &h, f);
            let (a2, b2) = rates(&q, &(w + a1 * dt / 2.0), &(h + b1 * dt / 2.0), f);
            let (a3, b3) = rates(&q, &(w + a2 * dt / 2.0), &(h + b2 * dt / 2.0), f);
            let (a4, b4) = rates(&q, &(w + a3 * dt), &(h + b3 * dt), f);
            let w_mid = w + (a1 + a2 * 2.0 + a3 * 2.0 + a4) * (dt / 12.0);
            w += (a1 + a2 * 2.0 + a3 * 2.0 + a4) * (dt / 6.0);
            h += (b1 + b2 * 2.0 + b3 * 2.0 + b4) * (dt / 6.0);
            if h.norm() > c.momentum_capacity_nms {
                h *= c.momentum_capacity_nms / h.norm();
            }
            // q_eci_to_body turns by -omega dt (q_dot = -1/2 omega (x) q).
            q = UnitQuaternion::from_scaled_axis(-w_mid * dt) * q;
            t += dt;
            let demand = out_at(&q, &w, &h, false).demand_body_nm;
            let full = hold.update_full(&h, &demand);
            let sat = out_at(&q, &w, &h, full).saturated;
            out.push((t, attitude_error_angle(&q, &q_ref), h.norm(), sat));
        }
        out
    }

    fn skylab_inertia() -> Matrix3<f64> {
        Matrix3::from_diagonal(&Vector3::new(5.84e5, 4.57e6, 4.44e6))
    }

    #[test]
    fn error_vector_is_the_rotation_from_the_reference() {
        // A body turned +0.1 rad about z from the reference: v_body = R^T v_ref.
        let q_ref = UnitQuaternion::from_euler_angles(0.2, -0.1, 0.3);
        let turn = UnitQuaternion::from_scaled_axis(Vector3::z() * 0.1);
        let q_body = turn.inverse() * q_ref;
        let e = attitude_error_vector(&q_body, &q_ref);
        assert!((e - Vector3::z() * 0.1_f64.sin()).norm() < 1e-12, "{e}");
        assert!((attitude_error_angle(&q_body, &q_ref) - 0.1).abs() < 1e-12);
        // The same attitude written with the opposite quaternion sign.
        let neg = UnitQuaternion::new_unchecked(-q_body.into_inner());
        assert!((attitude_error_vector(&neg, &q_ref) - e).norm() < 1e-12);
        // Continuous through 180 deg: sin(a) n on either side.
        for a in [std::f64::consts::PI - 1e-6, std::f64::consts::PI + 1e-6] {
            let turn = UnitQuaternion::from_scaled_axis(Vector3::x() * a);
            let e = attitude_error_vector(&(turn.inverse() * q_ref), &q_ref);
            assert!((e - Vector3::x() * a.sin()).norm() < 1e-12, "{a}: {e}");
        }
    }

    #[test]
    fn step_error_converges_with_the_design_damping() {
        // 0.5 deg about pitch, torque and momentum far from their limits: the linear loop
        // s^2 + 2 zeta wn s + wn^2, whose first overshoot is exp(-pi zeta / sqrt(1 - zeta^2))
        // = 4.6 % at zeta = 0.7, peaking at t = pi / (wn sqrt(1 - zeta^2)) = 220 s.
        let c = control(1e6, 1e9);
        let theta0 = 0.5_f64.to_radians();
        let q0 = UnitQuaternion::from_scaled_axis(Vector3::y() * theta0);
        let hist = fly(&c, &skylab_inertia(), q0, 600.0);
        let zeta: f64 = 0.7;
        let wd = 0.02 * (1.0 - zeta * zeta).sqrt();
        let t_peak = std::f64::consts::PI / wd;
        let expected = (-std::f64::consts::PI * zeta / (1.0 - zeta * zeta).sqrt()).exp();
        // The error angle crosses zero then overshoots: its largest value after the first
        // crossing is the overshoot.
        let first_zero = hist
            .iter()
            .position(|s| s.1 < 1e-3 * theta0)
            .unwrap_or(hist.len() - 1);
        let (t_os, os) = hist[first_zero..]
            .iter()
            .map(|s| (s.0, s.1))
            .fold((0.0, 0.0), |a, b| if b.1 > a.1 { b } else { a });
        assert!(
            (os / theta0 - expected).abs() < 0.003,
            "overshoot {} vs {expected}",
            os / theta0
        );
        assert!(
            (t_os - t_peak).abs() < 5.0,
            "peak at {t_os} s, expected {t_peak} s"
        );
        // Settled to 1 % of the step by about 4.6 / (zeta wn) = 330 s; here by 600 s.
        assert!(hist.last().is_some_and(|s| s.1 < 0.01 * theta0));
    }

    #[test]
    fn torque_limit_slows_the_convergence() {
        // A 10 deg pitch error: the unsaturated law asks J wn^2 sin(theta) = 317 N m at first.
        // With a 20 N m limit the body accelerates at most alpha = 20 / 4.57e6 rad/s^2, so
        // closing 90 % of the error takes at least sqrt(2 (0.9 theta) / alpha) = 268 s even
        // accelerating all the way; the limited PD, which must also brake, takes longer.
        let theta0 = 10.0_f64.to_radians();
        let q0 = UnitQuaternion::from_scaled_axis(Vector3::y() * theta0);
        let j = skylab_inertia();
        let free = fly(&control(1e6, 1e9), &j, q0, 1500.0);
        let limited = fly(&control(20.0, 1e9), &j, q0, 3000.0);
        let below = |h: &[Sample], frac: f64| {
            h.iter()
                .find(|s| s.1 < frac * theta0)
                .map_or(f64::INFINITY, |s| s.0)
        };
        let t_free = below(&free, 0.1);
        let t_lim = below(&limited, 0.1);
        let alpha = 20.0 / 4.57e6;
        let bound = (2.0 * 0.9 * theta0 / alpha).sqrt();
        println!("to 10 %: unlimited {t_free} s, 20 N m {t_lim} s (bound {bound:.0} s)");
        assert!(t_free < 300.0, "unlimited: {t_free} s");
        assert!(
            t_lim > bound,
            "limited: {t_lim} s, acceleration bound {bound} s"
        );
        assert!(
            t_lim > 1.5 * t_free,
            "limited {t_lim} s, unlimited {t_free} s"
        );
        assert!(
            below(&limited, 0.01).is_finite(),
            "the limited loop still converges"
        );
    }

    #[test]
    fn momentum_saturation_stops_the_torque_that_grows_it() {
        let c = control(100.0, 500.0);
        let w = Vector3::new(0.0, 1e-3, 0.0);
        let q = UnitQuaternion::from_scaled_axis(Vector3::y() * 0.01);
        let j = skylab_inertia();
        let id = UnitQuaternion::identity();
        let zero = Vector3::zeros();
        // The law asks for a torque along -y (the body is pitched -0.01 rad and turning
        // +y). The gyros full along +y: that torque would load them further (dh/dt = -tau).
        let h_full = Vector3::new(0.0, 500.0, 0.0);
        let free = cmg_output(&c, &j, &q, &w, &id, &zero, &zero, false);
        assert!(free.torque_body_nm.y < -1.0 && !free.saturated);
        let sat = cmg_output(&c, &j, &q, &w, &id, &zero, &h_full, true);
        assert!(sat.saturated);
        assert!(sat.torque_body_nm.y.abs() < 1e-12, "{}", sat.torque_body_nm);
        assert_eq!(sat.demand_body_nm, free.torque_body_nm);
        assert!(sat.h_dot_body_nm.dot(&h_full) <= 1e-9);
        // Stored the other way, the same demand unloads the gyros: allowed.
        let unload = cmg_output(&c, &j, &q, &w, &id, &zero, &-h_full, true);
        assert!(!unload.saturated);
        assert_eq!(unload.torque_body_nm, free.torque_body_nm);
        assert!(unload.h_dot_body_nm.dot(&-h_full) < 0.0);
        // The full flag: set at the capacity, kept while the law still loads, cleared when it
        // unloads.
        let mut hold = AttitudeHold::new(c, HoldReference::Inertial { q_eci_to_body: id });
        assert!(!hold.update_full(&(h_full * 0.99), &free.demand_body_nm));
        assert!(hold.update_full(&h_full, &free.demand_body_nm));
        assert!(hold.update_full(&(h_full * 0.99), &free.demand_body_nm));
        assert!(!hold.update_full(&(h_full * 0.99), &-free.demand_body_nm));
        // Flown: a 20 deg error needs more momentum than 500 N m s; |h| stops at the capacity
        // and the torque that would load the gyros then ends.
        let hist = fly(
            &c,
            &j,
            UnitQuaternion::from_scaled_axis(Vector3::y() * 0.35),
            2000.0,
        );
        let peak = hist.iter().map(|s| s.2).fold(0.0, f64::max);
        assert!(peak <= 500.0 + 1e-9 && peak > 499.0, "peak {peak}");
        assert!(hist.iter().any(|s| s.3), "saturation recorded");
    }

    #[test]
    fn lvlh_reference_rotates_with_the_orbit() {
        let r = Vector3::new(6.8e6, 0.0, 0.0);
        let v = Vector3::new(0.0, 7.656e3, 0.0);
        let q_body = UnitQuaternion::from_euler_angles(0.3, 0.2, -0.1);
        let hold = HoldReference::from_current(true, &q_body, &r, &v);
        let (q0, w0) = hold.target(&r, &v);
        assert!(q0.angle_to(&q_body) < 1e-12);
        let n = v.norm() / r.norm();
        assert!((w0 - Vector3::z() * n).norm() < 1e-15);
        // A quarter orbit later the reference has turned 90 deg about the orbit normal.
        let (r1, v1) = (
            Vector3::new(0.0, 6.8e6, 0.0),
            Vector3::new(-7.656e3, 0.0, 0.0),
        );
        let (q1, _) = hold.target(&r1, &v1);
        assert!((q0.angle_to(&q1) - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        let inertial = HoldReference::from_current(false, &q_body, &r, &v);
        assert_eq!(inertial.target(&r1, &v1), (q_body, Vector3::zeros()));
    }
}

//! 9.7.3 cross-product steering (digest 3.5): v_g decrement, time to go, omega_c and the
//! equivalent thrust-direction command.

use nalgebra::Vector3;

use crate::GncError;
use crate::error::{check_finite, check_finite_vec};

/// One cycle of cross-product steering.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteeringOutput {
    /// v_g(t) = v_g(t - Delta t) - Delta v, m/s.
    pub vg_eci: Vector3<f64>,
    /// t_go: time to the off signal, s (tail-off subtracted).
    pub t_go_s: f64,
    /// omega_c: commanded angular velocity, inertial, rad/s.
    pub omega_c_eci: Vector3<f64>,
}

/// 9.7.3 mass-depletion correction (digest 3.5): k_tgo = 1 - 1/2 |v_g . Dv| / (v_exh |Dv|),
/// the first-order expansion of (v_exh/a)(1 - exp(-v_g/v_exh)) / (v_g/a).
#[must_use]
pub fn k_tgo(vg: &Vector3<f64>, dv: &Vector3<f64>, v_exh_mps: f64) -> f64 {
    1.0 - 0.5 * vg.dot(dv).abs() / (v_exh_mps * dv.norm())
}

/// Time-to-go law of the steering cycles (digest 3.5).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TgoLaw {
    /// The printed formula, [`time_to_go`]: t_go = k_tgo |v_g . Dv / Dv . Dv| Delta t -
    /// Delta t_tail-off. It takes Dv/Delta t as the acceleration *now*, but the sensed
    /// Delta-v of the cycle ending at t measures it at about t - Delta t/2: t_go comes out
    /// long by about (Delta t/2)/tau_m (tau_m = m/mdot, the mass time constant) of itself.
    /// With a 2 s cycle, an OMS burn's last t_go of ~2 s is ~1.3 ms long, ~2.5e-3 m/s of
    /// overburn, above the seed's own 0.001 ft/s (3e-4 m/s) residual claim.
    Seed,
    /// \[RECON] [`time_to_go_constant_thrust`]: exact for constant thrust and exhaust
    /// velocity, the lag included; its first-order expansion is the seed's formula with
    /// k_tgo = 1 - (v_g' + |Dv|)/(2 v_exh), i.e. the seed's k_tgo plus the lag term.
    ConstantThrust,
}

impl TgoLaw {
    /// t_go by this law (see [`time_to_go`], [`time_to_go_constant_thrust`]).
    #[must_use]
    pub fn time_to_go(
        self,
        vg: &Vector3<f64>,
        dv: &Vector3<f64>,
        dt_cycle_s: f64,
        v_exh_mps: f64,
        dt_tailoff_s: f64,
    ) -> f64 {
        match self {
            Self::Seed => time_to_go(vg, dv, dt_cycle_s, v_exh_mps, dt_tailoff_s),
            Self::ConstantThrust => {
                time_to_go_constant_thrust(vg, dv, dt_cycle_s, v_exh_mps, dt_tailoff_s)
            }
        }
    }
}

/// Time to go for constant thrust and exhaust velocity \[RECON, derived from the rocket
/// equation the seed's k_tgo expands]: a cycle of length Delta t ending at mass m sensed
/// |Dv| = v_exh ln((m + mdot Delta t)/m), so m/mdot = Delta t / (exp(|Dv|/v_exh) - 1), and
/// gaining v_g' = v_g . unit(Dv) takes (m/mdot)(1 - exp(-v_g'/v_exh)):
/// t_go = Delta t (1 - exp(-v_g'/v_exh)) / (exp(|Dv|/v_exh) - 1) - Delta t_tail-off.
/// A v_g' <= 0 (already passed) gives -Delta t_tail-off. `dv` must be non-zero.
#[must_use]
pub fn time_to_go_constant_thrust(
    vg: &Vector3<f64>,
    dv: &Vector3<f64>,
    dt_cycle_s: f64,
    v_exh_mps: f64,
    dt_tailoff_s: f64,
) -> f64 {
    let dv_mag = dv.norm();
    let vg_along = (vg.dot(dv) / dv_mag).max(0.0);
    dt_cycle_s * (-(-vg_along / v_exh_mps).exp_m1()) / (dv_mag / v_exh_mps).exp_m1() - dt_tailoff_s
}

/// Thrust-direction command equivalent to omega_c held for one cycle (digest 3.5
/// \[RECON]: the seed outputs omega_c only): the measured thrust direction unit(Dv) turned
/// toward unit(v_g) about unit(Dv x v_g) by k_steer Delta t sin(angle) (= |omega_c| Delta t),
/// at most the whole angle. For k_steer Delta t = 1 and small angles it is unit(v_g).
/// Returns unit(v_g) when Dv is zero and unit(Dv) when v_g is zero or parallel; `None`
/// when both are zero.
#[must_use]
pub fn steering_direction(
    dv: &Vector3<f64>,
    vg: &Vector3<f64>,
    k_steer: f64,
    dt_cycle_s: f64,
) -> Option<Vector3<f64>> {
    let (dn, gn) = (dv.norm(), vg.norm());
    match (dn > 0.0, gn > 0.0) {
        (false, false) => None,
        (false, true) => Some(vg / gn),
        (true, false) => Some(dv / dn),
        (true, true) => {
            let (u, w) = (dv / dn, vg / gn);
            let axis = u.cross(&w);
            let s = axis.norm();
            if s <= 0.0 {
                return Some(u);
            }
            let angle = s.atan2(u.dot(&w));
            let turn = (k_steer * dt_cycle_s * s).min(angle);
            let axis = nalgebra::Unit::new_unchecked(axis / s);
            Some(nalgebra::Rotation3::from_axis_angle(&axis, turn) * u)
        }
    }
}

/// 9.7.3 time to go (digest 3.5), the printed formula:
/// t_go = k_tgo |(v_g . Dv) / (Dv . Dv)| Delta t - Delta t_tail-off.
/// \[RECON: the OCR prints "+ Delta t_tail-off"; the tail-off impulse comes after the off
/// signal, so the signal must come that much earlier: the digest's recommended minus
/// sign, confirmed by the tail-off burn test.]
#[must_use]
pub fn time_to_go(
    vg: &Vector3<f64>,
    dv: &Vector3<f64>,
    dt_cycle_s: f64,
    v_exh_mps: f64,
    dt_tailoff_s: f64,
) -> f64 {
    k_tgo(vg, dv, v_exh_mps) * (vg.dot(dv) / dv.norm_squared()).abs() * dt_cycle_s - dt_tailoff_s
}

/// 9.7.3 cross-product steering command (digest 3.5):
/// omega_c = -k_steer (v_g x Dv) / (|v_g| |Dv|) = k_steer (unit(Dv) x unit(v_g)), inertial
/// (the frame of its inputs); `thrust_dir` is the sensed Delta-v or any vector along the
/// thrust. Zero when either vector vanishes.
#[must_use]
pub fn omega_c(thrust_dir: &Vector3<f64>, vg: &Vector3<f64>, k_steer: f64) -> Vector3<f64> {
    let (dn, gn) = (thrust_dir.norm(), vg.norm());
    if dn > 0.0 && gn > 0.0 {
        -k_steer * vg.cross(thrust_dir) / (gn * dn)
    } else {
        Vector3::zeros()
    }
}

/// 9.7.3 cross-product steering routine (digest 3.5), one guidance cycle:
/// v_g(t) = v_g(t - Delta t) - Delta v, t_go by `law` ([`TgoLaw`]; `dt_cycle_s` is the
/// interval over which Delta v was sensed), and
/// omega_c = -k_steer (v_g x Dv) / (|v_g| |Dv|) = k_steer (unit(Dv) x unit(v_g)) (inertial).
/// omega_c is zero when v_g vanishes.
///
/// # Errors
/// Non-finite inputs; [`GncError::InvalidInput`] for a zero sensed Delta-v (no thrust:
/// t_go is undefined) or non-positive Delta t / v_exh.
pub fn cross_product_steering(
    vg_prev_eci: &Vector3<f64>,
    dv_sensed_eci: &Vector3<f64>,
    dt_cycle_s: f64,
    v_exh_mps: f64,
    dt_tailoff_s: f64,
    k_steer: f64,
    law: TgoLaw,
) -> Result<SteeringOutput, GncError> {
    const R: &str = "9.7.3 cross_product_steering";
    check_finite_vec(R, "vg_prev_eci", vg_prev_eci)?;
    check_finite_vec(R, "dv_sensed_eci", dv_sensed_eci)?;
    check_finite(
        R,
        &[
            ("dt_cycle_s", dt_cycle_s),
            ("v_exh_mps", v_exh_mps),
            ("dt_tailoff_s", dt_tailoff_s),
            ("k_steer", k_steer),
        ],
    )?;
    let dv_mag = dv_sensed_eci.norm();
    for (name, value) in [
        ("|dv_sensed_eci|", dv_mag),
        ("dt_cycle_s", dt_cycle_s),
        ("v_exh_mps", v_exh_mps),
    ] {
        if value <= 0.0 {
            return Err(GncError::InvalidInput {
                routine: R,
                name,
                value,
                reason: "must be > 0",
            });
        }
    }
    let vg_eci = vg_prev_eci - dv_sensed_eci;
    let t_go_s = law.time_to_go(&vg_eci, dv_sensed_eci, dt_cycle_s, v_exh_mps, dt_tailoff_s);
    let omega_c_eci = omega_c(dv_sensed_eci, &vg_eci, k_steer);
    Ok(SteeringOutput {
        vg_eci,
        t_go_s,
        omega_c_eci,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn omega_c_turns_the_thrust_toward_v_g() {
        // Thrust along x, v_g tilted toward +z: turn about -y (x toward z), k_steer sin.
        let w = omega_c(
            &Vector3::new(2.0, 0.0, 0.0),
            &Vector3::new(1.0, 0.0, 0.01),
            0.2,
        );
        let s = 0.01 / (1.0f64 + 1e-4).sqrt();
        assert!((w - Vector3::new(0.0, -0.2 * s, 0.0)).norm() < 1e-15, "{w}");
        let turned = nalgebra::Rotation3::new(w * 1e-3) * Vector3::x();
        assert!(turned.z > 0.0);
        assert_eq!(
            omega_c(&Vector3::zeros(), &Vector3::x(), 0.2),
            Vector3::zeros()
        );
        assert_eq!(
            omega_c(&Vector3::x(), &Vector3::zeros(), 0.2),
            Vector3::zeros()
        );
    }
}

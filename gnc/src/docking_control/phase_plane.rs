//! The time-fuel phase-plane law of 9.10.2 (part3 digest 7.6): a double integrator
//! `x'' = u`, `u in {-a, 0, +a}`, driven to the origin with a coast zone between the
//! time-optimal braking parabolas f1/f3, `|x| = x'^2/(2a)`, and the coast boundaries f2/f4,
//! `|x| = ((K+4)/K) x'^2/(2a)`. K weights time against fuel (K -> infinity: time-optimal).
//!
//! Region assignment \[RECON\] (Figs 6, 8, 9 lost; digest 7.6):
//! * **I**: closing and past the braking curve, faster than the region-I rate: brake to it
//!   (eq. 2, `t_I = (|x'| - x'_I)/a`);
//! * **II**: outside the coast boundary on the slow or opening side: thrust toward the goal
//!   along `x - x' = -x'^2/(2a)` until the coast boundary (eq. 3):
//!   `t_II = x'_0/a + sqrt((K/(K+2)) x'/a)`, `x' = x_0 + x'_0^2/(2a)` (mirrored coordinates);
//! * **coast** between the curves;
//! * **III**: inside the deadband with a rate above the rate deadband: null the rate (eq. 4,
//!   `t_III = |x'_0|/a`); **IV** inside the deadband below the rate deadband: no action.
//!
//! The deadband has hysteresis (the seed's XDBP "inner deadband"): the state counts as inside
//! once `|x|` falls below the inner deadband and stays inside until `|x|` exceeds the deadband.
//!
//! Every law here returns a signed velocity change (`dv`, m/s) in the sense of the error
//! variable; [`firing_for_dv`] turns it into a timed jet firing (at most one cycle).

use crate::GncError;
use crate::control::jet_select::AxisFiring;
use nalgebra::{Matrix3, Vector3};

const ROUTINE: &str = "docking_control::phase_plane";

/// Region of a phase-plane state (7.6, 7.8).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Region {
    /// Past the braking curve, closing too fast: brake to the region-I rate.
    I,
    /// Outside the coast boundary (too slow or opening): accelerate to the boundary.
    II,
    /// Between the braking curve and the coast boundary: no firing.
    Coast,
    /// Inside the deadband, rate above the rate deadband: null the rate.
    III,
    /// Inside the deadband, rate inside the rate deadband: no action (probe logic: only the
    /// differential firing of eqs. 13-16).
    IV,
}

/// Parameters of one time-fuel axis (the seed's flow-chart constants, 7.7).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeFuelAxis {
    /// K, the time/fuel weight (seed: 1.0 Phase 1 range, 0.594 lateral, 0.0575 probe).
    pub k: f64,
    /// Position deadband XDB, m (seed 5 ft).
    pub deadband_m: f64,
    /// Inner deadband (hysteresis line) XDBP, m, `<= deadband_m` (seed 4.5 ft).
    pub inner_deadband_m: f64,
    /// Rate deadband DXDB, m/s (seed 0.25 ft/s).
    pub rate_deadband_mps: f64,
    /// Target rate of region I, DXT, m/s (seed 0.125 ft/s).
    pub region1_rate_mps: f64,
}

impl TimeFuelAxis {
    /// Check every value's domain.
    ///
    /// # Errors
    /// [`GncError::InvalidConfig`] naming the first bad field (`law` is the caller's name).
    pub fn validate(&self, law: &'static str) -> Result<(), GncError> {
        crate::control::check_positive(law, "k", self.k)?;
        crate::control::check_positive(law, "deadband_m", self.deadband_m)?;
        crate::control::check_positive(law, "inner_deadband_m", self.inner_deadband_m)?;
        crate::control::check_positive(law, "rate_deadband_mps", self.rate_deadband_mps)?;
        crate::control::check_positive(law, "region1_rate_mps", self.region1_rate_mps)?;
        if self.inner_deadband_m > self.deadband_m {
            return Err(GncError::InvalidConfig {
                law,
                field: "inner_deadband_m",
                value: self.inner_deadband_m,
                reason: "must not exceed deadband_m",
            });
        }
        Ok(())
    }

    /// One decision: the region and the signed velocity change for state (x, v) with jet
    /// acceleration `a` (> 0), and the updated inside-deadband flag. Non-finite inputs or
    /// `a <= 0` give no firing.
    #[must_use]
    pub fn decide(&self, x: f64, v: f64, a: f64, inside: bool) -> (Region, f64, bool) {
        if !(x.is_finite() && v.is_finite() && a.is_finite() && a > 0.0) {
            return (Region::IV, 0.0, inside);
        }
        let inside = if inside {
            x.abs() <= self.deadband_m
        } else {
            x.abs() <= self.inner_deadband_m
        };
        if inside {
            if v.abs() > self.rate_deadband_mps {
                (Region::III, -v, true)
            } else {
                (Region::IV, 0.0, true)
            }
        } else {
            let (r, dv) = time_fuel(x, v, a, self.k, self.region1_rate_mps);
            (r, dv, false)
        }
    }
}

/// Braking curve f1/f3 (7.6): the distance `v^2/(2a)` in which full braking stops rate v.
#[must_use]
pub fn braking_distance(v: f64, a: f64) -> f64 {
    v * v / (2.0 * a)
}

/// Coast boundary f2/f4 (7.6): `|x| = ((K+4)/K) v^2/(2a)`.
#[must_use]
pub fn coast_boundary_distance(v: f64, a: f64, k: f64) -> f64 {
    (k + 4.0) / k * v * v / (2.0 * a)
}

/// Closing speed on the coast boundary at distance x (7.6/7.8): `sqrt(2 a x K/(K+4))`; the
/// seed's "maximum closing rate < 2 ft/s" of Phase 2 is this at 150 ft (1.96 ft/s).
#[must_use]
pub fn coast_boundary_speed(x: f64, a: f64, k: f64) -> f64 {
    (2.0 * a * x.abs() * k / (k + 4.0)).sqrt()
}

/// The effective coast-zone deceleration fraction K/(K+4) of the closure-time design (7.6).
#[must_use]
pub fn coast_fraction(k: f64) -> f64 {
    k / (k + 4.0)
}

/// K from the closure-time design equation (7.6): the slowest path from distance `x0_m`
/// with an initial rate `v0_away_mps` directed away from the goal (0 for a start at rest)
/// reaches the goal in `t_s` with acceleration `a_mps2`:
/// `K = [8a(X0 + |V0|T) - 4 V0^2] / [V0^2 + (aT)^2 - 4a(X0 + |V0|T)]`
/// (`K = 8 X0/(a T^2 - 4 X0)` at rest).
///
/// # Errors
/// [`GncError::NonFiniteInput`] for NaN; [`GncError::InvalidInput`] for `a` or `T` not
/// positive, a negative distance, or a closure time too short for any K (denominator or
/// numerator not positive).
pub fn k_for_closure_time(
    x0_m: f64,
    v0_away_mps: f64,
    a_mps2: f64,
    t_s: f64,
) -> Result<f64, GncError> {
    crate::error::check_finite(
        ROUTINE,
        &[
            ("x0_m", x0_m),
            ("v0_away_mps", v0_away_mps),
            ("a_mps2", a_mps2),
            ("t_s", t_s),
        ],
    )?;
    let bad = |name, value, reason| {
        Err(GncError::InvalidInput {
            routine: ROUTINE,
            name,
            value,
            reason,
        })
    };
    if a_mps2 <= 0.0 {
        return bad("a_mps2", a_mps2, "must be positive");
    }
    if t_s <= 0.0 {
        return bad("t_s", t_s, "must be positive");
    }
    if x0_m < 0.0 {
        return bad("x0_m", x0_m, "must not be negative");
    }
    let v = v0_away_mps.abs();
    let xe = x0_m + v * t_s;
    let num = 8.0 * a_mps2 * xe - 4.0 * v * v;
    let den = v * v + (a_mps2 * t_s).powi(2) - 4.0 * a_mps2 * xe;
    if !(den > 0.0 && num > 0.0) {
        return bad("t_s", t_s, "closure time too short for the acceleration");
    }
    Ok(num / den)
}

/// The time-fuel law outside any deadband (regions I, II and coast of 7.6): state (x, v)
/// toward x = 0 with acceleration `a` (> 0), weight `k`, region-I rate `v1`. Returns the
/// region and the signed velocity change. The seed's firing times are `|dv|/a`.
#[must_use]
pub fn time_fuel(x: f64, v: f64, a: f64, k: f64, v1: f64) -> (Region, f64) {
    // Mirror so that the error is positive; closing then means vm < 0.
    let s = if x < 0.0 { -1.0 } else { 1.0 };
    let xm = x.abs();
    let vm = s * v;
    let closing = vm < 0.0;
    if closing && xm <= braking_distance(vm, a) {
        if -vm > v1 {
            return (Region::I, s * (-vm - v1));
        }
        return (Region::Coast, 0.0);
    }
    if !closing || xm > coast_boundary_distance(vm, a, k) {
        // eq. (3): apex of the thrusting parabola, intersection with the coast boundary.
        let x_apex = xm + vm * vm / (2.0 * a);
        let v_int = -(a * k * x_apex / (k + 2.0)).sqrt();
        return (Region::II, s * (v_int - vm));
    }
    (Region::Coast, 0.0)
}

/// Firing time of eq. (3) for a mirrored state (x > 0 error, v its rate): the time to reach
/// the coast boundary under full thrust toward the goal. Used by the tests of the
/// reconstruction against the printed x_INT, x'_INT.
#[must_use]
pub fn region2_time(x: f64, v: f64, a: f64, k: f64) -> f64 {
    let x_apex = x + v * v / (2.0 * a);
    v / a + (k / (k + 2.0) * x_apex / a).sqrt()
}

/// A signed velocity change as a timed firing of jets of acceleration `a` (> 0): `|dv|/a`,
/// at most `cycle_s`; a firing shorter than `min_on_s` is raised to it only when that pulse
/// still reduces the error (`|dv| > a min_on/2`), otherwise nothing fires. Non-finite
/// values or `a <= 0` give no firing.
#[must_use]
pub fn firing_for_dv(dv: f64, a: f64, min_on_s: f64, cycle_s: f64) -> AxisFiring {
    if !(dv.is_finite() && a.is_finite() && a > 0.0 && cycle_s > 0.0) || dv == 0.0 {
        return AxisFiring::OFF;
    }
    let t = dv.abs() / a;
    if t < min_on_s && dv.abs() <= 0.5 * a * min_on_s {
        return AxisFiring::OFF;
    }
    AxisFiring {
        u: if dv > 0.0 { 1 } else { -1 },
        on_time_s: t.max(min_on_s).min(cycle_s),
    }
}

/// Jet acceleration along each axis of a frame F (m/s^2) when the port-axis jets of
/// accelerations `a_port` fire together to push along it: `1 / sum_j |R_jk| / a_j`, with
/// `r_port_to_f` the port-to-F rotation (`v_f = R v_port`).
#[must_use]
pub fn frame_accel(r_port_to_f: &Matrix3<f64>, a_port: &Vector3<f64>) -> Vector3<f64> {
    Vector3::from_fn(|k, _| {
        let row = r_port_to_f.row(k);
        1.0 / (0..3).map(|j| row[j].abs() / a_port[j]).sum::<f64>()
    })
}

/// The velocity change `dv_f` wanted along the axes of frame F (m/s, each axis's own law,
/// not limited to a cycle) as port-axis velocity changes that one cycle of `cycle_s` can
/// give, in the same direction \[RECON\]: each F axis is first limited to what its jets give
/// in a cycle ([`frame_accel`] times the cycle), then, rotated to port axes, the whole
/// vector is scaled down until no port axis needs more than the cycle. Limiting each port
/// axis on its own would turn the direction: a range-axis braking request of 1 m/s with
/// the port axis 5 deg off the range axis asks the lateral port axis for 0.09 m/s, and a
/// full cycle on both port axes fires a sideways push as large as the braking one (the
/// Skylab docking's Phase 1 lateral chatter).
#[must_use]
pub fn port_dv_for_cycle(
    r_port_to_f: &Matrix3<f64>,
    dv_f: &Vector3<f64>,
    a_port: &Vector3<f64>,
    cycle_s: f64,
) -> Vector3<f64> {
    let a_f = frame_accel(r_port_to_f, a_port);
    let capped = Vector3::from_fn(|k, _| {
        let cap = a_f[k] * cycle_s;
        if cap.is_finite() && cap > 0.0 {
            dv_f[k].clamp(-cap, cap)
        } else {
            dv_f[k]
        }
    });
    let dv_p = r_port_to_f.transpose() * capped;
    let scale = (0..3)
        .filter(|&k| dv_p[k] != 0.0 && a_port[k] > 0.0)
        .map(|k| a_port[k] * cycle_s / dv_p[k].abs())
        .fold(1.0, f64::min);
    dv_p * scale
}

/// The signed velocity change a firing delivers with acceleration `a`.
#[must_use]
pub fn dv_of_firing(f: &AxisFiring, a: f64) -> f64 {
    f64::from(f.u) * a * f.on_time_s
}

#[cfg(test)]
mod tests {
    use super::*;

    const A: f64 = 0.2;

    /// A range request of 1 m/s with the port axis 5 deg off the range axis: one cycle's
    /// firing keeps the request's direction (the lateral port axis gets tan 5 deg of the
    /// axial one), and no port axis is asked for more than a cycle gives.
    #[test]
    fn regress_cycle_limit_keeps_the_direction_of_a_tilted_range_request() {
        let tilt = 5f64.to_radians();
        // Port to F: a rotation of `tilt` about port z (F x is 5 deg from port x).
        let r = Matrix3::new(
            tilt.cos(),
            tilt.sin(),
            0.0,
            -tilt.sin(),
            tilt.cos(),
            0.0,
            0.0,
            0.0,
            1.0,
        );
        let a = Vector3::new(0.03, 0.04, 0.04);
        let cycle = 0.2;
        let dv = port_dv_for_cycle(&r, &Vector3::new(-1.0, 0.0, 0.0), &a, cycle);
        for k in 0..3 {
            assert!(dv[k].abs() <= a[k] * cycle * (1.0 + 1e-12), "{dv:?}");
        }
        // Back in F the firing is along -x only.
        let f = r * dv;
        assert!(
            f.x < 0.0 && f.y.abs() < 1e-12 * f.x.abs() && f.z == 0.0,
            "{f:?}"
        );
        assert!(((dv.y / dv.x).abs() - tilt.tan()).abs() < 1e-12);
        // Limiting each port axis on its own (the old way) gives both a full cycle.
        let naive = r.transpose() * Vector3::new(-1.0, 0.0, 0.0);
        let naive_y = naive.y.signum() * (a.y * cycle).min(naive.y.abs());
        assert!((naive_y / dv.x).abs() > 5.0 * tilt.tan());
        // A request one cycle can give passes unchanged.
        let small = Vector3::new(-0.002, 0.001, 0.0);
        let dv = port_dv_for_cycle(&r, &small, &a, cycle);
        assert!((r * dv - small).norm() < 1e-15);
    }

    #[test]
    fn regions_of_the_plane() {
        let (r, dv) = time_fuel(1000.0, 0.0, A, 1.0, 0.125);
        assert_eq!(r, Region::II);
        assert!(dv < 0.0);
        // On the braking curve at 10 ft/s closing (250 ft): region I.
        let (r, dv) = time_fuel(240.0, -10.0, A, 1.0, 0.125);
        assert_eq!(r, Region::I);
        assert!((dv - (10.0 - 0.125)).abs() < 1e-12);
        // Between the curves: coast.
        let (r, _) = time_fuel(600.0, -10.0, A, 1.0, 0.125);
        assert_eq!(r, Region::Coast);
        // Mirror image.
        let (r, dv) = time_fuel(-1000.0, 0.0, A, 1.0, 0.125);
        assert_eq!(r, Region::II);
        assert!(dv > 0.0);
        // Opening: always region II.
        assert_eq!(time_fuel(5.5, 0.3, A, 1.0, 0.125).0, Region::II);
    }

    #[test]
    fn region2_meets_the_coast_boundary() {
        // Printed intersection (7.6): x'_INT = -sqrt(aK x'/(K+2)), x_INT = ((K+4)/(K+2)) x'/2.
        for (x0, v0, k) in [(1350.0, 0.0, 1.0), (150.0, 0.9, 0.594), (80.0, -1.0, 0.27)] {
            let t = region2_time(x0, v0, A, k);
            let v1 = v0 - A * t;
            let x1 = x0 + v0 * t - 0.5 * A * t * t;
            let xp = x0 + v0 * v0 / (2.0 * A);
            assert!((v1 + (A * k * xp / (k + 2.0)).sqrt()).abs() < 1e-9);
            assert!((x1 - (k + 4.0) / (k + 2.0) * xp / 2.0).abs() < 1e-9);
            assert!((x1 - coast_boundary_distance(v1, A, k)).abs() < 1e-9);
            let (_, dv) = time_fuel(x0, v0, A, k, 0.125);
            assert!((dv.abs() / A - t).abs() < 1e-9);
        }
    }

    #[test]
    fn deadband_hysteresis_and_rate_null() {
        let ax = TimeFuelAxis {
            k: 1.0,
            deadband_m: 5.0,
            inner_deadband_m: 4.5,
            rate_deadband_mps: 0.25,
            region1_rate_mps: 0.125,
        };
        // Outside, not yet inside the inner line: time-fuel logic.
        let (r, _, inside) = ax.decide(4.8, 0.0, A, false);
        assert!(!inside);
        assert_eq!(r, Region::II);
        // Inside the inner line: region III nulls a fast rate, IV holds.
        let (r, dv, inside) = ax.decide(4.0, -0.6, A, false);
        assert!(inside);
        assert_eq!(r, Region::III);
        assert!((dv - 0.6).abs() < 1e-15);
        let (r, _, inside) = ax.decide(4.8, 0.1, A, true);
        assert_eq!((r, inside), (Region::IV, true));
        // Out through the deadband.
        assert!(!ax.decide(5.1, 0.1, A, true).2);
        // NaN: no firing.
        assert_eq!(ax.decide(f64::NAN, 0.0, A, false).1, 0.0);
    }

    #[test]
    fn firing_rules() {
        let f = firing_for_dv(-0.5, 0.2, 0.04, 1.0);
        assert_eq!(f.u, -1);
        assert!((f.on_time_s - 1.0).abs() < 1e-15);
        let f = firing_for_dv(0.1, 0.2, 0.04, 1.0);
        assert!((f.on_time_s - 0.5).abs() < 1e-15);
        assert_eq!(firing_for_dv(0.003, 0.2, 0.04, 1.0), AxisFiring::OFF);
        assert_eq!(firing_for_dv(0.005, 0.2, 0.04, 1.0).on_time_s, 0.04);
        assert!((dv_of_firing(&f, 0.2) - 0.1).abs() < 1e-15);
    }

    #[test]
    fn closure_design_errors() {
        assert!(k_for_closure_time(1500.0, 0.0, 0.2, 100.0).is_err());
        assert!(k_for_closure_time(f64::NAN, 0.0, 0.2, 300.0).is_err());
        assert!(k_for_closure_time(10.0, 0.0, 0.0, 300.0).is_err());
    }
}

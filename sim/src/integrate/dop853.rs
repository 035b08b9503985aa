//! Adaptive Dormand-Prince 8(5,3) (DOP853) with Hairer's error estimate and step control.
//!
//! The local error estimate combines the embedded 5th- and 3rd-order solutions exactly as in
//! `dop853.f`: err = |h| E5 / sqrt(n (E5 + 0.01 E3)), with E5, E3 the squared scaled norms.
//! The step controller is Hairer's (exponent 1/8, safety 0.9, factor limits 1/3 and 6).

use super::dop853_tableau::*;
use super::{Ode, all_finite};
use crate::SimError;
use nalgebra::SVector;

/// Error tolerances: the scaled error of each component is
/// err_i / (atol + rtol * max(|y_i(t)|, |y_i(t+h)|)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerances {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance (in the units of the state).
    pub atol: f64,
}

impl Default for Tolerances {
    /// rtol = 1e-12, atol = 1e-9: meets the validation tolerances of `j2.json` (1 cm after a
    /// day) for LEO with margin.
    fn default() -> Self {
        Tolerances {
            rtol: 1e-12,
            atol: 1e-9,
        }
    }
}

/// Counters of one integrator instance.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Dop853Stats {
    /// Accepted steps.
    pub accepted: usize,
    /// Rejected steps.
    pub rejected: usize,
    /// Right-hand-side evaluations.
    pub evaluations: usize,
}

/// What [`Dop853::judge`] makes of a try.
pub(super) enum Verdict {
    /// Accepted; the next step's size.
    Accept { h_new: f64 },
    /// Rejected; try again with this size.
    Retry { h: f64 },
}

/// An adaptive DOP853 integrator. It remembers its last step size, so that splitting an arc at
/// many events costs no new step-size search.
#[derive(Debug, Clone)]
pub struct Dop853 {
    /// Tolerances.
    pub tol: Tolerances,
    /// Largest step allowed (s).
    pub h_max: f64,
    /// Step budget per call of [`Dop853::integrate`].
    pub max_steps: usize,
    pub(super) h_next: Option<f64>,
    fac_old: f64,
    /// Counters since creation.
    pub stats: Dop853Stats,
}

const SAFE: f64 = 0.9;
const FAC1: f64 = 1.0 / 3.0;
const FAC2: f64 = 6.0;
const EXPO1: f64 = 1.0 / 8.0;

impl Dop853 {
    /// A new integrator with the given tolerances and maximum step (s).
    pub fn new(tol: Tolerances, h_max: f64) -> Dop853 {
        Dop853 {
            tol,
            h_max,
            max_steps: 1_000_000,
            h_next: None,
            fac_old: 1e-4,
            stats: Dop853Stats::default(),
        }
    }

    /// Forget the remembered step size (e.g. after an impulsive change of the dynamics).
    pub fn reset_step(&mut self) {
        self.h_next = None;
    }

    /// The step size the next call will try first, if known.
    pub fn next_step(&self) -> Option<f64> {
        self.h_next
    }

    fn scale<const N: usize>(&self, y0: &SVector<f64, N>, y1: &SVector<f64, N>, i: usize) -> f64 {
        self.tol.atol + self.tol.rtol * y0[i].abs().max(y1[i].abs())
    }

    /// Hairer's initial step-size guess (`hinit` of dop853.f).
    pub(super) fn initial_step<const N: usize, F: Ode<N>>(
        &mut self,
        f: &mut F,
        t: f64,
        y: &SVector<f64, N>,
        k1: &SVector<f64, N>,
        dir: f64,
    ) -> f64 {
        let mut dnf = 0.0;
        let mut dny = 0.0;
        for i in 0..N {
            let sk = self.tol.atol + self.tol.rtol * y[i].abs();
            dnf += (k1[i] / sk).powi(2);
            dny += (y[i] / sk).powi(2);
        }
        let mut h = if dnf <= 1e-10 || dny <= 1e-10 {
            1e-6
        } else {
            (dny / dnf).sqrt() * 0.01
        };
        h = h.min(self.h_max);
        let y1 = y + k1 * (h * dir);
        let k2 = f.derivative(t + h * dir, &y1);
        self.stats.evaluations += 1;
        let mut der2 = 0.0;
        for i in 0..N {
            let sk = self.tol.atol + self.tol.rtol * y[i].abs();
            der2 += ((k2[i] - k1[i]) / sk).powi(2);
        }
        let der2 = der2.sqrt() / h;
        let der12 = der2.max(dnf.sqrt());
        let h1 = if der12 <= 1e-15 {
            (1e-6f64).max(h.abs() * 1e-3)
        } else {
            (0.01 / der12).powf(1.0 / 8.0)
        };
        (100.0 * h).min(h1).min(self.h_max)
    }

    /// Integrate from (t0, y0) to exactly t1 (forward or backward).
    pub fn integrate<const N: usize, F: Ode<N>>(
        &mut self,
        f: &mut F,
        t0: f64,
        y0: &SVector<f64, N>,
        t1: f64,
    ) -> Result<SVector<f64, N>, SimError> {
        if t1 == t0 {
            return Ok(*y0);
        }
        if !all_finite(y0) {
            return Err(SimError::NonFinite {
                what: "initial state (DOP853)".into(),
                t_s: t0,
                detail: format!("{:?}", y0.as_slice()),
            });
        }
        let dir = (t1 - t0).signum();
        let mut t = t0;
        let mut y = *y0;
        let mut k1 = f.derivative(t, &y);
        self.stats.evaluations += 1;
        let mut h = match self.h_next {
            Some(h) => h.abs().min(self.h_max),
            None => self.initial_step(f, t, &y, &k1, dir),
        };
        let h_min = 1e-12 * t0.abs().max(t1.abs()).max(1.0);
        let mut steps = 0usize;
        let mut last_full_h = h;
        loop {
            let remaining = (t1 - t) * dir;
            let mut landing = false;
            if h >= remaining * (1.0 - 1e-13) {
                last_full_h = h;
                h = remaining;
                landing = true;
            }
            steps += 1;
            if steps > self.max_steps {
                return Err(SimError::TooManySteps {
                    max_steps: self.max_steps,
                    t0_s: t0,
                    t1_s: t1,
                });
            }
            let hs = h * dir;
            let (y_new, err) = self.try_step(f, t, &y, &k1, hs);
            match self.judge(err, h, h_min, t, &y, "state (DOP853)")? {
                Verdict::Retry { h: h_retry } => h = h_retry,
                Verdict::Accept { h_new } => {
                    t = if landing { t1 } else { t + hs };
                    y = y_new;
                    if landing {
                        // Remember the unshortened step so the next arc starts at full size.
                        self.h_next = Some(last_full_h.max(h_new).min(self.h_max));
                        return Ok(y);
                    }
                    h = h_new;
                    k1 = f.derivative(t, &y);
                    self.stats.evaluations += 1;
                }
            }
        }
    }

    /// Hairer's step-size control on one try of size `h` (magnitude) with scaled error
    /// `err`: accept (counted, with the next step size), or retry smaller (counted; a
    /// non-finite error shrinks tenfold). Below `h_min` the retry is an error: `what` names
    /// the state of a non-finite one.
    pub(super) fn judge<const N: usize>(
        &mut self,
        err: f64,
        h: f64,
        h_min: f64,
        t: f64,
        y: &SVector<f64, N>,
        what: &str,
    ) -> Result<Verdict, SimError> {
        if !err.is_finite() {
            self.stats.rejected += 1;
            // NaN somewhere in the stages: shrink hard, give up below h_min.
            let h = h * 0.1;
            if h < h_min {
                return Err(SimError::NonFinite {
                    what: what.into(),
                    t_s: t,
                    detail: format!("{:?}", y.as_slice()),
                });
            }
            return Ok(Verdict::Retry { h });
        }
        let fac11 = err.powf(EXPO1);
        if err > 1.0 {
            self.stats.rejected += 1;
            let h = h / (fac11 / SAFE).min(1.0 / FAC1);
            if h < h_min {
                return Err(SimError::StepSizeUnderflow {
                    t_s: t,
                    h_s: h,
                    h_min_s: h_min,
                });
            }
            return Ok(Verdict::Retry { h });
        }
        self.stats.accepted += 1;
        self.fac_old = err.max(1e-4);
        let fac = (fac11 / SAFE).clamp(1.0 / FAC2, 1.0 / FAC1);
        Ok(Verdict::Accept {
            h_new: (h / fac).min(self.h_max),
        })
    }

    /// One DOP853 step of signed size `h` from (t, y) with k1 = f(t, y). Returns the 8th-order
    /// solution and the scaled error norm (<= 1 means accept).
    #[inline]
    fn try_step<const N: usize, F: Ode<N>>(
        &mut self,
        f: &mut F,
        t: f64,
        y: &SVector<f64, N>,
        k1: &SVector<f64, N>,
        h: f64,
    ) -> (SVector<f64, N>, f64) {
        let (y_new, err, _) = self.try_step_stages(f, t, y, k1, h);
        (y_new, err)
    }

    /// [`Dop853::try_step`] that also returns stages 1 to 12 (`k[0]` = k1), for the dense
    /// output (`integrate::dense`).
    #[inline]
    pub(super) fn try_step_stages<const N: usize, F: Ode<N>>(
        &mut self,
        f: &mut F,
        t: f64,
        y: &SVector<f64, N>,
        k1: &SVector<f64, N>,
        h: f64,
    ) -> (SVector<f64, N>, f64, [SVector<f64, N>; 12]) {
        let k2 = f.derivative(t + C2 * h, &(y + k1 * (h * A21)));
        let k3 = f.derivative(t + C3 * h, &(y + (k1 * A31 + k2 * A32) * h));
        let k4 = f.derivative(t + C4 * h, &(y + (k1 * A41 + k3 * A43) * h));
        let k5 = f.derivative(t + C5 * h, &(y + (k1 * A51 + k3 * A53 + k4 * A54) * h));
        let k6 = f.derivative(t + C6 * h, &(y + (k1 * A61 + k4 * A64 + k5 * A65) * h));
        let k7 = f.derivative(
            t + C7 * h,
            &(y + (k1 * A71 + k4 * A74 + k5 * A75 + k6 * A76) * h),
        );
        let k8 = f.derivative(
            t + C8 * h,
            &(y + (k1 * A81 + k4 * A84 + k5 * A85 + k6 * A86 + k7 * A87) * h),
        );
        let k9 = f.derivative(
            t + C9 * h,
            &(y + (k1 * A91 + k4 * A94 + k5 * A95 + k6 * A96 + k7 * A97 + k8 * A98) * h),
        );
        let k10 = f.derivative(
            t + C10 * h,
            &(y + (k1 * A101
                + k4 * A104
                + k5 * A105
                + k6 * A106
                + k7 * A107
                + k8 * A108
                + k9 * A109)
                * h),
        );
        let k11 = f.derivative(
            t + C11 * h,
            &(y + (k1 * A111
                + k4 * A114
                + k5 * A115
                + k6 * A116
                + k7 * A117
                + k8 * A118
                + k9 * A119
                + k10 * A1110)
                * h),
        );
        let k12 = f.derivative(
            t + h,
            &(y + (k1 * A121
                + k4 * A124
                + k5 * A125
                + k6 * A126
                + k7 * A127
                + k8 * A128
                + k9 * A129
                + k10 * A1210
                + k11 * A1211)
                * h),
        );
        self.stats.evaluations += 11;
        let slope =
            k1 * B1 + k6 * B6 + k7 * B7 + k8 * B8 + k9 * B9 + k10 * B10 + k11 * B11 + k12 * B12;
        let y_new = y + slope * h;
        let e3 = slope - k1 * BHH1 - k9 * BHH2 - k12 * BHH3;
        let e5 = k1 * ER1
            + k6 * ER6
            + k7 * ER7
            + k8 * ER8
            + k9 * ER9
            + k10 * ER10
            + k11 * ER11
            + k12 * ER12;
        let mut err3 = 0.0;
        let mut err5 = 0.0;
        for i in 0..N {
            let sk = self.scale(y, &y_new, i);
            err3 += (e3[i] / sk).powi(2);
            err5 += (e5[i] / sk).powi(2);
        }
        let mut deno = err5 + 0.01 * err3;
        if deno <= 0.0 {
            deno = 1.0;
        }
        let err = h.abs() * err5 * (1.0 / (N as f64 * deno)).sqrt();
        let k = [*k1, k2, k3, k4, k5, k6, k7, k8, k9, k10, k11, k12];
        if !all_finite(&y_new) {
            return (y_new, f64::NAN, k);
        }
        (y_new, err, k)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Vector2, Vector6};

    #[test]
    fn dop853_harmonic_oscillator_to_tolerance() {
        let mut f = |_t: f64, y: &Vector2<f64>| Vector2::new(y[1], -y[0]);
        let mut int = Dop853::new(
            Tolerances {
                rtol: 1e-12,
                atol: 1e-12,
            },
            10.0,
        );
        let y = int
            .integrate(&mut f, 0.0, &Vector2::new(1.0, 0.0), 100.0)
            .unwrap();
        assert!(
            (y[0] - 100f64.cos()).abs() < 1e-9,
            "{}",
            y[0] - 100f64.cos()
        );
        assert!((y[1] + 100f64.sin()).abs() < 1e-9);
        // Backwards returns to the start.
        let y0 = int.integrate(&mut f, 100.0, &y, 0.0).unwrap();
        assert!((y0[0] - 1.0).abs() < 2e-9 && y0[1].abs() < 2e-9);
    }

    #[test]
    fn dop853_kepler_circular_orbit_period() {
        let mu = 3.986004418e14;
        let r0: f64 = 7.0e6;
        let v0 = (mu / r0).sqrt();
        let period = std::f64::consts::TAU * (r0.powi(3) / mu).sqrt();
        let mut f = |_t: f64, y: &Vector6<f64>| {
            let r = y.fixed_rows::<3>(0);
            let a = r * (-mu / r.norm().powi(3));
            Vector6::new(y[3], y[4], y[5], a[0], a[1], a[2])
        };
        let mut int = Dop853::new(Tolerances::default(), 600.0);
        let y0 = Vector6::new(r0, 0.0, 0.0, 0.0, v0, 0.0);
        let y = int.integrate(&mut f, 0.0, &y0, period).unwrap();
        let dr = (y.fixed_rows::<3>(0) - y0.fixed_rows::<3>(0)).norm();
        assert!(dr < 1e-4, "closure error {dr} m after one period");
        assert!(int.stats.accepted < 200, "{:?}", int.stats);
    }

    #[test]
    fn dop853_stops_exactly_at_many_events() {
        let mut f = |_t: f64, _y: &Vector2<f64>| Vector2::new(1.0, 0.0);
        let mut int = Dop853::new(Tolerances::default(), 1.0);
        let mut y = Vector2::new(0.0, 0.0);
        let mut t = 0.0;
        for k in 1..=100 {
            let t1 = k as f64 * 0.0137;
            y = int.integrate(&mut f, t, &y, t1).unwrap();
            t = t1;
        }
        assert!((y[0] - 1.37).abs() < 1e-13);
    }

    #[test]
    fn dop853_nan_is_an_error() {
        let mut f = |t: f64, _y: &Vector2<f64>| {
            if t > 0.5 {
                Vector2::new(f64::NAN, 0.0)
            } else {
                Vector2::new(1.0, 0.0)
            }
        };
        let mut int = Dop853::new(Tolerances::default(), 0.1);
        assert!(
            int.integrate(&mut f, 0.0, &Vector2::new(0.0, 0.0), 1.0)
                .is_err()
        );
    }
}

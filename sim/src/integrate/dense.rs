//! DOP853 steps with dense output, and a trajectory carried across output times.
//!
//! [`Dop853::integrate`] lands exactly on every requested time, so an arc cut at a
//! flight-software wake-up every 0.08 s costs a full 12-stage step per wake-up, whatever the
//! dynamics would allow. [`DenseTrack`] instead takes the steps the error control chooses
//! and answers each requested time from the step's 7th-order continuous extension: the
//! `contd8` interpolant of Hairer's `dop853.f` (E. Hairer, S. P. Norsett, G. Wanner, *Solving
//! Ordinary Differential Equations I*, 2nd ed., Springer 1993, section II.6, "Dense output",
//! and II.10), three extra stages per step. Its error is of the order of the step's own
//! local error, so output between steps is as good as output at their ends.
//!
//! The track is valid only while the right-hand side stays the same: a caller that changes
//! the dynamics at a time (an actuator command, a state edit) starts a new track there from
//! the state the old one gives.

use super::dop853::Verdict;
use super::dop853_tableau::*;
use super::{Dop853, Ode, all_finite};
use crate::SimError;
use nalgebra::SVector;

/// One accepted DOP853 step with its continuous extension.
#[derive(Debug, Clone, PartialEq)]
pub struct DenseStep<const N: usize> {
    /// Start of the step (s).
    pub t0_s: f64,
    /// Step length (s, > 0).
    pub h_s: f64,
    /// The 8th-order solution at the end of the step.
    pub y1: SVector<f64, N>,
    /// f(t0 + h, y1): the first stage of the next step (first same as last).
    pub k_end: SVector<f64, N>,
    /// Coefficients of the interpolant (`rcont1..8` of `dop853.f`).
    rcont: [SVector<f64, N>; 8],
}

impl<const N: usize> DenseStep<N> {
    /// End of the step (s).
    pub fn t1_s(&self) -> f64 {
        self.t0_s + self.h_s
    }

    /// The interpolated state at `t_s` (meant for t0 <= t <= t0 + h; outside it is an
    /// extrapolation). Exactly the step's start at t0 and its end at t0 + h.
    pub fn eval(&self, t_s: f64) -> SVector<f64, N> {
        if t_s == self.t1_s() {
            return self.y1;
        }
        let s = (t_s - self.t0_s) / self.h_s;
        let s1 = 1.0 - s;
        let r = &self.rcont;
        let mut acc = r[7] * s + r[6];
        acc = acc * s1 + r[5];
        acc = acc * s + r[4];
        acc = acc * s1 + r[3];
        acc = acc * s + r[2];
        acc = acc * s1 + r[1];
        acc * s + r[0]
    }
}

impl Dop853 {
    /// One accepted forward step from (t, y) with `k1` = f(t, y), of the size the error
    /// control chooses (at most [`Dop853::h_max`]), with its dense output. Rejected tries
    /// shrink the step as in [`Dop853::integrate`].
    pub fn step_dense<const N: usize, F: Ode<N>>(
        &mut self,
        f: &mut F,
        t: f64,
        y: &SVector<f64, N>,
        k1: &SVector<f64, N>,
    ) -> Result<DenseStep<N>, SimError> {
        if !all_finite(y) || !all_finite(k1) {
            return Err(SimError::NonFinite {
                what: "state (DOP853 dense step)".into(),
                t_s: t,
                detail: format!("{:?}", y.as_slice()),
            });
        }
        let mut h = match self.h_next {
            Some(h) => h.abs().min(self.h_max),
            None => self.initial_step(f, t, y, k1, 1.0),
        };
        let h_min = 1e-12 * t.abs().max(1.0);
        for _ in 0..self.max_steps {
            let (y1, err, k) = self.try_step_stages(f, t, y, k1, h);
            match self.judge(err, h, h_min, t, y, "state (DOP853 dense step)")? {
                Verdict::Retry { h: h_retry } => {
                    h = h_retry;
                    continue;
                }
                Verdict::Accept { h_new } => self.h_next = Some(h_new),
            }
            let k13 = f.derivative(t + h, &y1);
            let [k1, _, _, _, _, k6, k7, k8, k9, k10, k11, k12] = k;
            let k14 = f.derivative(
                t + C14 * h,
                &(y + (k1 * A141
                    + k7 * A147
                    + k8 * A148
                    + k9 * A149
                    + k10 * A1410
                    + k11 * A1411
                    + k12 * A1412
                    + k13 * A1413)
                    * h),
            );
            let k15 = f.derivative(
                t + C15 * h,
                &(y + (k1 * A151
                    + k6 * A156
                    + k7 * A157
                    + k8 * A158
                    + k11 * A1511
                    + k12 * A1512
                    + k13 * A1513
                    + k14 * A1514)
                    * h),
            );
            let k16 = f.derivative(
                t + C16 * h,
                &(y + (k1 * A161
                    + k6 * A166
                    + k7 * A167
                    + k8 * A168
                    + k9 * A169
                    + k13 * A1613
                    + k14 * A1614
                    + k15 * A1615)
                    * h),
            );
            self.stats.evaluations += 4;
            let stages = [k1, k6, k7, k8, k9, k10, k11, k12, k13, k14, k15, k16];
            let row = |d: &[f64; 12]| {
                let mut acc = SVector::<f64, N>::zeros();
                for (kj, dj) in stages.iter().zip(d) {
                    acc += kj * *dj;
                }
                acc * h
            };
            let ydiff = y1 - y;
            let bspl = k1 * h - ydiff;
            let rcont = [
                *y,
                ydiff,
                bspl,
                ydiff - k13 * h - bspl,
                row(&D[0]),
                row(&D[1]),
                row(&D[2]),
                row(&D[3]),
            ];
            if !all_finite(&k13) || rcont.iter().any(|r| !all_finite(r)) {
                return Err(SimError::NonFinite {
                    what: "dense output (DOP853)".into(),
                    t_s: t + h,
                    detail: format!("{:?}", y1.as_slice()),
                });
            }
            return Ok(DenseStep {
                t0_s: t,
                h_s: h,
                y1,
                k_end: k13,
                rcont,
            });
        }
        Err(SimError::TooManySteps {
            max_steps: self.max_steps,
            t0_s: t,
            t1_s: t,
        })
    }
}

/// A trajectory integrated step by step and read at any time inside its current step.
#[derive(Debug, Clone, PartialEq)]
pub struct DenseTrack<const N: usize> {
    step: DenseStep<N>,
}

impl<const N: usize> DenseTrack<N> {
    /// A track starting at (t0, y0): its first step is taken at once.
    pub fn start<F: Ode<N>>(
        integrator: &mut Dop853,
        f: &mut F,
        t0_s: f64,
        y0: &SVector<f64, N>,
    ) -> Result<Self, SimError> {
        let k1 = f.derivative(t0_s, y0);
        integrator.stats.evaluations += 1;
        Ok(Self {
            step: integrator.step_dense(f, t0_s, y0, &k1)?,
        })
    }

    /// The state at `t1_s` (not before the current step's start): steps on while the current
    /// step ends before it, then interpolates.
    pub fn state_at<F: Ode<N>>(
        &mut self,
        integrator: &mut Dop853,
        f: &mut F,
        t1_s: f64,
    ) -> Result<SVector<f64, N>, SimError> {
        let mut steps = 0usize;
        while self.step.t1_s() < t1_s {
            steps += 1;
            if steps > integrator.max_steps {
                return Err(SimError::TooManySteps {
                    max_steps: integrator.max_steps,
                    t0_s: self.step.t0_s,
                    t1_s,
                });
            }
            let (t, y, k) = (self.step.t1_s(), self.step.y1, self.step.k_end);
            self.step = integrator.step_dense(f, t, &y, &k)?;
        }
        Ok(self.step.eval(t1_s))
    }

    /// The current step.
    pub fn step(&self) -> &DenseStep<N> {
        &self.step
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrate::Tolerances;
    use nalgebra::{Vector2, Vector6};

    fn oscillator() -> impl FnMut(f64, &Vector2<f64>) -> Vector2<f64> {
        |_t: f64, y: &Vector2<f64>| Vector2::new(y[1], -y[0])
    }

    #[test]
    fn dense_step_interpolant_meets_the_step_ends() {
        let mut f = oscillator();
        let mut int = Dop853::new(Tolerances::default(), 1.0);
        let y0 = Vector2::new(1.0, 0.0);
        let k1 = f(0.0, &y0);
        let st = int.step_dense(&mut f, 0.0, &y0, &k1).unwrap();
        assert_eq!(st.eval(0.0), y0);
        assert_eq!(st.eval(st.t1_s()), st.y1);
        assert!((st.eval(st.t1_s() * (1.0 - 1e-15)) - st.y1).norm() < 1e-14);
    }

    /// The interpolant between steps is as accurate as the steps: harmonic oscillator over
    /// 100 s (steps of up to 5 s) read at 0.0137 s intervals.
    #[test]
    fn dense_track_reads_the_oscillator_between_steps_to_tolerance() {
        let mut f = oscillator();
        let tol = Tolerances {
            rtol: 1e-12,
            atol: 1e-12,
        };
        let mut int = Dop853::new(tol, 5.0);
        let mut track = DenseTrack::start(&mut int, &mut f, 0.0, &Vector2::new(1.0, 0.0)).unwrap();
        let mut worst = 0.0f64;
        let mut t = 0.0;
        while t < 100.0 {
            t += 0.0137;
            let y = track.state_at(&mut int, &mut f, t).unwrap();
            worst = worst
                .max((y[0] - t.cos()).abs())
                .max((y[1] + t.sin()).abs());
        }
        assert!(worst < 1e-9, "worst interpolation error {worst}");
        // The steps are the error control's (about 0.2 s at this tolerance), not one per
        // read (7300).
        assert!(int.stats.accepted < 1000, "{:?}", int.stats);
    }

    /// A circular Kepler orbit read every 0.08 s for a quarter period: position within
    /// 0.1 mm of the exact circle, with a few dozen steps.
    #[test]
    fn dense_track_kepler_orbit_read_at_a_dap_rate() {
        let mu = 3.986004418e14;
        let r0: f64 = 6.8e6;
        let v0 = (mu / r0).sqrt();
        let n = v0 / r0;
        let mut f = |_t: f64, y: &Vector6<f64>| {
            let r = y.fixed_rows::<3>(0);
            let a = r * (-mu / r.norm().powi(3));
            Vector6::new(y[3], y[4], y[5], a[0], a[1], a[2])
        };
        let mut int = Dop853::new(Tolerances::default(), 600.0);
        let y0 = Vector6::new(r0, 0.0, 0.0, 0.0, v0, 0.0);
        let mut track = DenseTrack::start(&mut int, &mut f, 0.0, &y0).unwrap();
        let quarter = std::f64::consts::FRAC_PI_2 / n;
        let mut worst = 0.0f64;
        let mut k = 0u32;
        loop {
            k += 1;
            let t = f64::from(k) * 0.08;
            if t > quarter {
                break;
            }
            let y = track.state_at(&mut int, &mut f, t).unwrap();
            let exact = nalgebra::Vector3::new(r0 * (n * t).cos(), r0 * (n * t).sin(), 0.0);
            worst = worst.max((y.fixed_rows::<3>(0) - exact).norm());
        }
        assert!(worst < 1e-4, "worst position error {worst} m");
        assert!(int.stats.accepted < 100, "{:?}", int.stats);
    }

    #[test]
    fn dense_step_nan_is_an_error() {
        let mut f = |t: f64, _y: &Vector2<f64>| {
            if t > 0.05 {
                Vector2::new(f64::NAN, 0.0)
            } else {
                Vector2::new(1.0, 0.0)
            }
        };
        let mut int = Dop853::new(Tolerances::default(), 1.0);
        let y0 = Vector2::new(0.0, 0.0);
        let r = DenseTrack::start(&mut int, &mut f, 0.0, &y0)
            .and_then(|mut tr| tr.state_at(&mut int, &mut f, 1.0));
        assert!(r.is_err());
    }
}

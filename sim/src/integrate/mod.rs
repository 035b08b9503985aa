//! Integrators for the truth world.
//!
//! * [`rk4`]: classical fixed-step Runge-Kutta 4, for powered and proximity phases where the
//!   flight-software cycle sets the step anyway.
//! * [`dop853`]: the adaptive embedded Dormand-Prince 8(5,3) method of Hairer, Norsett and
//!   Wanner (*Solving ODEs I*, 2nd ed., 1993, and their code `dop853.f`) for coasts, with
//!   relative and absolute tolerances from the mission file.
//!
//! Both integrate to an exact requested time: callers split the arc at every event (jet off
//! times, cycle boundaries, telemetry samples) and the last step is shortened to land on it.
//! [`dense`] instead carries a DOP853 trajectory across requested times with its continuous
//! extension, for arcs whose dynamics do not change at them.
//! A non-finite state is reported as [`SimError::NonFinite`](crate::SimError::NonFinite).

pub mod dense;
pub mod dop853;
mod dop853_tableau;
pub mod rk4;

pub use dense::{DenseStep, DenseTrack};
pub use dop853::{Dop853, Dop853Stats, Tolerances};
pub use rk4::{rk4_integrate, rk4_step};

use nalgebra::SVector;

/// Right-hand side of an ODE dy/dt = f(t, y) on a fixed-size state.
pub trait Ode<const N: usize> {
    /// The derivative at (t, y).
    fn derivative(&mut self, t: f64, y: &SVector<f64, N>) -> SVector<f64, N>;
}

impl<const N: usize, F> Ode<N> for F
where
    F: FnMut(f64, &SVector<f64, N>) -> SVector<f64, N>,
{
    fn derivative(&mut self, t: f64, y: &SVector<f64, N>) -> SVector<f64, N> {
        self(t, y)
    }
}

/// True when every component of `y` is finite.
#[inline]
pub fn all_finite<const N: usize>(y: &SVector<f64, N>) -> bool {
    y.iter().all(|v| v.is_finite())
}

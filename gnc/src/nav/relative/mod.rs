//! 9.8.2 Relative State Updating (Submittal 20, Muller & Phillips; part3 digest 3): the
//! rendezvous-radar navigation filter.
//!
//! The navigated state is always laid out in one 16-element vector
//! `x = (r_P, v_P, r_T, v_T, gamma)` (primary = own vehicle, target, up to four bias
//! states); the seed's options A-D (Table I) select which parts are *estimated*: the rows
//! of W of a part that is not estimated are zero, so the Potter update leaves it untouched
//! and the same code serves n = 6, 6 + j, 12 and 12 + j. The relative state is never a
//! state of its own: it is updated implicitly through the inertial states (9.8.2 [DOC]).

pub mod air;
pub mod config;
pub mod filter;
pub mod geometry;
pub mod reinit;

pub use air::{AirFix, AirInput, AirOutput, automatic_initialization};
pub use config::{
    BiasModel, EstimatedVehicles, ManeuverError, RadarNoise, RelativeNavConfig,
    RelativeUncertainty, StateOption, Vehicle,
};
pub use filter::{RadarOutcome, RelativeEstimate, RelativeNav, VehicleState};
pub use geometry::{RadarPrediction, radar_prediction};
pub use reinit::{RelWReinitConfig, RelWReinitState};

use nalgebra::{SMatrix, SVector};

/// Length of the padded relative-navigation state: 12 inertial + 4 bias slots.
pub const REL_N: usize = 16;
/// The relative-navigation state vector.
pub type RelState = SVector<f64, REL_N>;
/// The relative-navigation weighting matrix W (E = W W^T).
pub type RelW = SMatrix<f64, REL_N, REL_N>;
/// First bias slot.
pub const BIAS0: usize = 12;

//! `summary.json`: what a run did, in numbers a user (or a Monte Carlo batch) reads.

use crate::model::{AttitudeHoldMode, Role};
use crate::runner::VehicleSim;
use serde::{Deserialize, Serialize};
use sim::constants::MU_EARTH;
use sim::elements::Elements;
use sim::frames::altitude_m;

/// How a run ended.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum Outcome {
    /// The mission flew to its end.
    Completed,
    /// The run stopped early.
    Failed {
        /// Diagnostic.
        error: String,
    },
}

/// Summary of one run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    /// Mission name.
    pub mission: String,
    /// Mission file.
    pub mission_file: String,
    /// Master seed.
    pub seed: u64,
    /// Navigation mode, in plain words.
    pub navigation: String,
    /// Outcome.
    pub outcome: Outcome,
    /// Mission epoch (UTC).
    pub epoch_utc: String,
    /// Simulated time flown (s).
    pub sim_time_s: f64,
    /// Wall-clock time of the run (s). With its parts below, the only non-deterministic
    /// figures of the file.
    pub wall_time_s: f64,
    /// Part of `wall_time_s` spent in the flight software cycle: the sensor models it reads,
    /// navigation, guidance and control, without writing telemetry (s).
    #[serde(default)]
    pub fsw_wall_time_s: f64,
    /// Part of `fsw_wall_time_s` spent in navigation: the inertial, orbit, relative and
    /// docking navigation and the IRU alignment, without the sensor models and without
    /// guidance and control (s).
    #[serde(default)]
    pub nav_wall_time_s: f64,
    /// Part of `fsw_wall_time_s` spent in the sensor models (the simulated hardware the
    /// navigation reads: IMU, radar, docking sensor, beacons, horizon sensor, star
    /// trackers) (s).
    #[serde(default)]
    pub sensor_wall_time_s: f64,
    /// Part of `wall_time_s` spent writing the navigation telemetry (s).
    #[serde(default)]
    pub nav_telemetry_wall_time_s: f64,
    /// Navigation: mode, final errors against truth, mark counters (absent without an
    /// orbiter).
    #[serde(default)]
    pub nav: Option<crate::runner::fsw::NavSummary>,
    /// Guidance and control: the flight plan's burns and the autopilot's figures (absent
    /// without a flight plan).
    #[serde(default)]
    pub control: Option<ControlSummary>,
    /// The docking contact segment: outcome and first-contact record (absent when the
    /// mechanism never armed or the mission has no probe/drogue pair).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub contact: Option<crate::runner::ContactSummary>,
    /// The docked stack's flight after the hard dock (phase "docked"; absent otherwise).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stack: Option<crate::runner::StackSummary>,
    /// The rendezvous sequence's phases, in order (absent without `[rendezvous]`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub phases: Vec<crate::runner::fsw::PhaseReport>,
    /// The rendezvous sequencer's figures (absent without `[rendezvous]`).
    #[serde(default)]
    pub rendezvous: Option<crate::runner::fsw::RendezvousSummary>,
    /// Per vehicle.
    pub vehicles: Vec<VehicleSummary>,
    /// Integrator work.
    pub integration: IntegrationSummary,
    /// Telemetry file.
    pub telemetry_file: String,
    /// Messages written to it.
    pub telemetry_messages: u64,
}

/// Guidance and control figures of a run with a flight plan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ControlSummary {
    /// Burns flown, in order.
    pub burns: Vec<crate::runner::fsw::BurnReport>,
    /// The coast DAP's own (navigated) error statistics.
    pub dap: crate::runner::fsw::DapStats,
    /// Commanded on-time per jet (name, s), jets that fired only.
    pub jet_on_time_s: Vec<(String, f64)>,
}

/// Per-tank propellant figures.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TankSummary {
    /// Tank name.
    pub name: String,
    /// Loaded at the start (kg).
    pub initial_kg: f64,
    /// Left at the end (kg).
    pub final_kg: f64,
    /// Used (kg).
    pub used_kg: f64,
}

/// Final state of a vehicle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FinalState {
    /// Position, ECI (m).
    pub r_eci_m: [f64; 3],
    /// Velocity, ECI (m/s).
    pub v_eci_m_s: [f64; 3],
    /// Attitude (x, y, z, w), `v_body = q * v_eci`.
    pub q_eci_to_body_xyzw: [f64; 4],
    /// Body rate (rad/s).
    pub omega_body_rad_s: [f64; 3],
    /// Altitude above the WGS-84 ellipsoid (m).
    pub altitude_m: f64,
    /// Osculating elements, if elliptic: a (m), e, i, raan, argp, true anomaly (deg).
    pub elements: Option<ElementsSummary>,
}

/// Osculating elements with angles in degrees.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ElementsSummary {
    /// Semi-major axis (m).
    pub a_m: f64,
    /// Eccentricity.
    pub e: f64,
    /// Inclination (deg).
    pub i_deg: f64,
    /// Right ascension of the ascending node (deg).
    pub raan_deg: f64,
    /// Argument of perigee (deg).
    pub argp_deg: f64,
    /// True anomaly (deg).
    pub true_anomaly_deg: f64,
}

/// Summary of one vehicle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VehicleSummary {
    /// Mission name.
    pub name: String,
    /// "orbiter" or "target".
    pub role: String,
    /// Mass at the start (kg).
    pub initial_mass_kg: f64,
    /// Mass at the end (kg).
    pub final_mass_kg: f64,
    /// Propellant used, all tanks (kg).
    pub propellant_used_kg: f64,
    /// Per tank.
    pub tanks: Vec<TankSummary>,
    /// Sensed delta-v accumulated (integral of |thrust acceleration|, m/s).
    pub dv_sensed_m_s: f64,
    /// Final state.
    pub final_state: FinalState,
    /// The vehicle's own attitude hold (`attitude_hold` of its mission entry; absent
    /// without one).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub attitude_hold: Option<AttitudeHoldSummary>,
}

/// What a vehicle's own attitude controller (a target's CMGs) did. Figures are taken at the
/// end of every integration arc (every telemetry sample and flight-software wake-up at
/// least); the docking contact segment's own sub-steps are not seen.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AttitudeHoldSummary {
    /// "lvlh" or "inertial".
    pub mode: String,
    /// Largest angle between the body and the held attitude (deg).
    pub max_error_deg: f64,
    /// That angle at the end (deg).
    pub final_error_deg: f64,
    /// Largest stored momentum magnitude (N m s).
    pub peak_momentum_nms: f64,
    /// Stored momentum magnitude at the end (N m s).
    pub final_momentum_nms: f64,
    /// The hardware's momentum capacity (N m s).
    pub momentum_capacity_nms: f64,
    /// When the stored momentum first reached the capacity with the law asking to load the
    /// gyros further (s, to the arcs' resolution; absent if it never did).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub saturated_at_s: Option<f64>,
    /// Time spent at capacity, unable to load the gyros further (s).
    pub saturated_s: f64,
}

impl VehicleSummary {
    /// Summarise a vehicle at the end of a run.
    pub fn from_sim(v: &VehicleSim) -> VehicleSummary {
        let s = v.rigid();
        let tanks: Vec<TankSummary> = v
            .model
            .tanks
            .iter()
            .enumerate()
            .map(|(k, t)| {
                let fin = v.y[vehicles::dynamics::IDX_TANKS + k];
                TankSummary {
                    name: t.name.clone(),
                    initial_kg: v.initial_tanks[k],
                    final_kg: fin,
                    used_kg: v.initial_tanks[k] - fin,
                }
            })
            .collect();
        let el = Elements::from_state(MU_EARTH, &s.r_eci, &s.v_eci).map(|e| ElementsSummary {
            a_m: e.a_m,
            e: e.e,
            i_deg: e.i_rad.to_degrees(),
            raan_deg: e.raan_rad.to_degrees(),
            argp_deg: e.argp_rad.to_degrees(),
            true_anomaly_deg: e.true_anomaly_rad.to_degrees(),
        });
        VehicleSummary {
            name: v.name.clone(),
            role: match v.role {
                Role::Orbiter => "orbiter",
                Role::Target => "target",
            }
            .to_string(),
            initial_mass_kg: v.initial_mass_kg,
            final_mass_kg: v.own_mass_kg(),
            propellant_used_kg: tanks.iter().map(|t| t.used_kg).sum(),
            tanks,
            dv_sensed_m_s: v.dv_sensed_m_s(),
            attitude_hold: v.hold.as_ref().zip(v.hold_stats.as_ref()).map(|(h, st)| {
                AttitudeHoldSummary {
                    mode: match st.mode {
                        AttitudeHoldMode::Lvlh => "lvlh",
                        AttitudeHoldMode::Inertial => "inertial",
                    }
                    .to_string(),
                    max_error_deg: st.max_error_rad.to_degrees(),
                    final_error_deg: st.error_rad.to_degrees(),
                    peak_momentum_nms: st.peak_momentum_nms,
                    final_momentum_nms: v.cmg_momentum_nms(),
                    momentum_capacity_nms: h.control.momentum_capacity_nms,
                    saturated_at_s: st.first_saturation_s,
                    saturated_s: st.saturated_s,
                }
            }),
            final_state: FinalState {
                r_eci_m: s.r_eci.into(),
                v_eci_m_s: s.v_eci.into(),
                q_eci_to_body_xyzw: [
                    s.q_eci_to_body.coords[0],
                    s.q_eci_to_body.coords[1],
                    s.q_eci_to_body.coords[2],
                    s.q_eci_to_body.coords[3],
                ],
                omega_body_rad_s: s.omega_body.into(),
                altitude_m: altitude_m(&s.r_eci),
                elements: el,
            },
        }
    }
}

/// Integrator work of a run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct IntegrationSummary {
    /// RK4 steps, all vehicles.
    pub rk4_steps: usize,
    /// DOP853 accepted steps, all vehicles.
    pub dop853_accepted: usize,
    /// DOP853 rejected steps.
    pub dop853_rejected: usize,
    /// Right-hand-side evaluations of DOP853.
    pub dop853_evaluations: usize,
    /// Arcs flown powered / coasting.
    pub powered_arcs: usize,
    /// Arcs flown coasting.
    pub coast_arcs: usize,
}

impl IntegrationSummary {
    /// Totals over the vehicles of a run.
    pub fn from_vehicles(vs: &[VehicleSim]) -> IntegrationSummary {
        let mut s = IntegrationSummary {
            rk4_steps: 0,
            dop853_accepted: 0,
            dop853_rejected: 0,
            dop853_evaluations: 0,
            powered_arcs: 0,
            coast_arcs: 0,
        };
        for v in vs {
            let (c, p) = v.dop_stats();
            s.rk4_steps += v.rk4_steps;
            s.dop853_accepted += c.accepted + p.accepted;
            s.dop853_rejected += c.rejected + p.rejected;
            s.dop853_evaluations += c.evaluations + p.evaluations;
            s.powered_arcs += v.powered_arcs;
            s.coast_arcs += v.coast_arcs;
        }
        s
    }
}

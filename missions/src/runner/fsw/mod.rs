//! The flight-computer harness: the orbiter's navigation flight software in the loop.
//!
//! The runner owns one [`Fsw`] for the orbiter. At each of its wake-ups (the executive ends
//! integration arcs exactly on them) it takes the truth, turns it into sensor frames with
//! the vehicle's sensor models (module `sensors`), and feeds them to gnc's navigation:
//!
//! 1. the IMU sample of the cycle to the inertial navigation (module `inertial`: gnc's
//!    `PoweredNav`, average-g and strapdown attitude; precision extrapolation on long coast
//!    cycles);
//! 2. the relative filter is brought to the cycle time and the one onboard orbiter state kept
//!    (module `relative`);
//! 3. a radar frame when one is due, to the AIR or to gnc's `RelativeNav`; its marks go to
//!    telemetry;
//! 4. with `[navigation.orbit]`, at its mark times while the relative filter does not
//!    estimate the orbiter, ground-beacon and horizon-sensor marks to gnc's orbit filter
//!    (module `orbit`, 9.6.1.3); with `[navigation.alignment]`, an IRU fine alignment with
//!    the star trackers when the drift model asks for one (module `alignment`, 9.6.2.1);
//!    neither runs during a burn;
//! 5. in the rendezvous phase "docking", a due docking-sensor frame to 9.10.1 docking
//!    navigation and the docking filter (module `docking_nav`), whose estimate the phase
//!    (module `docking`) flies the 9.10.2 law on;
//! 6. at the telemetry rate, the estimates against truth (module `telemetry`).
//!
//! It then says when it next needs to run: its short `cycle` while a timeline command may
//! be acting, its `coast_cycle` otherwise (a coast of hours costs one wake-up a minute),
//! and never past a command start, a due radar frame (every `radar_interval` while the
//! radar tracks) or the mission end. While coasting, an FSW cycle that has nothing to do
//! but integrate the IMU would only cut the truth integration into short arcs: the
//! navigation needs the cycle in powered flight (average-g) and at the marks.
//!
//! gnc never sees truth: the truth is read here for the sensor models and for the telemetry
//! comparison only, except in mode "truth" (DEBUG), where the onboard states are set to it
//! and no sensor is sampled.

mod alignment;
mod control;
mod docking;
mod docking_nav;
mod docking_telemetry;
mod inertial;
mod orbit;
mod relative;
mod rendezvous;
mod report;
mod sensors;
mod telemetry;
mod windows;

pub use docking::DockingReport;
pub use docking_nav::DockingNavSummary;
pub use docking_telemetry::{DOCKING_NAV, DOCKING_NAV_NAME, docking_nav_topic};
pub use report::{
    AlignmentSummary, InertialNavSummary, MarkCounts, NavSummary, OrbitNavSummary, RadarSummary,
    RelativeNavSummary,
};
pub use telemetry::{
    NAV_INERTIAL, NAV_INERTIAL_NAME, NAV_MARKS, NAV_MARKS_NAME, NAV_ORBIT_MARKS,
    NAV_ORBIT_MARKS_NAME, NAV_RELATIVE, NAV_RELATIVE_NAME, inertial_topic, marks_topic,
    orbit_marks_topic, relative_topic,
};

use super::{Recorder, VehicleSim};
use crate::error::MissionError;
use crate::model::{INITIAL_ERROR_STREAM, Mission, NavigationMode, NavigationSettings, Role};
use gnc::nav::docking::filter::VelocityPrior;
use gnc::nav::powered::InertialState;
use gnc::nav::relative::{RelativeEstimate, VehicleState};
use inertial::InertialNav;
use nalgebra::{Matrix6, UnitQuaternion, Vector3};
use relative::RelativeChannel;
use sensors::{Sensors, Truth, attitude_error};
use sim::frames::Lvlh;
use sim::random::{normal, stream};
use sim::time::SimTime;
use std::time::{Duration, Instant};
use telemetry::{InertialMsg, RelativeMsg};
use windows::Windows;

pub use control::{BurnReport, DapStats};
pub use rendezvous::{PhaseReport, PhaseVehicle, RendezvousSummary};

/// Actuator commands of one FSW cycle for the executive.
#[derive(Debug, Default)]
pub struct FswCommands {
    /// Jet commands of a DAP cycle (jet index, on-time from now): `Some` decides every jet.
    pub jets: Option<Vec<(usize, f64)>>,
    /// Engine and gimbal actions at exact times (>= now).
    pub actions: Vec<(SimTime, super::Action)>,
}

/// Error of one FSW cycle (a navigation failure or a telemetry write).
pub type FswError = Box<dyn std::error::Error + Send + Sync>;

/// The orbiter's flight software in the loop.
pub struct Fsw {
    /// The docking probe's head contact indicator (`Fsw::set_probe_contact`).
    probe_contact: bool,
    settings: NavigationSettings,
    orbiter: usize,
    target: Option<usize>,
    name: String,
    target_name: String,
    sensors: Sensors,
    inertial: InertialNav,
    relative: Option<RelativeChannel>,
    windows: Windows,
    end: SimTime,
    t_prev: SimTime,
    prev_truth: Truth,
    next_wake: SimTime,
    next_record: SimTime,
    was_powered: bool,
    cycles: u64,
    wall: Duration,
    nav_wall: Duration,
    telemetry_wall: Duration,
    control: Option<control::Control>,
    /// The rendezvous sequencer (`[rendezvous]`).
    sequencer: Option<rendezvous::Sequencer>,
    /// The uplinked target state (time, r, v ECI) used when the relative filter has none.
    target_uplink: Option<(f64, Vector3<f64>, Vector3<f64>)>,
    /// Truth harness: the true sensed delta-v when the running burn started.
    burn_truth_start: Option<Vector3<f64>>,
    /// Truth harness: Lambert aim points to check (arrival, report index, target, offset).
    aim_checks: Vec<(SimTime, usize, usize, Vector3<f64>)>,
    /// Docking navigation (the docking phase), if the orbiter has a docking sensor.
    docking_nav: Option<docking_nav::DockingNavChannel>,
    /// This cycle's docking-navigation solution, for the docking phase.
    docking_fresh: Option<gnc::nav::docking::DockingSolution>,
    /// The target holds an LVLH attitude (mission file): its docking frame turns with the
    /// LVLH frame, so the relative filter's LVLH-frame velocity is the docking filter's
    /// T-frame velocity; otherwise (inertial hold or none) the inertial relative velocity.
    target_turns_with_lvlh: bool,
    /// Truth harness: |error| and estimated range of the last docking solution, m.
    docking_nav_error: Option<(f64, f64)>,
    /// Sensed velocity change since the last docking frame, ECI, m/s.
    docking_dv_eci: Vector3<f64>,
    /// Orbit navigation with beacons and the horizon sensor (`[navigation.orbit]`).
    orbit: Option<orbit::OrbitChannel>,
    /// IRU fine alignment (`[navigation.alignment]`).
    alignment: Option<alignment::AlignmentChannel>,
    /// The epoch of mission time 0 (the onboard ephemeris and Earth rotation).
    epoch: sim::time::Epoch,
}

fn vec3(v: &Vector3<f64>) -> [f64; 3] {
    [v.x, v.y, v.z]
}

fn xyzw(q: &UnitQuaternion<f64>) -> [f64; 4] {
    [q.coords[0], q.coords[1], q.coords[2], q.coords[3]]
}

fn draw3(rng: &mut sim::random::ChaCha8Rng, sigma: f64) -> Vector3<f64> {
    Vector3::new(normal(rng, sigma), normal(rng, sigma), normal(rng, sigma))
}

/// The errors of a relative estimate against truth, target LVLH axes: the relative-state
/// error (estimate minus truth of r_P - r_T and v_P - v_T, in the true target LVLH frame:
/// what the filter's covariance describes) and the frame error (the rest of the difference
/// between the estimate, expressed in the *estimated* target's LVLH frame, and the truth:
/// the frame turned by the target's inertial-state error, which relative measurements do
/// not observe and the filter's LVLH covariance neglects).
struct RelativeErrors {
    r: Vector3<f64>,
    v: Vector3<f64>,
    frame_r: Vector3<f64>,
    frame_v: Vector3<f64>,
}

fn relative_errors(
    e: &RelativeEstimate,
    orbiter: &sim::body::RigidState,
    target: &sim::body::RigidState,
) -> RelativeErrors {
    let lvlh = Lvlh::new(target.r_eci, target.v_eci);
    let ct = lvlh.c_lvlh_to_eci.transpose();
    let ddr = e.r_rel_eci_m - (orbiter.r_eci - target.r_eci);
    let ddv = e.v_rel_eci_mps - (orbiter.v_eci - target.v_eci);
    let r = ct * ddr;
    let v = ct * (ddv - lvlh.omega_eci.cross(&ddr));
    let (true_r, true_v) = lvlh.relative_from_eci(&orbiter.r_eci, &orbiter.v_eci);
    RelativeErrors {
        r,
        v,
        frame_r: e.r_rel_lvlh_m - true_r - r,
        frame_v: e.v_rel_lvlh_mps - true_v - v,
    }
}

/// The orbiter c.g.'s gravity-gradient acceleration relative to the target frame, body axes,
/// m/s^2, from docking navigation's c.g. position relative to the target port (the port
/// stands in for the target's c.g.: Skylab's drogue is 0.5-1.1 m off its c.g. radially,
/// 4e-6 m/s^2 of tidal acceleration) resolved in the target's LVLH frame (x radial, z orbit
/// normal) of the target state estimate: Clohessy-Wiltshire `n^2 (3x, 0, -z)` for a target
/// frame turning with LVLH (the centrifugal term of that turn included), the inertial tidal
/// acceleration `n^2 (2x, -y, -z)` for a target frame fixed in inertial space \[RECON\]; zero
/// without both estimates. (Not the radar filter's relative position: started at station
/// keeping, as in missions/docking_approach.toml, it is tens of metres off.)
fn tidal_accel_body(
    target: Option<(Vector3<f64>, Vector3<f64>)>,
    docking: Option<&gnc::nav::docking::filter::DockingEstimate>,
    nav: &InertialState,
    lvlh: bool,
) -> Vector3<f64> {
    let (Some((rt, vt)), Some(d)) = (target, docking) else {
        return Vector3::zeros();
    };
    let frame = Lvlh::new(rt, vt).rotation_lvlh_to_eci();
    let r_body = d.m_body_to_target.transpose() * d.r_cg_t_m;
    let r = frame.inverse() * (nav.q_eci_to_body.inverse() * r_body);
    let n2 = (rt.cross(&vt).norm() / rt.norm_squared()).powi(2);
    let a_lvlh = if lvlh {
        n2 * Vector3::new(3.0 * r.x, 0.0, -r.z)
    } else {
        n2 * Vector3::new(2.0 * r.x, -r.y, -r.z)
    };
    nav.q_eci_to_body * (frame * a_lvlh)
}

/// Square roots of the diagonal of W W^T.
fn sigmas<const R: usize, const C: usize>(w: &nalgebra::SMatrix<f64, R, C>) -> [f64; R] {
    std::array::from_fn(|i| w.row(i).norm())
}

impl Fsw {
    /// The flight software of the mission's orbiter at t = 0, or `None` for a mission
    /// without an orbiter. The initial onboard states are the truth plus a draw of the
    /// configured errors from the stream [`INITIAL_ERROR_STREAM`] (orbiter position,
    /// velocity, attitude, then target position, velocity; always all fifteen).
    pub fn new(mission: &Mission, vehicles: &[VehicleSim]) -> Result<Option<Fsw>, MissionError> {
        let Some(orbiter) = vehicles.iter().position(|v| v.role == Role::Orbiter) else {
            return Ok(None);
        };
        let target = vehicles.iter().position(|v| v.role == Role::Target);
        let nav = mission.navigation;
        let truth_mode = nav.mode == NavigationMode::Truth;
        let name = vehicles[orbiter].name.clone();
        // Mode "truth" samples no sensor: no star catalogue, no alignment.
        let catalog = if nav.alignment.enabled && !truth_mode {
            Some(
                sim::stars::StarCatalog::seed().map_err(|e| MissionError::OnboardData {
                    what: "the star catalogue (seed Appendix A)",
                    source: Box::new(e),
                })?,
            )
        } else {
            None
        };
        let sensors = Sensors::new(
            &vehicles[orbiter],
            target.map(|t| &vehicles[t]),
            &name,
            mission.seed,
            catalog.clone(),
        );
        let alignment = catalog
            .as_ref()
            .and_then(|c| alignment::AlignmentChannel::new(&nav, &sensors, c));
        let radar_boresight_body = sensors
            .radar_mount(&Vector3::zeros())
            .map(|m| m.q_body_to_sensor.inverse() * Vector3::z());
        let docking_nav = match (
            mission.rendezvous.as_ref().and_then(|r| r.docking),
            target,
            sensors.docking_mount(),
        ) {
            (Some(d), Some(ti), Some(mount)) => Some(docking_nav::DockingNavChannel::new(
                vehicles[orbiter].model,
                vehicles[ti].model,
                mount,
                d.rate_cycles,
                d.ambiguity_gate,
            )?),
            _ => None,
        };
        let truth = Truth::take(vehicles, orbiter, target);
        let e = &nav.initial_error;
        let mut rng = stream(mission.seed, INITIAL_ERROR_STREAM);
        let dr = draw3(&mut rng, e.orbiter_position_m);
        let dv = draw3(&mut rng, e.orbiter_velocity_m_s);
        let da = draw3(&mut rng, e.orbiter_attitude_rad);
        let tr = draw3(&mut rng, e.target_position_m);
        let tv = draw3(&mut rng, e.target_velocity_m_s);
        let o = truth.orbiter;
        let init = if truth_mode {
            InertialState {
                t_s: 0.0,
                r_eci_m: o.r_eci,
                v_eci_mps: o.v_eci,
                q_eci_to_body: o.q_eci_to_body,
            }
        } else {
            InertialState {
                t_s: 0.0,
                r_eci_m: o.r_eci + dr,
                v_eci_mps: o.v_eci + dv,
                q_eci_to_body: UnitQuaternion::from_scaled_axis(-da) * o.q_eci_to_body,
            }
        };
        let u = nav.relative.initial;
        let w0 = Matrix6::from_diagonal(&nalgebra::Vector6::new(
            u.primary_r_m,
            u.primary_r_m,
            u.primary_r_m,
            u.primary_v_mps,
            u.primary_v_mps,
            u.primary_v_mps,
        ));
        let inertial = InertialNav::new(&nav, sensors.imu_mount(), init, w0);
        let orbit = if nav.orbit.enabled() && !truth_mode {
            let stations = vehicles::sensors::stations::default_ground_stations().map_err(|e| {
                MissionError::OnboardData {
                    what: "the ground-station list (vehicles/ground_stations.toml)",
                    source: Box::new(e),
                }
            })?;
            orbit::OrbitChannel::new(
                &nav,
                stations,
                mission.epoch.gmst_rad(0.0),
                &sensors,
                (init.r_eci_m, init.v_eci_mps),
            )?
        } else {
            None
        };
        let relative = match (truth_mode, truth.target, sensors.radar_max_range_m()) {
            (false, Some(ts), Some(max_range)) => Some(RelativeChannel::new(
                &nav,
                max_range,
                VehicleState {
                    r_eci_m: init.r_eci_m,
                    v_eci_mps: init.v_eci_mps,
                },
                VehicleState {
                    r_eci_m: ts.r_eci + tr,
                    v_eci_mps: ts.v_eci + tv,
                },
            )?),
            _ => None,
        };
        Ok(Some(Fsw {
            probe_contact: false,
            settings: nav,
            orbiter,
            target,
            name,
            target_name: target.map(|t| vehicles[t].name.clone()).unwrap_or_default(),
            sensors,
            inertial,
            relative,
            windows: Windows::new(mission, orbiter, nav.cycle),
            end: mission.duration,
            t_prev: SimTime::ZERO,
            prev_truth: truth,
            next_wake: SimTime::ZERO,
            next_record: SimTime::ZERO,
            was_powered: false,
            cycles: 0,
            wall: Duration::ZERO,
            nav_wall: Duration::ZERO,
            telemetry_wall: Duration::ZERO,
            control: control::Control::new(
                mission,
                vehicles[orbiter].model,
                vehicles[orbiter].initial_tanks,
            ),
            sequencer: match &mission.rendezvous {
                Some(r) => Some(rendezvous::Sequencer::new(
                    r,
                    mission
                        .flight_plan
                        .iter()
                        .map(|c| c.index + 1)
                        .max()
                        .unwrap_or(0),
                    radar_boresight_body,
                )?),
                None => None,
            },
            target_uplink: truth.target.map(|ts| (0.0, ts.r_eci + tr, ts.v_eci + tv)),
            burn_truth_start: None,
            aim_checks: Vec::new(),
            docking_nav,
            docking_fresh: None,
            target_turns_with_lvlh: target.is_some_and(|ti| {
                mission.vehicles.iter().any(|mv| {
                    mv.name == vehicles[ti].name
                        && mv.attitude_hold == Some(crate::model::AttitudeHoldMode::Lvlh)
                })
            }),
            docking_nav_error: None,
            docking_dv_eci: Vector3::zeros(),
            orbit,
            alignment,
            epoch: mission.epoch,
        }))
    }

    /// The docking mechanism latched at `t` (the hard dock): the docking phase ends and the
    /// phase "docked" flies the stack.
    pub fn hard_docked(&mut self, t: SimTime) {
        if let Some(q) = self.sequencer.as_mut() {
            q.hard_docked(t.secs());
        }
        self.next_wake = self.next_wake.min(t);
    }

    /// The docking probe's head contact indicator now (`runner::contact`): set by the
    /// executive before each cycle, read by the docking phase's post-contact thrust.
    pub fn set_probe_contact(&mut self, on: bool) {
        self.probe_contact = on;
    }

    /// Index of the orbiter (the vehicle this flight software commands).
    pub fn orbiter(&self) -> usize {
        self.orbiter
    }

    /// When the flight software next needs to run.
    pub fn next_wake(&self) -> SimTime {
        self.next_wake
    }

    /// Wall-clock time spent in the flight software so far (sensor models, navigation,
    /// guidance and control, without writing its telemetry), s.
    pub fn wall_time_s(&self) -> f64 {
        self.wall.saturating_sub(self.telemetry_wall).as_secs_f64()
    }

    /// Wall-clock time spent in navigation so far (the flight software's inertial, orbit,
    /// relative and docking navigation and IRU alignment; without the sensor models, without
    /// guidance and control and without writing telemetry), s.
    pub fn nav_wall_time_s(&self) -> f64 {
        self.nav_wall.as_secs_f64()
    }

    /// Wall-clock time spent in the sensor models (the simulated IMU, radar, docking sensor,
    /// beacons, horizon sensor and star trackers) so far, s.
    pub fn sensor_wall_time_s(&self) -> f64 {
        self.sensors.wall.as_secs_f64()
    }

    /// Wall-clock time spent writing the navigation telemetry so far, s.
    pub fn telemetry_wall_time_s(&self) -> f64 {
        self.telemetry_wall.as_secs_f64()
    }

    /// Run one FSW cycle at `t` (the executive calls it at [`Fsw::next_wake`], with every
    /// vehicle integrated to `t` and the commands of `t` applied).
    pub fn run(
        &mut self,
        t: SimTime,
        mission: &Mission,
        vehicles: &[VehicleSim],
        recorder: &mut Recorder,
    ) -> Result<FswCommands, FswError> {
        let start = Instant::now();
        let out = self.cycle(t, mission, vehicles, recorder);
        self.wall += start.elapsed();
        out
    }

    fn cycle(
        &mut self,
        t: SimTime,
        mission: &Mission,
        vehicles: &[VehicleSim],
        recorder: &mut Recorder,
    ) -> Result<FswCommands, FswError> {
        // The truth harness and the IMU model (simulated hardware) first, timed as sensors.
        let sensor_start = Instant::now();
        let t_s = t.secs();
        let dt = t - self.t_prev;
        let truth = Truth::take(vehicles, self.orbiter, self.target);
        let imu_sample = if self.settings.mode != NavigationMode::Truth && dt > SimTime::ZERO {
            self.sensors
                .imu_sample(t_s, dt.secs(), &self.prev_truth, &truth)
        } else {
            None
        };
        let nav_start = Instant::now();
        self.sensors.wall += nav_start - sensor_start;
        let telemetry_before = self.telemetry_wall;
        let sensors_before = self.sensors.wall;
        self.cycles += 1;
        let dv_total_before = self.inertial.delta_v_total_eci();
        // What the control laws see of the cycle: the IMU's delta-v and rate (mode "truth":
        // an ideal IMU, the true ones).
        let mut sensed = control::Sensed {
            dt_s: dt.secs(),
            dv_eci: truth.dv_eci_m_s - self.prev_truth.dv_eci_m_s,
            omega_body: truth.orbiter.omega_body,
        };
        if self.settings.mode == NavigationMode::Truth {
            let o = truth.orbiter;
            self.inertial.set_truth(InertialState {
                t_s,
                r_eci_m: o.r_eci,
                v_eci_mps: o.v_eci,
                q_eci_to_body: o.q_eci_to_body,
            });
        } else {
            if dt > SimTime::ZERO {
                let powered = self.windows.overlaps(self.t_prev, t)
                    || self
                        .control
                        .as_ref()
                        .is_some_and(|c| c.thrusting(self.t_prev));
                let provided = self
                    .relative
                    .as_ref()
                    .is_some_and(RelativeChannel::estimates_orbiter);
                if let Some(s) = imu_sample {
                    self.inertial.step(&s, powered, provided)?;
                    sensed.omega_body = self.inertial.rate_body(&s);
                }
                sensed.dv_eci = self.inertial.delta_v_total_eci() - dv_total_before;
            }
            let maneuver_done = self.was_powered && !self.inertial.used_delta_v;
            if maneuver_done {
                self.inertial.reanchor();
            }
            self.was_powered = self.inertial.used_delta_v;
            let record = t >= self.next_record || t >= self.end;
            let long = dt > self.settings.cycle;
            if let Some(rel) = self.relative.as_mut() {
                rel.note_thrust(t_s, &self.inertial, maneuver_done);
                if rel.needs_cycle(t, record, long) {
                    rel.on_cycle(t_s, &mut self.inertial)?;
                }
                if rel.radar_due(t) {
                    let com = vehicles[self.orbiter].mass_properties().com_body_m;
                    let frame = self.sensors.radar_frame(t_s, &truth, &com);
                    let mount = self.sensors.radar_mount(&com);
                    if let (Some(m), Some(mount)) = (frame, mount) {
                        let report = rel.process(t, &m, &mount, &mut self.inertial)?;
                        if let Some(w) = recorder.writer() {
                            let start = Instant::now();
                            telemetry::write_marks(
                                w,
                                t.ns(),
                                &self.name,
                                &self.target_name,
                                &report,
                            )?;
                            self.telemetry_wall += start.elapsed();
                        }
                    }
                }
            }
            self.absolute_marks(t, &truth, recorder)?;
        }
        self.docking_frame(t, &sensed, &truth, vehicles, recorder)?;
        self.nav_wall += nav_start
            .elapsed()
            .saturating_sub(self.telemetry_wall.saturating_sub(telemetry_before))
            .saturating_sub(self.sensors.wall.saturating_sub(sensors_before));
        let commands = self.control_cycle(t, mission, &sensed, &truth, vehicles, recorder)?;
        self.t_prev = t;
        self.prev_truth = truth;
        if t >= self.next_record || t >= self.end {
            self.record(t, dt, &truth, recorder)?;
            self.next_record = t + recorder.interval(mission, vehicles);
        }
        self.next_wake = self.schedule(t);
        Ok(commands)
    }

    /// The absolute-navigation marks of a coast cycle at `t`: orbit marks (beacons, horizon)
    /// while the relative filter does not estimate the orbiter, and an IRU alignment when
    /// one is due; neither while the orbiter thrusts (its sensed delta-v this cycle) or in
    /// a command window.
    fn absolute_marks(
        &mut self,
        t: SimTime,
        truth: &Truth,
        recorder: &mut Recorder,
    ) -> Result<(), FswError> {
        let quiet = !self.inertial.used_delta_v
            && !self.windows.inside(t)
            && !self.control.as_ref().is_some_and(|c| c.thrusting(t));
        let orbit_due = self.orbit.as_ref().is_some_and(|o| o.due(t))
            && !self
                .relative
                .as_ref()
                .is_some_and(RelativeChannel::estimates_orbiter);
        let align_due = self.alignment.as_ref().is_some_and(|a| a.due(t));
        if !quiet || !(orbit_due || align_due) {
            return Ok(());
        }
        let sky = vehicles::sensors::Sky::at(&self.epoch, t.secs());
        if orbit_due && let Some(o) = self.orbit.as_mut() {
            let marks = o.cycle(t, truth, &sky, &mut self.sensors, &mut self.inertial)?;
            if let Some(w) = recorder.writer() {
                let start = Instant::now();
                telemetry::write_orbit_marks(
                    w,
                    t.ns(),
                    &telemetry::OrbitMarksMsg {
                        vehicle: &self.name,
                        met_s: t.secs(),
                        marks: &marks,
                        beacon_counters: o.counts.beacon_marks.into(),
                        horizon_counters: o.counts.horizon_marks.into(),
                    },
                )?;
                self.telemetry_wall += start.elapsed();
            }
        }
        if align_due
            && let Some(a) = self.alignment.as_mut()
            && let Some((t_a, sigma)) =
                a.cycle(t, truth, &sky, &mut self.sensors, &mut self.inertial)?
            && let Some(rel) = self.relative.as_mut()
        {
            rel.aligned(t_a, sigma);
        }
        Ok(())
    }

    /// The flight plan's guidance and control at `t`, and the truth harness of its burns.
    fn control_cycle(
        &mut self,
        t: SimTime,
        mission: &Mission,
        sensed: &control::Sensed,
        truth: &Truth,
        vehicles: &[VehicleSim],
        recorder: &mut Recorder,
    ) -> Result<FswCommands, FswError> {
        self.check_aim_points(t, vehicles, recorder)?;
        let Some(ctl) = self.control.as_mut() else {
            return Ok(FswCommands::default());
        };
        let nav = self.inertial.state();
        if let Some(seq) = self.sequencer.as_mut()
            && t >= seq.next_wake(t).min(ctl.next_wake())
        {
            let know = knowledge(
                t,
                &self.settings,
                self.relative.as_ref(),
                self.target_uplink,
                truth,
            );
            let mut know = know;
            let docking_estimate = self.docking_nav.as_ref().and_then(|c| c.estimate.as_ref());
            let tidal_accel_body = tidal_accel_body(
                docking_estimate.and_then(|_| *know.target),
                docking_estimate,
                &nav,
                self.target_turns_with_lvlh,
            );
            know.docking = Some(docking::DockingInputs {
                solution: self.docking_fresh.take(),
                omega_body: sensed.omega_body,
                target_rate_body: self
                    .docking_nav
                    .as_ref()
                    .and_then(|c| c.estimate)
                    .map_or(Vector3::zeros(), |e| e.omega_target_body_radps),
                tidal_accel_body,
                probe_contact: self.probe_contact,
            });
            let (orbiter, target) = (self.orbiter, self.target);
            let phase_truth: rendezvous::Lazy<'_, rendezvous::PhaseTruth> =
                rendezvous::Lazy::new(Box::new(|| {
                    phase_truth(
                        vehicles,
                        orbiter,
                        target,
                        truth,
                        (*know.target).map(|t| (&nav, t)),
                    )
                }));
            let names = [self.name.clone(), self.target_name.clone()];
            let mut ev = Vec::new();
            seq.step(
                t,
                &nav,
                &know,
                ctl,
                vehicles[self.orbiter].model,
                &phase_truth,
                &names,
                &mut ev,
            )?;
            for (kind, text) in &ev {
                recorder.event(t, kind, Some(&self.name), text)?;
            }
        }
        let direct = ctl.take_direct_jets();
        if t < ctl.next_wake() {
            return Ok(FswCommands {
                jets: direct,
                actions: Vec::new(),
            });
        }
        // The target as the flight software knows it: the relative filter's estimate, else
        // the uplinked state; mode "truth" (DEBUG) is handed the true state.
        let target = match self.relative.as_ref().and_then(|r| r.filter()) {
            _ if self.settings.mode == NavigationMode::Truth => {
                truth.target.map(|ts| (t.secs(), ts.r_eci, ts.v_eci))
            }
            Some(f) => {
                let tv = f.vehicle(gnc::nav::relative::Vehicle::Target);
                Some((f.t_s(), tv.r_eci_m, tv.v_eci_mps))
            }
            None => self.target_uplink,
        };
        let rel = &self.settings.relative;
        let predict = |t_arr: f64| -> Result<(Vector3<f64>, Vector3<f64>), gnc::GncError> {
            let (t0, r, v) = target.ok_or(gnc::GncError::InvalidInput {
                routine: "lambert_burn",
                name: "target state",
                value: f64::NAN,
                reason: "the flight software has no target state",
            })?;
            let out = gnc::precision::precision_extrapolate(
                rel.mu,
                &rel.gravity,
                &rel.precision,
                r,
                v,
                t0,
                t_arr,
            )?;
            Ok((out.r_eci, out.v_eci))
        };
        let reports_before = ctl.reports.len();
        let was_started = ctl.burn_started();
        let out = ctl.cycle(t, &nav, sensed, vehicles[self.orbiter].model, &predict)?;
        if !was_started && ctl.burn_started() {
            self.burn_truth_start = Some(self.prev_truth.dv_eci_m_s);
        }
        for i in reports_before..ctl.reports.len() {
            let start = self.burn_truth_start.take().unwrap_or(truth.dv_eci_m_s);
            let r = &mut ctl.reports[i];
            let vg0 = Vector3::from(r.vg_ignition_eci_m_s);
            r.true_dv_error_m_s = Some((truth.dv_eci_m_s - start - vg0).norm());
            let lambert = mission.flight_plan.iter().find(|c| c.index == r.index);
            if let Some(crate::model::PlannedCommand {
                command:
                    crate::model::FlightCommand::Burn {
                        target:
                            crate::model::BurnTarget::Lambert {
                                vehicle,
                                offset_lvlh_m,
                                transfer_time_s,
                            },
                        ..
                    },
                ..
            }) = lambert
            {
                let at = SimTime::from_secs_f64(r.t_ignition_s + transfer_time_s);
                self.aim_checks.push((at, i, *vehicle, *offset_lvlh_m));
                self.aim_checks.sort_by_key(|c| c.0);
            }
        }
        for (kind, text) in &out.events {
            recorder.event(t, kind, Some(&self.name), text)?;
        }
        Ok(FswCommands {
            jets: out.jets.or(direct),
            actions: out.actions,
        })
    }

    /// The docking phase's sensor frame at `t`, when one is due: the docking sensor's
    /// frame to docking navigation (rejected frames counted), the solution kept for the
    /// phase's cycle, the frame to `/gnc/<vehicle>/docking_nav` with the true hatch vector.
    fn docking_frame(
        &mut self,
        t: SimTime,
        sensed: &control::Sensed,
        truth: &Truth,
        vehicles: &[VehicleSim],
        recorder: &mut Recorder,
    ) -> Result<(), FswError> {
        self.docking_fresh = None;
        self.docking_dv_eci += sensed.dv_eci;
        let due = self
            .sequencer
            .as_ref()
            .and_then(|q| q.docking.as_ref())
            .is_some_and(|d| d.frame_due(t));
        // The hand-over: the docking filter starts from the relative filter's velocity (its
        // 1-sigma, floored at 1 cm/s) rather than from rest with 1 m/s.
        let prior = if due
            && self
                .docking_nav
                .as_ref()
                .is_some_and(|c| c.awaiting_first_solution())
        {
            let q = self.inertial.state().q_eci_to_body;
            self.estimate(truth).map(|(e, _)| {
                let v_eci = if self.target_turns_with_lvlh {
                    Lvlh::new(e.target.r_eci_m, e.target.v_eci_mps).rotation_lvlh_to_eci()
                        * e.v_rel_lvlh_mps
                } else {
                    e.v_rel_eci_mps
                };
                VelocityPrior {
                    v_cg_body_mps: q * v_eci,
                    sigma_mps: e.sigma_v_rel_lvlh_mps.max().max(0.01),
                }
            })
        } else {
            None
        };
        let (Some(chan), Some(ti), true) = (self.docking_nav.as_mut(), self.target, due) else {
            return Ok(());
        };
        let (o, tv) = (&vehicles[self.orbiter], &vehicles[ti]);
        let (Some(lights), Some(port_o), Some(port_t)) = (
            tv.model.docking_lights.as_ref(),
            o.model.docking.as_ref(),
            tv.model.docking.as_ref(),
        ) else {
            return Ok(());
        };
        let com_o = o.mass_properties().com_body_m;
        let com_t = tv.mass_properties().com_body_m;
        let Some(frame) = self
            .sensors
            .docking_frame(t.secs(), truth, &com_o, &com_t, lights)
        else {
            return Ok(());
        };
        let q = self.inertial.state().q_eci_to_body;
        let dv_body = q * std::mem::take(&mut self.docking_dv_eci);
        let com_fsw = self
            .control
            .as_ref()
            .map_or(com_o, |c| c.com_body_m(o.model));
        let lever = port_o.position_body_m - com_fsw;
        if let Some(p) = prior {
            chan.set_velocity_prior(t.secs(), p)?;
        }
        let sol = chan.process(&frame, &sensed.omega_body, &dv_body, &lever)?;
        // Truth harness: r_S = target port - orbiter port, orbiter body axes.
        let point = |s: &sim::body::RigidState, com: &Vector3<f64>, p: &Vector3<f64>| {
            s.r_eci + s.q_eci_to_body.inverse() * (p - com)
        };
        let true_hatch = truth.target.map(|ts| {
            let d = point(&ts, &com_t, &port_t.position_body_m)
                - point(&truth.orbiter, &com_o, &port_o.position_body_m);
            truth.orbiter.q_eci_to_body * d
        });
        if let (Some(s), Some(h)) = (&sol, &true_hatch) {
            self.docking_nav_error = Some(((s.r_hatch_body_m - h).norm(), s.r_hatch_body_m.norm()));
        }
        self.docking_fresh = sol;
        if let Some(w) = recorder.writer() {
            let start = Instant::now();
            let msg = chan.message(
                &self.name,
                &self.target_name,
                t.secs(),
                true_hatch.map(|h| vec3(&h)),
            );
            docking_telemetry::write_docking_nav(w, t.ns(), &msg)?;
            self.telemetry_wall += start.elapsed();
        }
        Ok(())
    }

    /// The run ended at `t`: close the rendezvous phase in progress (the hard dock ends the
    /// run inside the docking phase).
    pub fn close(&mut self, t: SimTime, vehicles: &[VehicleSim]) {
        let truth = Truth::take(vehicles, self.orbiter, self.target);
        let pt = phase_truth(vehicles, self.orbiter, self.target, &truth, None);
        let names = [self.name.clone(), self.target_name.clone()];
        if let Some(q) = self.sequencer.as_mut() {
            q.close(t, &pt, &names);
        }
    }

    /// Truth harness: the miss of each Lambert burn at its aim point, at the arrival time.
    fn check_aim_points(
        &mut self,
        t: SimTime,
        vehicles: &[VehicleSim],
        recorder: &mut Recorder,
    ) -> Result<(), FswError> {
        while let Some(&(at, i, vehicle, offset)) = self.aim_checks.first() {
            if at > t {
                break;
            }
            self.aim_checks.remove(0);
            let ts = vehicles[vehicle].rigid();
            let o = vehicles[self.orbiter].rigid();
            let (r, _) = Lvlh::new(ts.r_eci, ts.v_eci).relative_from_eci(&o.r_eci, &o.v_eci);
            let miss = r - offset;
            if let Some(rep) = self.control.as_mut().and_then(|c| c.reports.get_mut(i)) {
                rep.aim_miss_m = Some(miss.norm());
                rep.aim_miss_lvlh_m = Some(vec3(&miss));
            }
            recorder.event(
                t,
                "aim_point",
                Some(&self.name),
                &format!(
                    "flight_plan Lambert burn: true miss at the aim point {:.2} m (LVLH {:.2}, {:.2}, {:.2} m)",
                    miss.norm(),
                    miss.x,
                    miss.y,
                    miss.z
                ),
            )?;
        }
        Ok(())
    }

    /// Burns flown by the flight plan, with their truth figures.
    pub fn burn_reports(&self) -> Vec<BurnReport> {
        self.control
            .as_ref()
            .map_or(Vec::new(), |c| c.reports.clone())
    }

    /// The rendezvous sequence's phases and figures, if it ran.
    pub fn rendezvous(&self) -> Option<(Vec<PhaseReport>, RendezvousSummary)> {
        self.sequencer.as_ref().map(|q| {
            let mut summary = q.summary.clone();
            summary.docking = q.docking.as_ref().map(|d| {
                let mut r = d.report.clone();
                if let Some(c) = self.docking_nav.as_ref() {
                    r.nav = c.summary();
                }
                r.nav_error_last_m = self.docking_nav_error.map(|e| e.0);
                r.nav_range_last_m = self.docking_nav_error.map(|e| e.1);
                r
            });
            (q.reports.clone(), summary)
        })
    }

    /// Autopilot statistics, if a flight plan ran.
    pub fn dap_stats(&self) -> Option<DapStats> {
        self.control.as_ref().map(|c| c.stats)
    }

    /// Jet on-time commanded per jet, s.
    pub fn jet_on_times(&self) -> Vec<f64> {
        self.control
            .as_ref()
            .map_or(Vec::new(), |c| c.jet_on_time_s.clone())
    }

    /// The next wake-up after `t`.
    fn schedule(&self, t: SimTime) -> SimTime {
        if t >= self.end {
            return self.end;
        }
        let cycle = if self.windows.inside(t) {
            self.settings.cycle
        } else {
            self.settings.coast_cycle
        };
        let mut next = t + cycle;
        if let Some(c) = self.control.as_ref() {
            next = next.min(c.next_wake().max(t + SimTime::from_ns(1)));
        }
        if let Some(q) = self.sequencer.as_ref() {
            next = next.min(q.next_wake(t).max(t + SimTime::from_ns(1)));
        }
        if let Some(&(at, ..)) = self.aim_checks.first() {
            next = next.min(at.max(t + SimTime::from_ns(1)));
        }
        if let Some(s) = self.windows.next_start_after(t) {
            next = next.min(s);
        }
        if let Some(r) = self.relative.as_ref().and_then(|r| r.next_radar_after(t)) {
            next = next.min(r);
        }
        next.min(self.end)
    }

    /// The estimates against truth, at the telemetry rate.
    fn record(
        &mut self,
        t: SimTime,
        dt: SimTime,
        truth: &Truth,
        recorder: &mut Recorder,
    ) -> Result<(), FswError> {
        // The orbiter's W: the relative filter's (options C, D), else the inertial
        // navigation's own, extrapolated whether or not telemetry is written so that headless
        // runs fly alike.
        let w = match self.relative.as_ref().and_then(RelativeChannel::primary_w) {
            Some(w) => {
                self.inertial.set_w(w);
                w
            }
            None => self.inertial.w_at(t.secs())?,
        };
        let Some(writer) = recorder.writer() else {
            return Ok(());
        };
        let start = Instant::now();
        let msg = self.inertial_msg(t, dt, truth, &w);
        telemetry::write_inertial(writer, t.ns(), &msg)?;
        if let Some(a) = self
            .control
            .as_ref()
            .and_then(|c| c.attitude_msg(&self.name, t.secs()))
        {
            control::telemetry::write_attitude(writer, t.ns(), &a)?;
        }
        if let Some(ts) = truth.target {
            let msg = self.relative_msg(t, truth, &ts);
            telemetry::write_relative(writer, t.ns(), &msg)?;
        }
        self.telemetry_wall += start.elapsed();
        Ok(())
    }

    fn inertial_msg(
        &self,
        t: SimTime,
        dt: SimTime,
        truth: &Truth,
        w: &Matrix6<f64>,
    ) -> InertialMsg<'_> {
        let s = self.inertial.state();
        let o = &truth.orbiter;
        let er = s.r_eci_m - o.r_eci;
        let ev = s.v_eci_mps - o.v_eci;
        let c = Lvlh::new(o.r_eci, o.v_eci).c_lvlh_to_eci.transpose();
        let ea = attitude_error(&s.q_eci_to_body, &o.q_eci_to_body);
        let sig = sigmas(w);
        InertialMsg {
            vehicle: &self.name,
            met_s: t.secs(),
            mode: self.settings.mode.key(),
            cycle: self.inertial.last_cycle.key(),
            cycle_s: dt.secs(),
            r_eci_m: vec3(&s.r_eci_m),
            v_eci_m_s: vec3(&s.v_eci_mps),
            q_eci_to_body_xyzw: xyzw(&s.q_eci_to_body),
            sigma_r_eci_m: [sig[0], sig[1], sig[2]],
            sigma_v_eci_m_s: [sig[3], sig[4], sig[5]],
            true_r_eci_m: vec3(&o.r_eci),
            true_v_eci_m_s: vec3(&o.v_eci),
            true_q_eci_to_body_xyzw: xyzw(&o.q_eci_to_body),
            error_r_eci_m: vec3(&er),
            error_v_eci_m_s: vec3(&ev),
            error_r_lvlh_m: vec3(&(c * er)),
            error_v_lvlh_m_s: vec3(&(c * ev)),
            attitude_error_rad: vec3(&ea),
            attitude_error_deg: ea.norm().to_degrees(),
            imu: self.inertial.counters.into(),
        }
    }

    /// The relative estimate (filter or truth) and its sigmas; `None` before the filter.
    fn estimate(&self, truth: &Truth) -> Option<(RelativeEstimate, [f64; 16])> {
        if self.settings.mode == NavigationMode::Truth {
            let ts = truth.target?;
            let o = &truth.orbiter;
            let (r, v) = Lvlh::new(ts.r_eci, ts.v_eci).relative_from_eci(&o.r_eci, &o.v_eci);
            let z3 = Vector3::zeros();
            return Some((
                RelativeEstimate {
                    t_s: self.t_prev.secs(),
                    r_rel_lvlh_m: r,
                    v_rel_lvlh_mps: v,
                    r_rel_eci_m: o.r_eci - ts.r_eci,
                    v_rel_eci_mps: o.v_eci - ts.v_eci,
                    covariance_rel_lvlh: Matrix6::zeros(),
                    covariance_rel_eci: Matrix6::zeros(),
                    sigma_r_rel_lvlh_m: z3,
                    sigma_v_rel_lvlh_mps: z3,
                    primary: VehicleState {
                        r_eci_m: o.r_eci,
                        v_eci_mps: o.v_eci,
                    },
                    target: VehicleState {
                        r_eci_m: ts.r_eci,
                        v_eci_mps: ts.v_eci,
                    },
                    biases: nalgebra::Vector4::zeros(),
                },
                [0.0; 16],
            ));
        }
        let f = self.relative.as_ref()?.filter()?;
        Some((f.estimate(), sigmas(&f.w())))
    }

    fn relative_msg(
        &self,
        t: SimTime,
        truth: &Truth,
        ts: &sim::body::RigidState,
    ) -> RelativeMsg<'_> {
        let o = &truth.orbiter;
        let (tr, tv) = Lvlh::new(ts.r_eci, ts.v_eci).relative_from_eci(&o.r_eci, &o.v_eci);
        let nan3 = [f64::NAN; 3];
        let mut msg = RelativeMsg {
            vehicle: &self.name,
            target: &self.target_name,
            met_s: t.secs(),
            source: "none",
            tracking: self.relative.as_ref().is_some_and(|r| r.tracking()),
            r_lvlh_m: nan3,
            v_lvlh_m_s: nan3,
            sigma_r_lvlh_m: nan3,
            sigma_v_lvlh_m_s: nan3,
            true_r_lvlh_m: vec3(&tr),
            true_v_lvlh_m_s: vec3(&tv),
            error_r_lvlh_m: nan3,
            error_v_lvlh_m_s: nan3,
            frame_error_r_lvlh_m: nan3,
            frame_error_v_lvlh_m_s: nan3,
            range_m: f64::NAN,
            true_range_m: tr.norm(),
            target_error_r_eci_m: nan3,
            target_error_v_eci_m_s: nan3,
            sigma_state: [f64::NAN; 16],
            biases: [f64::NAN; 4],
        };
        if let Some((e, sig)) = self.estimate(truth) {
            msg.source = match self.settings.mode {
                NavigationMode::Truth => "truth",
                NavigationMode::Navigated => "filter",
            };
            msg.r_lvlh_m = vec3(&e.r_rel_lvlh_m);
            msg.v_lvlh_m_s = vec3(&e.v_rel_lvlh_mps);
            msg.sigma_r_lvlh_m = vec3(&e.sigma_r_rel_lvlh_m);
            msg.sigma_v_lvlh_m_s = vec3(&e.sigma_v_rel_lvlh_mps);
            let err = relative_errors(&e, o, ts);
            msg.error_r_lvlh_m = vec3(&err.r);
            msg.error_v_lvlh_m_s = vec3(&err.v);
            msg.frame_error_r_lvlh_m = vec3(&err.frame_r);
            msg.frame_error_v_lvlh_m_s = vec3(&err.frame_v);
            msg.range_m = e.r_rel_lvlh_m.norm();
            msg.target_error_r_eci_m = vec3(&(e.target.r_eci_m - ts.r_eci));
            msg.target_error_v_eci_m_s = vec3(&(e.target.v_eci_mps - ts.v_eci));
            msg.sigma_state = sig;
            msg.biases = [e.biases[0], e.biases[1], e.biases[2], e.biases[3]];
        }
        msg
    }

    /// The navigation part of the summary, against the truth of `vehicles` now.
    pub fn summary(&self, vehicles: &[VehicleSim]) -> NavSummary {
        let truth = Truth::take(vehicles, self.orbiter, self.target);
        let s = self.inertial.state();
        let o = &truth.orbiter;
        let er = s.r_eci_m - o.r_eci;
        let c = Lvlh::new(o.r_eci, o.v_eci).c_lvlh_to_eci.transpose();
        let inertial = InertialNavSummary {
            position_error_m: er.norm(),
            velocity_error_m_s: (s.v_eci_mps - o.v_eci).norm(),
            error_r_lvlh_m: vec3(&(c * er)),
            attitude_error_deg: attitude_error(&s.q_eci_to_body, &o.q_eci_to_body)
                .norm()
                .to_degrees(),
            imu: self.inertial.counters.into(),
        };
        let truth_mode = self.settings.mode == NavigationMode::Truth;
        let relative = truth.target.and_then(|ts| {
            if !truth_mode && self.relative.is_none() {
                return None;
            }
            let tr = Lvlh::new(ts.r_eci, ts.v_eci)
                .relative_from_eci(&o.r_eci, &o.v_eci)
                .0;
            let nan3 = [f64::NAN; 3];
            let mut out = RelativeNavSummary {
                source: "none".to_string(),
                initialized_at_s: self.relative.as_ref().and_then(|r| r.initialized_at_s),
                error_r_lvlh_m: nan3,
                sigma_r_lvlh_m: nan3,
                error_v_lvlh_m_s: nan3,
                sigma_v_lvlh_m_s: nan3,
                frame_error_r_lvlh_m: nan3,
                position_error_m: f64::NAN,
                velocity_error_m_s: f64::NAN,
                within_3_sigma: false,
                true_range_m: tr.norm(),
            };
            if let Some((e, _)) = self.estimate(&truth) {
                let err = relative_errors(&e, o, &ts);
                let (dr, dv) = (err.r, err.v);
                out.frame_error_r_lvlh_m = vec3(&err.frame_r);
                let sr = e.sigma_r_rel_lvlh_m;
                let sv = e.sigma_v_rel_lvlh_mps;
                out.source = if truth_mode { "truth" } else { "filter" }.to_string();
                out.error_r_lvlh_m = vec3(&dr);
                out.sigma_r_lvlh_m = vec3(&sr);
                out.error_v_lvlh_m_s = vec3(&dv);
                out.sigma_v_lvlh_m_s = vec3(&sv);
                out.position_error_m = dr.norm();
                out.velocity_error_m_s = dv.norm();
                out.within_3_sigma =
                    (0..3).all(|i| dr[i].abs() <= 3.0 * sr[i] && dv[i].abs() <= 3.0 * sv[i]);
            }
            Some(out)
        });
        let radar = self.relative.as_ref().map(|r| RadarSummary {
            frames: r.frames,
            frames_valid: r.frames_valid,
            frames_incorporated: r.frames_incorporated,
            air_failures: r.air_failures,
            marks: r.counters().into(),
        });
        let mut notes = Vec::new();
        if self.orbit.is_none() {
            notes.push(
                "orbit navigation with ground beacons and the horizon sensor is off \
                 ([navigation.orbit] turns it on)"
                    .to_string(),
            );
        }
        if self.alignment.is_none() {
            notes.push(
                "star-tracker IRU alignment is off ([navigation.alignment] turns it on): the \
                 attitude drifts with the gyros"
                    .to_string(),
            );
        }
        let orbit = self.orbit.as_ref().map(|o| {
            let c = o.counts;
            OrbitNavSummary {
                mark_times: c.mark_times,
                beacon_replies: c.beacon_frames,
                beacon_marks: c.beacon_marks.into(),
                horizon_readings: c.horizon_frames,
                horizon_marks: c.horizon_marks.into(),
                w_reinitializations: o.w_reinits(),
            }
        });
        let alignment = self.alignment.as_ref().map(|a| {
            let c = a.counts;
            AlignmentSummary {
                applied: c.applied,
                no_star_pair: c.no_pair,
                rejected: c.rejected,
                last_at_s: c.last_t_s,
                last_torquing_angles_deg: c.last_torquing_rad.map(|d| d.map(f64::to_degrees)),
                last_error_before_deg: c.last_error_rad.map(|e| e.0.to_degrees()),
                last_error_after_deg: c.last_error_rad.map(|e| e.1.to_degrees()),
            }
        });
        if self.docking_nav.is_none() {
            notes.push("docking navigation is not in the loop".to_string());
        }
        if !truth_mode && self.target.is_some() && self.relative.is_none() {
            notes.push("the orbiter has no rendezvous radar: relative navigation is off".into());
        }
        NavSummary {
            mode: self.settings.mode.key().to_string(),
            vehicle: self.name.clone(),
            cycles: self.cycles,
            inertial,
            relative,
            radar,
            orbit,
            alignment,
            notes,
        }
    }
}

/// What the flight software knows of the target at `t`: the relative filter's estimate
/// (brought to `t`) once it runs, else the uplinked state extrapolated to `t`; mode "truth"
/// (DEBUG) is handed the true state. The extrapolation (and the filter's relative estimate)
/// are computed only when the sequencer reads them: most DAP cycles do not.
fn knowledge<'a>(
    t: SimTime,
    nav: &'a NavigationSettings,
    relative: Option<&'a RelativeChannel>,
    uplink: Option<(f64, Vector3<f64>, Vector3<f64>)>,
    truth: &Truth,
) -> rendezvous::Knowledge<'a> {
    if nav.mode == NavigationMode::Truth {
        let target = truth.target.map(|ts| (ts.r_eci, ts.v_eci));
        return rendezvous::Knowledge {
            target: rendezvous::Lazy::new(Box::new(move || target)),
            relative: rendezvous::Lazy::new(Box::new(|| None)),
            docking: None,
        };
    }
    let rel = &nav.relative;
    let t_s = t.secs();
    let extrapolate = move |(t0, r, v): (f64, Vector3<f64>, Vector3<f64>)| {
        gnc::precision::precision_extrapolate(rel.mu, &rel.gravity, &rel.precision, r, v, t0, t_s)
            .ok()
            .map(|o| (o.r_eci, o.v_eci))
    };
    match relative.and_then(|r| r.filter()) {
        Some(f) => {
            let tv = f.vehicle(gnc::nav::relative::Vehicle::Target);
            let source = (f.t_s(), tv.r_eci_m, tv.v_eci_mps);
            let current = (f.t_s() - t_s).abs() < 1e-6;
            rendezvous::Knowledge {
                target: rendezvous::Lazy::new(Box::new(move || extrapolate(source))),
                relative: rendezvous::Lazy::new(Box::new(move || {
                    current.then(|| {
                        let e = f.estimate();
                        (
                            e.r_rel_lvlh_m,
                            e.v_rel_lvlh_mps,
                            e.sigma_r_rel_lvlh_m.norm(),
                        )
                    })
                })),
                docking: None,
            }
        }
        None => rendezvous::Knowledge {
            target: rendezvous::Lazy::new(Box::new(move || uplink.and_then(extrapolate))),
            relative: rendezvous::Lazy::new(Box::new(|| None)),
            docking: None,
        },
    }
}

/// An ECI state: position m, velocity m/s.
type EciState = (Vector3<f64>, Vector3<f64>);

/// Truth figures for the phase bookkeeping of the summary (never seen by the software).
/// `known`, the software's orbiter estimate and its target estimate (ECI) if it has one,
/// gives the errors of the relative state it knows (target LVLH) against the true one.
fn phase_truth(
    vehicles: &[VehicleSim],
    orbiter: usize,
    target: Option<usize>,
    truth: &Truth,
    known: Option<(&InertialState, EciState)>,
) -> rendezvous::PhaseTruth {
    let o = &vehicles[orbiter];
    let tg = target.map(|i| &vehicles[i]);
    let rel_true = truth.target.map(|ts| {
        Lvlh::new(ts.r_eci, ts.v_eci).relative_from_eci(&truth.orbiter.r_eci, &truth.orbiter.v_eci)
    });
    let (range_m, speed_m_s) = rel_true.map_or((f64::NAN, f64::NAN), |(r, v)| (r.norm(), v.norm()));
    let nav_error = match (known, rel_true) {
        (Some((nav, (r_t, v_t))), Some((r_true, v_true))) => {
            let (r, v) = Lvlh::new(r_t, v_t).relative_from_eci(&nav.r_eci_m, &nav.v_eci_mps);
            Some(((r - r_true).norm(), (v - v_true).norm()))
        }
        _ => None,
    };
    rendezvous::PhaseTruth {
        dv_m_s: [o.dv_sensed_m_s(), tg.map_or(0.0, |v| v.dv_sensed_m_s())],
        propellant_left_kg: [o.propellant_kg(), tg.map_or(0.0, |v| v.propellant_kg())],
        range_m,
        speed_m_s,
        nav_error,
    }
}

#[cfg(test)]
mod tidal_tests {
    use super::tidal_accel_body;
    use gnc::nav::docking::filter::DockingEstimate;
    use gnc::nav::powered::InertialState;
    use nalgebra::{Matrix3, UnitQuaternion, Vector3};

    fn estimate(r_cg_t_m: Vector3<f64>) -> DockingEstimate {
        DockingEstimate {
            t_s: 0.0,
            r_hatch_body_m: -r_cg_t_m,
            v_hatch_body_mps: Vector3::zeros(),
            m_body_to_target: Matrix3::identity(),
            r_cg_t_m,
            v_cg_t_mps: Vector3::zeros(),
            sigma_r_t_m: Vector3::repeat(0.01),
            sigma_v_t_mps: Vector3::repeat(0.001),
            omega_target_body_radps: Vector3::zeros(),
            sigma_attitude_rad: 1e-3,
            measurement_accepted: true,
        }
    }

    /// A target on a circular orbit along ECI x (LVLH = ECI axes there), the orbiter's body
    /// and the target frame on ECI axes: 10 m radially out gives CW's 3 n^2 x for a frame
    /// turning with LVLH and the inertial tidal 2 n^2 x for a fixed one; 5 m out of plane
    /// gives -n^2 z either way; no docking estimate, nothing.
    #[test]
    fn tidal_acceleration_is_clohessy_wiltshire_in_lvlh() {
        let mu: f64 = 3.986004418e14;
        let r: f64 = 7.0e6;
        let v = (mu / r).sqrt();
        let target = Some((Vector3::new(r, 0.0, 0.0), Vector3::new(0.0, v, 0.0)));
        let n2 = mu / r.powi(3);
        let nav = InertialState {
            t_s: 0.0,
            r_eci_m: Vector3::new(r + 10.0, 0.0, 0.0),
            v_eci_mps: Vector3::new(0.0, v, 0.0),
            q_eci_to_body: UnitQuaternion::identity(),
        };
        let up = estimate(Vector3::new(10.0, 0.0, 0.0));
        let a = tidal_accel_body(target, Some(&up), &nav, true);
        assert!(
            (a - Vector3::new(30.0 * n2, 0.0, 0.0)).norm() < 1e-12 * n2,
            "{a:?}"
        );
        let a = tidal_accel_body(target, Some(&up), &nav, false);
        assert!(
            (a - Vector3::new(20.0 * n2, 0.0, 0.0)).norm() < 1e-12 * n2,
            "{a:?}"
        );
        let side = estimate(Vector3::new(0.0, 0.0, 5.0));
        let a = tidal_accel_body(target, Some(&side), &nav, true);
        assert!(
            (a - Vector3::new(0.0, 0.0, -5.0 * n2)).norm() < 1e-12 * n2,
            "{a:?}"
        );
        // Along-track: nothing in LVLH, -n^2 y for an inertial frame.
        let ahead = estimate(Vector3::new(0.0, 20.0, 0.0));
        assert!(tidal_accel_body(target, Some(&ahead), &nav, true).norm() < 1e-12 * n2);
        let a = tidal_accel_body(target, Some(&ahead), &nav, false);
        assert!(
            (a - Vector3::new(0.0, -20.0 * n2, 0.0)).norm() < 1e-12 * n2,
            "{a:?}"
        );
        assert_eq!(tidal_accel_body(target, None, &nav, true), Vector3::zeros());
    }
}

//! The orbiter's sensors as the flight computer sees them: the truth snapshot the harness
//! takes at each FSW cycle, and the sensor models that turn it into `gnc::io` frames.
//!
//! Only this module and the telemetry comparison read truth; what goes to `gnc` is the
//! sensor frames (or, in mode "truth", the true states themselves).

use crate::runner::VehicleSim;
use gnc::io::{DockingSensorFrame, DockingSensorMount, ImuSample, RadarMeasurement, RadarMount};
use nalgebra::{UnitQuaternion, Vector3};
use sim::body::RigidState;
use sim::random::stream;
use std::time::{Duration, Instant};
use vehicles::dynamics::IDX_DV;
use vehicles::model::DockingLights;
use vehicles::sensors::beacon::BeaconInterrogator;
use vehicles::sensors::docking_sensor::DockingSensor;
use vehicles::sensors::horizon::HorizonSensor;
use vehicles::sensors::imu::Imu;
use vehicles::sensors::radar::Radar;
use vehicles::sensors::star_tracker::StarTracker;
use vehicles::sensors::stream_name;

/// The true states at one FSW cycle.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Truth {
    /// The orbiter's rigid-body state (centre of mass).
    pub orbiter: RigidState,
    /// The orbiter's integrated sensed delta-v, ECI, m/s.
    pub dv_eci_m_s: Vector3<f64>,
    /// The target's rigid-body state, if there is a target.
    pub target: Option<RigidState>,
}

impl Truth {
    /// Snapshot of `vehicles[orbiter]` (and `vehicles[target]`).
    pub fn take(vehicles: &[VehicleSim], orbiter: usize, target: Option<usize>) -> Truth {
        let o = &vehicles[orbiter];
        Truth {
            orbiter: o.rigid(),
            dv_eci_m_s: Vector3::new(o.y[IDX_DV], o.y[IDX_DV + 1], o.y[IDX_DV + 2]),
            target: target.map(|t| vehicles[t].rigid()),
        }
    }
}

/// Run a sensor model, adding its wall-clock time to `clock` ([`Sensors::wall`]).
pub(crate) fn timed<T>(clock: &mut Duration, f: impl FnOnce() -> T) -> T {
    let start = Instant::now();
    let out = f();
    *clock += start.elapsed();
    out
}

/// The orbiter's navigation sensors, each with its own random stream.
pub(crate) struct Sensors {
    /// Strapdown IMU (required in mode "navigated": the loader checks it).
    pub imu: Option<Imu>,
    /// Rendezvous radar, if the vehicle has one.
    pub radar: Option<Radar>,
    /// Docking sensor (9.10.1), if the vehicle has one.
    pub docking: Option<DockingSensor>,
    /// Ground-beacon interrogator (9.6.1.3 A), if the vehicle has one.
    pub beacon: Option<BeaconInterrogator>,
    /// Horizon sensor (9.6.1.3 B), if the vehicle has one.
    pub horizon: Option<HorizonSensor>,
    /// Star trackers (9.6.2.1), if the vehicle has them.
    pub star_tracker: Option<StarTracker>,
    /// Wall-clock time spent in the sensor models (the simulated hardware, not the flight
    /// software) so far.
    pub wall: Duration,
}

impl Sensors {
    /// The sensors of `vehicle` (mission name `name`) for a run with master seed `seed`;
    /// the radar's range is that against `target` (its `[radar_signature]`, 9.8.2). The star
    /// trackers exist when the vehicle has them and `catalog` (the sky they see) is given.
    pub fn new(
        vehicle: &VehicleSim,
        target: Option<&VehicleSim>,
        name: &str,
        seed: u64,
        catalog: Option<sim::stars::StarCatalog>,
    ) -> Sensors {
        let s = &vehicle.model.sensors;
        let target_cross_section_m2 = target.and_then(|t| t.model.radar_cross_section_m2);
        Sensors {
            imu: s
                .imu
                .as_ref()
                .map(|spec| Imu::new(spec, stream(seed, &stream_name(name, "imu")))),
            radar: s.radar.as_ref().map(|spec| {
                Radar::new(
                    &spec.against_target(target_cross_section_m2),
                    stream(seed, &stream_name(name, "radar")),
                )
            }),
            docking: s.docking_sensor.as_ref().map(|spec| {
                DockingSensor::new(spec, stream(seed, &stream_name(name, "docking_sensor")))
            }),
            beacon: s.beacon.as_ref().map(|spec| {
                BeaconInterrogator::new(spec, stream(seed, &stream_name(name, "beacon")))
            }),
            horizon: s
                .horizon
                .as_ref()
                .map(|spec| HorizonSensor::new(spec, stream(seed, &stream_name(name, "horizon")))),
            star_tracker: match (s.star_tracker.as_ref(), catalog) {
                (Some(spec), Some(catalog)) => Some(StarTracker::new(
                    spec,
                    catalog,
                    stream(seed, &stream_name(name, "star_tracker")),
                )),
                _ => None,
            },
            wall: Duration::ZERO,
        }
    }

    /// One IMU cycle from the truth at its start and end; `None` without an IMU (the
    /// caller adds its time to [`Self::wall`], with the cycle's other truth-side work).
    pub fn imu_sample(
        &mut self,
        t_s: f64,
        dt_s: f64,
        prev: &Truth,
        now: &Truth,
    ) -> Option<ImuSample> {
        let imu = self.imu.as_mut()?;
        Some(imu.sample(
            t_s,
            dt_s,
            &prev.orbiter.q_eci_to_body,
            &now.orbiter.q_eci_to_body,
            &prev.dv_eci_m_s,
            &now.dv_eci_m_s,
        ))
    }

    /// One radar frame (`com_body_m`: the orbiter's centre of mass, body frame); `None`
    /// without a radar or without a target.
    pub fn radar_frame(
        &mut self,
        t_s: f64,
        now: &Truth,
        com_body_m: &Vector3<f64>,
    ) -> Option<RadarMeasurement> {
        let radar = self.radar.as_mut()?;
        let target = now.target.as_ref()?;
        Some(timed(&mut self.wall, || {
            radar.sample(t_s, &now.orbiter, com_body_m, target)
        }))
    }

    /// One docking-sensor frame of the target's lights (`com_body_m`: each vehicle's centre
    /// of mass, body frame); `None` without a docking sensor or without a target.
    pub fn docking_frame(
        &mut self,
        t_s: f64,
        now: &Truth,
        com_body_m: &Vector3<f64>,
        target_com_body_m: &Vector3<f64>,
        lights: &DockingLights,
    ) -> Option<DockingSensorFrame> {
        let sensor = self.docking.as_mut()?;
        let target = now.target.as_ref()?;
        Some(timed(&mut self.wall, || {
            sensor.sample(
                t_s,
                &now.orbiter,
                com_body_m,
                target,
                target_com_body_m,
                lights,
            )
        }))
    }

    /// The docking-sensor mount as docking navigation uses it (relative to the body
    /// reference point, as the hatch vector is: no mass-properties dependence).
    pub fn docking_mount(&self) -> Option<DockingSensorMount> {
        let spec = self.docking.as_ref()?.spec();
        Some(DockingSensorMount {
            q_body_to_sensor: spec.mount.q_body_to_sensor,
            position_body_m: spec.mount.position_body_m,
        })
    }

    /// The radar mount as navigation uses it: the antenna relative to the centre of mass
    /// (the navigated state is a centre-of-mass state; the flight software's mass-properties
    /// model is taken as exact).
    pub fn radar_mount(&self, com_body_m: &Vector3<f64>) -> Option<RadarMount> {
        let spec = self.radar.as_ref()?.spec();
        Some(RadarMount {
            q_body_to_sensor: spec.mount.q_body_to_sensor,
            position_body_m: spec.mount.position_body_m - com_body_m,
        })
    }

    /// Longest tracked range of the radar, m.
    pub fn radar_max_range_m(&self) -> Option<f64> {
        self.radar.as_ref().map(|r| r.spec().max_range_m)
    }

    /// The IMU mount (identity without an IMU).
    pub fn imu_mount(&self) -> gnc::io::ImuMount {
        self.imu.as_ref().map(|i| *i.mount()).unwrap_or_default()
    }
}

/// Small rotation taking `q_true` to `q_est`, body axes (rad): the attitude error.
pub(crate) fn attitude_error(
    q_est: &UnitQuaternion<f64>,
    q_true: &UnitQuaternion<f64>,
) -> Vector3<f64> {
    (q_true * q_est.inverse()).scaled_axis()
}

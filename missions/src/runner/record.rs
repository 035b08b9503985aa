//! Telemetry recording of a run: vehicle samples, frames and events.

use super::VehicleSim;
use crate::model::{Mission, Role};
use sim::frames::{Lvlh, altitude_m};
use sim::telemetry::{
    AttitudeHoldSample, EngineSample, Event, FRAME_ECI, LvlhPose, RelativeSample, RunMeta,
    TankSample, TelemetryError, TelemetryWriter, VehicleSample, lvlh_frame_id,
};
use sim::time::SimTime;
use std::collections::BTreeMap;
use std::path::Path;
use vehicles::attitude_control::attitude_error_angle;
use vehicles::dynamics::{cmg_momentum, gimbal_angles, tank_masses};

/// Writes a run's telemetry. A disabled recorder ([`Recorder::disabled`], for headless Monte
/// Carlo runs) writes nothing but keeps the same sample schedule, so a run flies bit-identically
/// with and without telemetry.
pub struct Recorder {
    writer: Option<TelemetryWriter>,
    target: Option<usize>,
    lvlh_frame: Option<String>,
}

fn xyzw(q: &nalgebra::UnitQuaternion<f64>) -> [f64; 4] {
    [q.coords[0], q.coords[1], q.coords[2], q.coords[3]]
}

impl Recorder {
    /// Create the telemetry file of a run.
    pub fn create(
        path: &Path,
        mission: &Mission,
        target: Option<usize>,
    ) -> Result<Recorder, TelemetryError> {
        let mut extra = BTreeMap::new();
        extra.insert(
            "mission_file".to_string(),
            mission.source.display().to_string(),
        );
        extra.insert("epoch_utc".to_string(), mission.epoch.to_string());
        for v in &mission.vehicles {
            extra.insert(format!("vehicle.{}", v.name), v.file.display().to_string());
        }
        let meta = RunMeta {
            mission: mission.name.clone(),
            epoch_unix_ns: mission.epoch.unix_ns(),
            seed: mission.seed,
            navigation_mode: mission.navigation.mode.describe().to_string(),
            extra,
        };
        Ok(Recorder {
            writer: Some(TelemetryWriter::create(path, &meta)?),
            target,
            lvlh_frame: target.map(|t| lvlh_frame_id(&mission.vehicles[t].name)),
        })
    }

    /// A recorder that writes nothing (same sample schedule as [`Recorder::create`]).
    pub fn disabled(mission: &Mission, target: Option<usize>) -> Recorder {
        Recorder {
            writer: None,
            target,
            lvlh_frame: target.map(|t| lvlh_frame_id(&mission.vehicles[t].name)),
        }
    }

    /// Range between the first orbiter and the target, if both exist.
    fn range_m(&self, vehicles: &[VehicleSim]) -> Option<f64> {
        let t = self.target?;
        let o = vehicles.iter().position(|v| v.role == Role::Orbiter)?;
        Some((vehicles[o].rigid().r_eci - vehicles[t].rigid().r_eci).norm())
    }

    /// The telemetry interval that applies now (proximity rate near the target).
    pub fn interval(&self, mission: &Mission, vehicles: &[VehicleSim]) -> SimTime {
        let tel = &mission.telemetry;
        match self.range_m(vehicles) {
            Some(r) if r < tel.proximity_range_m => tel.proximity_interval,
            _ => tel.coast_interval,
        }
    }

    /// Sample every vehicle.
    pub fn sample(&mut self, t: SimTime, vehicles: &[VehicleSim]) -> Result<(), TelemetryError> {
        let Some(writer) = self.writer.as_mut() else {
            return Ok(());
        };
        if let (Some(ti), Some(frame)) = (self.target, &self.lvlh_frame) {
            let s = vehicles[ti].rigid();
            let lvlh = Lvlh::new(s.r_eci, s.v_eci);
            let q_lvlh_to_eci =
                nalgebra::UnitQuaternion::from_rotation_matrix(&lvlh.rotation_lvlh_to_eci());
            writer.write_frame_transform(
                t.ns(),
                FRAME_ECI,
                frame,
                s.r_eci.into(),
                xyzw(&q_lvlh_to_eci),
            )?;
        }
        for k in 0..vehicles.len() {
            self.sample_one(t, vehicles, k)?;
        }
        Ok(())
    }

    /// Sample one vehicle.
    pub fn sample_one(
        &mut self,
        t: SimTime,
        vehicles: &[VehicleSim],
        k: usize,
    ) -> Result<(), TelemetryError> {
        if self.writer.is_none() {
            return Ok(());
        }
        let v = &vehicles[k];
        let s = v.rigid();
        let mp = v.mass_properties();
        let tanks = tank_masses(&v.y);
        let rel = match self.target {
            Some(ti) if ti != k => {
                let ts = vehicles[ti].rigid();
                let lvlh = Lvlh::new(ts.r_eci, ts.v_eci);
                let (r, vel) = lvlh.relative_from_eci(&s.r_eci, &s.v_eci);
                let q_lvlh_to_eci =
                    nalgebra::UnitQuaternion::from_rotation_matrix(&lvlh.rotation_lvlh_to_eci());
                Some((
                    vehicles[ti].name.clone(),
                    r,
                    vel,
                    s.q_eci_to_body * q_lvlh_to_eci,
                ))
            }
            _ => None,
        };
        let j = mp.inertia_body_kg_m2;
        let sample = VehicleSample {
            vehicle: v.name.clone(),
            met_s: t.secs(),
            r_eci_m: s.r_eci.into(),
            v_eci_m_s: s.v_eci.into(),
            q_eci_to_body_xyzw: xyzw(&s.q_eci_to_body),
            omega_body_rad_s: s.omega_body.into(),
            mass_kg: mp.mass_kg,
            com_body_m: mp.com_body_m.into(),
            inertia_body_kg_m2: [
                j[(0, 0)],
                j[(1, 1)],
                j[(2, 2)],
                j[(0, 1)],
                j[(0, 2)],
                j[(1, 2)],
            ],
            propellant_kg: v
                .model
                .tanks
                .iter()
                .zip(tanks)
                .map(|(tk, m)| TankSample {
                    name: tk.name.clone(),
                    mass_kg: m,
                })
                .collect(),
            engines: v
                .model
                .engines
                .iter()
                .zip(&v.act.engines)
                .map(|(e, timing)| {
                    let (p, w) = e
                        .gimbal_slot
                        .map(|s| gimbal_angles(&v.y, s))
                        .unwrap_or((0.0, 0.0));
                    EngineSample {
                        name: e.name.clone(),
                        thrust_n: e.thrust_n * timing.level(e, t.secs()),
                        gimbal_pitch_rad: p,
                        gimbal_yaw_rad: w,
                        on: timing.ignition_s.is_some() && timing.cutoff_s.is_none(),
                    }
                })
                .collect(),
            jets_on: v
                .model
                .jets
                .iter()
                .zip(&v.act.jets_on)
                .filter(|(_, on)| **on)
                .map(|(jet, _)| jet.name.clone())
                .collect(),
            dv_sensed_m_s: v.dv_sensed_m_s(),
            altitude_m: altitude_m(&s.r_eci),
            attitude_hold: v.hold.as_ref().map(|hold| {
                let (q_ref, _) = hold.reference.target(&s.r_eci, &s.v_eci);
                let h = cmg_momentum(&v.y);
                AttitudeHoldSample {
                    error_deg: attitude_error_angle(&s.q_eci_to_body, &q_ref).to_degrees(),
                    momentum_body_nms: h.into(),
                    momentum_nms: h.norm(),
                    full: hold.full,
                }
            }),
            rel_lvlh: rel.as_ref().map(|(of, r, vel, _)| RelativeSample {
                of: of.clone(),
                r_lvlh_m: (*r).into(),
                v_lvlh_m_s: (*vel).into(),
                range_m: r.norm(),
                range_rate_m_s: if r.norm() > 0.0 {
                    r.dot(vel) / r.norm()
                } else {
                    0.0
                },
            }),
        };
        let Some(writer) = self.writer.as_mut() else {
            return Ok(());
        };
        writer.write_vehicle(t.ns(), &sample)?;
        let pose = match (&rel, &self.lvlh_frame) {
            (Some((_, r, _, q)), Some(frame)) => Some(LvlhPose {
                frame_id: frame,
                r_lvlh_m: (*r).into(),
                q_lvlh_to_body_xyzw: xyzw(q),
            }),
            _ => None,
        };
        writer.write_vehicle_frames(
            t.ns(),
            &v.name,
            s.r_eci.into(),
            xyzw(&s.q_eci_to_body),
            pose,
        )
    }

    /// Record a mission event.
    pub fn event(
        &mut self,
        t: SimTime,
        kind: &str,
        vehicle: Option<&str>,
        text: &str,
    ) -> Result<(), TelemetryError> {
        let Some(writer) = self.writer.as_mut() else {
            return Ok(());
        };
        writer.write_event(
            t.ns(),
            &Event {
                met_s: t.secs(),
                kind: kind.to_string(),
                vehicle: vehicle.map(str::to_string),
                text: text.to_string(),
            },
        )
    }

    /// The telemetry writer, if this recorder writes (the flight software's navigation
    /// topics, `super::fsw`).
    pub(crate) fn writer(&mut self) -> Option<&mut TelemetryWriter> {
        self.writer.as_mut()
    }

    /// Finish the file; returns the number of messages written (0 when disabled).
    pub fn finish(self) -> Result<u64, TelemetryError> {
        let Some(writer) = self.writer else {
            return Ok(0);
        };
        let n = writer.summary_counts().values().sum();
        writer.finish()?;
        Ok(n)
    }
}

//! The docking contact segment (issue 6; MSC-04217 9.10.2, digest part3 section 7.9 for the
//! contact conditions): when the orbiter's probe tip comes within
//! [`ContactSettings::arm_distance_m`] of the target's drogue apex, the executive stops
//! integrating the two vehicles on their own and hands them to the probe-and-drogue
//! mechanism (`sim::contact::docking::DockingMechanism`, built from the vehicle files'
//! `[docking]` tables with `vehicles::docking`), which steps both in a target-centred,
//! non-rotating (ECI-axes) contact frame with its own sub-steps.
//!
//! The contact frame's origin is the target's centre of mass at arming, carried on a
//! free-fall orbit (RK4 of `sim::dynamics::OrbitOde`); each vehicle gets the differential
//! gravity `m (g(r_origin + r) - g(r_origin))` and its jets' and engines' thrust as loads
//! held over one step. Not modelled during the segment: the gravity-gradient torque (about
//! 1e-2 N m here, against contact torques of kN m) and the propellant the jets use (the
//! tanks are frozen; once in contact only the flight software's post-contact pulses fire).
//! The flight software sees the mechanism only through its discretes: the probe head's
//! contact indicator ([`Contact::probe_contact`]) and the latches at the hard dock.
//!
//! When the attempt ends (docked, missed capture, bounced off, structural limit, timeout),
//! both vehicles get their states back in ECI. After a hard dock the stack is one body
//! ([`sim::contact::docking::Stack`], merged mass properties): the run ends there, or, with
//! the rendezvous phase "docked", the executive merges the two vehicles (`runner::stack`)
//! and flies the stack on. Any other outcome lets both vehicles fly on separately.

use super::VehicleSim;
use crate::model::Role;
use nalgebra::{SVector, Vector3};
use serde::{Deserialize, Serialize};
use sim::body::RigidState;
use sim::contact::RelState;
use sim::contact::docking::{DockingLoads, DockingMechanism, DockingOutcome, DockingVehicle};
use sim::dynamics::{Environment, OrbitOde, pack_rigid};
use sim::integrate::rk4_integrate;
use sim::time::SimTime;

/// Settings of the contact segment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactSettings {
    /// Probe-tip-to-drogue-apex distance at which the mechanism takes over, m \[ASSUMED\]
    /// (1.5 m: the probe is 0.8 m long, so the segment starts tens of seconds before first
    /// contact at the seed's 0.05-0.1 ft/s).
    pub arm_distance_m: f64,
    /// Longest step with the loads held (differential gravity, thrust), s \[ASSUMED\] 0.1 s;
    /// the mechanism sub-steps inside it.
    pub max_step_s: f64,
    /// RK4 step of the contact frame's origin orbit, s \[ASSUMED\] 1 s.
    pub origin_step_s: f64,
}

impl Default for ContactSettings {
    fn default() -> Self {
        Self {
            arm_distance_m: 1.5,
            max_step_s: 0.1,
            origin_step_s: 1.0,
        }
    }
}

/// The first-contact record and outcome, for `summary.json` (key `contact`; the names the
/// quick-look report reads, `missions::report::extras`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ContactSummary {
    /// "docked", "missed_capture", "bounced_off", "structural_limit", "timeout" or
    /// "no_contact" (the segment was armed but the run ended first).
    pub outcome: String,
    /// Mission time the segment started, s.
    pub armed_at_s: f64,
    /// Mission time of first contact, s.
    pub first_contact_s: Option<f64>,
    /// Mission time the attempt ended, s.
    pub ended_at_s: Option<f64>,
    /// Closing speed of the probe tip along the drogue axis at first contact, m/s.
    pub closing_speed_m_s: Option<f64>,
    /// Lateral miss of the probe tip from the drogue axis at first contact, m.
    pub lateral_miss_m: Option<f64>,
    /// Lateral rate of the probe tip at first contact, m/s.
    pub lateral_rate_m_s: Option<f64>,
    /// Misalignment about drogue up, side and the axis (roll) at first contact, deg.
    pub misalignment_deg: Option<[f64; 3]>,
    /// Relative roll at first contact, deg.
    pub roll_deg: Option<f64>,
    /// Relative angular rate at first contact, drogue axes, deg/s.
    pub relative_rate_deg_s: Option<[f64; 3]>,
    /// Peak interface load of the whole attempt (attenuator, lateral and contact loads), N.
    pub peak_force_n: Option<f64>,
    /// The first-contact record's peak head-on-drogue contact force (the solver's normal
    /// impulse per sub-step, up to soft capture), N; zero when the head went into the
    /// socket without touching the cone.
    pub peak_head_contact_force_n: Option<f64>,
    /// Peak interface load of the whole attempt, N.
    pub peak_load_n: f64,
    /// Attenuator stroke used, m.
    pub attenuator_stroke_m: f64,
    /// Mass of the docked stack, kg (docked only).
    pub stack_mass_kg: Option<f64>,
    /// The docked stack's centre of mass, target body frame, m (docked only).
    pub stack_com_target_body_m: Option<[f64; 3]>,
    /// Wall-clock time spent flying the mechanism (the contact sub-steps), s (not
    /// deterministic, as the run's `wall_time_s`; the benchmark's contact share).
    #[serde(default)]
    pub wall_time_s: f64,
}

fn outcome_key(o: &DockingOutcome) -> &'static str {
    match o {
        DockingOutcome::Docked { .. } => "docked",
        DockingOutcome::MissedCapture { .. } => "missed_capture",
        DockingOutcome::BouncedOff { .. } => "bounced_off",
        DockingOutcome::StructuralLimit { .. } => "structural_limit",
        DockingOutcome::Timeout { .. } => "timeout",
    }
}

/// `/contact` telemetry message.
#[derive(Debug, Serialize)]
struct ContactMsg<'a> {
    met_s: f64,
    phase: String,
    force_n: f64,
    head_contact: bool,
    probe_extension_m: f64,
    outcome: &'a str,
}

const CONTACT_TOPIC: &str = "/contact";
const CONTACT_SCHEMA_NAME: &str = "rvd.Contact";
const CONTACT_SCHEMA: &str = r#"{"type":"object","properties":{"met_s":{"type":"number"},"phase":{"type":"string"},"force_n":{"type":"number"},"head_contact":{"type":"boolean"},"probe_extension_m":{"type":"number"},"outcome":{"type":"string"}}}"#;

/// The segment's running state.
struct Active {
    mech: DockingMechanism,
    /// Contact-world time zero in mission time.
    t0: SimTime,
    /// Origin orbit (r, v ECI) at `t_origin`.
    origin: SVector<f64, 6>,
    t_origin_s: f64,
}

/// The contact segment of a run with an orbiter (probe) and a target (drogue).
pub(crate) struct Contact {
    settings: ContactSettings,
    orbiter: usize,
    target: usize,
    active: Option<Active>,
    /// Set once the attempt has ended (or could not start).
    pub summary: Option<ContactSummary>,
    done: bool,
}

fn port_point(v: &VehicleSim, p_body: &Vector3<f64>) -> Vector3<f64> {
    let s = v.rigid();
    let com = v.mass_properties().com_body_m;
    s.r_eci + s.q_eci_to_body.inverse() * (p_body - com)
}

impl Contact {
    /// The segment, if the mission has an orbiter with a probe port and a target with a
    /// drogue port.
    pub fn new(vehicles: &[VehicleSim], settings: ContactSettings) -> Option<Contact> {
        let orbiter = vehicles.iter().position(|v| v.role == Role::Orbiter)?;
        let target = vehicles.iter().position(|v| v.role == Role::Target)?;
        let (p, d) = (
            vehicles[orbiter].model.docking.as_ref()?,
            vehicles[target].model.docking.as_ref()?,
        );
        vehicles::docking::mechanism_params(p, d).ok()?;
        Some(Contact {
            settings,
            orbiter,
            target,
            active: None,
            summary: None,
            done: false,
        })
    }

    /// The (orbiter, target) indices of the pair.
    pub fn pair(&self) -> (usize, usize) {
        (self.orbiter, self.target)
    }

    /// Whether the mechanism flies the two vehicles now.
    pub fn active(&self) -> bool {
        self.active.is_some()
    }

    /// Whether the mechanism flies vehicle `i` now.
    pub fn flies(&self, i: usize) -> bool {
        self.active.is_some() && (i == self.orbiter || i == self.target)
    }

    /// The probe head's contact indicator: the head has touched the drogue and the capture
    /// latches have not closed (the mechanism's phase "Contact"), the discrete a probe's
    /// head switches give its flight software.
    pub fn probe_contact(&self) -> bool {
        self.active
            .as_ref()
            .is_some_and(|a| a.mech.phase() == sim::contact::docking::DockingPhase::Contact)
    }

    /// Whether a hard dock ended the attempt (the run then ends).
    pub fn docked(&self) -> bool {
        self.summary.as_ref().is_some_and(|s| s.outcome == "docked")
    }

    /// The probe tip's distance from the drogue apex now, m.
    pub fn port_distance_m(&self, vehicles: &[VehicleSim]) -> f64 {
        let (o, t) = (&vehicles[self.orbiter], &vehicles[self.target]);
        let (Some(p), Some(d)) = (o.model.docking.as_ref(), t.model.docking.as_ref()) else {
            return f64::INFINITY;
        };
        (port_point(o, &p.position_body_m) - port_point(t, &d.position_body_m)).norm()
    }

    /// Arm the mechanism at `t` if the ports are close enough. Returns the event text.
    pub fn check_arm(
        &mut self,
        t: SimTime,
        vehicles: &[VehicleSim],
    ) -> Result<Option<String>, sim::contact::ContactError> {
        if self.done || self.active.is_some() {
            return Ok(None);
        }
        let dist = self.port_distance_m(vehicles);
        if dist > self.settings.arm_distance_m {
            return Ok(None);
        }
        let (o, tv) = (&vehicles[self.orbiter], &vehicles[self.target]);
        let (p, d) = (
            o.model.docking.as_ref().expect("checked in new"),
            tv.model.docking.as_ref().expect("checked in new"),
        );
        let params = vehicles::docking::mechanism_params(p, d).map_err(|e| {
            sim::contact::ContactError::InvalidParameter {
                what: "docking pair".to_string(),
                reason: e.to_string(),
            }
        })?;
        let ts = tv.rigid();
        let rel = |s: &RigidState| RelState {
            r_frame_m: s.r_eci - ts.r_eci,
            v_frame_m_s: s.v_eci - ts.v_eci,
            q_frame_to_body: s.q_eci_to_body,
            omega_body_rad_s: s.omega_body,
        };
        let probe = DockingVehicle {
            name: o.name.clone(),
            mass: o.mass_properties(),
            interface: vehicles::docking::interface_spec(p),
            state: rel(&o.rigid()),
        };
        let drogue = DockingVehicle {
            name: tv.name.clone(),
            mass: tv.mass_properties(),
            interface: vehicles::docking::interface_spec(d),
            state: rel(&ts),
        };
        let mech = DockingMechanism::new(&probe, &drogue, params)?;
        self.active = Some(Active {
            mech,
            t0: t,
            origin: SVector::<f64, 6>::new(
                ts.r_eci.x, ts.r_eci.y, ts.r_eci.z, ts.v_eci.x, ts.v_eci.y, ts.v_eci.z,
            ),
            t_origin_s: t.secs(),
        });
        self.summary = Some(ContactSummary {
            outcome: "no_contact".to_string(),
            armed_at_s: t.secs(),
            first_contact_s: None,
            ended_at_s: None,
            closing_speed_m_s: None,
            lateral_miss_m: None,
            lateral_rate_m_s: None,
            misalignment_deg: None,
            roll_deg: None,
            relative_rate_deg_s: None,
            peak_force_n: None,
            peak_head_contact_force_n: None,
            peak_load_n: 0.0,
            attenuator_stroke_m: 0.0,
            stack_mass_kg: None,
            stack_com_target_body_m: None,
            wall_time_s: 0.0,
        });
        Ok(Some(format!(
            "docking contact segment armed: probe tip {dist:.3} m from the drogue apex"
        )))
    }

    /// Fly both vehicles from `t0` to `t1` with the mechanism. Returns the telemetry events
    /// (kind, text) of the interval.
    pub fn advance(
        &mut self,
        env: &Environment,
        t0: SimTime,
        t1: SimTime,
        vehicles: &mut [VehicleSim],
        recorder: &mut super::Recorder,
    ) -> Result<Vec<(&'static str, String)>, Box<dyn std::error::Error + Send + Sync>> {
        let start = std::time::Instant::now();
        let out = self.advance_mechanism(env, t0, t1, vehicles, recorder);
        if let Some(s) = self.summary.as_mut() {
            s.wall_time_s += start.elapsed().as_secs_f64();
        }
        out
    }

    fn advance_mechanism(
        &mut self,
        env: &Environment,
        t0: SimTime,
        t1: SimTime,
        vehicles: &mut [VehicleSim],
        recorder: &mut super::Recorder,
    ) -> Result<Vec<(&'static str, String)>, Box<dyn std::error::Error + Send + Sync>> {
        let mut events = Vec::new();
        let Some(a) = self.active.as_mut() else {
            return Ok(events);
        };
        let (oi, ti) = (self.orbiter, self.target);
        let span = (t1 - t0).secs();
        if span <= 0.0 {
            return Ok(events);
        }
        let n = (span / self.settings.max_step_s).ceil().max(1.0) as usize;
        let h = span / n as f64;
        let mut ode = OrbitOde {
            gravity: env.gravity,
            drag_cd_area_over_mass: None,
        };
        let had_contact = a.mech.first_contact().is_some();
        let mut ended = None;
        for i in 0..n {
            let t_s = t0.secs() + h * i as f64;
            let (ps, ds) = a.mech.vehicle_states()?;
            let r_o = a.origin.fixed_rows::<3>(0).into_owned();
            let g0 = env.gravity.acceleration(&r_o);
            let mp = a.mech.probe_vehicle_mass().mass_kg;
            let md = vehicles[ti].mass_properties().mass_kg;
            let tidal = |r: &Vector3<f64>| env.gravity.acceleration(&(r_o + r)) - g0;
            let thrust = |v: &VehicleSim, q: &nalgebra::UnitQuaternion<f64>| {
                let com = v.mass_properties().com_body_m;
                let p = vehicles::dynamics::propulsion(v.model, &v.act, t_s, &v.y, &com);
                (q.inverse() * p.force_body_n, q.inverse() * p.torque_body_nm)
            };
            let (fo, to) = thrust(&vehicles[oi], &ps.q_frame_to_body);
            let (fd, td) = thrust(&vehicles[ti], &ds.q_frame_to_body);
            let loads = DockingLoads {
                probe_force_frame_n: tidal(&ps.r_frame_m) * mp + fo,
                probe_torque_frame_nm: to,
                drogue_force_frame_n: tidal(&ds.r_frame_m) * md + fd,
                drogue_torque_frame_nm: td,
            };
            let before_s = a.mech.time_s();
            let rep = a.mech.step(h, &loads)?;
            // The origin's free fall over the time the mechanism flew (shorter than `h` when
            // the attempt ended inside the step).
            let flown_s = a.mech.time_s() - before_s;
            if flown_s > 0.0 {
                let (y, _) = rk4_integrate(
                    &mut ode,
                    a.t_origin_s,
                    &a.origin,
                    a.t_origin_s + flown_s,
                    self.settings.origin_step_s,
                )?;
                a.origin = y;
                a.t_origin_s += flown_s;
            }
            for c in &rep.changes {
                events.push((
                    "docking_phase",
                    format!(
                        "docking mechanism: {:?} -> {:?} at t = {:.3} s",
                        c.from,
                        c.to,
                        a.t0.secs() + c.t_s
                    ),
                ));
            }
            let outcome = rep.outcome.map(|o| outcome_key(&o)).unwrap_or("");
            if let Some(w) = recorder.writer() {
                let t_ns = t0.ns() + ((t_s + h - t0.secs()) * 1e9).round() as i64;
                w.write_json(
                    CONTACT_TOPIC,
                    CONTACT_SCHEMA_NAME,
                    CONTACT_SCHEMA,
                    t_ns,
                    &ContactMsg {
                        met_s: t_s + h,
                        phase: format!("{:?}", rep.phase),
                        force_n: rep.peak_load_n,
                        head_contact: rep.head_contact,
                        probe_extension_m: rep.probe_extension_m,
                        outcome,
                    },
                )?;
            }
            if let Some(o) = rep.outcome {
                ended = Some(o);
                break;
            }
        }
        if !had_contact && let Some(fc) = a.mech.first_contact() {
            events.push((
                "first_contact",
                format!(
                    "first contact at t = {:.3} s: closing {:.4} m/s, lateral miss {:.4} m",
                    a.t0.secs() + fc.t_s,
                    fc.closing_speed_m_s,
                    fc.lateral_miss_norm_m()
                ),
            ));
        }
        self.write_back(vehicles)?;
        self.fill_summary();
        if let Some(o) = ended {
            // The attempt ended inside the interval: both vehicles fly on their own from then
            // to `t1` (a hard dock ends the run at `t1`).
            let a = self.active.as_ref().expect("active");
            let t_end = (a.t0 + SimTime::from_secs_f64(a.mech.time_s())).min(t1);
            for i in [oi, ti] {
                vehicles[i].advance(env, t_end, t1)?;
            }
            let s = self.summary.as_mut().expect("armed");
            s.outcome = outcome_key(&o).to_string();
            s.ended_at_s = Some(t_end.secs());
            events.push(("docking_outcome", format!("docking: {o:?}")));
            let a = self.active.take().expect("active");
            if let Some(stack) = a.mech.stack()? {
                s.stack_mass_kg = Some(stack.mass.mass_kg);
                let c = stack.mass.com_body_m;
                s.stack_com_target_body_m = Some([c.x, c.y, c.z]);
            }
            self.done = true;
        }
        Ok(events)
    }

    fn fill_summary(&mut self) {
        let (Some(a), Some(s)) = (self.active.as_ref(), self.summary.as_mut()) else {
            return;
        };
        let f = a.mech.figures();
        s.peak_load_n = f.peak_load_n;
        s.attenuator_stroke_m = f.attenuator_stroke_m;
        if let Some(fc) = a.mech.first_contact() {
            let deg = |v: Vector3<f64>| [v.x.to_degrees(), v.y.to_degrees(), v.z.to_degrees()];
            s.first_contact_s = Some(a.t0.secs() + fc.t_s);
            s.closing_speed_m_s = Some(fc.closing_speed_m_s);
            s.lateral_miss_m = Some(fc.lateral_miss_norm_m());
            s.lateral_rate_m_s = Some(fc.lateral_rate_m_s.norm());
            s.misalignment_deg = Some(deg(fc.misalignment_rad));
            s.roll_deg = Some(fc.roll_rad().to_degrees());
            s.relative_rate_deg_s = Some(deg(fc.relative_rate_rad_s));
            s.peak_head_contact_force_n = Some(fc.peak_contact_force_n);
            s.peak_force_n = Some(f.peak_load_n);
        }
    }

    /// The mechanism's states back into the two vehicles (ECI).
    fn write_back(&self, vehicles: &mut [VehicleSim]) -> Result<(), sim::contact::ContactError> {
        let Some(a) = self.active.as_ref() else {
            return Ok(());
        };
        let (ps, ds) = a.mech.vehicle_states()?;
        let r_o = a.origin.fixed_rows::<3>(0).into_owned();
        let v_o = a.origin.fixed_rows::<3>(3).into_owned();
        for (i, s) in [(self.orbiter, ps), (self.target, ds)] {
            let rigid = RigidState {
                r_eci: r_o + s.r_frame_m,
                v_eci: v_o + s.v_frame_m_s,
                q_eci_to_body: s.q_frame_to_body,
                omega_body: s.omega_body_rad_s,
            };
            pack_rigid(&rigid, &mut vehicles[i].y);
        }
        Ok(())
    }
}

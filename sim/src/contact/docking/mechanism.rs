//! [`DockingMechanism`]: the probe-and-drogue mechanism in its own contact world, driven by
//! the mission executive one step at a time.

use nalgebra::{Matrix3, Vector3};

use super::super::{
    ContactBodyId, ContactBodySpec, ContactError, ContactParams, ContactWorld, RelState,
};
use super::capture::{CaptureJoint, HeadJoint, head_in_socket};
use super::first_contact::{BodyPose, FirstContact, PortGeometry};
use super::geometry::{ConeGeometry, InterfaceKind, InterfaceSpec, head_collider};
use super::outcome::{Action, DockingOutcome, DockingPhase, PhaseChange, Sample, Sequencer};
use super::params::DockingParams;
use crate::body::{MassProperties, parallel_axis};

/// One vehicle entering the docking contact.
#[derive(Debug, Clone, PartialEq)]
pub struct DockingVehicle {
    /// Name (errors, reports).
    pub name: String,
    /// The whole vehicle's mass properties, body frame.
    pub mass: MassProperties,
    /// Its docking interface, body frame.
    pub interface: InterfaceSpec,
    /// Its centre-of-mass state in the target-centred non-rotating contact frame.
    pub state: RelState,
}

/// External loads on the two vehicles held over one [`DockingMechanism::step`]: orbital
/// relative (differential) accelerations times mass, thrusters. Forces act at each vehicle's
/// centre of mass; torques are about it; contact-frame axes.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DockingLoads {
    /// Force on the probe vehicle (N).
    pub probe_force_frame_n: Vector3<f64>,
    /// Torque on the probe vehicle (N m).
    pub probe_torque_frame_nm: Vector3<f64>,
    /// Force on the drogue vehicle (N).
    pub drogue_force_frame_n: Vector3<f64>,
    /// Torque on the drogue vehicle (N m).
    pub drogue_torque_frame_nm: Vector3<f64>,
}

/// What one [`DockingMechanism::step`] did.
#[derive(Debug, Clone, PartialEq)]
pub struct DockingStepReport {
    /// Contact-world time at the end of the step (s); earlier than requested when the
    /// sequence ended inside the step.
    pub t_end_s: f64,
    /// Phase at the end of the step.
    pub phase: DockingPhase,
    /// Phase changes during the step, in order.
    pub changes: Vec<PhaseChange>,
    /// The outcome, once the sequence has ended (in this step or before).
    pub outcome: Option<DockingOutcome>,
    /// Largest interface load during the step (N).
    pub peak_load_n: f64,
    /// The head touched the drogue during the step.
    pub head_contact: bool,
    /// Probe extension after the step (m): 0 fully extended, negative compressed.
    pub probe_extension_m: f64,
}

/// Figures of the whole attempt so far.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DockingFigures {
    /// Largest interface load (N) and when (s).
    pub peak_load_n: f64,
    /// Time of the peak load (s).
    pub peak_load_t_s: f64,
    /// Soft capture time (s).
    pub capture_t_s: Option<f64>,
    /// Retraction start (s).
    pub retraction_t_s: Option<f64>,
    /// Hard dock time (s).
    pub hard_dock_t_s: Option<f64>,
    /// Deepest probe compression before retraction: the attenuator stroke used (m, >= 0).
    pub attenuator_stroke_m: f64,
    /// Probe axis angle from the reversed drogue axis at hard dock (rad).
    pub hard_dock_axis_angle_rad: Option<f64>,
}

/// The docked stack as one body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stack {
    /// Merged mass properties in the drogue vehicle's body frame (parallel-axis sum of the
    /// probe vehicle, its head and the drogue vehicle in their welded poses).
    pub mass: MassProperties,
    /// State of the stack's centre of mass in the contact frame; attitude and body rates
    /// are the drogue vehicle's body axes.
    pub state: RelState,
}

/// The probe-and-drogue docking mechanism (see the module doc).
pub struct DockingMechanism {
    world: ContactWorld,
    params: DockingParams,
    probe: InterfaceSpec,
    drogue: InterfaceSpec,
    probe_vehicle_mass: MassProperties,
    probe_body_mass: MassProperties,
    head_mass: MassProperties,
    drogue_mass: MassProperties,
    drogue_id: ContactBodyId,
    probe_id: ContactBodyId,
    head_id: ContactBodyId,
    head_joint: Option<HeadJoint>,
    capture: Option<CaptureJoint>,
    seq: Sequencer,
    first_contact: Option<FirstContact>,
    outcome: Option<DockingOutcome>,
    figures: DockingFigures,
    cone: ConeGeometry,
}

fn spec_of(
    name: &str,
    m: &MassProperties,
    colliders: Vec<super::super::ColliderSpec>,
) -> ContactBodySpec {
    ContactBodySpec {
        name: name.to_string(),
        mass_kg: m.mass_kg,
        com_body_m: m.com_body_m,
        inertia_body_kg_m2: m.inertia_body_kg_m2,
        colliders,
    }
}

/// `whole` minus a part: mass, centre and inertia of the remainder, so that
/// `MassProperties::combine(&[remainder, part]) == whole`.
fn remove_part(whole: &MassProperties, part: &MassProperties) -> MassProperties {
    let m = whole.mass_kg - part.mass_kg;
    let com = (whole.com_body_m * whole.mass_kg - part.com_body_m * part.mass_kg) / m;
    let inertia = whole.inertia_body_kg_m2
        - part.inertia_body_kg_m2
        - parallel_axis(part.mass_kg, &(part.com_body_m - whole.com_body_m))
        - parallel_axis(m, &(com - whole.com_body_m));
    MassProperties {
        mass_kg: m,
        com_body_m: com,
        inertia_body_kg_m2: inertia,
    }
}

impl DockingMechanism {
    /// Builds the contact world: the drogue vehicle with the cone colliders, the probe
    /// vehicle (less its head) and the head on its attenuated shaft, in the given states.
    pub fn new(
        probe: &DockingVehicle,
        drogue: &DockingVehicle,
        params: DockingParams,
    ) -> Result<Self, ContactError> {
        params.validate()?;
        probe
            .interface
            .validate(&probe.name, InterfaceKind::Probe)?;
        drogue
            .interface
            .validate(&drogue.name, InterfaceKind::Drogue)?;
        let (p, d) = (probe.interface, drogue.interface);
        let cone = ConeGeometry {
            socket_radius_m: p.radius_m + params.socket_clearance_m,
            socket_depth_m: params.socket_depth_m,
            mouth_radius_m: d.radius_m,
            depth_m: d.length_m,
            wall_m: params.drogue_wall_m,
            segments: params.drogue_segments,
        };
        let bad = |reason: &str| ContactError::InvalidParameter {
            what: format!("docking pair `{}` / `{}`", probe.name, drogue.name),
            reason: reason.to_string(),
        };
        if cone.socket_radius_m >= cone.mouth_radius_m {
            return Err(bad(
                "the probe head (plus clearance) does not fit the drogue mouth",
            ));
        }
        if cone.socket_depth_m >= cone.depth_m {
            return Err(bad("the socket bore is deeper than the drogue"));
        }
        if p.length_m <= d.length_m {
            return Err(bad("the probe must be longer than the drogue is deep"));
        }
        if probe.mass.mass_kg <= params.head_mass_kg || probe.mass.mass_kg.is_nan() {
            return Err(bad("the probe vehicle is not heavier than the probe head"));
        }
        // The world's sub-step is a hair longer than the mechanism's, so that each of the
        // mechanism's sub-steps is exactly one rapier step.
        let contact = ContactParams {
            substep_dt_s: params.contact.substep_dt_s * (1.0 + 1e-9),
            ..params.contact
        };
        let mut world = ContactWorld::new(contact)?;
        let r_h = p.radius_m;
        let head_mass = MassProperties {
            mass_kg: params.head_mass_kg,
            com_body_m: p.head_centre_body_m(),
            inertia_body_kg_m2: Matrix3::from_diagonal_element(
                0.4 * params.head_mass_kg * r_h * r_h,
            ),
        };
        let probe_body_mass = remove_part(&probe.mass, &head_mass);
        let drogue_id = world.add_body(
            &spec_of(
                &drogue.name,
                &drogue.mass,
                cone.drogue_colliders(&d, params.friction, params.restitution),
            ),
            drogue.state,
        )?;
        let pose = BodyPose::new(&probe.state, &probe.mass.com_body_m);
        let r_body = pose.point(&probe_body_mass.com_body_m);
        let probe_id = world.add_body(
            &spec_of(&probe.name, &probe_body_mass, vec![]),
            RelState {
                r_frame_m: r_body,
                v_frame_m_s: pose.velocity_at(&r_body),
                ..probe.state
            },
        )?;
        let r_head = pose.point(&head_mass.com_body_m);
        let head_spec = ContactBodySpec {
            name: format!("{} probe head", probe.name),
            mass_kg: head_mass.mass_kg,
            com_body_m: Vector3::zeros(),
            inertia_body_kg_m2: head_mass.inertia_body_kg_m2,
            colliders: vec![head_collider(&p, params.friction, params.restitution)],
        };
        let head_id = world.add_body(
            &head_spec,
            RelState {
                r_frame_m: r_head,
                v_frame_m_s: pose.velocity_at(&r_head),
                ..probe.state
            },
        )?;
        let head_joint = HeadJoint::create(
            &mut world,
            probe_id,
            head_id,
            &p,
            d.length_m - p.length_m,
            &params,
        )?;
        Ok(Self {
            world,
            params,
            probe: p,
            drogue: d,
            probe_vehicle_mass: probe.mass,
            probe_body_mass,
            head_mass,
            drogue_mass: drogue.mass,
            drogue_id,
            probe_id,
            head_id,
            head_joint: Some(head_joint),
            capture: None,
            seq: Sequencer::new(
                cone.mouth_radius_m,
                cone.wall_m,
                cone.depth_m,
                p.load_limit_n.min(d.load_limit_n),
            ),
            first_contact: None,
            outcome: None,
            figures: DockingFigures::default(),
            cone,
        })
    }

    /// Contact-world time (s).
    pub fn time_s(&self) -> f64 {
        self.world.time_s()
    }

    /// The current phase.
    pub fn phase(&self) -> DockingPhase {
        self.seq.phase()
    }

    /// The outcome, once the sequence has ended.
    pub fn outcome(&self) -> Option<DockingOutcome> {
        self.outcome
    }

    /// The first-contact record, once there was contact (or capture).
    pub fn first_contact(&self) -> Option<&FirstContact> {
        self.first_contact.as_ref()
    }

    /// Figures of the attempt so far.
    pub fn figures(&self) -> &DockingFigures {
        &self.figures
    }

    /// The load limit checked: the smaller of the two interfaces' (N).
    pub fn load_limit_n(&self) -> f64 {
        self.seq.load_limit_n()
    }

    /// The drogue cone built from the two interfaces.
    pub fn cone(&self) -> &ConeGeometry {
        &self.cone
    }

    fn poses(&self) -> Result<(BodyPose, BodyPose), ContactError> {
        Ok((
            BodyPose::new(
                &self.world.state(self.probe_id)?,
                &self.probe_body_mass.com_body_m,
            ),
            BodyPose::new(
                &self.world.state(self.drogue_id)?,
                &self.drogue_mass.com_body_m,
            ),
        ))
    }

    /// Relative geometry of the interfaces now (drogue axes).
    pub fn geometry(&self) -> Result<PortGeometry, ContactError> {
        let (pp, dp) = self.poses()?;
        Ok(PortGeometry::new(&self.probe, &pp, &self.drogue, &dp))
    }

    /// Probe extension now (m): 0 fully extended, negative compressed.
    pub fn probe_extension_m(&self) -> Result<f64, ContactError> {
        if let Some(c) = &self.capture {
            let (pp, dp) = self.poses()?;
            return Ok(c.stroke(&self.probe, &pp, &self.drogue, &dp).x_m);
        }
        match self.head_joint {
            Some(_) => {
                let (pp, _) = self.poses()?;
                let head = self.world.state(self.head_id)?;
                Ok(HeadJoint::stroke_m(&self.probe, &pp, &head.r_frame_m))
            }
            // Hard docked: the faces touch.
            None => Ok(self.drogue.length_m - self.probe.length_m),
        }
    }

    /// The two vehicles' centre-of-mass states (probe vehicle with its head, drogue vehicle).
    pub fn vehicle_states(&self) -> Result<(RelState, RelState), ContactError> {
        let b = self.world.state(self.probe_id)?;
        let h = self.world.state(self.head_id)?;
        let (mb, mh) = (self.probe_body_mass.mass_kg, self.head_mass.mass_kg);
        let m = mb + mh;
        let probe = RelState {
            r_frame_m: (b.r_frame_m * mb + h.r_frame_m * mh) / m,
            v_frame_m_s: (b.v_frame_m_s * mb + h.v_frame_m_s * mh) / m,
            ..b
        };
        Ok((probe, self.world.state(self.drogue_id)?))
    }

    /// The docked stack, once hard docked (`None` before).
    pub fn stack(&self) -> Result<Option<Stack>, ContactError> {
        if !matches!(self.outcome, Some(DockingOutcome::Docked { .. })) {
            return Ok(None);
        }
        let head_centred = MassProperties {
            com_body_m: Vector3::zeros(),
            ..self.head_mass
        };
        let parts = [
            (self.probe_id, self.probe_body_mass),
            (self.head_id, head_centred),
            (self.drogue_id, self.drogue_mass),
        ];
        let d_pose = BodyPose::new(
            &self.world.state(self.drogue_id)?,
            &self.drogue_mass.com_body_m,
        );
        let r_f2d = d_pose.r_b2f.transpose();
        let mut in_drogue = Vec::with_capacity(3);
        let mut kin = Vec::with_capacity(3);
        for (id, m) in parts {
            let s = self.world.state(id)?;
            let pose = BodyPose::new(&s, &m.com_body_m);
            let i_frame = pose.r_b2f * m.inertia_body_kg_m2 * pose.r_b2f.transpose();
            in_drogue.push(MassProperties {
                mass_kg: m.mass_kg,
                com_body_m: d_pose.body_point(&s.r_frame_m),
                inertia_body_kg_m2: r_f2d * i_frame * r_f2d.transpose(),
            });
            kin.push((
                m.mass_kg,
                s.r_frame_m,
                s.v_frame_m_s,
                i_frame * pose.omega_frame_rad_s,
            ));
        }
        let mass = MassProperties::combine(&in_drogue);
        let m = mass.mass_kg;
        let r = kin.iter().map(|k| k.1 * k.0).sum::<Vector3<f64>>() / m;
        let v = kin.iter().map(|k| k.2 * k.0).sum::<Vector3<f64>>() / m;
        let h: Vector3<f64> = kin
            .iter()
            .map(|k| k.3 + (k.1 - r).cross(&((k.2 - v) * k.0)))
            .sum();
        let i_frame = d_pose.r_b2f * mass.inertia_body_kg_m2 * r_f2d;
        let omega_frame =
            i_frame
                .try_inverse()
                .ok_or_else(|| ContactError::DegenerateMassProperties {
                    body: "docked stack".to_string(),
                    reason: "singular merged inertia".to_string(),
                })?
                * h;
        let d_state = self.world.state(self.drogue_id)?;
        Ok(Some(Stack {
            mass,
            state: RelState {
                r_frame_m: r,
                v_frame_m_s: v,
                q_frame_to_body: d_state.q_frame_to_body,
                omega_body_rad_s: r_f2d * omega_frame,
            },
        }))
    }

    /// Axial damping of the retraction (N s/m): the larger of the attenuator's and
    /// `retract_damping_ratio` times critical damping for the attenuator stiffness and the
    /// pair's reduced mass ([`DockingParams::retract_damping_ratio`]).
    pub fn retract_damping_n_s_m(&self) -> f64 {
        let (m1, m2) = (self.probe_vehicle_mass.mass_kg, self.drogue_mass.mass_kg);
        let reduced_kg = m1 * m2 / (m1 + m2);
        let critical = 2.0 * (self.params.attenuator_stiffness_n_m * reduced_kg).sqrt();
        self.params
            .attenuator_damping_n_s_m
            .max(self.params.retract_damping_ratio * critical)
    }

    /// The probe vehicle's whole mass properties (as given).
    pub fn probe_vehicle_mass(&self) -> &MassProperties {
        &self.probe_vehicle_mass
    }

    /// Advances the mechanism by `dt_s` with the loads held constant, in sub-steps of at
    /// most `params.contact.substep_dt_s` while the head can touch the drogue, of
    /// `params.latched_substep_dt_s` once the capture latches have closed, and in one
    /// sub-step while the approach is still clear of the cone (`free_flight`). After the
    /// sequence has ended, returns the final report without stepping. On error the mechanism
    /// must be discarded.
    pub fn step(
        &mut self,
        dt_s: f64,
        loads: &DockingLoads,
    ) -> Result<DockingStepReport, ContactError> {
        let mut report = DockingStepReport {
            t_end_s: self.world.time_s(),
            phase: self.seq.phase(),
            changes: Vec::new(),
            outcome: self.outcome,
            peak_load_n: 0.0,
            head_contact: false,
            probe_extension_m: self.probe_extension_m()?,
        };
        if self.outcome.is_some() {
            return Ok(report);
        }
        if !(dt_s.is_finite() && dt_s > 0.0) {
            return Err(ContactError::InvalidParameter {
                what: "dt_s".to_string(),
                reason: format!("docking step length {dt_s} s must be > 0"),
            });
        }
        let max_substep_s = match self.seq.phase() {
            DockingPhase::SoftCapture | DockingPhase::Retraction => {
                self.params.latched_substep_dt_s
            }
            _ if self.free_flight(dt_s)? => dt_s,
            _ => self.params.contact.substep_dt_s,
        };
        let n = (dt_s / max_substep_s).ceil().max(1.0) as usize;
        let h_s = dt_s / n as f64;
        for _ in 0..n {
            let before = self.seq.phase();
            self.substep(h_s, loads, &mut report)?;
            let after = self.seq.phase();
            if after != before {
                report.changes.push(PhaseChange {
                    t_s: self.world.time_s(),
                    from: before,
                    to: after,
                });
            }
            if self.outcome.is_some() {
                break;
            }
        }
        report.t_end_s = self.world.time_s();
        report.phase = self.seq.phase();
        report.outcome = self.outcome;
        report.probe_extension_m = self.probe_extension_m()?;
        Ok(report)
    }

    /// Whether a step of `dt_s` can be one sub-step: still on the approach, and the head
    /// further from every drogue collider than rapier's prediction distance plus twice the
    /// distance its speed relative to the drogue covers in the step. Free flight has no
    /// contact to resolve, and its loads (differential gravity, thrust) are held over the
    /// step anyway; the short sub-steps resume before the head can reach the cone.
    fn free_flight(&self, dt_s: f64) -> Result<bool, ContactError> {
        if self.seq.phase() != DockingPhase::Approach || self.capture.is_some() {
            return Ok(false);
        }
        let clearance = self.world.clearance_m(self.head_id, self.drogue_id)?;
        if !clearance.is_finite() {
            return Ok(false);
        }
        let head = self.world.state(self.head_id)?;
        let (_, dp) = self.poses()?;
        let v_rel = (head.v_frame_m_s - dp.velocity_at(&head.r_frame_m)).norm();
        Ok(clearance > self.params.contact.prediction_distance_m + 2.0 * v_rel * dt_s)
    }

    fn apply_loads(&mut self, loads: &DockingLoads) -> Result<(), ContactError> {
        let m_vehicle = self.probe_vehicle_mass.mass_kg;
        let share_head = self.head_mass.mass_kg / m_vehicle;
        let f_body = loads.probe_force_frame_n * (1.0 - share_head);
        let (pp, _) = self.poses()?;
        let com_vehicle = pp.point(&self.probe_vehicle_mass.com_body_m);
        self.world
            .apply_force_at_point(self.probe_id, f_body, com_vehicle)?;
        self.world
            .apply_force(self.probe_id, Vector3::zeros(), loads.probe_torque_frame_nm)?;
        self.world.apply_force(
            self.head_id,
            loads.probe_force_frame_n * share_head,
            Vector3::zeros(),
        )?;
        self.world.apply_force(
            self.drogue_id,
            loads.drogue_force_frame_n,
            loads.drogue_torque_frame_nm,
        )?;
        Ok(())
    }

    fn substep(
        &mut self,
        h_s: f64,
        loads: &DockingLoads,
        report: &mut DockingStepReport,
    ) -> Result<(), ContactError> {
        let t0 = self.world.time_s();
        let (pp0, dp0) = self.poses()?;
        let geom0 = PortGeometry::new(&self.probe, &pp0, &self.drogue, &dp0);
        self.apply_loads(loads)?;
        let share_body = 1.0 - self.head_mass.mass_kg / self.probe_vehicle_mass.mass_kg;
        let world_report = self.world.step_with(h_s, h_s * (1.0 + 1e-9))?;
        let (pp1, dp1) = self.poses()?;
        // Interface load: each vehicle's momentum change not explained by its external force.
        let f_probe = (pp1.v_frame_m_s - pp0.v_frame_m_s) * (self.probe_body_mass.mass_kg / h_s)
            - loads.probe_force_frame_n * share_body;
        let f_drogue = (dp1.v_frame_m_s - dp0.v_frame_m_s) * (self.drogue_mass.mass_kg / h_s)
            - loads.drogue_force_frame_n;
        let load_n = f_probe.norm().max(f_drogue.norm());
        let t1 = self.world.time_s();
        report.peak_load_n = report.peak_load_n.max(load_n);
        if load_n > self.figures.peak_load_n {
            self.figures.peak_load_n = load_n;
            self.figures.peak_load_t_s = t1;
        }
        let pair = world_report.pair(self.head_id, self.drogue_id);
        let head_contact = pair.is_some_and(|p| p.normal_impulse_n_s > 0.0);
        report.head_contact |= head_contact;
        let head = self.world.state(self.head_id)?;
        let socket = head_in_socket(&head.r_frame_m, &self.probe, &pp1, &self.drogue, &dp1);
        let a_d = dp1.r_b2f * self.drogue.axis_body;
        let head_tip = head.r_frame_m + pp1.r_b2f * self.probe.axis_body * self.probe.radius_m;
        let opening = (head.v_frame_m_s - dp1.velocity_at(&head_tip)).dot(&a_d);
        let geom1 = PortGeometry::new(&self.probe, &pp1, &self.drogue, &dp1);
        let stroke = self
            .capture
            .as_ref()
            .map(|c| c.stroke(&self.probe, &pp1, &self.drogue, &dp1));
        let extension = match (stroke, self.head_joint) {
            (Some(s), _) => s.x_m,
            (None, Some(_)) => HeadJoint::stroke_m(&self.probe, &pp1, &head.r_frame_m),
            (None, None) => 0.0,
        };
        if self.figures.retraction_t_s.is_none() {
            self.figures.attenuator_stroke_m = self.figures.attenuator_stroke_m.max(-extension);
        }
        let sample = Sample {
            t_s: t1,
            head_contact,
            load_n,
            head: socket,
            head_opening_speed_m_s: opening,
            axis_angle_rad: geom1.axis_angle_rad,
            stroke,
            x_faces_m: self.capture.as_ref().map_or(0.0, |c| c.x_faces_m),
        };
        let action = self.seq.advance(&sample, h_s, &self.params);
        if matches!(action, Action::FirstContact | Action::Capture) && self.first_contact.is_none()
        {
            self.first_contact = Some(FirstContact::from_geometry(t0, &geom0));
        }
        if let (Some(fc), Some(p), None) = (self.first_contact.as_mut(), pair, &self.capture) {
            fc.peak_contact_force_n = fc.peak_contact_force_n.max(p.peak_force_n);
        }
        match action {
            Action::None | Action::FirstContact => {}
            Action::Capture => self.close_capture_latches(&pp1, &dp1, t1)?,
            Action::Retract => {
                if let Some(c) = &self.capture {
                    let damping = self.retract_damping_n_s_m();
                    c.set_axial_target(&mut self.world, c.x_faces_m, damping, &self.params)?;
                }
                self.figures.retraction_t_s = Some(t1);
            }
            Action::Finish(outcome) => {
                if let DockingOutcome::Docked { .. } = outcome {
                    if let Some(c) = self.capture.take() {
                        c.remove(&mut self.world);
                    }
                    let tip = pp1.point(&self.probe.position_body_m);
                    self.world
                        .add_fixed_joint(self.drogue_id, self.probe_id, tip)?;
                    self.figures.hard_dock_t_s = Some(t1);
                    self.figures.hard_dock_axis_angle_rad = Some(geom1.axis_angle_rad);
                }
                self.outcome = Some(outcome);
            }
        }
        Ok(())
    }

    fn close_capture_latches(
        &mut self,
        pp: &BodyPose,
        dp: &BodyPose,
        t_s: f64,
    ) -> Result<(), ContactError> {
        let head = self.world.state(self.head_id)?;
        let head_stroke_m = match self.head_joint.take() {
            Some(j) => {
                j.remove(&mut self.world);
                HeadJoint::stroke_m(&self.probe, pp, &head.r_frame_m)
            }
            None => 0.0,
        };
        self.world
            .add_fixed_joint(self.drogue_id, self.head_id, head.r_frame_m)?;
        self.capture = Some(CaptureJoint::create(
            &mut self.world,
            self.drogue_id,
            self.probe_id,
            &self.probe,
            pp,
            &self.drogue,
            dp,
            head_stroke_m,
            &self.params,
        )?);
        self.figures.capture_t_s = Some(t_s);
        Ok(())
    }
}

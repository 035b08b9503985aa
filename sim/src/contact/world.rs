//! [`ContactWorld`]: the rapier world, its parameters, bodies, loads and stepping.

use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::fmt;

use nalgebra::{UnitQuaternion, Vector3};
use rapier3d_f64::dynamics::{
    CCDSolver, ImpulseJointSet, IntegrationParameters, IslandManager, MultibodyJointSet,
    RigidBodyBuilder, RigidBodyHandle, RigidBodySet, SoftBodySet,
};
use rapier3d_f64::geometry::{ColliderHandle, ColliderSet, DefaultBroadPhase, NarrowPhase};
use rapier3d_f64::math::{Pose, Vector};
use rapier3d_f64::pipeline::PhysicsPipeline;

use super::body::{ContactBodySpec, RelState, build_collider, mass_properties};
use super::convert::{rot_from_rapier, rot_to_rapier, vec_from_rapier, vec_to_rapier};
use super::error::ContactError;
use super::events::{ContactPoint, StepAccumulator, StepReport, SubstepPair};
use super::joint::JointEntry;
use super::params::ContactParams;
use super::restitution::{BodyKinematics, Restitution};

/// Handle of a body in a [`ContactWorld`] (its insertion index).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct ContactBodyId(pub(crate) usize);

impl ContactBodyId {
    /// The insertion index (0 for the first body added).
    pub fn index(self) -> usize {
        self.0
    }
}

impl fmt::Display for ContactBodyId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.0)
    }
}

/// A force and torque (contact frame, at the centre of mass) held for the next step.
#[derive(Debug, Clone, Copy, Default)]
struct Load {
    force_frame_n: Vector3<f64>,
    torque_frame_nm: Vector3<f64>,
}

#[derive(Debug)]
pub(crate) struct BodyEntry {
    pub(crate) name: String,
    pub(crate) handle: RigidBodyHandle,
    load: Option<Load>,
}

/// A rapier world for docking contact, in a target-centred non-rotating frame (module doc).
///
/// Gravity is zero: the caller applies the orbital relative accelerations (and any thruster
/// forces) as external forces with [`ContactWorld::apply_force`] before each step.
pub struct ContactWorld {
    params: ContactParams,
    integration: IntegrationParameters,
    pipeline: PhysicsPipeline,
    islands: IslandManager,
    broad_phase: DefaultBroadPhase,
    narrow_phase: NarrowPhase,
    pub(crate) rigid_bodies: RigidBodySet,
    colliders: ColliderSet,
    pub(crate) impulse_joints: ImpulseJointSet,
    multibody_joints: MultibodyJointSet,
    soft_bodies: SoftBodySet,
    ccd: CCDSolver,
    pub(crate) entries: Vec<BodyEntry>,
    by_handle: HashMap<RigidBodyHandle, ContactBodyId>,
    /// Restitution coefficient of each collider (rapier itself sees 0).
    collider_restitution: HashMap<ColliderHandle, f64>,
    restitution: Restitution,
    pub(crate) joints: Vec<Option<JointEntry>>,
    touching: BTreeSet<(ContactBodyId, ContactBodyId)>,
    t_s: f64,
}

impl ContactWorld {
    /// An empty world with the given solver settings.
    pub fn new(params: ContactParams) -> Result<Self, ContactError> {
        params.validate()?;
        Ok(Self {
            params,
            integration: params.integration_parameters(),
            pipeline: PhysicsPipeline::new(),
            islands: IslandManager::new(),
            broad_phase: DefaultBroadPhase::new(),
            narrow_phase: NarrowPhase::new(),
            rigid_bodies: RigidBodySet::new(),
            colliders: ColliderSet::new(),
            impulse_joints: ImpulseJointSet::new(),
            multibody_joints: MultibodyJointSet::new(),
            soft_bodies: SoftBodySet::new(),
            ccd: CCDSolver::new(),
            entries: Vec::new(),
            by_handle: HashMap::new(),
            collider_restitution: HashMap::new(),
            restitution: Restitution::default(),
            joints: Vec::new(),
            touching: BTreeSet::new(),
            t_s: 0.0,
        })
    }

    /// The settings this world was built with.
    pub fn params(&self) -> &ContactParams {
        &self.params
    }

    /// Contact-world time: the sum of the step lengths so far (s).
    pub fn time_s(&self) -> f64 {
        self.t_s
    }

    /// Adds a dynamic body with its colliders in the given state.
    pub fn add_body(
        &mut self,
        spec: &ContactBodySpec,
        state: RelState,
    ) -> Result<ContactBodyId, ContactError> {
        let mprops = mass_properties(spec)?;
        state.check_finite(&spec.name, self.t_s)?;
        let colliders = spec
            .colliders
            .iter()
            .enumerate()
            .map(|(i, c)| build_collider(&spec.name, i, c))
            .collect::<Result<Vec<_>, _>>()?;
        let id = ContactBodyId(self.entries.len());
        let rb = RigidBodyBuilder::dynamic()
            .additional_mass_properties(mprops)
            .can_sleep(false)
            .allow_fast_rotation(true)
            .user_data(id.0 as u128)
            .build();
        let handle = self.rigid_bodies.insert(rb);
        for (c, c_spec) in colliders.into_iter().zip(&spec.colliders) {
            let ch = self
                .colliders
                .insert_with_parent(c, handle, &mut self.rigid_bodies);
            self.collider_restitution.insert(ch, c_spec.restitution);
        }
        // rapier would refresh the mass properties at the next step only; the state
        // conversion below needs the centre of mass now.
        self.rigid_bodies[handle].recompute_mass_properties_from_colliders(&self.colliders);
        self.entries.push(BodyEntry {
            name: spec.name.clone(),
            handle,
            load: None,
        });
        self.by_handle.insert(handle, id);
        self.write_state(id, &state);
        Ok(id)
    }

    /// Number of bodies.
    pub fn body_count(&self) -> usize {
        self.entries.len()
    }

    /// The name a body was added with.
    pub fn body_name(&self, id: ContactBodyId) -> Result<&str, ContactError> {
        Ok(&self.entry(id)?.name)
    }

    pub(crate) fn entry(&self, id: ContactBodyId) -> Result<&BodyEntry, ContactError> {
        self.entries
            .get(id.0)
            .ok_or(ContactError::UnknownBody { id: id.0 })
    }

    /// Overwrites a body's state (teleport); a NaN or infinite state is an error and leaves
    /// the world unchanged.
    pub fn set_state(&mut self, id: ContactBodyId, state: RelState) -> Result<(), ContactError> {
        let name = &self.entry(id)?.name;
        state.check_finite(name, self.t_s)?;
        self.write_state(id, &state);
        Ok(())
    }

    fn write_state(&mut self, id: ContactBodyId, state: &RelState) {
        let handle = self.entries[id.0].handle;
        let rb = &mut self.rigid_bodies[handle];
        let q_body_to_frame: UnitQuaternion<f64> = state.q_frame_to_body.inverse();
        let rotation = rot_to_rapier(&q_body_to_frame);
        let com_local = rb.local_center_of_mass();
        let origin = vec_to_rapier(&state.r_frame_m) - rotation * com_local;
        rb.set_position(Pose::from_parts(origin, rotation), true);
        rb.set_linvel(vec_to_rapier(&state.v_frame_m_s), true);
        rb.set_angvel(
            vec_to_rapier(&(q_body_to_frame * state.omega_body_rad_s)),
            true,
        );
    }

    /// A body's state: centre-of-mass position and velocity in the contact frame, attitude
    /// and body-axis angular velocity.
    pub fn state(&self, id: ContactBodyId) -> Result<RelState, ContactError> {
        let rb = &self.rigid_bodies[self.entry(id)?.handle];
        let pose = rb.position();
        let com = pose.translation + pose.rotation * rb.local_center_of_mass();
        let q_frame_to_body = rot_from_rapier(pose.rotation).inverse();
        Ok(RelState {
            r_frame_m: vec_from_rapier(com),
            v_frame_m_s: vec_from_rapier(rb.linvel()),
            q_frame_to_body,
            omega_body_rad_s: q_frame_to_body * vec_from_rapier(rb.angvel()),
        })
    }

    /// Holds a force through the centre of mass and a torque (both in contact-frame axes)
    /// for the next [`ContactWorld::step`] only; calls add up. A non-finite load is an error.
    pub fn apply_force(
        &mut self,
        id: ContactBodyId,
        force_frame_n: Vector3<f64>,
        torque_frame_nm: Vector3<f64>,
    ) -> Result<(), ContactError> {
        let t_s = self.t_s;
        let entry = self
            .entries
            .get_mut(id.0)
            .ok_or(ContactError::UnknownBody { id: id.0 })?;
        if !force_frame_n
            .iter()
            .chain(torque_frame_nm.iter())
            .all(|x| x.is_finite())
        {
            return Err(ContactError::NonFinite {
                body: entry.name.clone(),
                what: "applied force/torque".to_string(),
                t_s,
                detail: format!("force {force_frame_n:?} N, torque {torque_frame_nm:?} N m"),
            });
        }
        let load = entry.load.get_or_insert_with(Load::default);
        load.force_frame_n += force_frame_n;
        load.torque_frame_nm += torque_frame_nm;
        Ok(())
    }

    /// Like [`ContactWorld::apply_force`] with the force applied at a point (contact frame),
    /// which adds the torque `(p - r_com) x F` about the centre of mass.
    pub fn apply_force_at_point(
        &mut self,
        id: ContactBodyId,
        force_frame_n: Vector3<f64>,
        point_frame_m: Vector3<f64>,
    ) -> Result<(), ContactError> {
        let r_com = self.state(id)?.r_frame_m;
        let torque = (point_frame_m - r_com).cross(&force_frame_n);
        self.apply_force(id, force_frame_n, torque)
    }

    /// Advances the world by `dt_s`, cut into equal sub-steps of at most
    /// [`ContactParams::substep_dt_s`]. Loads from [`ContactWorld::apply_force`] act
    /// (constant) over the whole step and are cleared afterwards.
    ///
    /// On error (a state went non-finite) the world must be discarded.
    pub fn step(&mut self, dt_s: f64) -> Result<StepReport, ContactError> {
        self.step_with(dt_s, self.params.substep_dt_s)
    }

    /// [`ContactWorld::step`] with sub-steps of at most `max_substep_s` instead of
    /// [`ContactParams::substep_dt_s`]: for free flight with nothing near contact (the
    /// docking mechanism's approach), where the short sub-steps buy nothing.
    pub fn step_with(&mut self, dt_s: f64, max_substep_s: f64) -> Result<StepReport, ContactError> {
        if !(max_substep_s.is_finite() && max_substep_s > 0.0) {
            return Err(ContactError::InvalidParameter {
                what: "max_substep_s".to_string(),
                reason: format!("sub-step length {max_substep_s} s must be > 0"),
            });
        }
        if !(dt_s.is_finite() && dt_s > 0.0) {
            return Err(ContactError::InvalidParameter {
                what: "dt_s".to_string(),
                reason: format!("step length {dt_s} s must be > 0"),
            });
        }
        let n = (dt_s / max_substep_s).ceil();
        if n > 1.0e7 {
            return Err(ContactError::InvalidParameter {
                what: "dt_s".to_string(),
                reason: format!("step length {dt_s} s needs {n} sub-steps (limit 1e7)"),
            });
        }
        let substeps = (n as usize).max(1);
        let h_s = dt_s / substeps as f64;
        self.integration.dt = h_s;
        self.apply_loads();
        let mut acc = StepAccumulator::default();
        for _ in 0..substeps {
            let pre = self.kinematics();
            self.pipeline.step(
                Vector::ZERO,
                &self.integration,
                &mut self.islands,
                &mut self.broad_phase,
                &mut self.narrow_phase,
                &mut self.rigid_bodies,
                &mut self.colliders,
                &mut self.impulse_joints,
                &mut self.multibody_joints,
                &mut self.soft_bodies,
                &mut self.ccd,
                &(),
                &(),
            );
            if let Some(h) = self.pipeline.quarantine().bodies().first() {
                let body = self.name_of(*h);
                self.clear_loads();
                return Err(ContactError::Quarantined {
                    body,
                    t_s: self.t_s + dt_s,
                });
            }
            let contacts = self.collect_contacts();
            let post = self.kinematics();
            let bounces = self.restitution.after_substep(
                &pre,
                &post,
                &contacts,
                self.params.restitution_threshold_m_s,
            );
            acc.add_substep(h_s, &contacts);
            for (key, bounce) in &bounces {
                let p = bounce.p_frame_m;
                let j = bounce.n_frame * bounce.impulse_n_s;
                let (ha, hb) = (self.entries[key.0.0].handle, self.entries[key.1.0].handle);
                self.rigid_bodies[ha].apply_impulse_at_point(
                    vec_to_rapier(&-j),
                    vec_to_rapier(&p),
                    true,
                );
                self.rigid_bodies[hb].apply_impulse_at_point(
                    vec_to_rapier(&j),
                    vec_to_rapier(&p),
                    true,
                );
                acc.add_bounce(*key, bounce);
            }
        }
        self.clear_loads();
        self.t_s += dt_s;
        for i in 0..self.entries.len() {
            let id = ContactBodyId(i);
            self.state(id)?
                .check_finite(&self.entries[i].name, self.t_s)?;
        }
        Ok(acc.finish(&mut self.touching, self.t_s, dt_s, substeps))
    }

    /// The smallest distance between any collider of body `a` and any collider of body `b`
    /// now (m; 0 when they touch or overlap, infinite when either has none). The colliders
    /// are placed from their bodies' poses now (rapier moves them only inside a step, so a
    /// state just set would otherwise be seen at its old place).
    pub fn clearance_m(&self, a: ContactBodyId, b: ContactBodyId) -> Result<f64, ContactError> {
        let (ha, hb) = (self.entry(a)?.handle, self.entry(b)?.handle);
        let placed = |body: RigidBodyHandle, c: ColliderHandle| {
            let c = &self.colliders[c];
            let pose = match c.position_wrt_parent() {
                Some(rel) => *self.rigid_bodies[body].position() * *rel,
                None => *c.position(),
            };
            (pose, c.shape())
        };
        let mut best = f64::INFINITY;
        for &ca in self.rigid_bodies[ha].colliders() {
            for &cb in self.rigid_bodies[hb].colliders() {
                let ((p1, s1), (p2, s2)) = (placed(ha, ca), placed(hb, cb));
                let d = rapier3d_f64::parry::query::distance(&p1, s1, &p2, s2).map_err(|_| {
                    ContactError::InvalidParameter {
                        what: format!("colliders of bodies {a} and {b}"),
                        reason: "no distance query for this shape pair".to_string(),
                    }
                })?;
                best = best.min(d.distance);
            }
        }
        Ok(best)
    }

    /// Centre of mass and velocities of every body (indexed by body id).
    fn kinematics(&self) -> Vec<BodyKinematics> {
        self.entries
            .iter()
            .map(|e| {
                let rb = &self.rigid_bodies[e.handle];
                let pose = rb.position();
                BodyKinematics {
                    com_frame_m: vec_from_rapier(
                        pose.translation + pose.rotation * rb.local_center_of_mass(),
                    ),
                    v_frame_m_s: vec_from_rapier(rb.linvel()),
                    omega_frame_rad_s: vec_from_rapier(rb.angvel()),
                }
            })
            .collect()
    }

    fn name_of(&self, handle: RigidBodyHandle) -> String {
        self.by_handle.get(&handle).map_or_else(
            || "<unknown>".to_string(),
            |id| self.entries[id.0].name.clone(),
        )
    }

    fn apply_loads(&mut self) {
        for e in &self.entries {
            if let Some(load) = e.load {
                let rb = &mut self.rigid_bodies[e.handle];
                rb.reset_forces(false);
                rb.reset_torques(false);
                rb.add_force(vec_to_rapier(&load.force_frame_n), true);
                rb.add_torque(vec_to_rapier(&load.torque_frame_nm), true);
            }
        }
    }

    fn clear_loads(&mut self) {
        for e in &mut self.entries {
            if e.load.take().is_some() {
                let rb = &mut self.rigid_bodies[e.handle];
                rb.reset_forces(false);
                rb.reset_torques(false);
            }
        }
    }

    /// Reads the normal impulses the solver applied during the last sub-step.
    fn collect_contacts(&self) -> BTreeMap<(ContactBodyId, ContactBodyId), SubstepPair> {
        let mut out: BTreeMap<(ContactBodyId, ContactBodyId), SubstepPair> = BTreeMap::new();
        let body_of = |c| {
            self.colliders
                .get(c)
                .and_then(|c| c.parent())
                .and_then(|h| self.by_handle.get(&h).copied())
        };
        for pair in self.narrow_phase.contact_pairs() {
            let (Some(b1), Some(b2)) = (body_of(pair.collider1), body_of(pair.collider2)) else {
                continue;
            };
            // Orient everything from the smaller id `a` to the larger `b`.
            let (key, sign) = if b1 < b2 {
                ((b1, b2), 1.0)
            } else {
                ((b2, b1), -1.0)
            };
            let restitution = 0.5
                * (self
                    .collider_restitution
                    .get(&pair.collider1)
                    .copied()
                    .unwrap_or(0.0)
                    + self
                        .collider_restitution
                        .get(&pair.collider2)
                        .copied()
                        .unwrap_or(0.0));
            for m in pair.solver_manifolds() {
                let n_frame = vec_from_rapier(m.data.normal) * sign;
                for sc in &m.data.solver_contacts {
                    let idx = sc.contact_indices()[0] as usize;
                    let Some(tracked) = m.points.get(idx) else {
                        continue;
                    };
                    let impulse = tracked.data.impulse;
                    if impulse == 0.0 {
                        continue;
                    }
                    let (p1, p2) = m.data.solver_contact_world_points(sc, &self.rigid_bodies);
                    let entry = out.entry(key).or_default();
                    entry.normal_impulse_n_s += impulse;
                    // The normal points from collider 1 to collider 2: the contact pushes
                    // collider 1's body along -normal.
                    let p_frame_m = vec_from_rapier((p1 + p2) * 0.5);
                    let j_on_a = -n_frame * impulse;
                    entry.impulse_on_a_frame_n_s += j_on_a;
                    entry.moment_on_a_frame_n_m_s += p_frame_m.cross(&j_on_a);
                    entry.points.push(ContactPoint {
                        p_frame_m,
                        n_frame,
                        normal_impulse_n_s: impulse,
                        separation_m: tracked.dist,
                    });
                    entry.restitution.push(restitution);
                }
            }
        }
        out
    }
}

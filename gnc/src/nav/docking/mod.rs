//! 9.10.1 Docking and Undocking Navigation (Submittal 5, Blanchard & Levine; part3 digest
//! 6): relative position and attitude of the target from the azimuth/elevation of three or
//! four light sources, with rates by f-cycle differencing.
//!
//! The seed's shuttle docking axis is body +X; a vehicle whose docking port points another
//! way gives that axis in [`DockingNavConfig::docking_axis_body`], and the operating cone is
//! measured about it.

pub mod filter;
pub mod ident;
pub mod layout;
pub mod solve;

use crate::GncError;
use crate::io::{DockingSensorFrame, DockingSensorMount};
use crate::nav::counters::MarkCounters;
use crate::nav::error::RejectReason;
use ident::identify_four;
use layout::source_positions_target;
use nalgebra::{Matrix3, Rotation3, SMatrix, UnitQuaternion, Vector3};
use solve::{attitude_from_triad, range_solutions, refine_pose, rotation_angles};
use std::collections::VecDeque;

/// Which third source completes the triangle with 1 and 3 (the seed's indicator p).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SourceSet {
    /// p = 2 (K = 0.4): the short baseline, for close range when 4 leaves the field.
    P2,
    /// p = 4 (K = 2.5): the long baseline, more accurate at long range.
    P4,
    /// p = 4 when four sources are identified, otherwise whatever three are seen.
    Auto,
}

/// Configuration of docking navigation (values not in the seed are [ASSUMED]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DockingNavConfig {
    /// Scale factor rho of the source layout, m (no value in the seed; recommended 1 m, so
    /// the pattern spans 2.5 m and fits a docking target of shuttle-payload size).
    pub rho_m: f64,
    /// Position of the shuttle's docking hatch (the reference point of r_S), body axes, m;
    /// the seed's y_S is this minus the sensor position.
    pub hatch_body_m: Vector3<f64>,
    /// z_T: source 1 to the target hatch, target axes, m (vehicle file).
    pub z_t_m: Vector3<f64>,
    /// Source-set indicator p.
    pub source_set: SourceSet,
    /// f: cycles spanned by the rate differencing (recommended 5).
    pub rate_cycles: usize,
    /// epsilon: tolerance on Delta r = s1 - r1 of the range solution, m (recommended
    /// 1e-6 m).
    pub tol_m: f64,
    /// Operating cone: the shuttle docking axis ([`Self::docking_axis_body`]) within this of
    /// the target docking axis X_T [DOC: 30 deg]. Solutions outside are rejected.
    pub max_cone_rad: f64,
    /// Unit docking axis of the shuttle, body axes: the seed's shuttle X axis, the axis the
    /// operating cone is measured about. Seed default +X; a vehicle whose docking port points
    /// elsewhere (the orbiter's is body -z, `vehicles/orbiter.toml [docking] axis`) gives its
    /// port axis here. The target's X_T points away from the shuttle along it when aligned.
    pub docking_axis_body: Vector3<f64>,
    /// Collinearity tolerance of the identification (see [`ident::Identification`];
    /// recommended 0.05).
    pub collinearity_tol: f64,
    /// Least-squares refinement of the pose over all identified sources (recommended
    /// true; false gives the seed's pure three-source solution).
    pub refine: bool,
    /// 1-sigma angular noise of one azimuth/elevation reading, rad, used only to scale the
    /// pose covariance of the solution (recommended 2e-4 rad [ASSUMED], a CCD docking
    /// sensor of ~0.01 deg).
    pub sigma_angle_rad: f64,
}

impl Default for DockingNavConfig {
    fn default() -> Self {
        Self {
            rho_m: 1.0,
            hatch_body_m: Vector3::zeros(),
            z_t_m: Vector3::zeros(),
            source_set: SourceSet::Auto,
            rate_cycles: 5,
            tol_m: 1e-6,
            max_cone_rad: 30f64.to_radians(),
            docking_axis_body: Vector3::x(),
            collinearity_tol: 0.05,
            refine: true,
            sigma_angle_rad: 2e-4,
        }
    }
}

/// One docking-navigation solution (9.10.1 outputs [DOC]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DockingSolution {
    /// Time of the frame, s.
    pub t_s: f64,
    /// r_S: target hatch relative to the shuttle hatch, shuttle body axes, m.
    pub r_hatch_body_m: Vector3<f64>,
    /// d r_S / dt by f-cycle differencing, m/s (`None` on the first cycle).
    pub v_hatch_body_mps: Option<Vector3<f64>>,
    /// M: shuttle body to target axes (`v_target = m * v_body`).
    pub m_body_to_target: Matrix3<f64>,
    /// The same as a quaternion (project convention `v_target = q * v_body`).
    pub q_body_to_target: UnitQuaternion<f64>,
    /// gamma = (g1, g2, g3): M = R_z(g3) R_y(g2) R_x(g1), rad.
    pub gamma_rad: Vector3<f64>,
    /// d gamma / dt, rad/s (`None` on the first cycle).
    pub gamma_dot_radps: Option<Vector3<f64>>,
    /// Sensor-to-source ranges r1..r4 (r4 or r2 0 when not solved for), m.
    pub ranges_m: [f64; 4],
    /// Position of source 1 relative to the sensor, body axes, m.
    pub r_source1_body_m: Vector3<f64>,
    /// Angle between the shuttle docking axis (`docking_axis_body`) and the target docking
    /// axis X_T, rad.
    pub cone_angle_rad: f64,
    /// Sighting index of sources 1..4 (`usize::MAX` if not seen).
    pub identification: [usize; 4],
    /// RMS angular residual of the fit, rad.
    pub residual_rms_rad: f64,
    /// Covariance of (source-1 position in body axes m, attitude error rad about body
    /// axes) from the least-squares fit, scaled by `sigma_angle_rad^2` (refined solutions
    /// only).
    pub covariance_pose: Option<SMatrix<f64, 6, 6>>,
    /// More than one admissible solution existed (three-source case); the one nearest the
    /// previous solution (or, without one, nearest the operating-cone axis) was taken.
    pub ambiguous: bool,
}

/// Docking navigation (9.10.1).
#[derive(Debug, Clone)]
pub struct DockingNav {
    /// Configuration.
    pub config: DockingNavConfig,
    history: VecDeque<(f64, Vector3<f64>, Vector3<f64>)>,
    last_pose: Option<(Vector3<f64>, Matrix3<f64>)>,
    /// Frames solved (accepted) and rejected by reason.
    pub counters: MarkCounters,
    layout: [Vector3<f64>; 4],
}

struct Candidate {
    t: Vector3<f64>,
    m: Matrix3<f64>,
    ranges: [f64; 4],
    err: f64,
    cone: f64,
    info: Option<SMatrix<f64, 6, 6>>,
}

const ROUTINE: &str = "nav::docking";

/// Tolerance on the norm of [`DockingNavConfig::docking_axis_body`].
const AXIS_NORM_TOL: f64 = 1e-6;

impl DockingNavConfig {
    /// Checks the values the solution depends on: `rho_m`, `tol_m` and `max_cone_rad`
    /// positive and finite (the cone at most pi), `sigma_angle_rad` not negative, and
    /// `docking_axis_body` a unit vector (norm within 1e-6 of 1; its norm is reported).
    ///
    /// # Errors
    /// [`GncError::NavConfig`] naming the first bad field.
    pub fn validate(&self) -> Result<(), GncError> {
        let bad = |name: &'static str, value: f64, reason: &'static str| {
            Err(GncError::NavConfig {
                routine: ROUTINE,
                name,
                value,
                reason,
            })
        };
        for (name, v) in [
            ("rho_m", self.rho_m),
            ("tol_m", self.tol_m),
            ("max_cone_rad", self.max_cone_rad),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return bad(name, v, "must be positive and finite");
            }
        }
        if self.max_cone_rad > std::f64::consts::PI {
            return bad("max_cone_rad", self.max_cone_rad, "must be at most pi");
        }
        if !(self.sigma_angle_rad.is_finite() && self.sigma_angle_rad >= 0.0) {
            return bad(
                "sigma_angle_rad",
                self.sigma_angle_rad,
                "must be >= 0 and finite",
            );
        }
        let n = self.docking_axis_body.norm();
        if !(n.is_finite() && (n - 1.0).abs() <= AXIS_NORM_TOL) {
            return bad(
                "docking_axis_body",
                n,
                "must be a unit vector (the value is its norm)",
            );
        }
        Ok(())
    }
}

impl DockingNav {
    /// A docking navigator after [`DockingNavConfig::validate`].
    ///
    /// # Errors
    /// The first invalid configuration value ([`GncError::NavConfig`]).
    pub fn try_new(config: DockingNavConfig) -> Result<Self, GncError> {
        config.validate()?;
        Ok(Self::new(config))
    }

    /// A docking navigator; the configuration is not checked (see [`Self::try_new`]): a
    /// docking axis that is not a unit vector distorts the cone angle (a zero or NaN axis
    /// rejects every frame as `Geometry`).
    #[must_use]
    pub fn new(config: DockingNavConfig) -> Self {
        Self {
            layout: source_positions_target(config.rho_m),
            config,
            history: VecDeque::new(),
            last_pose: None,
            counters: MarkCounters::default(),
        }
    }

    /// Forget the rate history (after a gap or when docking navigation restarts).
    pub fn reset_rates(&mut self) {
        self.history.clear();
        self.last_pose = None;
    }

    /// Angle between the docking axis and the target's X_T for `m` (body to target).
    fn cone_angle(&self, m: &Matrix3<f64>) -> f64 {
        let x_t_body = m.transpose() * Vector3::x();
        self.config
            .docking_axis_body
            .dot(&x_t_body)
            .clamp(-1.0, 1.0)
            .acos()
    }

    fn reject(&mut self, r: RejectReason) -> Result<DockingSolution, RejectReason> {
        self.counters.record_reject(r);
        Err(r)
    }

    /// Solve one frame: identification, ranges, attitude, hatch vector and rates.
    ///
    /// # Errors
    /// The [`RejectReason`] (counted): invalid status, non-finite or out-of-range angles,
    /// fewer than 3 sightings (`Missing`), no identification or no admissible solution
    /// (`Geometry`).
    pub fn update(
        &mut self,
        frame: &DockingSensorFrame,
        mount: &DockingSensorMount,
    ) -> Result<DockingSolution, RejectReason> {
        if !frame.status.is_valid() {
            return self.reject(RejectReason::SensorInvalid);
        }
        if !frame.t_s.is_finite() {
            return self.reject(RejectReason::BadTimeTag);
        }
        if let Some(&(t_last, _, _)) = self.history.back()
            && frame.t_s <= t_last
        {
            return self.reject(RejectReason::BadTimeTag);
        }
        let mut los = Vec::with_capacity(frame.sightings.len());
        for s in &frame.sightings {
            if !(s.azimuth_rad.is_finite() && s.elevation_rad.is_finite()) {
                return self.reject(RejectReason::NonFinite);
            }
            if s.elevation_rad.abs() > std::f64::consts::FRAC_PI_2
                || s.azimuth_rad.abs() > std::f64::consts::PI
            {
                return self.reject(RejectReason::OutOfRange);
            }
            los.push(mount.q_body_to_sensor.inverse() * s.los_sensor());
        }
        if los.len() < 3 {
            return self.reject(RejectReason::Missing);
        }
        let Some((cand, ident, ambiguous)) = self.solve(&los) else {
            return self.reject(RejectReason::Geometry);
        };
        self.counters.accepted += 1;
        self.last_pose = Some((cand.t, cand.m));
        let cfg = self.config;
        let r1_body = cand.t + mount.position_body_m;
        let r_hatch = r1_body - cfg.hatch_body_m + cand.m.transpose() * cfg.z_t_m;
        let gamma = rotation_angles(&cand.m);
        self.history.push_back((frame.t_s, r_hatch, gamma));
        while self.history.len() > cfg.rate_cycles.max(1) + 1 {
            self.history.pop_front();
        }
        let (v, gdot) = if self.history.len() >= 2 {
            let &(t0, r0, g0) = self.history.front().unwrap_or(&(frame.t_s, r_hatch, gamma));
            let dt = frame.t_s - t0;
            let dg = (gamma - g0).map(crate::nav::relative::geometry::wrap_pi);
            (Some((r_hatch - r0) / dt), Some(dg / dt))
        } else {
            (None, None)
        };
        Ok(DockingSolution {
            t_s: frame.t_s,
            r_hatch_body_m: r_hatch,
            v_hatch_body_mps: v,
            m_body_to_target: cand.m,
            q_body_to_target: UnitQuaternion::from_rotation_matrix(
                &Rotation3::from_matrix_unchecked(cand.m),
            ),
            gamma_rad: gamma,
            gamma_dot_radps: gdot,
            ranges_m: cand.ranges,
            r_source1_body_m: r1_body,
            cone_angle_rad: cand.cone,
            identification: ident,
            residual_rms_rad: cand.err,
            covariance_pose: cand.info.map(|i| i * cfg.sigma_angle_rad.powi(2)),
            ambiguous,
        })
    }

    /// Candidates from the triangle (1, 3, p) for given sighting indices.
    fn triangle(
        &self,
        los: &[Vector3<f64>],
        i1: usize,
        i3: usize,
        ip: usize,
        p: usize,
    ) -> Vec<Candidate> {
        let l = &self.layout;
        let (u1, u3, up) = (los[i1], los[i3], los[ip]);
        let c = [u1.dot(&u3), u1.dot(&up), u3.dot(&up)];
        let d = [
            (l[2] - l[0]).norm(),
            (l[p] - l[0]).norm(),
            (l[p] - l[2]).norm(),
        ];
        let mut out = Vec::new();
        for [r1, r3, rp] in range_solutions(c, d, p == 3, self.config.tol_m) {
            let (s1, s3, sp) = (u1 * r1, u3 * r3, up * rp);
            let Some(m) = attitude_from_triad(&(s3 - s1), &(sp - s1), &l[2], &l[p]) else {
                continue;
            };
            let cone = self.cone_angle(&m);
            let mut ranges = [0.0; 4];
            ranges[0] = r1;
            ranges[2] = r3;
            ranges[p] = rp;
            out.push(Candidate {
                t: s1,
                m,
                ranges,
                err: 0.0,
                cone,
                info: None,
            });
        }
        out
    }

    /// Predicted unit LOS of source k (0-based) for a candidate.
    fn predict(&self, c: &Candidate, k: usize) -> Vector3<f64> {
        (c.t + c.m.transpose() * self.layout[k]).normalize()
    }

    /// Range ordering r1 < r2 < r3 < r4 of the candidate's pattern.
    fn ordered(&self, c: &Candidate) -> bool {
        let r: Vec<f64> = (0..4)
            .map(|k| (c.t + c.m.transpose() * self.layout[k]).norm())
            .collect();
        r.windows(2).all(|w| w[0] < w[1])
    }

    fn admissible(&self, c: &Candidate) -> bool {
        self.ordered(c) && c.cone <= self.config.max_cone_rad
    }

    /// [RECON] A four-source solution that fits all four sightings (angular residual within
    /// 5 `sigma_angle_rad`, at least 1e-9 rad) with the ranges ordered, but outside the
    /// operating cone: the target really is off the cone, and the frame is rejected rather
    /// than handed to the three-source fallback, which would find a spurious in-cone
    /// solution from three of the four sightings.
    fn consistent_off_cone(&self, c: &Candidate) -> bool {
        let tol = (5.0 * self.config.sigma_angle_rad).max(1e-9);
        self.ordered(c) && c.cone > self.config.max_cone_rad && c.err <= tol
    }

    fn solve(&self, los: &[Vector3<f64>]) -> Option<(Candidate, [usize; 4], bool)> {
        let n = los.len();
        let mut best: Option<(Candidate, [usize; 4], bool)> = None;
        let mut off_cone = false;
        let mut consider = |c: Candidate, ident: [usize; 4], amb: bool| {
            if best
                .as_ref()
                .is_none_or(|b| (c.err, c.cone) < (b.0.err, b.0.cone))
            {
                best = Some((c, ident, amb));
            }
        };
        if n >= 4 {
            // every 4-subset (spurious detections); the identification picks the roles
            let idx: Vec<usize> = (0..n).collect();
            for a in 0..n {
                for b in a + 1..n {
                    for c in b + 1..n {
                        for d in c + 1..n {
                            let sub = [idx[a], idx[b], idx[c], idx[d]];
                            let four = [los[sub[0]], los[sub[1]], los[sub[2]], los[sub[3]]];
                            let Some(id) =
                                identify_four(&four, self.config.collinearity_tol, (0.04, 0.5))
                            else {
                                continue;
                            };
                            let order = id.order.map(|k| sub[k]);
                            if let Some(c) = self.solve_identified(los, &order) {
                                if self.admissible(&c) {
                                    consider(c, order, false);
                                } else if self.consistent_off_cone(&c) {
                                    off_cone = true;
                                }
                            }
                        }
                    }
                }
            }
            if best.is_some() {
                return best;
            }
            if n > 4 || off_cone {
                return None;
            }
        }
        // three sightings (or four without a fitting identification): try every role assignment
        // to (1, 3, p) and both p, keep the admissible solutions.
        let mut admissible: Vec<(Candidate, [usize; 4])> = Vec::new();
        let trip: Vec<[usize; 3]> = perms3(n);
        for [i1, i3, ip] in trip {
            for p in [1usize, 3] {
                if self.config.source_set == SourceSet::P2 && p == 3 {
                    continue;
                }
                if self.config.source_set == SourceSet::P4 && p == 1 {
                    continue;
                }
                for c in self.triangle(los, i1, i3, ip, p) {
                    if self.admissible(&c) {
                        let mut order = [usize::MAX; 4];
                        order[0] = i1;
                        order[2] = i3;
                        order[p] = ip;
                        admissible.push((c, order));
                    }
                }
            }
        }
        let amb = admissible.len() > 1;
        // [RECON] disambiguation: nearest the previous pose when there is one (the pattern
        // moves little between cycles), otherwise nearest the cone axis.
        let key = |c: &Candidate| match self.last_pose {
            Some((t, m)) => (c.t - t).norm() / t.norm().max(1e-3) + (c.m - m).norm(),
            None => c.cone,
        };
        admissible
            .into_iter()
            .min_by(|a, b| key(&a.0).total_cmp(&key(&b.0)))
            .map(|(mut c, order)| {
                if self.config.refine {
                    let (l, p): (Vec<_>, Vec<_>) = order
                        .iter()
                        .enumerate()
                        .filter(|(_, i)| **i != usize::MAX)
                        .map(|(k, &i)| (los[i], self.layout[k]))
                        .unzip();
                    let (t, m, rms, info) = refine_pose(&l, &p, c.t, c.m);
                    c.t = t;
                    c.m = m;
                    c.err = rms;
                    c.info = info;
                    c.cone = self.cone_angle(&m);
                }
                (c, order, amb)
            })
    }

    /// Solve with the four roles known: triangle (1, 3, p), root chosen by the fourth
    /// source, then the optional refinement over all four. The caller checks admissibility.
    fn solve_identified(&self, los: &[Vector3<f64>], order: &[usize; 4]) -> Option<Candidate> {
        let p = match self.config.source_set {
            SourceSet::P2 => 1,
            SourceSet::P4 | SourceSet::Auto => 3,
        };
        let other = if p == 3 { 1 } else { 3 };
        let mut best: Option<Candidate> = None;
        for mut c in self.triangle(los, order[0], order[2], order[p], p) {
            let u = self.predict(&c, other);
            c.err = (u - los[order[other]]).norm();
            if best.as_ref().is_none_or(|b| c.err < b.err) {
                best = Some(c);
            }
        }
        let mut c = best?;
        for k in 0..4 {
            c.ranges[k] = (c.t + c.m.transpose() * self.layout[k]).norm();
        }
        if self.config.refine {
            let l: Vec<_> = order.iter().map(|&i| los[i]).collect();
            let (t, m, rms, info) = refine_pose(&l, &self.layout, c.t, c.m);
            c.t = t;
            c.m = m;
            c.err = rms;
            c.info = info;
            for k in 0..4 {
                c.ranges[k] = (t + m.transpose() * self.layout[k]).norm();
            }
        }
        c.cone = self.cone_angle(&c.m);
        Some(c)
    }
}

/// All ordered triples of distinct indices below n.
fn perms3(n: usize) -> Vec<[usize; 3]> {
    let mut v = Vec::new();
    for a in 0..n {
        for b in 0..n {
            for c in 0..n {
                if a != b && b != c && a != c {
                    v.push([a, b, c]);
                }
            }
        }
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn config_validate_rejects_a_non_unit_docking_axis() {
        assert!(DockingNavConfig::default().validate().is_ok());
        let cfg = DockingNavConfig {
            docking_axis_body: Vector3::new(0.0, 0.0, -2.0),
            ..DockingNavConfig::default()
        };
        match DockingNav::try_new(cfg) {
            Err(GncError::NavConfig { name, value, .. }) => {
                assert_eq!(name, "docking_axis_body");
                assert_eq!(value, 2.0);
            }
            other => panic!("{other:?}"),
        }
        let nan = DockingNavConfig {
            docking_axis_body: Vector3::new(f64::NAN, 0.0, 0.0),
            ..DockingNavConfig::default()
        };
        assert!(nan.validate().is_err());
        let cone = DockingNavConfig {
            max_cone_rad: 0.0,
            ..DockingNavConfig::default()
        };
        assert!(cone.validate().is_err());
    }

    #[test]
    fn cone_angle_is_measured_about_the_configured_axis() {
        // Target X_T along body -z (m maps body -z to target x).
        let m = Matrix3::new(0.0, 0.0, -1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0);
        let seed = DockingNav::new(DockingNavConfig::default());
        assert!((seed.cone_angle(&m) - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        let port = DockingNav::new(DockingNavConfig {
            docking_axis_body: -Vector3::z(),
            ..DockingNavConfig::default()
        });
        assert!(port.cone_angle(&m).abs() < 1e-7);
    }
}

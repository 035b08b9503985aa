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
    /// \[RECON\] Gate of the three-source ambiguity test, a chi-square value on the six
    /// pose errors (position m, attitude rad) normalised by their variances (recommended
    /// 22.46, the 0.999 quantile for 6 degrees of freedom). Two admissible three-source
    /// solutions closer than this (under the sum of their covariances) are the same
    /// solution within noise; farther apart, the frame is ambiguous and a solution is
    /// given only when exactly one lies within this of the prior
    /// ([`DockingNav::update_with_prior`]).
    pub ambiguity_gate: f64,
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
            ambiguity_gate: 22.46,
        }
    }
}

/// \[RECON\] A predicted pose for [`DockingNav::update_with_prior`] (normally the docking
/// filter's prediction to the frame time, [`filter::DockingEstimate::pose_prior`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PosePrior {
    /// Predicted `r_S`: target hatch relative to the shuttle hatch, body axes, m.
    pub r_hatch_body_m: Vector3<f64>,
    /// Predicted M: body to target axes.
    pub m_body_to_target: Matrix3<f64>,
    /// 1-sigma of `r_hatch_body_m` per axis, m (positive).
    pub sigma_position_m: f64,
    /// 1-sigma of the attitude per axis, rad (positive).
    pub sigma_attitude_rad: f64,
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
    /// More than one admissible solution, distinct beyond noise, existed (three-source
    /// case) and the prior resolved it: exactly one lay within the ambiguity gate of it
    /// ([`DockingNav::update_with_prior`]).
    pub ambiguous: bool,
}

/// Docking navigation (9.10.1).
#[derive(Debug, Clone)]
pub struct DockingNav {
    /// Configuration.
    pub config: DockingNavConfig,
    history: VecDeque<(f64, Vector3<f64>, Vector3<f64>)>,
    /// Frames solved (accepted) and rejected by reason.
    pub counters: MarkCounters,
    /// Of the `Geometry` rejections, the ambiguous three-source frames: two or more
    /// admissible solutions distinct beyond noise that no prior (or not exactly one within
    /// the gate of the prior) resolved.
    pub ambiguous_rejected: u64,
    layout: [Vector3<f64>; 4],
}

struct Candidate {
    t: Vector3<f64>,
    m: Matrix3<f64>,
    ranges: [f64; 4],
    err: f64,
    cone: f64,
    info: Option<SMatrix<f64, 6, 6>>,
    /// Per-axis (position, attitude) variances, see [`Candidate::vars`].
    vars: (f64, f64),
}

/// What the solver found.
enum Solved {
    /// One solution (the flag: an ambiguity the prior resolved).
    One(Box<Candidate>, [usize; 4], bool),
    /// No admissible solution.
    None,
    /// Several admissible solutions distinct beyond noise, not resolved.
    Ambiguous,
}

/// Fallback variances of a candidate without a covariance (unrefined): none, so that it
/// merges only with a numerically identical one.
const NO_COVARIANCE_VAR: (f64, f64) = (1e-12, 1e-12);

impl Candidate {
    /// Mean per-axis variances of the position of source 1 (m^2) and of the attitude
    /// (rad^2): the fit's covariance (`info` times `sigma_angle_rad^2`), or
    /// [`NO_COVARIANCE_VAR`] without one.
    fn vars(&self) -> (f64, f64) {
        self.vars
    }
}

/// Mean per-axis (position, attitude) variances of a normal-matrix inverse scaled by the
/// angular variance `sigma2`.
fn info_vars(info: &Option<SMatrix<f64, 6, 6>>, sigma2: f64) -> (f64, f64) {
    match info {
        Some(i) => {
            let v_t = i.fixed_view::<3, 3>(0, 0).trace() / 3.0 * sigma2;
            let v_a = i.fixed_view::<3, 3>(3, 3).trace() / 3.0 * sigma2;
            if v_t.is_finite() && v_a.is_finite() && v_t >= 0.0 && v_a >= 0.0 {
                (v_t.max(NO_COVARIANCE_VAR.0), v_a.max(NO_COVARIANCE_VAR.1))
            } else {
                NO_COVARIANCE_VAR
            }
        }
        None => NO_COVARIANCE_VAR,
    }
}

/// Normalised squared difference between candidate `c` and the pose (`t`, `m`) whose
/// per-axis variances are `vars` (position m^2, attitude rad^2): the position difference
/// over the sum of the position variances plus the attitude difference (rotation angle)
/// over the sum of the attitude variances.
fn pose_distance2(c: &Candidate, t: Vector3<f64>, m: &Matrix3<f64>, vars: (f64, f64)) -> f64 {
    let (cv_t, cv_a) = c.vars();
    let dt2 = (c.t - t).norm_squared();
    let dphi = Rotation3::from_matrix_unchecked(m.transpose() * c.m).angle();
    dt2 / (cv_t + vars.0).max(1e-300) + dphi * dphi / (cv_a + vars.1).max(1e-300)
}

const ROUTINE: &str = "nav::docking";

/// Tolerance on the norm of [`DockingNavConfig::docking_axis_body`].
const AXIS_NORM_TOL: f64 = 1e-6;

impl DockingNavConfig {
    /// Checks the values the solution depends on: `rho_m`, `tol_m` and `max_cone_rad`
    /// positive and finite (the cone at most pi), `sigma_angle_rad` not negative,
    /// `ambiguity_gate` positive and finite, and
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
        if !(self.ambiguity_gate.is_finite() && self.ambiguity_gate > 0.0) {
            return bad(
                "ambiguity_gate",
                self.ambiguity_gate,
                "must be positive and finite",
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
            counters: MarkCounters::default(),
            ambiguous_rejected: 0,
        }
    }

    /// Forget the rate history (after a gap or when docking navigation restarts).
    pub fn reset_rates(&mut self) {
        self.history.clear();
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

    /// Solve one frame without a prior: identification, ranges, attitude, hatch vector and
    /// rates; an ambiguous three-source frame is rejected (see
    /// [`Self::update_with_prior`]).
    ///
    /// # Errors
    /// As [`Self::update_with_prior`].
    pub fn update(
        &mut self,
        frame: &DockingSensorFrame,
        mount: &DockingSensorMount,
    ) -> Result<DockingSolution, RejectReason> {
        self.update_with_prior(frame, mount, None)
    }

    /// Solve one frame: identification, ranges, attitude, hatch vector and rates.
    ///
    /// Four (or more) sightings: the geometric identification (module [`ident`]) and the
    /// over-determined four-source solution, which is unique. Three sightings \[RECON\]
    /// (issue 4 point 4; close in, source 4 leaves the field of view): every assignment of
    /// the images to the roles (1, 3, p), p = 2 or 4, and every root of the range triangle
    /// is solved and refined; the admissible ones (ranges ordered, inside the operating
    /// cone) are merged where two agree within noise (normalised squared difference under
    /// the sum of their covariances within `ambiguity_gate`). One distinct solution is
    /// given. Several are an ambiguity: with a `prior` (the docking filter's prediction),
    /// the solution is given when exactly one of them lies within `ambiguity_gate` of the
    /// prior (position difference over the prior's and the solution's position variances
    /// plus attitude difference over theirs; `ambiguous` is then set) -- this is the
    /// source identification by prediction; otherwise, and always without a prior, the
    /// frame is rejected (`Geometry`, counted in [`Self::ambiguous_rejected`]) and nothing
    /// reaches the filter.
    ///
    /// # Errors
    /// The [`RejectReason`] (counted): invalid status, non-finite or out-of-range angles,
    /// fewer than 3 sightings (`Missing`), no identification, no admissible solution or an
    /// unresolved ambiguity (`Geometry`).
    pub fn update_with_prior(
        &mut self,
        frame: &DockingSensorFrame,
        mount: &DockingSensorMount,
        prior: Option<&PosePrior>,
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
        let cfg = self.config;
        // The prior in the solver's terms: source 1 relative to the sensor, body axes
        // (r_S = t + sensor - hatch + M^T z_T), with the position variance.
        let prior_t = prior.map(|p| {
            let t = p.r_hatch_body_m - mount.position_body_m + cfg.hatch_body_m
                - p.m_body_to_target.transpose() * cfg.z_t_m;
            (
                t,
                p.m_body_to_target,
                p.sigma_position_m.powi(2),
                p.sigma_attitude_rad.powi(2),
            )
        });
        let (cand, ident, ambiguous) = match self.solve(&los, prior_t) {
            Solved::One(c, id, amb) => (*c, id, amb),
            Solved::None => return self.reject(RejectReason::Geometry),
            Solved::Ambiguous => {
                self.ambiguous_rejected += 1;
                return self.reject(RejectReason::Geometry);
            }
        };
        self.counters.accepted += 1;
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
                vars: NO_COVARIANCE_VAR,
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

    fn solve(
        &self,
        los: &[Vector3<f64>],
        prior: Option<(Vector3<f64>, Matrix3<f64>, f64, f64)>,
    ) -> Solved {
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
            if let Some((c, id, amb)) = best {
                return Solved::One(Box::new(c), id, amb);
            }
            if n > 4 || off_cone {
                return Solved::None;
            }
        }
        // Three sightings (or four without a fitting identification): every role
        // assignment to (1, 3, p), both p, every root; keep the admissible solutions,
        // refined over the sources they use (so that each has its covariance).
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
                    let mut order = [usize::MAX; 4];
                    order[0] = i1;
                    order[2] = i3;
                    order[p] = ip;
                    let c = self.refined(los, &order, c);
                    if self.admissible(&c) {
                        admissible.push((c, order));
                    }
                }
            }
        }
        // Merge the solutions that agree within noise (keep the better fit).
        admissible.sort_by(|a, b| a.0.err.total_cmp(&b.0.err));
        let gate = self.config.ambiguity_gate;
        let mut distinct: Vec<(Candidate, [usize; 4])> = Vec::new();
        for (c, order) in admissible {
            if !distinct
                .iter()
                .any(|(d, _)| pose_distance2(&c, d.t, &d.m, d.vars()) <= gate)
            {
                distinct.push((c, order));
            }
        }
        match distinct.len() {
            0 => Solved::None,
            1 => {
                let (c, order) = distinct.swap_remove(0);
                Solved::One(Box::new(c), order, false)
            }
            _ => {
                // [RECON] Ambiguous: resolved only by a prior that exactly one fits.
                let Some((t_p, m_p, var_t, var_a)) = prior else {
                    return Solved::Ambiguous;
                };
                let mut fits = distinct
                    .into_iter()
                    .filter(|(c, _)| pose_distance2(c, t_p, &m_p, (var_t, var_a)) <= gate);
                match (fits.next(), fits.next()) {
                    (Some((c, order)), None) => Solved::One(Box::new(c), order, true),
                    _ => Solved::Ambiguous,
                }
            }
        }
    }

    /// The candidate refined over the sources of `order` (with its covariance), when
    /// `refine` is set.
    fn refined(&self, los: &[Vector3<f64>], order: &[usize; 4], mut c: Candidate) -> Candidate {
        if !self.config.refine {
            return c;
        }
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
        c.vars = info_vars(&info, self.config.sigma_angle_rad.powi(2));
        c.info = info;
        c.cone = self.cone_angle(&m);
        for (k, &i) in order.iter().enumerate() {
            if i != usize::MAX {
                c.ranges[k] = (t + m.transpose() * self.layout[k]).norm();
            }
        }
        c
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

    /// Noise-free sightings of `which` sources for source 1 at `t` (body axes, the sensor
    /// at the body origin, sensor axes = body axes) and attitude `m` (body to target).
    fn frame3(t: &Vector3<f64>, m: &Matrix3<f64>, which: &[usize]) -> DockingSensorFrame {
        let p = source_positions_target(1.0);
        DockingSensorFrame {
            t_s: 1.0,
            sightings: which
                .iter()
                .map(|&k| crate::io::SourceSighting::from_los(&(t + m.transpose() * p[k])))
                .collect(),
            status: crate::io::SensorStatus::Valid,
        }
    }

    fn mount0() -> DockingSensorMount {
        DockingSensorMount {
            q_body_to_sensor: UnitQuaternion::identity(),
            position_body_m: Vector3::zeros(),
        }
    }

    /// Poses 2-10 m out with up to 12 deg per axis and 10 % lateral offset (inside the cone).
    fn poses() -> impl Iterator<Item = (Vector3<f64>, Matrix3<f64>)> {
        let mut g = crate::rng::SplitMix64::new(31);
        (0..400).map(move |_| {
            let range = g.uniform_in(2.0, 10.0);
            let gam = Vector3::from_fn(|_, _| g.uniform_in(-0.2, 0.2));
            let m = (Rotation3::from_axis_angle(&Vector3::z_axis(), gam.z)
                * Rotation3::from_axis_angle(&Vector3::y_axis(), gam.y)
                * Rotation3::from_axis_angle(&Vector3::x_axis(), gam.x))
            .into_inner();
            let t = Vector3::new(
                range,
                g.uniform_in(-0.1, 0.1) * range,
                g.uniform_in(-0.1, 0.1) * range,
            );
            (t, m)
        })
    }

    #[test]
    fn three_sources_ambiguous_geometry_is_rejected_without_a_prior_and_resolved_with_one() {
        let cfg = DockingNavConfig {
            source_set: SourceSet::P2,
            ..DockingNavConfig::default()
        };
        let (mut ambiguous, mut unique) = (0, 0);
        for (t, m) in poses() {
            let f = frame3(&t, &m, &[0, 1, 2]);
            let mut nav = DockingNav::new(cfg);
            match nav.update(&f, &mount0()) {
                Ok(sol) => {
                    // A unique geometry: accepted, and it is the truth.
                    assert!((sol.r_hatch_body_m - t).norm() < 1e-6, "{t} {m}");
                    assert!(!sol.ambiguous);
                    unique += 1;
                }
                Err(RejectReason::Geometry) => {
                    assert_eq!(nav.ambiguous_rejected, 1, "{t} {m}");
                    ambiguous += 1;
                    // A prediction near the truth (3 cm, 0.3 deg off; sigma 5 cm, 0.5 deg)
                    // picks the true solution out of the candidates.
                    let near = PosePrior {
                        r_hatch_body_m: t + Vector3::new(0.03, 0.0, -0.03),
                        m_body_to_target: m * Rotation3::new(Vector3::new(0.0, 0.005, 0.0))
                            .into_inner(),
                        sigma_position_m: 0.05,
                        sigma_attitude_rad: 0.5f64.to_radians(),
                    };
                    let sol = nav
                        .update_with_prior(&frame3(&t, &m, &[0, 1, 2]), &mount0(), Some(&near))
                        .unwrap_or_else(|r| panic!("{r:?}: {t} {m}"));
                    assert!(sol.ambiguous);
                    assert!((sol.r_hatch_body_m - t).norm() < 1e-6);
                    // A prediction too vague to tell them apart: still rejected.
                    let vague = PosePrior {
                        sigma_position_m: 100.0,
                        sigma_attitude_rad: 3.0,
                        ..near
                    };
                    let mut nav = DockingNav::new(cfg);
                    assert_eq!(
                        nav.update_with_prior(&f, &mount0(), Some(&vague)),
                        Err(RejectReason::Geometry)
                    );
                    assert_eq!(nav.ambiguous_rejected, 1);
                }
                Err(r) => panic!("{r:?}"),
            }
        }
        println!("three sources: {unique} unique, {ambiguous} ambiguous of 400");
        assert!(ambiguous > 0 && unique > 0, "{ambiguous} {unique}");
    }

    #[test]
    fn three_sources_solution_within_noise_of_another_is_one_solution() {
        // Two candidates that differ by less than their noise are merged: the distance
        // test is normalised by the variances.
        let c = |dx: f64| Candidate {
            t: Vector3::new(5.0 + dx, 0.0, 0.0),
            m: Matrix3::identity(),
            ranges: [0.0; 4],
            err: 0.0,
            cone: 0.0,
            info: None,
            vars: (1e-4, 1e-6),
        };
        let a = c(0.0);
        assert!(pose_distance2(&c(0.01), a.t, &a.m, a.vars()) < 22.46);
        assert!(pose_distance2(&c(0.1), a.t, &a.m, a.vars()) > 22.46);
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

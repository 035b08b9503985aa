//! ACPS (reaction-control) jet table and jet selection.
//!
//! \[RECON\] The seed gives no jet layout or selection logic (part2 section 8). The runner
//! fills a [`JetTable`] from the vehicle file (`[[jets]]`, mapped to body axes and SI by the
//! lead); this module never sees the `vehicles` crate.
//!
//! Design (the Shuttle on-orbit DAP's table-driven jet select, simplified): at construction,
//! for each jet group ([`JetGroup::Primary`], [`JetGroup::Vernier`]) and for each of the 12
//! elementary commands (+-roll, +-pitch, +-yaw, +-x, +-y, +-z), every subset of at most
//! [`JetSelectConfig::rotation_jets`] (rotation) or [`JetSelectConfig::translation_jets`]
//! (translation) jets of that group is scored and the best is stored:
//! * rotation about axis k, sense s: feasible if the on-axis angular acceleration
//!   `s alpha_k > 0` and the cross-axis coupling `|alpha_other| <= max_cross_coupling s alpha_k`;
//!   the feasible set with the largest `s alpha_k` wins (ties within 1 % go to the smaller
//!   linear acceleration, then to fewer jets);
//! * translation along k, sense s: feasible if `s a_k > 0` and
//!   `|a_other| <= max_cross_coupling s a_k` and at least
//!   [`JetSelectConfig::min_translation_efficiency`] of its thrust acts along the axis; the
//!   feasible set with the smallest rotational
//!   coupling `max_j (|alpha_j| / A_j) / (s a_k)` wins, where `A_j` is the rotation
//!   authority of axis j (the smaller of its two rotation sets' accelerations), i.e. the
//!   set whose torques the attitude law can cancel most easily per unit of translation
//!   (ties within 1 % go to the larger `s a_k`).
//!
//! Per cycle the DAP asks for (sense, on-time) per rotation axis and per translation axis;
//! [`JetSelector::combine`] merges the stored sets into one jet command list: a jet asked
//! for by several requests (a rotation and a translation set may share jets) gets the *sum*
//! of the on-times, so that the effects superpose as the laws assumed (each jet's impulse is
//! linear in its on-time). Where the sum would exceed the cycle, rotation has priority: the
//! rotation requests are merged first and the translation requests only fill the time left,
//! each set as a whole: its on-time is cut to the longest that every one of its jets can
//! still give at its duty weight, so a cut set keeps its torque balance (cut jet by jet, a
//! throttled fore-aft set turns into a torque the attitude law then fights, the start of a
//! runaway the Skylab station keeping showed with four-jet sets).
//! The per-cycle work is a table look-up, no search.
//!
//! Minimum on-times are the laws' business, not the merger's: every law raises the first
//! piece of a firing to the jets' minimum on-time, and a piece shorter than that is the tail
//! of a firing that began in an earlier cycle (the jet stays on across the cycle boundary).
//! The runner's jet model must treat a jet that was on at the end of the previous cycle as
//! continuing, not as a new (minimum-impulse) firing.
//!
//! Angular accelerations use the full inertia matrix estimate (`alpha = I^-1 tau`) and the
//! torques the centre-of-mass estimate (`tau = (p - cg) x F`), both inputs of
//! [`JetSelector::new`]; rebuild the selector when they change appreciably (tank depletion).

use crate::GncError;
use nalgebra::{Matrix3, Vector3};

/// Jet group (vehicle file `group = "primary" | "vernier"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum JetGroup {
    /// Primary RCS jets (Shuttle: 870 lbf, 80 ms minimum on-time).
    Primary,
    /// Vernier RCS jets (Shuttle: 24 lbf, 40 ms minimum on-time).
    Vernier,
}

/// One ACPS jet, in body axes and SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct JetSpec {
    /// Name (Shuttle convention, e.g. "F2U"), for telemetry.
    pub name: String,
    /// Position of the thrust point, body axes, m (same origin as the cg estimate).
    pub position_body_m: Vector3<f64>,
    /// Direction of the force on the vehicle (opposite the plume), body axes, unit.
    pub direction_body: Vector3<f64>,
    /// Vacuum thrust, N.
    pub thrust_n: f64,
    /// Minimum on-time (minimum impulse bit), s.
    pub min_on_time_s: f64,
    /// Group.
    pub group: JetGroup,
}

/// The vehicle's jet table.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct JetTable {
    /// All jets; commands refer to them by index.
    pub jets: Vec<JetSpec>,
}

/// Jet commands of one cycle: (jet index in the [`JetTable`], on-time from cycle start, s).
pub type JetCommands = Vec<(usize, f64)>;

/// Jet-selection thresholds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JetSelectConfig {
    /// Most jets in a rotation set. Recommended 2 (the Shuttle DAP's usual jets per axis for
    /// primary rotation; 1 for verniers is also sensible).
    pub rotation_jets: usize,
    /// Most jets in a translation set. Recommended 3 (one fore jet and a throttled aft pair,
    /// or the reverse: with the duty weights of [`JetSet::weights`] their torques cancel in
    /// pitch, yaw and roll at once; two jets can balance one axis only). Four would let the
    /// orbiter's canted forward down-firing pair translate without a side force: the Skylab
    /// mission then docked on seeds 21 and 6, but the docking approach from 1000 ft
    /// (`missions/docking_approach.toml`) docked on 4 of seeds 1..12 instead of 10, five
    /// of them dry of forward RCS and drifting into the drogue (issue 6).
    pub translation_jets: usize,
    /// Largest allowed ratio of off-axis to on-axis effect in a set. Recommended 0.5.
    pub max_cross_coupling: f64,
    /// Least share of a translation set's thrust (each jet's thrust times its duty weight,
    /// summed) that acts along the commanded axis. Recommended 0.5 (\[RECON\]): without it
    /// a set whose jets mostly oppose each other (the orbiter's up-firing F2U against its
    /// down-firing pair, 1 % of their thrust along -z) can win on torque balance alone and
    /// burn propellant for almost no velocity change.
    pub min_translation_efficiency: f64,
}

impl Default for JetSelectConfig {
    fn default() -> Self {
        Self {
            rotation_jets: 2,
            translation_jets: 3,
            max_cross_coupling: 0.5,
            min_translation_efficiency: 0.5,
        }
    }
}

/// A stored jet set and its effect when its jets fire for a commanded on-time, each jet for
/// its duty weight of it.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct JetSet {
    /// Jet indices (into the [`JetTable`]).
    pub jets: Vec<usize>,
    /// Duty weight of each jet in (0, 1]: the share of the commanded on-time it fires (1
    /// for every jet of a rotation set; below 1 for the jets a translation set throttles to
    /// cancel the torque of the others).
    pub weights: Vec<f64>,
    /// Angular acceleration, body axes, rad/s^2 (the weighted sum).
    pub angular_accel: Vector3<f64>,
    /// Linear acceleration, body axes, m/s^2 (the weighted sum).
    pub linear_accel: Vector3<f64>,
}

impl JetSet {
    /// True when no jet can produce this command.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.jets.is_empty()
    }

    /// Duty weight of the set's `i`-th jet (1 where none is stored).
    #[must_use]
    pub fn weight(&self, i: usize) -> f64 {
        self.weights.get(i).copied().unwrap_or(1.0)
    }
}

/// Per-axis request of one cycle: sense (-1, 0, +1) and on-time (s).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AxisFiring {
    /// Sense of the requested effect: -1, 0 or +1.
    pub u: i8,
    /// On-time from cycle start, s (0 when `u == 0`).
    pub on_time_s: f64,
}

impl AxisFiring {
    /// No firing.
    pub const OFF: AxisFiring = AxisFiring {
        u: 0,
        on_time_s: 0.0,
    };
}

/// Precomputed jet-selection tables.
#[derive(Debug, Clone, PartialEq)]
pub struct JetSelector {
    /// Per group (0 primary, 1 vernier), rotation sets `[axis][0: -, 1: +]`.
    rotation: [[[JetSet; 2]; 3]; 2],
    /// Per group, translation sets `[axis][0: -, 1: +]`.
    translation: [[[JetSet; 2]; 3]; 2],
    /// Minimum on-time of each jet, s.
    min_on: Vec<f64>,
}

fn group_index(g: JetGroup) -> usize {
    match g {
        JetGroup::Primary => 0,
        JetGroup::Vernier => 1,
    }
}

fn sense_index(u: i8) -> usize {
    usize::from(u > 0)
}

/// Visit every subset of `items` with 1..=k elements.
fn for_each_subset(items: &[usize], k: usize, f: &mut impl FnMut(&[usize])) {
    fn rec(
        items: &[usize],
        k: usize,
        start: usize,
        cur: &mut Vec<usize>,
        f: &mut impl FnMut(&[usize]),
    ) {
        if !cur.is_empty() {
            f(cur);
        }
        if cur.len() == k {
            return;
        }
        for i in start..items.len() {
            cur.push(items[i]);
            rec(items, k, i + 1, cur, f);
            cur.pop();
        }
    }
    let mut cur = Vec::with_capacity(k);
    rec(items, k, 0, &mut cur, f);
}

fn off_axis_norm(v: &Vector3<f64>, k: usize) -> f64 {
    let mut w = *v;
    w[k] = 0.0;
    w.norm()
}

/// One weighting of a translation subset ([`JetSelector::split_weightings`]): the jets whose bit is
/// set in `mask` fire for the duty weight `w`, the others at full on-time.
#[derive(Debug, Clone, Copy)]
struct Weighting {
    mask: usize,
    w: f64,
    alpha: Vector3<f64>,
    acc: Vector3<f64>,
}

impl Weighting {
    /// The duty weight of each of the subset's `n` jets.
    fn weights(&self, n: usize) -> Vec<f64> {
        (0..n)
            .map(|i| {
                if self.mask & (1 << i) != 0 {
                    self.w
                } else {
                    1.0
                }
            })
            .collect()
    }
}

impl JetSelector {
    /// Build the selection tables for `table`, with the vehicle's mass (kg), centre of mass
    /// (body axes, m, same origin as the jet positions) and inertia matrix about the cg
    /// (body axes, kg m^2) as estimated by the flight software.
    ///
    /// # Errors
    /// [`GncError::InvalidJet`] for a jet with non-finite or non-positive thrust, a zero
    /// direction or a negative minimum on-time; [`GncError::InvalidMassProperties`] for a
    /// non-positive mass or an inertia that is not invertible. A command that no jet can
    /// produce is *not* an error: its set is empty (see [`JetSelector::missing`]).
    pub fn new(
        table: &JetTable,
        mass_kg: f64,
        cg_body_m: &Vector3<f64>,
        inertia_body: &Matrix3<f64>,
        cfg: &JetSelectConfig,
    ) -> Result<Self, GncError> {
        let mass_ok = mass_kg.is_finite() && mass_kg > 0.0;
        if !mass_ok || !cg_body_m.iter().all(|c| c.is_finite()) {
            return Err(GncError::InvalidMassProperties {
                reason: "mass must be positive and finite, cg finite",
            });
        }
        let Some(i_inv) = inertia_body
            .try_inverse()
            .filter(|m| m.iter().all(|c| c.is_finite()))
        else {
            return Err(GncError::InvalidMassProperties {
                reason: "inertia matrix is not invertible",
            });
        };
        let mut torque = Vec::with_capacity(table.jets.len());
        let mut force = Vec::with_capacity(table.jets.len());
        for (index, j) in table.jets.iter().enumerate() {
            let dir = j.direction_body.try_normalize(1e-12);
            let ok = j.thrust_n.is_finite()
                && j.thrust_n > 0.0
                && j.min_on_time_s.is_finite()
                && j.min_on_time_s >= 0.0
                && j.position_body_m.iter().all(|c| c.is_finite());
            let (Some(dir), true) = (dir, ok) else {
                return Err(GncError::InvalidJet {
                    index,
                    name: j.name.clone(),
                    reason: "thrust must be positive, direction non-zero, all values finite",
                });
            };
            let f = dir * j.thrust_n;
            force.push(f);
            torque.push((j.position_body_m - cg_body_m).cross(&f));
        }
        let mut rotation: [[[JetSet; 2]; 3]; 2] = Default::default();
        let mut translation: [[[JetSet; 2]; 3]; 2] = Default::default();
        for group in [JetGroup::Primary, JetGroup::Vernier] {
            let g = group_index(group);
            let members: Vec<usize> = (0..table.jets.len())
                .filter(|&i| table.jets[i].group == group)
                .collect();
            for (k, sets) in rotation[g].iter_mut().enumerate() {
                for (si, s) in [(0usize, -1.0f64), (1, 1.0)] {
                    sets[si] =
                        Self::best_rotation(&members, &torque, &force, &i_inv, mass_kg, k, s, cfg);
                }
            }
            let authority = Vector3::from_fn(|k, _| {
                let a = |si: usize| (rotation[g][k][si].angular_accel[k]).abs();
                if rotation[g][k][0].is_empty() || rotation[g][k][1].is_empty() {
                    0.0
                } else {
                    a(0).min(a(1))
                }
            });
            translation[g] = Self::best_translations(
                &members, &torque, &force, &i_inv, mass_kg, &authority, cfg,
            );
        }
        Ok(Self {
            rotation,
            translation,
            min_on: table.jets.iter().map(|j| j.min_on_time_s).collect(),
        })
    }

    fn effect(
        set: &[usize],
        torque: &[Vector3<f64>],
        force: &[Vector3<f64>],
        i_inv: &Matrix3<f64>,
        mass: f64,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let t: Vector3<f64> = set.iter().map(|&i| torque[i]).sum();
        let f: Vector3<f64> = set.iter().map(|&i| force[i]).sum();
        (i_inv * t, f / mass)
    }

    #[allow(clippy::too_many_arguments)]
    fn best_rotation(
        members: &[usize],
        torque: &[Vector3<f64>],
        force: &[Vector3<f64>],
        i_inv: &Matrix3<f64>,
        mass: f64,
        k: usize,
        s: f64,
        cfg: &JetSelectConfig,
    ) -> JetSet {
        let mut best: Option<(f64, f64, usize, JetSet)> = None;
        for_each_subset(members, cfg.rotation_jets.max(1), &mut |set| {
            let (alpha, acc) = Self::effect(set, torque, force, i_inv, mass);
            let on = s * alpha[k];
            if on <= 0.0 || off_axis_norm(&alpha, k) > cfg.max_cross_coupling * on {
                return;
            }
            let lin = acc.norm();
            let better = match &best {
                None => true,
                Some((b_on, b_lin, b_n, _)) => {
                    if on > b_on * 1.01 {
                        true
                    } else if on >= b_on * 0.99 {
                        lin < b_lin * 0.99 || (lin <= b_lin * 1.01 && set.len() < *b_n)
                    } else {
                        false
                    }
                }
            };
            if better {
                best = Some((
                    on,
                    lin,
                    set.len(),
                    JetSet {
                        jets: set.to_vec(),
                        weights: vec![1.0; set.len()],
                        angular_accel: alpha,
                        linear_accel: acc,
                    },
                ));
            }
        });
        best.map(|b| b.3).unwrap_or_default()
    }

    /// The best translation set of each body axis and sense (`[axis][sense]`, sense 0
    /// negative). One pass over the subsets serves all six: each subset's weightings are
    /// computed once and offered to every axis and sense in the same order as a pass per
    /// axis would, so the choice is the same.
    fn best_translations(
        members: &[usize],
        torque: &[Vector3<f64>],
        force: &[Vector3<f64>],
        i_inv: &Matrix3<f64>,
        mass: f64,
        authority: &Vector3<f64>,
        cfg: &JetSelectConfig,
    ) -> [[JetSet; 2]; 3] {
        // Per axis and sense: (coupling, on-axis acceleration, subset, weights, effect).
        type Best = Option<(f64, f64, Vec<usize>, Vec<f64>, Vector3<f64>, Vector3<f64>)>;
        let mut best: [[Best; 2]; 3] = Default::default();
        // One buffer for every subset's weightings (no allocation per subset).
        let mut ws: Vec<Weighting> = Vec::new();
        for_each_subset(members, cfg.translation_jets.max(1), &mut |set| {
            // A sense whose all-full weighting fails its tests skips the subset's other
            // weightings (as the per-axis search did).
            let mut skip = [[false; 2]; 3];
            let mut offer = |wt: &Weighting, skip: &mut [[bool; 2]; 3]| {
                let (alpha, acc) = (wt.alpha, wt.acc);
                // Thrust of the weighting over the mass: the acceleration its jets would give
                // if they all pushed one way.
                let thrust_acc = set
                    .iter()
                    .enumerate()
                    .map(|(i, &j)| {
                        let w = if wt.mask & (1 << i) != 0 { wt.w } else { 1.0 };
                        w * force[j].norm()
                    })
                    .sum::<f64>()
                    / mass;
                // Torque in units of each axis's rotation authority (an axis without
                // authority counts in absolute terms, heavily).
                let share = (0..3)
                    .map(|j| {
                        if authority[j] > 0.0 {
                            alpha[j].abs() / authority[j]
                        } else {
                            alpha[j].abs() * 1e12
                        }
                    })
                    .fold(0.0, f64::max);
                for k in 0..3 {
                    for (si, s) in [(0usize, -1.0f64), (1, 1.0)] {
                        if skip[k][si] {
                            continue;
                        }
                        let on = s * acc[k];
                        if on <= 0.0 || off_axis_norm(&acc, k) > cfg.max_cross_coupling * on {
                            skip[k][si] = true;
                            continue;
                        }
                        if on < cfg.min_translation_efficiency * thrust_acc {
                            // Another weighting of the subset may still pass.
                            continue;
                        }
                        let coupling = share / on;
                        let better = match &best[k][si] {
                            None => true,
                            Some((b_c, b_on, ..)) => {
                                coupling < b_c * 0.99 - 1e-15
                                    || (coupling <= b_c * 1.01 + 1e-15 && on > *b_on)
                            }
                        };
                        if better {
                            best[k][si] = Some((
                                coupling,
                                on,
                                set.to_vec(),
                                wt.weights(set.len()),
                                alpha,
                                acc,
                            ));
                        }
                    }
                }
                // Every sense skipped: the subset's further weightings cannot count.
                skip.iter().flatten().all(|&x| x)
            };
            let (alpha, acc) = Self::effect(set, torque, force, i_inv, mass);
            let full = Weighting {
                mask: 0,
                w: 1.0,
                alpha,
                acc,
            };
            if offer(&full, &mut skip) {
                return;
            }
            Self::split_weightings(set, torque, force, i_inv, mass, &mut ws);
            for wt in &ws {
                if offer(wt, &mut skip) {
                    return;
                }
            }
        });
        best.map(|axis| {
            axis.map(|b| {
                b.map(|(_, _, jets, weights, alpha, acc)| JetSet {
                    jets,
                    weights,
                    angular_accel: alpha,
                    linear_accel: acc,
                })
                .unwrap_or_default()
            })
        })
    }

    /// The split weightings of a translation subset \[RECON] (the other weighting is all
    /// jets at full on-time, [`JetSelector::effect`]): each split of the subset into jets at
    /// full on-time (A) and throttled jets (B, one shared duty weight w) with `w = -(T_A . T_B) / |T_B|^2` in (0, 1), the weight that leaves the
    /// least torque (a fore jet at full on-time, the aft ones throttled by the ratio of
    /// their moment arms: the Shuttle's translation jets are not balanced at equal on-time).
    /// Fills `out` with one [`Weighting`] per admissible split, in mask order.
    fn split_weightings(
        set: &[usize],
        torque: &[Vector3<f64>],
        force: &[Vector3<f64>],
        i_inv: &Matrix3<f64>,
        mass: f64,
        out: &mut Vec<Weighting>,
    ) {
        out.clear();
        let n = set.len();
        if n < 2 {
            return;
        }
        for mask in 1..(1usize << n) - 1 {
            let in_b = |i: usize| mask & (1 << i) != 0;
            // Summed from zero in index order, as `Iterator::sum` of nalgebra vectors does.
            let sum = |b: bool, v: &[Vector3<f64>]| -> Vector3<f64> {
                let mut acc = Vector3::zeros();
                for (i, &j) in set.iter().enumerate() {
                    if in_b(i) == b {
                        acc += v[j];
                    }
                }
                acc
            };
            let (t_a, t_b) = (sum(false, torque), sum(true, torque));
            let tb2 = t_b.norm_squared();
            if tb2 <= 0.0 {
                continue;
            }
            let w = -t_a.dot(&t_b) / tb2;
            if !(w > 0.0 && w < 1.0) {
                continue;
            }
            let (f_a, f_b) = (sum(false, force), sum(true, force));
            out.push(Weighting {
                mask,
                w,
                alpha: i_inv * (t_a + t_b * w),
                acc: (f_a + f_b * w) / mass,
            });
        }
    }

    /// Rotation set of `group` for axis `axis` (0 roll, 1 pitch, 2 yaw) and sense `u`.
    #[must_use]
    pub fn rotation_set(&self, group: JetGroup, axis: usize, u: i8) -> &JetSet {
        &self.rotation[group_index(group)][axis.min(2)][sense_index(u)]
    }

    /// Translation set of `group` for axis `axis` (0 x, 1 y, 2 z) and sense `u`.
    #[must_use]
    pub fn translation_set(&self, group: JetGroup, axis: usize, u: i8) -> &JetSet {
        &self.translation[group_index(group)][axis.min(2)][sense_index(u)]
    }

    /// Minimum on-time of jet `jet`, s (0 for an unknown index).
    #[must_use]
    pub fn min_on_time(&self, jet: usize) -> f64 {
        self.min_on.get(jet).copied().unwrap_or(0.0)
    }

    /// Longest minimum on-time of a set's jets, s (0 for an empty set).
    #[must_use]
    pub fn set_min_on_time(&self, set: &JetSet) -> f64 {
        set.jets
            .iter()
            .map(|&j| self.min_on_time(j))
            .fold(0.0, f64::max)
    }

    /// Longest minimum on-time of `group`'s translation sets (and, with `rotation`, its
    /// rotation sets too), over every axis and sense, s.
    #[must_use]
    pub fn group_min_on_time(&self, group: JetGroup, rotation: bool) -> f64 {
        (0..3)
            .flat_map(|k| [-1i8, 1].map(|u| (k, u)))
            .map(|(k, u)| {
                let t = self.set_min_on_time(self.translation_set(group, k, u));
                if rotation {
                    t.max(self.set_min_on_time(self.rotation_set(group, k, u)))
                } else {
                    t
                }
            })
            .fold(0.0, f64::max)
    }

    /// On-axis angular acceleration magnitude (rad/s^2) of the rotation set for `axis`,
    /// sense `u`; 0 if the set is empty.
    #[must_use]
    pub fn control_accel(&self, group: JetGroup, axis: usize, u: i8) -> f64 {
        let set = self.rotation_set(group, axis, u);
        (set.angular_accel[axis.min(2)] * f64::from(u.signum())).max(0.0)
    }

    /// Smaller of the two senses' control accelerations per axis (rad/s^2): the `V` of the
    /// 9.7.4.1 normalisation and the acceleration the coast DAP plans with.
    #[must_use]
    pub fn control_accel_min(&self, group: JetGroup) -> Vector3<f64> {
        Vector3::from_fn(|k, _| {
            self.control_accel(group, k, 1)
                .min(self.control_accel(group, k, -1))
        })
    }

    /// On-axis linear acceleration magnitude (m/s^2) of the translation set.
    #[must_use]
    pub fn translation_accel(&self, group: JetGroup, axis: usize, u: i8) -> f64 {
        let set = self.translation_set(group, axis, u);
        (set.linear_accel[axis.min(2)] * f64::from(u.signum())).max(0.0)
    }

    /// The elementary commands of `group` that no jet subset can produce, as
    /// ("rotation" | "translation", axis, sense).
    #[must_use]
    pub fn missing(&self, group: JetGroup) -> Vec<(&'static str, usize, i8)> {
        let mut out = Vec::new();
        for k in 0..3 {
            for u in [-1i8, 1] {
                if self.rotation_set(group, k, u).is_empty() {
                    out.push(("rotation", k, u));
                }
                if self.translation_set(group, k, u).is_empty() {
                    out.push(("translation", k, u));
                }
            }
        }
        out
    }

    /// Merge per-axis rotation and translation requests into one jet command list for a
    /// cycle of `cycle_s` seconds (sorted by jet index). Each jet's on-time is the sum of the
    /// on-times requested of it, at most `cycle_s`, rotation first, each translation set cut
    /// as a whole to the time its jets have left (minimum on-times are enforced by the laws,
    /// see the module documentation). Cannot fail: an axis whose set is empty is simply not
    /// commanded.
    #[must_use]
    pub fn combine(
        &self,
        group: JetGroup,
        rotation: &[AxisFiring; 3],
        translation: &[AxisFiring; 3],
        cycle_s: f64,
    ) -> JetCommands {
        let mut out: JetCommands = Vec::with_capacity(8);
        let push = |out: &mut JetCommands, set: &JetSet, on: f64| {
            for (i, &j) in set.jets.iter().enumerate() {
                let t = (on * set.weight(i)).min(cycle_s);
                match out.iter_mut().find(|(i, _)| *i == j) {
                    Some(entry) => entry.1 = (entry.1 + t).min(cycle_s),
                    None => out.push((j, t)),
                }
            }
        };
        for (k, r) in rotation.iter().enumerate() {
            if r.u != 0 && r.on_time_s > 0.0 {
                push(&mut out, self.rotation_set(group, k, r.u), r.on_time_s);
            }
        }
        for (k, t) in translation.iter().enumerate() {
            if t.u != 0 && t.on_time_s > 0.0 {
                let set = self.translation_set(group, k, t.u);
                // The longest on-time every jet of the set can still give at its duty
                // weight: a set cut short as a whole keeps its torque balance, one cut jet
                // by jet would not.
                let room = set
                    .jets
                    .iter()
                    .enumerate()
                    .map(|(i, &j)| {
                        let used = out.iter().find(|e| e.0 == j).map_or(0.0, |e| e.1);
                        (cycle_s - used).max(0.0) / set.weight(i)
                    })
                    .fold(f64::INFINITY, f64::min);
                let on = t.on_time_s.min(room);
                if on > 0.0 {
                    push(&mut out, set, on);
                }
            }
        }
        out.sort_unstable_by_key(|e| e.0);
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A symmetric box vehicle: 16 jets, couples about every axis.
    fn box_table() -> JetTable {
        let mut jets = Vec::new();
        let mut add = |p: [f64; 3], d: [f64; 3]| {
            jets.push(JetSpec {
                name: format!("J{}", jets.len()),
                position_body_m: Vector3::from(p),
                direction_body: Vector3::from(d),
                thrust_n: 100.0,
                min_on_time_s: 0.04,
                group: JetGroup::Primary,
            });
        };
        for sx in [-1.0, 1.0] {
            // Pitch (and z translation) jets, yaw (and y translation) jets at the ends.
            add([sx * 5.0, 0.0, 0.0], [0.0, 0.0, 1.0]);
            add([sx * 5.0, 0.0, 0.0], [0.0, 0.0, -1.0]);
            add([sx * 5.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
            add([sx * 5.0, 0.0, 0.0], [0.0, -1.0, 0.0]);
            // x translation pairs (their yaw torques cancel).
            add([sx * 5.0, 1.0, 0.0], [sx, 0.0, 0.0]);
            add([sx * 5.0, -1.0, 0.0], [sx, 0.0, 0.0]);
            // Roll jets at the sides.
            add([0.0, sx, 0.0], [0.0, 0.0, 1.0]);
            add([0.0, sx, 0.0], [0.0, 0.0, -1.0]);
        }
        JetTable { jets }
    }

    /// The selector of `box_table` at its test mass properties (1000 kg, cg at the origin).
    fn box_selector(t: &JetTable) -> JetSelector {
        JetSelector::new(
            t,
            1000.0,
            &Vector3::zeros(),
            &Matrix3::from_diagonal(&Vector3::new(100.0, 800.0, 800.0)),
            &JetSelectConfig::default(),
        )
        .unwrap()
    }

    #[test]
    fn every_command_has_a_clean_set() {
        let t = box_table();
        let sel = box_selector(&t);
        assert!(
            sel.missing(JetGroup::Primary).is_empty(),
            "{:?}",
            sel.missing(JetGroup::Primary)
        );
        for k in 0..3 {
            for u in [-1i8, 1] {
                let r = sel.rotation_set(JetGroup::Primary, k, u);
                assert!(r.angular_accel[k] * f64::from(u) > 0.0);
                let tr = sel.translation_set(JetGroup::Primary, k, u);
                assert!(tr.linear_accel[k] * f64::from(u) > 0.0);
                assert!(
                    tr.angular_accel.norm() < 1e-9,
                    "translation set {k} {u} rotates"
                );
            }
        }
        // Vernier group is empty: every command missing, combine returns nothing.
        assert_eq!(sel.missing(JetGroup::Vernier).len(), 12);
        let rot = [
            AxisFiring {
                u: 1,
                on_time_s: 0.01,
            },
            AxisFiring::OFF,
            AxisFiring {
                u: -1,
                on_time_s: 0.5,
            },
        ];
        let cmds = sel.combine(JetGroup::Primary, &rot, &[AxisFiring::OFF; 3], 0.08);
        assert_eq!(cmds.len(), 4);
        for &(j, t) in &cmds {
            let roll = sel.rotation_set(JetGroup::Primary, 0, 1).jets.contains(&j);
            assert_eq!(
                t,
                if roll { 0.01 } else { 0.08 },
                "passed through, cut to the cycle"
            );
        }
        assert_eq!(sel.min_on_time(0), 0.04);
        assert!(
            sel.combine(JetGroup::Vernier, &rot, &[AxisFiring::OFF; 3], 0.08)
                .is_empty()
        );
    }

    /// A translation set must spend at least `min_translation_efficiency` of its thrust
    /// along the axis: the orbiter's pathology, an up-firing jet against a down-firing pair
    /// at the same station (torques cancel, 1 % of the thrust left along the axis), loses
    /// to a balanced fore-aft pair with a little roll although its torque balance is better.
    #[test]
    fn opposing_jets_do_not_make_a_translation_set() {
        let jet = |name: &str, p: [f64; 3], d: [f64; 3], thrust_n: f64| JetSpec {
            name: name.into(),
            position_body_m: Vector3::from(p),
            direction_body: Vector3::from(d),
            thrust_n,
            min_on_time_s: 0.04,
            group: JetGroup::Primary,
        };
        let t = JetTable {
            jets: vec![
                // Balanced +z pair (fore jet throttled by the arm ratio), slightly off the
                // roll axis: a small roll torque per unit of translation.
                jet("FORE_UP", [2.0, 0.05, 0.0], [0.0, 0.0, 1.0], 100.0),
                jet("AFT_UP", [-1.0, 0.05, 0.0], [0.0, 0.0, 1.0], 100.0),
                // Two opposing jets side by side: their pitch torques all but cancel,
                // 1 N net.
                jet("MID_UP", [0.5, 0.0, 0.0], [0.0, 0.0, 1.0], 100.0),
                jet("MID_DOWN", [0.505, 0.0, 0.0], [0.0, 0.0, -1.0], 99.0),
                // Rotation authority about every axis (and the -z set).
                jet("R1", [0.0, 1.0, 0.0], [0.0, 0.0, -1.0], 100.0),
                jet("R2", [0.0, -1.0, 0.0], [0.0, 0.0, -1.0], 100.0),
                jet("P1", [3.0, 0.0, 0.0], [0.0, 0.0, -1.0], 100.0),
                jet("Y1", [3.0, 0.0, 0.0], [0.0, 1.0, 0.0], 100.0),
                jet("Y2", [3.0, 0.0, 0.0], [0.0, -1.0, 0.0], 100.0),
            ],
        };
        let inertia = Matrix3::from_diagonal(&Vector3::new(100.0, 800.0, 800.0));
        let select = |eff: f64| {
            let cfg = JetSelectConfig {
                min_translation_efficiency: eff,
                ..JetSelectConfig::default()
            };
            JetSelector::new(&t, 1000.0, &Vector3::zeros(), &inertia, &cfg).unwrap()
        };
        let names = |sel: &JetSelector| -> Vec<&str> {
            let set = sel.translation_set(JetGroup::Primary, 2, 1);
            set.jets.iter().map(|&j| t.jets[j].name.as_str()).collect()
        };
        // Without the test the nearly torque-free opposing pair wins, for 1 mm/s^2.
        let loose = select(0.0);
        assert!(names(&loose).contains(&"MID_DOWN"), "{:?}", names(&loose));
        assert!(loose.translation_accel(JetGroup::Primary, 2, 1) < 0.002);
        // With it, the fore-aft pair: all of its thrust along +z.
        let sel = select(0.5);
        let set = sel.translation_set(JetGroup::Primary, 2, 1);
        assert!(!names(&sel).contains(&"MID_DOWN"), "{:?}", names(&sel));
        let thrust: f64 = set
            .jets
            .iter()
            .enumerate()
            .map(|(i, &j)| set.weight(i) * t.jets[j].thrust_n)
            .sum();
        let on = sel.translation_accel(JetGroup::Primary, 2, 1);
        assert!(on * 1000.0 >= 0.5 * thrust, "{on} {thrust}");
        assert!(on >= 0.09, "{on}");
    }

    /// Rotation first, and a translation set cut as a whole: when a rotation request
    /// already fills one of the set's jets for the cycle, the set's other jets do not fire
    /// alone (they would be a torque, not a translation).
    #[test]
    fn a_translation_set_is_cut_as_a_whole_by_rotation() {
        let t = box_table();
        let sel = box_selector(&t);
        let g = JetGroup::Primary;
        let cycle = 0.1;
        let mut checked = 0;
        for k in 0..3 {
            for u in [-1i8, 1] {
                let trans = sel.translation_set(g, k, u);
                for r in 0..3 {
                    for v in [-1i8, 1] {
                        let rot = sel.rotation_set(g, r, v);
                        let shared = trans.jets.iter().any(|j| rot.jets.contains(j));
                        if !shared || trans.jets.iter().all(|j| rot.jets.contains(j)) {
                            continue;
                        }
                        let mut rf = [AxisFiring::OFF; 3];
                        rf[r] = AxisFiring {
                            u: v,
                            on_time_s: cycle,
                        };
                        let mut tf = [AxisFiring::OFF; 3];
                        tf[k] = AxisFiring {
                            u,
                            on_time_s: cycle,
                        };
                        let out = sel.combine(g, &rf, &tf, cycle);
                        for &j in trans.jets.iter().filter(|j| !rot.jets.contains(j)) {
                            assert!(
                                out.iter().all(|e| e.0 != j || e.1 == 0.0),
                                "axis {k}{u:+} under rotation {r}{v:+}: {out:?}"
                            );
                        }
                        checked += 1;
                    }
                }
            }
        }
        assert!(
            checked > 0,
            "no rotation set shares a jet with a translation set"
        );
    }

    #[test]
    fn bad_inputs_are_errors() {
        let mut t = box_table();
        t.jets[3].thrust_n = -1.0;
        let e = JetSelector::new(
            &t,
            1.0,
            &Vector3::zeros(),
            &Matrix3::identity(),
            &JetSelectConfig::default(),
        );
        assert!(matches!(e, Err(GncError::InvalidJet { index: 3, .. })));
        let e = JetSelector::new(
            &box_table(),
            1.0,
            &Vector3::zeros(),
            &Matrix3::zeros(),
            &JetSelectConfig::default(),
        );
        assert!(matches!(e, Err(GncError::InvalidMassProperties { .. })));
    }
}

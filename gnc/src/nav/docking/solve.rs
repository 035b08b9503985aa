//! Ranges by the triangle (law-of-cosines) solution, attitude from the source vectors, and
//! a least-squares pose refinement over all identified sources (9.10.1 steps 2-7, part3
//! digest 6.5).

use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

/// The range equations around the triangle sensor-1-3-p (9.10.1 step 3 [DOC + OCR-FIX]):
/// `r3 = s1 c13 + sqrt(r13^2 - (1 - c13^2) s1^2)`,
/// `rp = r3 c3p +- sqrt(r3p^2 - (1 - c3p^2) r3^2)` (+ for p = 4, - for p = 2),
/// `r1 = rp c1p - sqrt(r1p^2 - (1 - c1p^2) rp^2)`; returns (r1 - s1... as dr = s1 - r1,
/// r3, rp) or `None` when a radicand is negative.
fn chain(s1: f64, c: [f64; 3], d: [f64; 3], p_far: bool) -> Option<(f64, f64, f64, f64)> {
    let [c13, c1p, c3p] = c;
    let [d13, d1p, d3p] = d;
    let rad1 = d13 * d13 - (1.0 - c13 * c13) * s1 * s1;
    if rad1 < 0.0 {
        return None;
    }
    let r3 = s1 * c13 + rad1.sqrt();
    let rad2 = d3p * d3p - (1.0 - c3p * c3p) * r3 * r3;
    if rad2 < 0.0 {
        return None;
    }
    let rp = r3 * c3p + if p_far { rad2.sqrt() } else { -rad2.sqrt() };
    let rad3 = d1p * d1p - (1.0 - c1p * c1p) * rp * rp;
    if rad3 < 0.0 || rp <= 0.0 {
        return None;
    }
    let r1 = rp * c1p - rad3.sqrt();
    Some((s1 - r1, r1, r3, rp))
}

/// All solutions (r1, r3, rp) of the range triangle for LOS cosines `c = (cos theta_13,
/// cos theta_1p, cos theta_3p)` and source distances `d = (r_13, r_1p, r_3p)`.
///
/// [RECON] of the seed's interval halving: the seed halves s1 from r_M = r_13 / sin
/// theta_13 (the largest r1 with a real r3) until Delta r = s1 - r1 changes sign and then
/// refines; here the interval (0, r_M] is scanned on a fine geometric-plus-linear grid
/// for every sign change of Delta r where all radicands are real, and each bracket is
/// bisected to `tol_m` (the seed's epsilon). This finds every root the seed's search can
/// find, and more (its single descent finds one); the caller chooses among them with the
/// range ordering, the 30-degree cone and the 4th source.
#[must_use]
pub fn range_solutions(c: [f64; 3], d: [f64; 3], p_far: bool, tol_m: f64) -> Vec<[f64; 3]> {
    let sin13 = (1.0 - c[0] * c[0]).max(1e-300).sqrt();
    let r_m = d[0] / sin13;
    let grid = scan_grid(r_m);
    let mut out: Vec<[f64; 3]> = Vec::new();
    let f = |s: f64| chain(s, c, d, p_far);
    // each grid value is evaluated once and serves as the end of one cell and the start of
    // the next
    let mut f_prev = f(grid[0]);
    for pair in grid.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        let f_next = f(b);
        let (Some(fa), Some(fb)) = (std::mem::replace(&mut f_prev, f_next), f_next) else {
            continue;
        };
        if fa.0 == 0.0 {
            out.push([fa.1, fa.2, fa.3]);
            continue;
        }
        if fa.0.signum() == fb.0.signum() {
            continue;
        }
        let (mut lo, mut hi, mut flo) = (a, b, fa.0);
        let mut best = fa;
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            let Some(fm) = f(mid) else { break };
            best = fm;
            if (hi - lo) < tol_m || fm.0 == 0.0 {
                break;
            }
            if fm.0.signum() == flo.signum() {
                lo = mid;
                flo = fm.0;
            } else {
                hi = mid;
            }
        }
        if best.0.abs() < 10.0 * tol_m.max(1e-9) {
            out.push([best.1, best.2, best.3]);
        }
    }
    out
}

/// Points of the scan grid: 400 equal steps over [0, r_m] and `r_m 0.8^k`, k = 1..59.
const GRID_LINEAR: usize = 400;
const GRID_GEOMETRIC: usize = 59;

/// The scan grid of [`range_solutions`] in ascending order: the linear points merged with
/// the geometric ones (both already sorted, so no sort is needed; equal values keep their
/// multiplicity).
fn scan_grid(r_m: f64) -> [f64; GRID_LINEAR + 1 + GRID_GEOMETRIC] {
    let n = GRID_LINEAR as f64;
    let linear = |k: usize| r_m * k as f64 / n;
    // ascending: 0.8^59 .. 0.8^1
    let geometric = |j: usize| r_m * 0.8f64.powi((GRID_GEOMETRIC - j) as i32);
    let mut grid = [0.0; GRID_LINEAR + 1 + GRID_GEOMETRIC];
    // (`powi` is evaluated at run time here as in the sorted grid it replaces: a constant
    // exponent may fold to other last bits)
    let (mut i, mut j) = (0usize, 0usize);
    for g in &mut grid {
        let take_linear =
            j >= GRID_GEOMETRIC || (i <= GRID_LINEAR && linear(i).total_cmp(&geometric(j)).is_le());
        if take_linear {
            *g = linear(i);
            i += 1;
        } else {
            *g = geometric(j);
            j += 1;
        }
    }
    grid
}

/// Nearest rotation (polar decomposition by SVD) of a 3 x 3 matrix.
#[must_use]
pub fn orthonormalize(m: &Matrix3<f64>) -> Matrix3<f64> {
    let svd = m.svd(true, true);
    let (u, vt) = (svd.u.unwrap(), svd.v_t.unwrap());
    let mut r = u * vt;
    if r.determinant() < 0.0 {
        let mut u2 = u;
        u2.column_mut(2).neg_mut();
        r = u2 * vt;
    }
    r
}

/// Attitude from three source vectors (9.10.1 step 5 [DOC + DERIVED]): `M^T = A B` with
/// `A = [r_13S, r_1pS, r_13S x r_1pS]`, `B = [r_13T, r_1pT, r_13T x r_1pT]^-1`, M taking
/// shuttle coordinates to target coordinates; orthonormalised (polar decomposition) as the
/// digest recommends for noisy data.
#[must_use]
pub fn attitude_from_triad(
    r13_s: &Vector3<f64>,
    r1p_s: &Vector3<f64>,
    r13_t: &Vector3<f64>,
    r1p_t: &Vector3<f64>,
) -> Option<Matrix3<f64>> {
    let a = Matrix3::from_columns(&[*r13_s, *r1p_s, r13_s.cross(r1p_s)]);
    let b = Matrix3::from_columns(&[*r13_t, *r1p_t, r13_t.cross(r1p_t)]).try_inverse()?;
    Some(orthonormalize(&(a * b)).transpose())
}

/// Rotation angles (9.10.1 step 6 [DOC + OCR-FIX]): M = R_z(g3) R_y(g2) R_x(g1) (passive
/// rotations), `g2 = asin(m31)`, `g3 = -asin(m21 / cos g2)`, `g1 = -asin(m32 / cos g2)`
/// (evaluated with atan2 for robustness: g1 = atan2(-m32, m33), g3 = atan2(-m21, m11)).
#[must_use]
pub fn rotation_angles(m: &Matrix3<f64>) -> Vector3<f64> {
    let g2 = m[(2, 0)].clamp(-1.0, 1.0).asin();
    let g1 = (-m[(2, 1)]).atan2(m[(2, 2)]);
    let g3 = (-m[(1, 0)]).atan2(m[(0, 0)]);
    Vector3::new(g1, g2, g3)
}

/// Gauss-Newton step below which [`refine_pose`] stops: 1e-9 (m for the position, rad for
/// the rotation), five orders of magnitude under the docking sensor's noise (its forward
/// differences do not let the step fall much further: with 1e-12 it ran 7 of its 8
/// iterations on average).
pub const REFINE_STEP_TOL: f64 = 1e-9;

/// Least-squares pose refinement [RECON, the digest's "solve the Wahba problem over all 3
/// or 4 sources"]: Gauss-Newton on the angular residuals of every identified source, with
/// unknowns the position of source 1 `t` (shuttle axes) and a rotation increment of
/// `m_s_to_t`; sources at `t + M^T p_i`. Returns the refined pose, the RMS angular
/// residual (rad) and the 6 x 6 normal-matrix inverse (multiply by sigma^2 for the
/// covariance of (t, rotation)). The iteration stops when the step is below
/// [`REFINE_STEP_TOL`] (at most 8 iterations).
#[must_use]
pub fn refine_pose(
    los: &[Vector3<f64>],
    p_t: &[Vector3<f64>],
    t0: Vector3<f64>,
    m0: Matrix3<f64>,
) -> (Vector3<f64>, Matrix3<f64>, f64, Option<SMatrix<f64, 6, 6>>) {
    let n = los.len();
    let (mut t, mut m) = (t0, m0);
    let resid = |t: &Vector3<f64>, m: &Matrix3<f64>, out: &mut Vec<f64>| {
        out.clear();
        for (u, p) in los.iter().zip(p_t) {
            let s = t + m.transpose() * p;
            let sn = s / s.norm();
            // residual: measured LOS minus predicted, in two tangent-plane directions
            let e1 = sn
                .cross(&Vector3::z())
                .try_normalize(1e-9)
                .unwrap_or(Vector3::x());
            let e2 = sn.cross(&e1);
            let d = u - sn;
            out.push(d.dot(&e1));
            out.push(d.dot(&e2));
        }
    };
    let mut r0 = Vec::with_capacity(2 * n);
    let mut r1 = Vec::with_capacity(2 * n);
    let mut info = None;
    for _ in 0..8 {
        resid(&t, &m, &mut r0);
        let mut jtj = SMatrix::<f64, 6, 6>::zeros();
        let mut jtr = SVector::<f64, 6>::zeros();
        let mut cols = [[0.0; 8]; 6];
        for (k, col) in cols.iter_mut().enumerate() {
            let h = if k < 3 {
                1e-6 * t.norm().max(1.0)
            } else {
                1e-7
            };
            let (tp, mp) = perturb(&t, &m, k, h);
            resid(&tp, &mp, &mut r1);
            for (i, c) in col.iter_mut().enumerate().take(2 * n.min(4)) {
                *c = (r1[i] - r0[i]) / h;
            }
        }
        let rows = 2 * n.min(4);
        for a in 0..6 {
            for b in 0..6 {
                jtj[(a, b)] = (0..rows).map(|i| cols[a][i] * cols[b][i]).sum();
            }
            jtr[a] = (0..rows).map(|i| cols[a][i] * r0[i]).sum();
        }
        let Some(inv) = jtj.try_inverse() else { break };
        let dx = -(inv * jtr);
        info = Some(inv);
        let (tn, mn) = apply(&t, &m, &dx);
        t = tn;
        m = mn;
        if dx.norm() < REFINE_STEP_TOL {
            break;
        }
    }
    resid(&t, &m, &mut r0);
    let rms = (r0.iter().map(|x| x * x).sum::<f64>() / r0.len().max(1) as f64).sqrt();
    (t, m, rms, info)
}

fn perturb(t: &Vector3<f64>, m: &Matrix3<f64>, k: usize, h: f64) -> (Vector3<f64>, Matrix3<f64>) {
    let mut dx = SVector::<f64, 6>::zeros();
    dx[k] = h;
    apply(t, m, &dx)
}

/// Apply (dt, dphi): t + dt and M exp(-[dphi x]) (a rotation of the shuttle-to-target
/// matrix about shuttle axes).
fn apply(t: &Vector3<f64>, m: &Matrix3<f64>, dx: &SVector<f64, 6>) -> (Vector3<f64>, Matrix3<f64>) {
    let dphi = Vector3::new(dx[3], dx[4], dx[5]);
    let rot = nalgebra::Rotation3::new(dphi).into_inner();
    (t + Vector3::new(dx[0], dx[1], dx[2]), m * rot)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scan_grid_is_the_sorted_union_of_its_two_sequences() {
        for r_m in [1e-3, 0.7, 15.0, 1234.5] {
            let mut sorted: Vec<f64> = (0..=GRID_LINEAR)
                .map(|k| r_m * k as f64 / GRID_LINEAR as f64)
                .collect();
            sorted.extend((1..=GRID_GEOMETRIC as i32).map(|k| r_m * 0.8f64.powi(k)));
            sorted.sort_by(f64::total_cmp);
            assert_eq!(scan_grid(r_m).to_vec(), sorted, "{r_m}");
        }
    }
}

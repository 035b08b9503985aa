//! Phase 2 of 9.10.2 (part3 digest 7.8, 7.9): from station keeping to contact.
//!
//! * **Range**: the c.g.-based probe distance `X` (the seed's `X = R cos cos + l cos cos - l`,
//!   the x of [`RelativeGeometry::r_aligned_probe_t_m`], sign: positive short of the target)
//!   by the time-fuel law with K = 0.2734 toward the start of the rate-limiting zone at
//!   `X = d` (5 ft), and inside `X <= d + 0.1 ft` the rate-limiting logic: keep the closing
//!   rate in 0.05-0.1 ft/s, aiming at 0.075 ft/s (regions I and III, eqs. 5 and 7); the last
//!   5 ft are coasted.
//! * **Lateral, per plane** (Z: pitch, Y: yaw): translation controls the c.g. (`Z_cg`,
//!   deadband `l sin(gamma)`, K = 0.594), pitch/yaw rotation controls the probe (`Z_p`,
//!   deadband 1 ft, K = 0.0575, acceleration `l u_theta`), with the c.g. firing treated as a
//!   known disturbance on the probe: eqs. (11)-(16).
//! * **Roll**: the Phase 1 attitude law on the relative roll with a 2 deg deadband.
//!
//! \[RECON\] The region boundaries follow [`super::phase_plane`]; the probe's region III is
//! "inside the deadband, rate above its rate deadband" and region IV "inside, below it".

use super::frames::{RelativeGeometry, attitude_error_port};
use super::phase_plane::{Region, TimeFuelAxis, time_fuel};
use super::roll::AttitudeAxisConfig;
use crate::GncError;
use nalgebra::Vector3;

const LAW: &str = "docking_control::phase2";

/// Phase 2 configuration (7.8 \[DOC\] unless marked).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Phase2Config {
    /// K of the range law (0.2734: 3 min from 150 ft, 0.25 ft/s).
    pub range_k: f64,
    /// Length d of the rate-limiting coast zone, m (5 ft).
    pub coast_distance_m: f64,
    /// Margin of the zone line `X = d + 0.1 ft`, m (0.1 ft).
    pub zone_margin_m: f64,
    /// Lower bound of the rate-limiting zone, closing m/s (0.05 ft/s).
    pub rate_low_mps: f64,
    /// Upper bound (the assumed maximum impact velocity), m/s (0.1 ft/s).
    pub rate_high_mps: f64,
    /// Aim rate, m/s (0.075 ft/s).
    pub rate_aim_mps: f64,
    /// K of the c.g. lateral law (the Phase 1 value 0.594, used instead of 0.2265).
    pub cg_k: f64,
    /// Allowable per-axis misalignment gamma, rad (2 deg): c.g. deadband `l sin(gamma)`.
    pub misalignment_rad: f64,
    /// Part of the misalignment budget `l sin(gamma)` kept for the probe's own excursion, m:
    /// the c.g. deadband is `l sin(gamma) - reserve`. \[RECON\] The seed's 2.5 ft (reserve 0)
    /// bounds the misalignment `(Z_cg - Z_p)/l` by gamma only when `Z_p = 0`; with the probe
    /// anywhere in its 1 ft deadband it allows 2.8 deg at l = 71.6 ft, beyond the 2 deg of 7.9.
    /// Recommended: the probe deadband (1 ft: c.g. deadband 1.5 ft at l = 71.6 ft).
    pub cg_deadband_reserve_m: f64,
    /// Inner (hysteresis) deadband of the c.g. as a fraction of its deadband \[RECON\]: 0.9
    /// (Phase 1's XDBP/XDB = 4.5/5).
    pub cg_inner_fraction: f64,
    /// c.g. rate deadband, m/s \[ASSUMED\] (not in the seed for Phase 2): 0.05 ft/s.
    pub cg_rate_deadband_mps: f64,
    /// c.g. region-I rate, m/s (Phase 1 DXT, 0.125 ft/s).
    pub cg_region1_rate_mps: f64,
    /// Probe law: K = 0.0575, deadband 1 ft, region-I rate 0.125 ft/s (eq. 8); inner
    /// deadband 0.1 ft \[RECON\]: the seed drives the probe "into a very small deadband" and
    /// toward `Z_p = 0` (7.8 steps 2-3) while its limit cycle is bounded by the 1 ft deadband;
    /// rate deadband 0.05 ft/s \[ASSUMED\].
    pub probe: TimeFuelAxis,
    /// Relative-roll law: 2 deg deadband (rates \[ASSUMED\]).
    pub roll: AttitudeAxisConfig,
    /// Probe distance at which contact is declared, m (0: probe tip at the target port).
    pub contact_distance_m: f64,
    /// Rate deadband of the rate-limiting zone's pitch and yaw hold, rad/s \[RECON\] (0.02
    /// deg/s: the coast rate hold's, about one primary minimum impulse): in the zone the
    /// rotation logic holds the target frame's rate ([`zone_lateral_dv`]).
    pub zone_rate_deadband_radps: f64,
}

impl Phase2Config {
    /// Check every value's domain.
    ///
    /// # Errors
    /// [`GncError::InvalidConfig`] naming the first bad field.
    pub fn validate(&self) -> Result<(), GncError> {
        use crate::control::check_positive;
        for (f, v) in [
            ("range_k", self.range_k),
            ("coast_distance_m", self.coast_distance_m),
            ("zone_margin_m", self.zone_margin_m),
            ("rate_low_mps", self.rate_low_mps),
            ("rate_high_mps", self.rate_high_mps),
            ("rate_aim_mps", self.rate_aim_mps),
            ("cg_k", self.cg_k),
            ("misalignment_rad", self.misalignment_rad),
            ("cg_inner_fraction", self.cg_inner_fraction),
            ("cg_rate_deadband_mps", self.cg_rate_deadband_mps),
            ("cg_region1_rate_mps", self.cg_region1_rate_mps),
            ("zone_rate_deadband_radps", self.zone_rate_deadband_radps),
        ] {
            check_positive(LAW, f, v)?;
        }
        if !(self.rate_low_mps < self.rate_aim_mps && self.rate_aim_mps < self.rate_high_mps) {
            return Err(GncError::InvalidConfig {
                law: LAW,
                field: "rate_aim_mps",
                value: self.rate_aim_mps,
                reason: "must lie strictly between rate_low_mps and rate_high_mps",
            });
        }
        if self.cg_inner_fraction > 1.0 {
            return Err(GncError::InvalidConfig {
                law: LAW,
                field: "cg_inner_fraction",
                value: self.cg_inner_fraction,
                reason: "must not exceed 1",
            });
        }
        if !(self.cg_deadband_reserve_m.is_finite() && self.cg_deadband_reserve_m >= 0.0) {
            return Err(GncError::InvalidConfig {
                law: LAW,
                field: "cg_deadband_reserve_m",
                value: self.cg_deadband_reserve_m,
                reason: "must be finite and not negative",
            });
        }
        if !(self.contact_distance_m.is_finite() && self.contact_distance_m >= 0.0) {
            return Err(GncError::InvalidConfig {
                law: LAW,
                field: "contact_distance_m",
                value: self.contact_distance_m,
                reason: "must be finite and not negative",
            });
        }
        self.probe.validate("docking_control::phase2.probe")?;
        self.roll.validate("docking_control::phase2.roll")
    }

    /// The c.g. lateral axis for the axial lever arm `l_m` (deadband `l sin(gamma) -
    /// reserve`; the seed's `l sin(gamma)` with a zero reserve).
    ///
    /// # Errors
    /// [`GncError::InvalidInput`] when the lever arm is too short for the reserve (no c.g.
    /// deadband left).
    pub fn cg_axis(&self, l_m: f64) -> Result<TimeFuelAxis, GncError> {
        let db = l_m * self.misalignment_rad.sin() - self.cg_deadband_reserve_m;
        if !(db.is_finite() && db > 0.0) {
            return Err(GncError::InvalidInput {
                routine: LAW,
                name: "lever_port_m.x",
                value: l_m,
                reason: "lever arm too short: l sin(gamma) does not exceed the c.g. deadband reserve",
            });
        }
        Ok(TimeFuelAxis {
            k: self.cg_k,
            deadband_m: db,
            inner_deadband_m: self.cg_inner_fraction * db,
            rate_deadband_mps: self.cg_rate_deadband_mps,
            region1_rate_mps: self.cg_region1_rate_mps,
        })
    }
}

/// The controlled quantities of Phase 2 (7.8 (a)-(e)) in the TCS.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Phase2State {
    /// Range X: c.g.-based probe distance along `X_T`, m (> 0 short of contact).
    pub range_m: f64,
    /// dX/dt, m/s (< 0 closing).
    pub range_rate_mps: f64,
    /// c.g. lateral errors (`Y_cg`, `Z_cg`: the aligned-probe point's TCS y, z), m.
    pub cg_m: [f64; 2],
    /// Their rates, m/s.
    pub cg_rate_mps: [f64; 2],
    /// Probe lateral errors (`Y_p`, `Z_p`: probe TCS y, z), m.
    pub probe_m: [f64; 2],
    /// Their rates, m/s.
    pub probe_rate_mps: [f64; 2],
    /// Probe distance along `X_T` (`-x` of the probe), m.
    pub probe_distance_m: f64,
    /// Its rate, m/s (< 0 closing).
    pub probe_distance_rate_mps: f64,
    /// Axial lever arm l (c.g. to probe along the port axis), m.
    pub lever_axial_m: f64,
}

/// The Phase 2 state of one cycle.
///
/// # Errors
/// [`GncError::InvalidInput`] when the probe is not ahead of the c.g. along the port axis
/// (`l <= 0`: the probe law's rotation authority `l u_theta` would vanish or reverse).
pub fn phase2_state(geom: &RelativeGeometry) -> Result<Phase2State, GncError> {
    let l = geom.lever_port_m.x;
    if !(l.is_finite() && l > 0.0) {
        return Err(GncError::InvalidInput {
            routine: LAW,
            name: "lever_port_m.x",
            value: l,
            reason: "probe must be ahead of the c.g. along the port axis",
        });
    }
    let a = geom.r_aligned_probe_t_m();
    let va = geom.v_cg_t_mps;
    let p = geom.r_probe_t_m;
    let vp = geom.v_probe_t_mps;
    Ok(Phase2State {
        range_m: -a.x,
        range_rate_mps: -va.x,
        cg_m: [a.y, a.z],
        cg_rate_mps: [va.y, va.z],
        probe_m: [p.y, p.z],
        probe_rate_mps: [vp.y, vp.z],
        probe_distance_m: -p.x,
        probe_distance_rate_mps: -vp.x,
        lever_axial_m: l,
    })
}

/// Phase 2 range law (7.8): region and the velocity change wanted of X (m/s; > 0 slows the
/// closure), for X (m), dX/dt (m/s), the rate used inside the rate-limiting zone
/// `xdot_zone_mps` and the ±X jet acceleration `a` (> 0).
///
/// Inside the zone the rate is the one the last d feet are coasted at: the law
/// ([`super::DockingLaw::update`]) passes the c.g.-based dX/dt, the seed's Ẋ (7.8). The
/// probe's own rate also carries the relative rotation (for a probe off the axis through
/// the c.g., as the orbiter's 12.5 ft off, `l x w` moves it along X by up to 10 mm/s at the
/// 0.1-0.2 deg/s the probe logic leaves), which does not last: over the coast the relative
/// rate is held at zero, so the probe closes at the c.g.'s rate.
#[must_use]
pub fn range_decision(
    x_m: f64,
    xdot_mps: f64,
    xdot_zone_mps: f64,
    a: f64,
    cfg: &Phase2Config,
) -> (Region, f64) {
    if !(x_m.is_finite() && xdot_mps.is_finite() && xdot_zone_mps.is_finite() && a > 0.0) {
        return (Region::IV, 0.0);
    }
    if x_m <= cfg.coast_distance_m + cfg.zone_margin_m {
        let closing = -xdot_zone_mps;
        // Rate-limiting zone: regions I (eq. 5) and III (eq. 7), coast inside the band.
        if closing > cfg.rate_high_mps {
            (Region::I, closing - cfg.rate_aim_mps)
        } else if closing < cfg.rate_low_mps {
            (Region::III, closing - cfg.rate_aim_mps)
        } else {
            (Region::Coast, 0.0)
        }
    } else {
        let closing = -xdot_mps;
        let (r, dv) = time_fuel(
            x_m - cfg.coast_distance_m,
            xdot_mps,
            a,
            cfg.range_k,
            cfg.rate_aim_mps,
        );
        if r == Region::I && closing <= cfg.rate_high_mps {
            return (Region::Coast, 0.0);
        }
        (r, dv)
    }
}

/// Lateral velocity change of the rate-limiting zone (7.8: the last d feet are coasted, and
/// "Z_cg and Z_p must be in their deadbands before range control reaches the rate-limiting
/// zone"), TCS axis `j` (0: y, 1: z), m/s, for the c.g. translation jets \[RECON\].
///
/// Over the coast the relative rate is held at zero, so the probe drifts with the c.g.: it
/// reaches the port after `t_go = X_p / Xdot` (probe distance over the c.g. closing rate,
/// at least the zone's lower bound) at the lateral position
/// `miss = Y_p + Ydot_cg t_go + a t_go^2 / 2`, with `a` = `accel_t_mps2[j]` the c.g.'s
/// acceleration relative to the TCS in the coast (the caller's: the Coriolis term
/// `-2 w_T x v` of a target frame turning at `w_T` and the gravity gradient,
/// `DockingLawInput::tidal_accel_body_mps2`; the seed's law neglects orbital
/// mechanics, 7.5, but over a coast of a minute or more the V-bar approach's Coriolis push,
/// `2 n v` = 5e-5 m/s^2 at 0.08 ft/s, drifts the probe 0.2 m off the axis).
/// Outside the probe deadband the c.g. is given the velocity change `-miss / t_go` that puts
/// the coast on the axis; inside, nothing. The c.g. deadband logic outside the zone leaves
/// the c.g. rate anywhere within its rate deadband, which over a coast of a minute or more
/// (5 ft at 0.05-0.1 ft/s: 50-100 s) drifts the probe by more than the contact allows (the
/// 0.01 ft/s of missions/docking_approach.toml: 0.2-0.3 m in 70 s). Inside the zone the
/// rotation jets hold the relative rate ([`Phase2Config::zone_rate_deadband_radps`]): the
/// probe logic's rotation would not last through the coast.
#[must_use]
pub fn zone_lateral_dv(
    st: &Phase2State,
    j: usize,
    accel_t_mps2: &[f64; 2],
    cfg: &Phase2Config,
) -> f64 {
    let closing = (-st.range_rate_mps).max(cfg.rate_low_mps);
    let t_go = st.probe_distance_m.max(0.0) / closing;
    let (y, v, a) = (st.probe_m[j], st.cg_rate_mps[j], accel_t_mps2[j]);
    if !(t_go.is_finite() && t_go > 0.0 && y.is_finite() && v.is_finite() && a.is_finite()) {
        return 0.0;
    }
    let miss = y + v * t_go + 0.5 * a * t_go * t_go;
    if miss.abs() <= cfg.probe.deadband_m {
        return 0.0;
    }
    -miss / t_go
}

/// The probe velocity change to be made by rotation (7.8 eqs. 11-14), given the probe law's
/// region and wanted change `dv_law`, the change `dv_cg` the c.g. firing of this cycle gives
/// the probe, and the probe rate `v_probe` (all m/s, one lateral axis):
/// * I, II: an opposing c.g. firing is added (eq. 11), a helpful one is not;
/// * III: the c.g. firing is compensated either way (eq. 12);
/// * IV: with a c.g. firing, null the probe's rate by differential firing (eqs. 13-16);
/// * coast: nothing.
#[must_use]
pub fn probe_rotation_dv(region: Region, dv_law: f64, dv_cg: f64, v_probe: f64) -> f64 {
    match region {
        Region::I | Region::II => {
            if dv_cg * dv_law < 0.0 {
                dv_law - dv_cg
            } else {
                dv_law
            }
        }
        Region::III => dv_law - dv_cg,
        Region::IV => {
            if dv_cg == 0.0 {
                0.0
            } else {
                -(v_probe + dv_cg)
            }
        }
        Region::Coast => 0.0,
    }
}

/// Docking contact limits (7.9).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactLimits {
    /// Lowest closing speed, m/s (0.05 ft/s).
    pub min_closing_mps: f64,
    /// Highest closing speed (maximum impact velocity), m/s (0.1 ft/s).
    pub max_closing_mps: f64,
    /// Lateral probe displacement per axis, m (1 ft).
    pub max_lateral_m: f64,
    /// Pitch/yaw misalignment per axis, rad (2 deg).
    pub max_misalignment_rad: f64,
    /// Relative roll, rad (2 deg).
    pub max_roll_rad: f64,
}

impl Default for ContactLimits {
    fn default() -> Self {
        Self {
            min_closing_mps: 0.05 * FT,
            max_closing_mps: 0.1 * FT,
            max_lateral_m: FT,
            max_misalignment_rad: 2f64.to_radians(),
            max_roll_rad: 2f64.to_radians(),
        }
    }
}

const FT: f64 = 0.3048;

/// The contact conditions of one state (7.10 "contact detector and report").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactReport {
    /// Closing speed of the probe along `X_T`, m/s.
    pub closing_mps: f64,
    /// Probe lateral displacement (TCS y, z), m.
    pub lateral_m: [f64; 2],
    /// Port frame relative to the TCS (roll, pitch, yaw), rad.
    pub misalignment_rad: Vector3<f64>,
    /// Every quantity inside the limits.
    pub within_limits: bool,
}

/// Report the contact conditions of a geometry against the limits.
///
/// # Errors
/// [`GncError::InvalidInput`] when the port axis lies along `Z_T`.
pub fn contact_report(
    geom: &RelativeGeometry,
    limits: &ContactLimits,
) -> Result<ContactReport, GncError> {
    let mis = attitude_error_port(&geom.m_port_to_target, &Vector3::x())?;
    let closing = geom.v_probe_t_mps.x;
    let lat = [geom.r_probe_t_m.y, geom.r_probe_t_m.z];
    let within = closing >= limits.min_closing_mps
        && closing <= limits.max_closing_mps
        && lat.iter().all(|l| l.abs() <= limits.max_lateral_m)
        && mis.y.abs() <= limits.max_misalignment_rad
        && mis.z.abs() <= limits.max_misalignment_rad
        && mis.x.abs() <= limits.max_roll_rad;
    Ok(ContactReport {
        closing_mps: closing,
        lateral_m: lat,
        misalignment_rad: mis,
        within_limits: within,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cfg() -> Phase2Config {
        crate::docking_control::DockingControlConfig::seed(
            crate::docking_control::frames::PortFrame::seed_body_x(71.6 * FT),
        )
        .phase2
    }

    #[test]
    fn rate_limiting_zone() {
        let c = cfg();
        let a = 0.2 * FT;
        // Inside the last 5.1 ft: too fast -> brake to 0.075 ft/s; too slow -> speed up.
        let (r, dv) = range_decision(3.0 * FT, -0.15 * FT, -0.15 * FT, a, &c);
        assert_eq!(r, Region::I);
        assert!((dv - 0.075 * FT).abs() < 1e-12);
        let (r, dv) = range_decision(3.0 * FT, -0.02 * FT, -0.02 * FT, a, &c);
        assert_eq!(r, Region::III);
        assert!((dv + 0.055 * FT).abs() < 1e-12);
        assert_eq!(
            range_decision(3.0 * FT, -0.07 * FT, -0.07 * FT, a, &c).0,
            Region::Coast
        );
        // Far out at rest: region II toward the coast boundary.
        let (r, dv) = range_decision(150.0 * FT, 0.0, 0.0, a, &c);
        assert_eq!(r, Region::II);
        assert!(dv < 0.0);
    }

    #[test]
    fn regress_docking_zone_lateral_aims_the_coast_at_the_axis() {
        let mut c = cfg();
        c.probe.deadband_m = 0.06;
        let st = Phase2State {
            range_m: 1.5,
            range_rate_mps: -0.025,
            cg_m: [0.0; 2],
            cg_rate_mps: [0.002, -0.0005],
            probe_m: [0.1, 0.02],
            probe_rate_mps: [0.0; 2],
            probe_distance_m: 1.5,
            probe_distance_rate_mps: -0.025,
            lever_axial_m: 21.8,
        };
        // t_go = 60 s: y misses by 0.1 + 0.12 = 0.22 m, z by 0.02 - 0.03 = -0.01 m.
        let none = [0.0; 2];
        assert!((zone_lateral_dv(&st, 0, &none, &c) + 0.22 / 60.0).abs() < 1e-12);
        assert_eq!(zone_lateral_dv(&st, 1, &none, &c), 0.0);
        // A steady acceleration over the coast: z, inside the deadband without it, now
        // misses by -0.01 + 0.5 * 5e-5 * 3600 = 0.08 m and is aimed back.
        let coriolis = [0.0, 5e-5];
        let dz = zone_lateral_dv(&st, 1, &coriolis, &c);
        assert!((dz + 0.08 / 60.0).abs() < 1e-12, "{dz}");
        // Below the zone's lower bound the coast time is the bound's.
        let slow = Phase2State {
            range_rate_mps: 0.0,
            ..st
        };
        let t_go = 1.5 / c.rate_low_mps;
        assert!((zone_lateral_dv(&slow, 0, &none, &c) + (0.1 + 0.002 * t_go) / t_go).abs() < 1e-12);
        let bad = Phase2State {
            probe_m: [f64::NAN, 0.0],
            ..st
        };
        assert_eq!(zone_lateral_dv(&bad, 0, &none, &c), 0.0);
        assert_eq!(zone_lateral_dv(&st, 0, &[f64::NAN, 0.0], &c), 0.0);
    }

    #[test]
    fn disturbance_compensation() {
        // Opposing c.g. firing lengthens (11); a helpful one does not.
        assert_eq!(probe_rotation_dv(Region::II, -1.0, 0.2, 0.0), -1.2);
        assert_eq!(probe_rotation_dv(Region::I, -1.0, -0.2, 0.0), -1.0);
        // Region III: either way (12).
        assert_eq!(probe_rotation_dv(Region::III, -1.0, -0.2, 0.0), -0.8);
        // Region IV: null v_p + dv_cg (13, 14).
        assert_eq!(probe_rotation_dv(Region::IV, 0.0, 0.04, 0.01), -0.05);
        assert_eq!(probe_rotation_dv(Region::IV, 0.0, 0.0, 0.01), 0.0);
    }
}

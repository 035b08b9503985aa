//! `[attitude_control]` -> [`AttitudeControl`]: the vehicle's own attitude controller, every
//! value checked and located.
//!
//! Checks: torque limit, momentum capacity and bandwidth positive; damping ratio finite, above
//! zero and at most 2 (an overdamped loop beyond that is slower than the bandwidth says).

use crate::check;
use crate::diag::{Diagnostic, SourceFile};
use crate::file::{AttitudeControlKindName, AttitudeControlSection};
use crate::model::{AttitudeControl, AttitudeControlKind};

/// Largest accepted damping ratio.
const MAX_DAMPING_RATIO: f64 = 2.0;

/// Check `[attitude_control]`.
pub(crate) fn attitude_control(
    src: &SourceFile<'_>,
    a: &AttitudeControlSection,
) -> Result<AttitudeControl, Box<Diagnostic>> {
    let kind = match a.kind.value {
        AttitudeControlKindName::Cmg => AttitudeControlKind::Cmg,
    };
    let max_torque_nm = check::positive(
        src,
        &a.max_torque,
        "attitude_control.max_torque",
        "torque limit",
    )?;
    let momentum_capacity_nms = check::positive(
        src,
        &a.momentum_capacity,
        "attitude_control.momentum_capacity",
        "momentum capacity",
    )?;
    let bandwidth_rad_s =
        check::positive(src, &a.bandwidth, "attitude_control.bandwidth", "bandwidth")?;
    let damping_ratio = check::finite(src, &a.damping, "attitude_control.damping")?;
    if damping_ratio <= 0.0 || damping_ratio > MAX_DAMPING_RATIO {
        return Err(src.at(
            a.damping.span.clone(),
            "attitude_control.damping",
            format!(
                "damping ratio {} is outside (0, {MAX_DAMPING_RATIO}]",
                check::show(damping_ratio)
            ),
            Some(format!(
                "0 < damping <= {MAX_DAMPING_RATIO} (about 0.7 for a well-damped hold)"
            )),
        ));
    }
    Ok(AttitudeControl {
        kind,
        max_torque_nm,
        momentum_capacity_nms,
        bandwidth_rad_s,
        damping_ratio,
    })
}

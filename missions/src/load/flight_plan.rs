//! `[[flight_plan]]` and `[control]`: closed-loop commands to the orbiter's flight software,
//! checked against the orbiter's hardware, the vehicles and the mission's duration.

use super::navigation::{quantity, ratio, time};
use super::sim_time;
use super::state::frame_to_body_321;
use super::timeline::forbidden as forbid;
use crate::file::{
    ControlSection, DapSpec, FlightCommandName, FlightPlanEntry, JetGroupName, PlanFrameName,
    PropulsionName, TvcSteeringName,
};
use crate::model::{
    BurnTarget, ControlSettings, FlightCommand, MissionVehicle, OmpsSteering, PlanFrame,
    PlannedCommand, Propulsion, Role,
};
use gnc::control::coast_dap::CoastDapConfig;
use gnc::control::jet_select::JetGroup;
use sim::time::SimTime;
use vehicles::check;
use vehicles::diag::{Diagnostic, SourceFile};
use vehicles::located::Located;

type D = Box<Diagnostic>;

const ATTITUDE_KEYS: &str = "frame, attitude and jets";
const BURN_KEYS: &str = "propulsion, engines (omps), align (omps), jets, and delta_v or aim";

/// A key that the command needs.
fn need<'a, T>(
    src: &SourceFile<'_>,
    v: &'a Option<Located<T>>,
    entry: &FlightPlanEntry,
    key: &str,
    expected: &str,
) -> Result<&'a Located<T>, D> {
    v.as_ref().ok_or_else(|| {
        src.at(
            entry.command.span.clone(),
            key,
            format!("missing key \"{}\"", key.rsplit('.').next().unwrap_or(key)),
            Some(expected.to_string()),
        )
    })
}

fn group(v: &Option<Located<JetGroupName>>) -> JetGroup {
    match v.as_ref().map(|g| g.value) {
        Some(JetGroupName::Vernier) => JetGroup::Vernier,
        _ => JetGroup::Primary,
    }
}

fn frame(v: &Located<PlanFrameName>) -> PlanFrame {
    match v.value {
        PlanFrameName::Lvlh => PlanFrame::Lvlh,
        PlanFrameName::Eci => PlanFrame::Eci,
    }
}

/// The jets of `group` must exist on the orbiter.
fn check_jets(
    src: &SourceFile<'_>,
    e: &FlightPlanEntry,
    key: &str,
    orbiter: &MissionVehicle,
    g: JetGroup,
) -> Result<(), D> {
    let wanted = match g {
        JetGroup::Primary => vehicles::model::JetGroup::Primary,
        JetGroup::Vernier => vehicles::model::JetGroup::Vernier,
    };
    if orbiter.model.jets.iter().any(|j| j.group == wanted) {
        return Ok(());
    }
    let span = e
        .jets
        .as_ref()
        .map_or(e.command.span.clone(), |j| j.span.clone());
    Err(src.at(
        span,
        format!("{key}.jets"),
        format!("vehicle \"{}\" has no {g:?} jets", orbiter.name),
        Some("a jet group the vehicle file lists".to_string()),
    ))
}

fn attitude_command(
    src: &SourceFile<'_>,
    e: &FlightPlanEntry,
    key: &str,
    name: &str,
    maneuver: bool,
) -> Result<FlightCommand, D> {
    forbid(
        src,
        &e.propulsion,
        &format!("{key}.propulsion"),
        name,
        ATTITUDE_KEYS,
    )?;
    forbid(
        src,
        &e.engines,
        &format!("{key}.engines"),
        name,
        ATTITUDE_KEYS,
    )?;
    forbid(
        src,
        &e.delta_v,
        &format!("{key}.delta_v"),
        name,
        ATTITUDE_KEYS,
    )?;
    forbid(src, &e.aim, &format!("{key}.aim"), name, ATTITUDE_KEYS)?;
    forbid(src, &e.align, &format!("{key}.align"), name, ATTITUDE_KEYS)?;
    let f = frame(need(
        src,
        &e.frame,
        e,
        &format!("{key}.frame"),
        "\"lvlh\" or \"eci\"",
    )?);
    let jets = group(&e.jets);
    if maneuver {
        let a = need(
            src,
            &e.attitude,
            e,
            &format!("{key}.attitude"),
            "[yaw, pitch, roll] of the body axes in `frame`",
        )?;
        Ok(FlightCommand::AttitudeManeuver {
            frame: f,
            attitude: frame_to_body_321(&a.value.si()),
            jets,
        })
    } else {
        Ok(FlightCommand::AttitudeHold {
            frame: f,
            attitude: e
                .attitude
                .as_ref()
                .map(|a| frame_to_body_321(&a.value.si())),
            jets,
        })
    }
}

fn propulsion(
    src: &SourceFile<'_>,
    e: &FlightPlanEntry,
    key: &str,
    name: &str,
    orbiter: &MissionVehicle,
) -> Result<Propulsion, D> {
    let p = need(
        src,
        &e.propulsion,
        e,
        &format!("{key}.propulsion"),
        "\"omps\" or \"acps\"",
    )?;
    match p.value {
        PropulsionName::Acps => {
            let takes = "propulsion = \"acps\" takes jets and delta_v or aim";
            forbid(src, &e.engines, &format!("{key}.engines"), name, takes)?;
            forbid(src, &e.align, &format!("{key}.align"), name, takes)?;
            Ok(Propulsion::Acps)
        }
        PropulsionName::Omps => {
            let model = &orbiter.model;
            let valid: Vec<&str> = model.engines.iter().map(|x| x.name.as_str()).collect();
            let list = need(
                src,
                &e.engines,
                e,
                &format!("{key}.engines"),
                &format!("a list of gimballed engines: {}", valid.join(", ")),
            )?;
            let mut engines = Vec::new();
            for (j, n) in list.value.iter().enumerate() {
                let k = format!("{key}.engines[{j}]");
                let Some(i) = valid.iter().position(|v| *v == n.value) else {
                    return Err(src.at(
                        n.span.clone(),
                        k,
                        format!("vehicle \"{}\" has no engine \"{}\"", orbiter.name, n.value),
                        Some(format!("one of: {}", valid.join(", "))),
                    ));
                };
                if engines.contains(&i) {
                    return Err(src.at(
                        n.span.clone(),
                        k,
                        format!("engine \"{}\" is listed twice", n.value),
                        Some("each engine once".to_string()),
                    ));
                }
                if model.engines[i].gimbal.is_none() {
                    return Err(src.at(
                        n.span.clone(),
                        k,
                        format!("engine \"{}\" has no gimbal", n.value),
                        Some("gimballed engines (9.7.4.2 TVC steers with the gimbals)".into()),
                    ));
                }
                engines.push(i);
            }
            if engines.is_empty() || engines.len() > 2 {
                return Err(src.at(
                    list.span.clone(),
                    format!("{key}.engines"),
                    format!("{} engines listed", engines.len()),
                    Some("one or two OMPS engines".to_string()),
                ));
            }
            let a = need(
                src,
                &e.align,
                e,
                &format!("{key}.align"),
                "the time before ignition to start the maneuver to the burn attitude",
            )?;
            let align = sim_time(src, a, &format!("{key}.align"), "align", true)?;
            Ok(Propulsion::Omps { engines, align })
        }
    }
}

fn burn_target(
    src: &SourceFile<'_>,
    e: &FlightPlanEntry,
    key: &str,
    lambert: bool,
    vehicles: &[MissionVehicle],
) -> Result<BurnTarget, D> {
    if !lambert {
        forbid(
            src,
            &e.aim,
            &format!("{key}.aim"),
            "delta_v_burn",
            BURN_KEYS,
        )?;
        let dv = need(
            src,
            &e.delta_v,
            e,
            &format!("{key}.delta_v"),
            "[radial, along-track, normal] speeds",
        )?;
        let v = dv.value.si();
        if !v.iter().all(|x| x.is_finite()) || v.norm() == 0.0 {
            return Err(src.at(
                dv.span.clone(),
                format!("{key}.delta_v"),
                "delta-v must be finite and not zero",
                Some("a finite, non-zero delta-v".to_string()),
            ));
        }
        return Ok(BurnTarget::DeltaVLvlh(v));
    }
    forbid(
        src,
        &e.delta_v,
        &format!("{key}.delta_v"),
        "lambert_burn",
        BURN_KEYS,
    )?;
    let aim = need(
        src,
        &e.aim,
        e,
        &format!("{key}.aim"),
        "{ vehicle, offset, transfer_time }",
    )?;
    let a = &aim.value;
    let targets: Vec<&str> = vehicles
        .iter()
        .filter(|v| v.role == Role::Target)
        .map(|v| v.name.as_str())
        .collect();
    let Some(vehicle) = vehicles
        .iter()
        .position(|v| v.role == Role::Target && v.name == a.vehicle.value)
    else {
        return Err(src.at(
            a.vehicle.span.clone(),
            format!("{key}.aim.vehicle"),
            format!(
                "\"{}\" is not a target vehicle of this mission",
                a.vehicle.value
            ),
            Some(if targets.is_empty() {
                "a mission with a target vehicle".to_string()
            } else {
                format!("one of: {}", targets.join(", "))
            }),
        ));
    };
    let offset = a.offset.value.si();
    if !offset.iter().all(|x| x.is_finite()) {
        return Err(src.at(
            a.offset.span.clone(),
            format!("{key}.aim.offset"),
            "offset is not finite",
            Some("a finite offset".to_string()),
        ));
    }
    let tof = sim_time(
        src,
        &a.transfer_time,
        &format!("{key}.aim.transfer_time"),
        "transfer time",
        false,
    )?;
    Ok(BurnTarget::Lambert {
        vehicle,
        offset_lvlh_m: offset,
        transfer_time_s: tof.secs(),
    })
}

/// Resolve `[[flight_plan]]`; sorted by time (stable).
pub(crate) fn flight_plan(
    src: &SourceFile<'_>,
    entries: &[FlightPlanEntry],
    vehicles: &[MissionVehicle],
    duration: SimTime,
) -> Result<Vec<PlannedCommand>, D> {
    let mut out = Vec::with_capacity(entries.len());
    let Some(orbiter) = vehicles.iter().find(|v| v.role == Role::Orbiter) else {
        return Ok(out);
    };
    for (i, e) in entries.iter().enumerate() {
        let key = format!("flight_plan[{i}]");
        let at = sim_time(src, &e.at, &format!("{key}.at"), "command time", true)?;
        if at >= duration {
            return Err(src.at(
                e.at.span.clone(),
                format!("{key}.at"),
                format!(
                    "command at {} s is not before the mission ends at {} s",
                    check::show(at.secs()),
                    check::show(duration.secs())
                ),
                Some("at < mission.duration".to_string()),
            ));
        }
        let command = match e.command.value {
            FlightCommandName::AttitudeHold => {
                attitude_command(src, e, &key, "attitude_hold", false)?
            }
            FlightCommandName::AttitudeManeuver => {
                attitude_command(src, e, &key, "attitude_maneuver", true)?
            }
            FlightCommandName::DeltaVBurn | FlightCommandName::LambertBurn => {
                let lambert = e.command.value == FlightCommandName::LambertBurn;
                let name = if lambert {
                    "lambert_burn"
                } else {
                    "delta_v_burn"
                };
                forbid(src, &e.frame, &format!("{key}.frame"), name, BURN_KEYS)?;
                forbid(
                    src,
                    &e.attitude,
                    &format!("{key}.attitude"),
                    name,
                    BURN_KEYS,
                )?;
                let propulsion = propulsion(src, e, &key, name, orbiter)?;
                if let Propulsion::Omps { align, .. } = &propulsion
                    && *align > at
                {
                    return Err(src.at(
                        e.align
                            .as_ref()
                            .map_or(e.at.span.clone(), |a| a.span.clone()),
                        format!("{key}.align"),
                        format!(
                            "the alignment would start {} s before mission start",
                            check::show((*align - at).secs())
                        ),
                        Some(format!("align <= at ({} s)", check::show(at.secs()))),
                    ));
                }
                FlightCommand::Burn {
                    propulsion,
                    target: burn_target(src, e, &key, lambert, vehicles)?,
                    jets: group(&e.jets),
                }
            }
        };
        let g = match &command {
            FlightCommand::AttitudeHold { jets, .. }
            | FlightCommand::AttitudeManeuver { jets, .. }
            | FlightCommand::Burn { jets, .. } => *jets,
        };
        check_jets(src, e, &key, orbiter, g)?;
        out.push(PlannedCommand {
            at,
            command,
            index: i,
        });
    }
    out.sort_by_key(|c| c.at);
    Ok(out)
}

fn dap(
    src: &SourceFile<'_>,
    spec: &Option<Located<DapSpec>>,
    key: &str,
    mut cfg: CoastDapConfig,
) -> Result<CoastDapConfig, D> {
    let Some(s) = spec else {
        return Ok(cfg);
    };
    let s = &s.value;
    let k = |f: &str| format!("{key}.{f}");
    cfg.cycle_s = time(
        src,
        &s.cycle,
        &k("cycle"),
        SimTime::from_secs_f64(cfg.cycle_s),
        1.0,
    )?
    .secs();
    let db = quantity(
        src,
        &s.attitude_deadband,
        &k("attitude_deadband"),
        cfg.attitude_deadband_rad.x,
        false,
    )?;
    cfg.attitude_deadband_rad = nalgebra::Vector3::repeat(db);
    let rdb = quantity(
        src,
        &s.rate_deadband,
        &k("rate_deadband"),
        cfg.rate_deadband_rad_s.x,
        false,
    )?;
    cfg.rate_deadband_rad_s = nalgebra::Vector3::repeat(rdb);
    cfg.maneuver_rate_rad_s = quantity(
        src,
        &s.maneuver_rate,
        &k("maneuver_rate"),
        cfg.maneuver_rate_rad_s,
        false,
    )?;
    cfg.drift_rate_fraction = ratio(
        src,
        &s.drift_rate_fraction,
        &k("drift_rate_fraction"),
        cfg.drift_rate_fraction,
    )?;
    cfg.maneuver_accel_fraction = ratio(
        src,
        &s.maneuver_accel_fraction,
        &k("maneuver_accel_fraction"),
        cfg.maneuver_accel_fraction,
    )?;
    cfg.auto_maneuver_threshold_rad = quantity(
        src,
        &s.auto_maneuver_threshold,
        &k("auto_maneuver_threshold"),
        cfg.auto_maneuver_threshold_rad,
        false,
    )?;
    cfg.translation_authority_fraction = ratio(
        src,
        &s.translation_authority_fraction,
        &k("translation_authority_fraction"),
        cfg.translation_authority_fraction,
    )?;
    if let Err(gnc::GncError::InvalidConfig { field, reason, .. }) = cfg.validate() {
        return Err(src.at(
            spec.as_ref().map_or(0..0, |s| s.span.clone()),
            key,
            format!("{field}: {reason}"),
            Some("values in their domain (see gnc::control::coast_dap)".to_string()),
        ));
    }
    Ok(cfg)
}

/// Resolve `[control]` (absent: the defaults of [`ControlSettings::default`]).
pub(crate) fn control(
    src: &SourceFile<'_>,
    sec: Option<&Located<ControlSection>>,
) -> Result<ControlSettings, D> {
    let mut out = ControlSettings::default();
    let Some(sec) = sec else {
        return Ok(out);
    };
    let c = &sec.value;
    out.primary = dap(src, &c.primary, "control.primary", out.primary)?;
    out.vernier = dap(src, &c.vernier, "control.vernier", out.vernier)?;
    out.translation_deadband_m_s = quantity(
        src,
        &c.translation_deadband,
        "control.translation_deadband",
        out.translation_deadband_m_s,
        false,
    )?;
    out.residual_threshold_m_s = quantity(
        src,
        &c.residual_threshold,
        "control.residual_threshold",
        out.residual_threshold_m_s,
        false,
    )?;
    out.translation_timeout_s = time(
        src,
        &c.translation_timeout,
        "control.translation_timeout",
        SimTime::from_secs_f64(out.translation_timeout_s),
        3600.0,
    )?
    .secs();
    if let Some(l) = &c.tvc_steering {
        out.tvc_steering = match l.value {
            TvcSteeringName::CrossProduct => OmpsSteering::CrossProduct,
            TvcSteeringName::ExternalDeltaV => OmpsSteering::ExternalDeltaV,
        };
    }
    out.k_steer_rad_s = quantity(src, &c.k_steer, "control.k_steer", out.k_steer_rad_s, false)?;
    out.steer_start_s = quantity(
        src,
        &c.steer_start,
        "control.steer_start",
        out.steer_start_s,
        true,
    )?;
    out.steer_cutoff_s = quantity(
        src,
        &c.steer_cutoff,
        "control.steer_cutoff",
        out.steer_cutoff_s,
        true,
    )?;
    out.thrust_offset_start_s = quantity(
        src,
        &c.thrust_offset_start,
        "control.thrust_offset_start",
        out.thrust_offset_start_s,
        true,
    )?;
    Ok(out)
}

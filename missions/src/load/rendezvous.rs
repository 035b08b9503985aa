//! `[rendezvous]`: the orbiter's rendezvous sequence, checked against the vehicles, the
//! orbiter's engines and jets, and the sequencer's phase order (unknown phases, holds that
//! reference no phase of the sequence, impossible orderings: each a located diagnostic).

use super::navigation::quantity;
use super::sim_time;
use crate::file::{
    BrakingModeName, DockedHoldName, JetGroupName, RendezvousSection, TrackWingName,
};
use crate::model::rendezvous::{DockedHold, DockedSettings, NavHold, PHASES, RendezvousSettings};
use crate::model::{MissionVehicle, Role};
use gnc::control::jet_select::JetGroup;
use gnc::proximity::{BrakingConfig, BrakingMode, StationKeepingConfig};
use gnc::rendezvous::SkylabProfile;
use nalgebra::Vector3;
use sim::time::SimTime;
use vehicles::check;
use vehicles::diag::{Diagnostic, SourceFile};
use vehicles::located::Located;

type D = Box<Diagnostic>;

const K: &str = "rendezvous";

fn known_phases() -> String {
    PHASES[..PHASES.len() - 1].join(", ")
}

/// The phase list: known names, the sequencer's order, no repeats; NC1..TPI all present
/// (Table 2 plans the five together); midcourses as many as `midcourses`; station keeping
/// only after braking.
fn phases(
    src: &SourceFile<'_>,
    list: &Located<Vec<Located<String>>>,
    n_mc: usize,
) -> Result<Vec<usize>, D> {
    let mut out: Vec<usize> = Vec::new();
    for (j, p) in list.value.iter().enumerate() {
        let key = format!("{K}.phases[{j}]");
        let Some(i) = PHASES[..PHASES.len() - 1]
            .iter()
            .position(|n| *n == p.value)
        else {
            return Err(src.at(
                p.span.clone(),
                key,
                format!("unknown phase \"{}\"", p.value),
                Some(format!("one of: {}", known_phases())),
            ));
        };
        if let Some(&last) = out.last()
            && i <= last
        {
            return Err(src.at(
                p.span.clone(),
                key,
                format!(
                    "phase \"{}\" cannot follow \"{}\" (impossible ordering)",
                    p.value, PHASES[last]
                ),
                Some(format!("phases in the order: {}", known_phases())),
            ));
        }
        out.push(i);
    }
    let need = |name: &str, why: &str| -> Result<(), D> {
        let i = PHASES.iter().position(|n| *n == name).expect("known");
        if out.contains(&i) {
            return Ok(());
        }
        Err(src.at(
            list.span.clone(),
            format!("{K}.phases"),
            format!("the sequence has no phase \"{name}\""),
            Some(why.to_string()),
        ))
    };
    // A sequence may start at a proximity phase (braking, station keeping, docking): then
    // nothing is planned. Any targeting phase needs the whole Table 2 plan.
    let planned = out.iter().any(|&i| maneuver_phase(PHASES[i]));
    if planned {
        for m in ["insertion", "NC1", "NC2", "NCC", "NSR", "TPI"] {
            need(
                m,
                "insertion and NC1, NC2, NCC, NSR, TPI: Table 2 plans the five maneuvers together",
            )?;
        }
    }
    let mcs = out.iter().filter(|&&i| PHASES[i].starts_with("MC")).count();
    if planned && mcs != n_mc {
        return Err(src.at(
            list.span.clone(),
            format!("{K}.phases"),
            format!("{mcs} midcourse phases for {n_mc} midcourses"),
            Some("one phase MC1, MC2, ... per entry of rendezvous.midcourses".to_string()),
        ));
    }
    let has = |name: &str| out.iter().any(|&i| PHASES[i] == name);
    let first = out.first().map(|&i| PHASES[i]);
    if has("station_keeping") && !has("braking") && first != Some("station_keeping") {
        need("braking", "station keeping starts where braking ends")?;
    }
    if has("docked") && !has("docking") {
        need(
            "docking",
            "the stack flies after the docking phase's hard dock",
        )?;
    }
    if has("docking") && !has("station_keeping") && first != Some("docking") {
        need(
            "station_keeping",
            "docking starts from the station-keeping point",
        )?;
    }
    Ok(out)
}

fn group(name: Option<&Located<JetGroupName>>) -> JetGroup {
    match name.map(|g| g.value) {
        Some(JetGroupName::Vernier) => JetGroup::Vernier,
        _ => JetGroup::Primary,
    }
}

/// The 9.8.1.1 targeting phases (insertion, NC1 ... MCn).
fn maneuver_phase(name: &str) -> bool {
    !matches!(
        name,
        "braking" | "station_keeping" | "docking" | "docked" | "end"
    )
}

fn engines(
    src: &SourceFile<'_>,
    list: &Located<Vec<Located<String>>>,
    orbiter: &MissionVehicle,
) -> Result<Vec<usize>, D> {
    let model = &orbiter.model;
    let valid: Vec<&str> = model.engines.iter().map(|x| x.name.as_str()).collect();
    let mut out = Vec::new();
    for (j, n) in list.value.iter().enumerate() {
        let key = format!("{K}.engines[{j}]");
        let Some(i) = valid.iter().position(|v| *v == n.value) else {
            return Err(src.at(
                n.span.clone(),
                key,
                format!("vehicle \"{}\" has no engine \"{}\"", orbiter.name, n.value),
                Some(format!("one of: {}", valid.join(", "))),
            ));
        };
        if out.contains(&i) || model.engines[i].gimbal.is_none() {
            return Err(src.at(
                n.span.clone(),
                key,
                format!("engine \"{}\" is listed twice or has no gimbal", n.value),
                Some("each gimballed OMPS engine once".to_string()),
            ));
        }
        out.push(i);
    }
    if out.is_empty() || out.len() > 2 {
        return Err(src.at(
            list.span.clone(),
            format!("{K}.engines"),
            format!("{} engines listed", out.len()),
            Some("one or two OMPS engines".to_string()),
        ));
    }
    Ok(out)
}

/// The resolved `[rendezvous]` section.
pub(crate) fn rendezvous(
    src: &SourceFile<'_>,
    sec: &Located<RendezvousSection>,
    vehicles: &[MissionVehicle],
    duration: SimTime,
) -> Result<RendezvousSettings, D> {
    let r = &sec.value;
    let target = vehicles
        .iter()
        .position(|v| v.name == r.target.value && v.role == Role::Target)
        .ok_or_else(|| {
            src.at(
                r.target.span.clone(),
                format!("{K}.target"),
                format!("no target vehicle \"{}\"", r.target.value),
                Some("the name of the vehicle with role = \"target\"".to_string()),
            )
        })?;
    let orbiter = vehicles
        .iter()
        .find(|v| v.role == Role::Orbiter)
        .ok_or_else(|| {
            src.at(
                sec.span.clone(),
                K,
                "the mission has no orbiter",
                Some("a vehicle with role = \"orbiter\"".to_string()),
            )
        })?;
    let d = SkylabProfile::default();
    // nc1 and tpi matter only to a sequence that plans (one with the targeting phases).
    let planned = r.phases.value.iter().any(|p| maneuver_phase(&p.value));
    let time_of = |q: &Option<Located<vehicles::units::Quantity<vehicles::units::Time>>>,
                   name: &str,
                   default: f64|
     -> Result<f64, D> {
        match q {
            Some(q) => Ok(sim_time(src, q, &format!("{K}.{name}"), name, false)?.secs()),
            None if !planned => Ok(default),
            None => Err(src.at(
                sec.span.clone(),
                format!("{K}.{name}"),
                format!("missing {name}"),
                Some(format!(
                    "{name}: the targeting phases (insertion ... TPI) need it"
                )),
            )),
        }
    };
    let nc1 = time_of(&r.nc1, "nc1", 0.0)?;
    let tpi = time_of(&r.tpi, "tpi", d.t_tpi_s)?;
    if let Some(tq) = r
        .tpi
        .as_ref()
        .filter(|_| tpi <= nc1 || tpi >= duration.secs())
    {
        return Err(src.at(
            tq.span.clone(),
            format!("{K}.tpi"),
            format!(
                "TPI at {} s is not between NC1 ({} s) and the mission's end",
                check::show(tpi),
                check::show(nc1)
            ),
            Some("nc1 < tpi < mission.duration (impossible ordering)".to_string()),
        ));
    }
    let mut fractions = d.midcourse_fractions.clone();
    if let Some(m) = &r.midcourses {
        fractions.clear();
        for (j, f) in m.value.iter().enumerate() {
            let key = format!("{K}.midcourses[{j}]");
            let x = check::finite(src, f, &key)?;
            let prev = fractions.last().copied().unwrap_or(0.0);
            if x <= prev || x >= 1.0 {
                return Err(src.at(
                    f.span.clone(),
                    key,
                    format!(
                        "midcourse fraction {} out of order or range",
                        check::show(x)
                    ),
                    Some("increasing fractions of the TPI transfer, 0 < f < 1".to_string()),
                ));
            }
            fractions.push(x);
        }
    }
    let revs = |v: &Option<Located<f64>>, key: &str, default: f64| -> Result<f64, D> {
        match v {
            None => Ok(default),
            Some(x) => {
                let n = check::finite(src, x, key)?;
                if n <= 0.0 {
                    return Err(src.at(
                        x.span.clone(),
                        key,
                        "revolutions must be > 0",
                        Some("a number > 0".to_string()),
                    ));
                }
                Ok(n)
            }
        }
    };
    let profile = SkylabProfile {
        t_tpi_s: tpi,
        dh_ncc_m: quantity(src, &r.dh_ncc, &format!("{K}.dh_ncc"), d.dh_ncc_m, false)?,
        dh_tpi_m: quantity(src, &r.dh_tpi, &format!("{K}.dh_tpi"), d.dh_tpi_m, false)?,
        nr_nc1_nc2: revs(
            &r.revolutions_nc1_nc2,
            &format!("{K}.revolutions_nc1_nc2"),
            d.nr_nc1_nc2,
        )?,
        nr_nc2_ncc: revs(
            &r.revolutions_nc2_ncc,
            &format!("{K}.revolutions_nc2_ncc"),
            d.nr_nc2_ncc,
        )?,
        dt_ncc_nsr_s: quantity(
            src,
            &r.ncc_to_nsr,
            &format!("{K}.ncc_to_nsr"),
            d.dt_ncc_nsr_s,
            false,
        )?,
        elevation_angle_rad: quantity(
            src,
            &r.elevation_angle,
            &format!("{K}.elevation_angle"),
            d.elevation_angle_rad,
            false,
        )?,
        theta_tpf_rad: quantity(
            src,
            &r.transfer_angle,
            &format!("{K}.transfer_angle"),
            d.theta_tpf_rad,
            false,
        )?,
        midcourse_fractions: fractions,
        ..d
    };
    let phase_list = phases(src, &r.phases, profile.midcourse_fractions.len())?;
    let has_docking = phase_list.iter().any(|&i| PHASES[i] == "docking");
    let has_docked = phase_list.iter().any(|&i| PHASES[i] == "docked");
    let mut holds = Vec::new();
    for (j, h) in r.hold.iter().enumerate() {
        let key = format!("{K}.hold[{j}]");
        let Some(i) = PHASES
            .iter()
            .position(|n| *n == h.phase.value)
            .filter(|i| phase_list.contains(i))
        else {
            return Err(src.at(
                h.phase.span.clone(),
                format!("{key}.phase"),
                format!(
                    "the hold references \"{}\", which is no phase of the sequence",
                    h.phase.value
                ),
                Some("a phase of rendezvous.phases".to_string()),
            ));
        };
        holds.push(NavHold {
            phase: i,
            max_position_sigma_m: check::positive(
                src,
                &h.position_sigma,
                &format!("{key}.position_sigma"),
                "position_sigma",
            )?,
            timeout_s: sim_time(src, &h.timeout, &format!("{key}.timeout"), "timeout", false)?
                .secs(),
        });
    }
    let mut braking = BrakingConfig::default();
    if let Some(m) = &r.braking {
        braking.mode = match m.value {
            BrakingModeName::LosControl => BrakingMode::LosControl,
            BrakingModeName::Lambert => BrakingMode::Lambert,
        };
    }
    let mut station_keeping = StationKeepingConfig::default();
    if let Some(h) = &r.hold_range {
        let range = check::positive(src, h, &format!("{K}.hold_range"), "hold_range")?;
        let z = &mut braking.zone;
        let scale = range / z.hold_range_m;
        z.hold_range_m = range;
        z.range_min_m *= scale;
        z.range_max_m *= scale;
        station_keeping.hold_point_lvlh_m = Vector3::new(0.0, -range, 0.0);
    }
    if let Some(c) = &r.zone_cone {
        let gamma = check::positive(src, c, &format!("{K}.zone_cone"), "zone_cone")?;
        if gamma > 90f64.to_radians() {
            return Err(src.at(
                c.span.clone(),
                format!("{K}.zone_cone"),
                format!("zone_cone {:.1} deg is beyond 90 deg", gamma.to_degrees()),
                Some("a cone half-angle about the approach axis in (0, 90] deg".into()),
            ));
        }
        braking.zone.cone_half_angle_rad = gamma;
    }
    let prox = quantity(
        src,
        &r.proximity_cycle,
        &format!("{K}.proximity_cycle"),
        braking.cycle_s,
        false,
    )?;
    braking.cycle_s = prox;
    if let Err(e) = braking.validate() {
        return Err(src.at(
            sec.span.clone(),
            K,
            format!("braking configuration: {e}"),
            None,
        ));
    }
    if let Err(e) = station_keeping.validate() {
        return Err(src.at(
            sec.span.clone(),
            K,
            format!("station-keeping configuration: {e}"),
            None,
        ));
    }
    Ok(RendezvousSettings {
        target,
        profile,
        nc1_s: nc1,
        lead_s: sim_time(src, &r.lead, &format!("{K}.lead"), "lead", false)?.secs(),
        omps_min_dv_m_s: check::positive(
            src,
            &r.omps_above,
            &format!("{K}.omps_above"),
            "omps_above",
        )?,
        engines: engines(src, &r.engines, orbiter)?,
        align: sim_time(src, &r.align, &format!("{K}.align"), "align", false)?,
        jets: group(r.jets.as_ref()),
        track_jets: group(r.track_jets.as_ref().or(r.jets.as_ref())),
        track_wing_plus_normal: r
            .track_wing
            .as_ref()
            .is_some_and(|w| w.value == TrackWingName::PlusOrbitNormal),
        holds,
        phases: phase_list,
        braking,
        braking_start_delay_s: quantity(
            src,
            &r.braking_delay,
            &format!("{K}.braking_delay"),
            0.0,
            true,
        )?,
        station_keeping,
        station_keeping_s: sim_time(
            src,
            &r.station_keeping,
            &format!("{K}.station_keeping"),
            "station_keeping",
            false,
        )?
        .secs(),
        proximity_cycle_s: prox,
        track_range_m: r
            .track_range
            .as_ref()
            .map(|q| check::positive(src, q, &format!("{K}.track_range"), "track_range"))
            .transpose()?,
        track_retarget_rad: quantity(
            src,
            &r.track_retarget,
            &format!("{K}.track_retarget"),
            5f64.to_radians(),
            false,
        )?,
        track_rate_rad_s: match &r.track_rate {
            Some(_) => Some(quantity(
                src,
                &r.track_rate,
                &format!("{K}.track_rate"),
                0.0,
                false,
            )?),
            None => None,
        },
        docking: match (&r.docking, has_docking) {
            (Some(d), _) => Some(super::docking::docking(src, d, vehicles, target)?),
            (None, true) => {
                return Err(src.at(
                    r.phases.span.clone(),
                    format!("{K}.phases"),
                    "phase \"docking\" has no [rendezvous.docking] table",
                    Some("a [rendezvous.docking] table (missions/README.md)".to_string()),
                ));
            }
            (None, false) => None,
        },
        docked: match (&r.docked, has_docked) {
            (Some(d), true) => {
                let duration_s = sim_time(
                    src,
                    &d.value.duration,
                    &format!("{K}.docked.duration"),
                    "duration",
                    false,
                )?
                .secs();
                Some(DockedSettings {
                    duration_s,
                    hold: match d.value.attitude_hold.as_ref().map(|h| h.value) {
                        None | Some(DockedHoldName::Lvlh) => DockedHold::Lvlh,
                        Some(DockedHoldName::Inertial) => DockedHold::Inertial,
                    },
                })
            }
            (Some(d), false) => {
                return Err(src.at(
                    d.span.clone(),
                    format!("{K}.docked"),
                    "[rendezvous.docked] without the phase \"docked\"".to_string(),
                    Some(
                        "\"docked\" as the last of rendezvous.phases, or no [rendezvous.docked]"
                            .to_string(),
                    ),
                ));
            }
            (None, true) => {
                return Err(src.at(
                    r.phases.span.clone(),
                    format!("{K}.phases"),
                    "phase \"docked\" has no [rendezvous.docked] table",
                    Some(
                        "a [rendezvous.docked] table with its duration (missions/README.md)"
                            .to_string(),
                    ),
                ));
            }
            (None, false) => None,
        },
    })
}

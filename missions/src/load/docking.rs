//! `[rendezvous.docking]`: the automatic docking phase (9.10.1 docking navigation, 9.10.2
//! docking control law), checked against the vehicles (the orbiter's docking sensor and
//! port, the target's lights and port) and the law's own validation (each failure a located
//! diagnostic). Omitted values are the seed's, read from
//! `gnc::docking_control::DockingControlConfig::seed`.

use super::navigation::quantity;
use super::sim_time;
use crate::file::{DockingSpec, JetGroupName};
use crate::model::rendezvous::DockingSettings;
use crate::model::{MissionVehicle, Role};
use gnc::control::jet_select::JetGroup;
use gnc::docking_control::{DockingControlConfig, PortFrame};
use gnc::nav::docking::DockingNavConfig;
use vehicles::check;
use vehicles::diag::{Diagnostic, SourceFile};
use vehicles::located::Located;

type D = Box<Diagnostic>;

const K: &str = "rendezvous.docking";

/// Phase 1 time limit T_max of 9.10.2 (part3 7.7: "T_max = 300 s"), s.
const SEED_PHASE1_TIME_S: f64 = 300.0;

/// Largest rate-differencing span f accepted (a sanity bound: 1000 cycles).
const MAX_RATE_CYCLES: f64 = 1000.0;

/// The orbiter's port frame for the law (its `[docking]` position, axis and up).
pub(crate) fn port_frame(orbiter: &MissionVehicle) -> Option<PortFrame> {
    let p = orbiter.model.docking.as_ref()?;
    PortFrame::new(p.position_body_m, p.axis_body, p.up_body).ok()
}

/// The resolved `[rendezvous.docking]`, for the sequence's `target`.
pub(crate) fn docking(
    src: &SourceFile<'_>,
    sec: &Located<DockingSpec>,
    vehicles: &[MissionVehicle],
    target: usize,
) -> Result<DockingSettings, D> {
    let d = &sec.value;
    let need = |ok: bool, what: &str, help: &str| -> Result<(), D> {
        if ok {
            return Ok(());
        }
        Err(src.at(
            sec.span.clone(),
            K,
            what.to_string(),
            Some(help.to_string()),
        ))
    };
    let orbiter = vehicles.iter().find(|v| v.role == Role::Orbiter);
    let tv = &vehicles[target];
    need(
        orbiter.is_some_and(|o| o.model.sensors.docking_sensor.is_some()),
        "the orbiter has no docking sensor",
        "a [sensors.docking_sensor] in the orbiter's vehicle file",
    )?;
    let port = orbiter.and_then(port_frame);
    need(
        port.is_some(),
        "the orbiter has no usable docking port",
        "a [docking] port (position, axis, up not parallel) in the orbiter's vehicle file",
    )?;
    need(
        tv.model.docking_lights.is_some() && tv.model.docking.is_some(),
        &format!(
            "target \"{}\" has no docking lights or no docking port",
            tv.name
        ),
        "[docking_lights] and [docking] in the target's vehicle file",
    )?;
    let seed = DockingControlConfig::seed(port.expect("checked"));
    let key = |k: &str| format!("{K}.{k}");
    let rate_cycles = match &d.rate_cycles {
        None => DockingNavConfig::default().rate_cycles,
        Some(v) => {
            let x = check::finite(src, v, &key("rate_cycles"))?;
            if !(1.0..=MAX_RATE_CYCLES).contains(&x) || x.fract() != 0.0 {
                return Err(src.at(
                    v.span.clone(),
                    key("rate_cycles"),
                    format!(
                        "rate_cycles {} is not a whole number of cycles",
                        check::show(x)
                    ),
                    Some("an integer from 1 to 1000".to_string()),
                ));
            }
            x as usize
        }
    };
    let ambiguity_gate = match &d.ambiguity_gate {
        None => DockingNavConfig::default().ambiguity_gate,
        Some(v) => {
            let x = check::finite(src, v, &key("ambiguity_gate"))?;
            if x <= 0.0 {
                return Err(src.at(
                    v.span.clone(),
                    key("ambiguity_gate"),
                    format!("ambiguity_gate {} is not positive", check::show(x)),
                    Some(
                        "a chi-square value > 0 (22.46: the 0.999 quantile with 6 degrees of \
                         freedom)"
                            .to_string(),
                    ),
                ));
            }
            x
        }
    };
    let authority_fraction = match &d.authority_fraction {
        None => 1.0,
        Some(v) => {
            let x = check::finite(src, v, &key("authority_fraction"))?;
            if !(x > 0.0 && x <= 1.0) {
                return Err(src.at(
                    v.span.clone(),
                    key("authority_fraction"),
                    format!("authority_fraction {} is out of range", check::show(x)),
                    Some("0 < authority_fraction <= 1".to_string()),
                ));
            }
            x
        }
    };
    let cycle_s = sim_time(src, &d.cycle, &key("cycle"), "cycle", false)?.secs();
    let post_contact_pulse_s = quantity(
        src,
        &d.post_contact_pulse,
        &key("post_contact_pulse"),
        0.0,
        true,
    )?;
    if let Some(v) = &d.post_contact_pulse
        && post_contact_pulse_s > cycle_s
    {
        return Err(src.at(
            v.span.clone(),
            key("post_contact_pulse"),
            format!(
                "post_contact_pulse {} s is longer than the docking cycle ({} s)",
                check::show(post_contact_pulse_s),
                check::show(cycle_s)
            ),
            Some("0 s (none) up to one cycle".to_string()),
        ));
    }
    let p2 = &seed.phase2;
    let coast_distance_m = quantity(
        src,
        &d.coast_distance,
        &key("coast_distance"),
        p2.coast_distance_m,
        false,
    )?;
    let out = DockingSettings {
        cycle_s,
        standoff_m: quantity(
            src,
            &d.standoff,
            &key("standoff"),
            seed.phase1.standoff_m,
            false,
        )?,
        phase1_timeout_s: quantity(
            src,
            &d.phase1_timeout,
            &key("phase1_timeout"),
            SEED_PHASE1_TIME_S,
            false,
        )?,
        station_hold_s: quantity(
            src,
            &d.station_hold,
            &key("station_hold"),
            seed.station_hold_s,
            true,
        )?,
        closing_low_mps: quantity(
            src,
            &d.closing_low,
            &key("closing_low"),
            p2.rate_low_mps,
            false,
        )?,
        closing_high_mps: quantity(
            src,
            &d.closing_high,
            &key("closing_high"),
            p2.rate_high_mps,
            false,
        )?,
        closing_aim_mps: quantity(
            src,
            &d.closing_aim,
            &key("closing_aim"),
            p2.rate_aim_mps,
            false,
        )?,
        coast_distance_m,
        handover_distance_m: quantity(
            src,
            &d.handover_distance,
            &key("handover_distance"),
            coast_distance_m,
            false,
        )?,
        coast_hold_margin_m: quantity(
            src,
            &d.coast_hold_margin,
            &key("coast_hold_margin"),
            0.0,
            true,
        )?,
        post_contact_pulse_s,
        post_contact_interval_s: quantity(
            src,
            &d.post_contact_interval,
            &key("post_contact_interval"),
            2.0,
            false,
        )?,
        probe_deadband_m: quantity(
            src,
            &d.probe_deadband,
            &key("probe_deadband"),
            p2.probe.deadband_m,
            false,
        )?,
        probe_inner_deadband_m: quantity(
            src,
            &d.probe_inner_deadband,
            &key("probe_inner_deadband"),
            p2.probe.inner_deadband_m,
            true,
        )?,
        lateral_rate_deadband_mps: quantity(
            src,
            &d.lateral_rate_deadband,
            &key("lateral_rate_deadband"),
            p2.probe.rate_deadband_mps,
            false,
        )?,
        cg_deadband_reserve_m: quantity(
            src,
            &d.cg_deadband_reserve,
            &key("cg_deadband_reserve"),
            p2.cg_deadband_reserve_m,
            true,
        )?,
        roll_deadband_rad: quantity(
            src,
            &d.roll_deadband,
            &key("roll_deadband"),
            p2.roll.deadband_rad,
            false,
        )?,
        rate_cycles,
        ambiguity_gate,
        timeout_s: sim_time(src, &d.timeout, &key("timeout"), "timeout", false)?.secs(),
        jets: match d.jets.as_ref().map(|g| g.value) {
            Some(JetGroupName::Vernier) => JetGroup::Vernier,
            _ => JetGroup::Primary,
        },
        authority_fraction,
        coast_jets: match d.coast_jets.as_ref().map(|g| g.value) {
            Some(JetGroupName::Primary) => JetGroup::Primary,
            _ => JetGroup::Vernier,
        },
        coast_rate_deadband_rad_s: match &d.coast_rate_deadband {
            Some(_) => Some(quantity(
                src,
                &d.coast_rate_deadband,
                &key("coast_rate_deadband"),
                0.0,
                false,
            )?),
            None => None,
        },
    };
    let order = |ok: bool, k: &str, span: Option<&std::ops::Range<usize>>, what: String, help| {
        if ok {
            return Ok(());
        }
        Err(src.at(
            span.cloned().unwrap_or_else(|| sec.span.clone()),
            key(k),
            what,
            Some(String::from(help)),
        ))
    };
    order(
        out.closing_low_mps < out.closing_aim_mps && out.closing_aim_mps < out.closing_high_mps,
        "closing_aim",
        d.closing_aim.as_ref().map(|q| &q.span),
        format!(
            "closing speeds {} < {} < {} m/s do not hold",
            check::show(out.closing_low_mps),
            check::show(out.closing_aim_mps),
            check::show(out.closing_high_mps)
        ),
        "closing_low < closing_aim < closing_high",
    )?;
    order(
        out.standoff_m > out.coast_distance_m,
        "standoff",
        d.standoff.as_ref().map(|q| &q.span),
        format!(
            "standoff {} m is not beyond the coast distance {} m",
            check::show(out.standoff_m),
            check::show(out.coast_distance_m)
        ),
        "standoff > coast_distance",
    )?;
    order(
        out.handover_distance_m <= out.coast_distance_m,
        "handover_distance",
        d.handover_distance.as_ref().map(|q| &q.span),
        format!(
            "handover_distance {} m is beyond the coast distance {} m",
            check::show(out.handover_distance_m),
            check::show(out.coast_distance_m)
        ),
        "handover_distance <= coast_distance",
    )?;
    order(
        out.timeout_s > out.phase1_timeout_s,
        "timeout",
        Some(&d.timeout.span),
        format!(
            "timeout {} s is not longer than phase1_timeout {} s",
            check::show(out.timeout_s),
            check::show(out.phase1_timeout_s)
        ),
        "timeout > phase1_timeout",
    )?;
    let cfg = out.law_config(seed.port);
    if let Err(e) = cfg.validate() {
        return Err(src.at(
            sec.span.clone(),
            K,
            format!("docking law configuration: {e}"),
            Some("see missions/README.md, section \"Rendezvous\", [rendezvous.docking]".into()),
        ));
    }
    Ok(out)
}

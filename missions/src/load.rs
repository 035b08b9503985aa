//! Mission file -> [`Mission`]: parse (`crate::file`), check every value, load the vehicle
//! files it names, resolve names to indices, sort the timeline.
//!
//! Every problem is one [`MissionError`] located to file, line, column and key path; the
//! loader never panics on input. Vehicle files are found relative to the mission file's folder
//! first, then relative to each folder above it (so `"../vehicles/orbiter.toml"` from
//! `missions/` and the repository-root form `"vehicles/orbiter.toml"` both work).

mod docking;
mod flight_plan;
mod mc_values;
mod monte_carlo;
mod navigation;
mod rendezvous;
mod settings;
mod state;
mod timeline;
mod vehicles_list;

use crate::error::MissionError;
use crate::file::MissionFile;
use crate::model::Mission;
use sim::time::{Epoch, SimTime};
use std::path::{Path, PathBuf};
use vehicles::check;
use vehicles::diag::{Diagnostic, SourceFile};
use vehicles::located::Located;
use vehicles::units::{Quantity, Time};

/// Longest mission (and longest time value): 100 days, within which `SimTime` seconds keep
/// nanosecond resolution.
pub const MAX_DURATION_S: f64 = 100.0 * 86_400.0;

/// Read, check and resolve a mission file and the vehicle files it names.
pub fn load_mission(path: &Path) -> Result<Mission, MissionError> {
    let text = std::fs::read_to_string(path).map_err(|source| MissionError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    load_mission_str(&text, path)
}

/// Check and resolve a mission file's text. `path` names it in messages and anchors the
/// relative paths of the vehicle files.
pub fn load_mission_str(text: &str, path: &Path) -> Result<Mission, MissionError> {
    let src = SourceFile::new(path, text);
    let file: MissionFile = toml::from_str(text).map_err(|e| src.from_toml(&e))?;
    resolve(&src, &file)
}

/// A time value as integer nanoseconds, checked to lie in [0, 100 d] (or (0, 100 d] when
/// `zero_allowed` is false).
pub(crate) fn sim_time(
    src: &SourceFile<'_>,
    q: &Located<Quantity<Time>>,
    key: &str,
    what: &str,
    zero_allowed: bool,
) -> Result<SimTime, Box<Diagnostic>> {
    let s = q.value.si();
    let low_ok = if zero_allowed { s >= 0.0 } else { s > 0.0 };
    if !low_ok || s > MAX_DURATION_S {
        let low = if zero_allowed { "0 <= " } else { "0 < " };
        return Err(src.at(
            q.span.clone(),
            key,
            format!("{what} {} s is out of range", check::show(s)),
            Some(format!("{low}{what} <= 100 d")),
        ));
    }
    let t = SimTime::from_secs_f64(s);
    if !zero_allowed && t.ns() == 0 {
        return Err(src.at(
            q.span.clone(),
            key,
            format!("{what} {} s rounds to 0 ns", check::show(s)),
            Some(format!("{what} of at least 1 ns")),
        ));
    }
    Ok(t)
}

fn resolve(src: &SourceFile<'_>, file: &MissionFile) -> Result<Mission, MissionError> {
    let m = &file.mission;
    let name = check::name(src, &m.name, "mission.name")?;
    let epoch = Epoch::parse(&m.epoch.value.0).map_err(|e| {
        let reason = match e {
            sim::SimError::Epoch { reason, .. } => reason,
            other => other.to_string(),
        };
        src.at(
            m.epoch.span.clone(),
            "mission.epoch",
            format!("invalid UTC epoch \"{}\": {reason}", m.epoch.value.0),
            Some("an ISO 8601 UTC instant such as \"2026-12-14T12:00:00Z\"".to_string()),
        )
    })?;
    let duration = sim_time(src, &m.duration, "mission.duration", "duration", false)?;
    let environment = settings::environment(&file.environment);
    let integrator = settings::integrator(src, &file.integrator)?;
    let telemetry = settings::telemetry(src, &file.telemetry)?;
    let vehicles = vehicles_list::vehicles(src, &file.vehicles)?;
    let timeline = timeline::timeline(src, &file.timeline, &vehicles, duration)?;
    let navigation = navigation::navigation(src, file.navigation.as_ref(), &vehicles)?;
    if file.navigation.is_none() {
        navigation::default_needs_imu(src, &file.vehicles, &vehicles)?;
    }
    let flight_plan = flight_plan::flight_plan(src, &file.flight_plan, &vehicles, duration)?;
    let control = flight_plan::control(src, file.control.as_ref())?;
    let rendezvous = match &file.rendezvous {
        Some(r) => Some(rendezvous::rendezvous(src, r, &vehicles, duration)?),
        None => None,
    };
    let output_dir = file
        .output
        .as_ref()
        .and_then(|o| o.dir.as_ref())
        .map(PathBuf::from);
    let mut mission = Mission {
        name,
        description: m.description.clone(),
        source: src.path().to_path_buf(),
        epoch,
        duration,
        seed: m.seed,
        environment,
        integrator,
        telemetry,
        output_dir,
        vehicles,
        timeline,
        monte_carlo: None,
        navigation,
        flight_plan,
        control,
        rendezvous,
    };
    if let Some(mc) = &file.monte_carlo {
        mission.monte_carlo = Some(monte_carlo::monte_carlo(src, mc, &mission)?);
    }
    Ok(mission)
}

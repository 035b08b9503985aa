//! `[[vehicles]]`: names, roles, vehicle files, initial states and attitudes, attitude holds
//! (only for a vehicle whose file has `[attitude_control]`).

use super::state;
use crate::error::MissionError;
use crate::file::{AttitudeHoldName, RoleName, VehicleEntry};
use crate::model::{AttitudeHoldMode, InitialState, MissionVehicle, Role};
use std::path::{Path, PathBuf};
use vehicles::check;
use vehicles::diag::SourceFile;
use vehicles::located::Located;
use vehicles::units::{Mass, Quantity};

/// Candidate locations of a vehicle file named `rel` in the mission file `mission`: the
/// mission file's folder, then each folder above it.
pub(crate) fn candidates(mission: &Path, rel: &str) -> Vec<PathBuf> {
    let rel_path = Path::new(rel);
    if rel_path.is_absolute() {
        return vec![rel_path.to_path_buf()];
    }
    let dir = mission
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let mut out: Vec<PathBuf> = Vec::new();
    for ancestor in dir.ancestors() {
        let candidate = if ancestor.as_os_str().is_empty() || ancestor == Path::new(".") {
            rel_path.to_path_buf()
        } else {
            ancestor.join(rel_path)
        };
        if !out.contains(&candidate) {
            out.push(candidate);
        }
    }
    out
}

fn load_model(
    src: &SourceFile<'_>,
    entry: &VehicleEntry,
    key: &str,
) -> Result<(PathBuf, vehicles::model::VehicleModel), MissionError> {
    let tried = candidates(src.path(), &entry.file.value);
    let found = tried.iter().find(|p| p.is_file()).cloned();
    let at = |message: String, expected: Option<String>| {
        src.at(
            entry.file.span.clone(),
            format!("{key}.file"),
            message,
            expected,
        )
    };
    match found {
        None => {
            let list: Vec<String> = tried.iter().map(|p| p.display().to_string()).collect();
            Err(MissionError::MissingVehicleFile {
                diagnostic: at(
                    format!("vehicle file \"{}\" not found", entry.file.value),
                    Some(
                        "a vehicle file path relative to the mission file's folder (or to a \
                             folder above it)"
                            .to_string(),
                    ),
                )
                .with_hint(format!("tried: {}", list.join(", "))),
                tried,
            })
        }
        Some(path) => match vehicles::load::load_vehicle(&path) {
            Ok(model) => Ok((path, model)),
            Err(source) => Err(MissionError::Vehicle {
                source,
                referenced_at: at(
                    format!("vehicle file \"{}\" named here", entry.file.value),
                    None,
                ),
            }),
        },
    }
}

/// Check the vehicle list and load every vehicle file.
pub(crate) fn vehicles(
    src: &SourceFile<'_>,
    list: &Located<Vec<VehicleEntry>>,
) -> Result<Vec<MissionVehicle>, MissionError> {
    if list.value.is_empty() {
        return Err(src
            .at(
                list.span.clone(),
                "vehicles",
                "no vehicles",
                Some("one orbiter and at most one target under [[vehicles]]".to_string()),
            )
            .into());
    }
    let mut names: Vec<String> = Vec::new();
    let mut orbiter: Option<usize> = None;
    let mut target: Option<usize> = None;
    for (i, v) in list.value.iter().enumerate() {
        let key = format!("vehicles[{i}]");
        let name = check::name(src, &v.name, &format!("{key}.name"))?;
        check::unique(src, &v.name, &format!("{key}.name"), &names, "vehicle")?;
        names.push(name);
        let slot = match v.role.value {
            RoleName::Orbiter => &mut orbiter,
            RoleName::Target => &mut target,
        };
        if let Some(first) = *slot {
            let role = match v.role.value {
                RoleName::Orbiter => "orbiter",
                RoleName::Target => "target",
            };
            return Err(src
                .at(
                    v.role.span.clone(),
                    format!("{key}.role"),
                    format!("a second {role}: vehicles[{first}] is already the {role}"),
                    Some("exactly one orbiter and at most one target".to_string()),
                )
                .into());
        }
        *slot = Some(i);
    }
    if orbiter.is_none() {
        return Err(src
            .at(
                list.span.clone(),
                "vehicles",
                "no vehicle has role = \"orbiter\"",
                Some("exactly one orbiter".to_string()),
            )
            .into());
    }
    let mut out = Vec::with_capacity(list.value.len());
    for (i, v) in list.value.iter().enumerate() {
        let key = format!("vehicles[{i}]");
        let initial_state = state::initial_state(
            src,
            &v.initial_state,
            &format!("{key}.initial_state"),
            &names,
            i,
        )?;
        let initial_attitude =
            state::attitude(src, &v.initial_attitude, &format!("{key}.initial_attitude"))?;
        let (file, mut model) = load_model(src, v, &key)?;
        if let Some(p) = &v.propellant {
            load_propellant(src, p, &format!("{key}.propellant"), &mut model)?;
        }
        let attitude_hold = attitude_hold(src, v, &key, &file, &model)?;
        out.push(MissionVehicle {
            name: names[i].clone(),
            role: match v.role.value {
                RoleName::Orbiter => Role::Orbiter,
                RoleName::Target => Role::Target,
            },
            file,
            model,
            initial_state,
            initial_attitude,
            attitude_hold,
        });
    }
    reject_cycles(src, list, &out)?;
    Ok(out)
}

/// The mission's propellant loading of `model`'s tanks: each named tank must exist, each
/// load be finite, >= 0 and at most the vehicle file's load (the capacity). The vehicle
/// file's dry mass properties stay; the tank masses change (vehicles::dynamics).
fn load_propellant(
    src: &SourceFile<'_>,
    loads: &Located<std::collections::BTreeMap<String, Located<Quantity<Mass>>>>,
    key: &str,
    model: &mut vehicles::model::VehicleModel,
) -> Result<(), MissionError> {
    let names: Vec<&str> = model.tanks.iter().map(|t| t.name.as_str()).collect();
    let mut loaded = Vec::with_capacity(loads.value.len());
    for (tank, q) in &loads.value {
        let k = format!("{key}.{tank}");
        let Some(i) = names.iter().position(|n| n == tank) else {
            return Err(src
                .at(
                    q.span.clone(),
                    k,
                    format!("vehicle `{}` has no tank `{tank}`", model.name),
                    Some(format!("one of: {}", names.join(", "))),
                )
                .into());
        };
        let kg = check::non_negative(src, q, &k, "propellant load")?;
        let capacity = model.tanks[i].propellant_kg;
        if kg > capacity {
            return Err(src
                .at(
                    q.span.clone(),
                    k,
                    format!(
                        "{} kg is more than tank `{tank}` holds ({} kg, the vehicle file's load)",
                        check::show(kg),
                        check::show(capacity)
                    ),
                    Some(format!("0 <= load <= {} kg", check::show(capacity))),
                )
                .into());
        }
        loaded.push((i, kg));
    }
    for (i, kg) in loaded {
        model.tanks[i].propellant_kg = kg;
    }
    Ok(())
}

/// `attitude_hold`: allowed only for a vehicle whose file has `[attitude_control]`.
fn attitude_hold(
    src: &SourceFile<'_>,
    entry: &VehicleEntry,
    key: &str,
    file: &Path,
    model: &vehicles::model::VehicleModel,
) -> Result<Option<AttitudeHoldMode>, MissionError> {
    let Some(hold) = &entry.attitude_hold else {
        return Ok(None);
    };
    if model.attitude_control.is_none() {
        return Err(src
            .at(
                hold.span.clone(),
                format!("{key}.attitude_hold"),
                format!(
                    "vehicle `{}` has no attitude control to hold an attitude with: {} has no \
                     [attitude_control]",
                    entry.name.value,
                    file.display()
                ),
                Some(
                    "attitude_hold only on a vehicle whose file has [attitude_control] \
                     (e.g. vehicles/skylab.toml); omit it for no control"
                        .to_string(),
                ),
            )
            .into());
    }
    Ok(Some(match hold.value {
        AttitudeHoldName::Lvlh => AttitudeHoldMode::Lvlh,
        AttitudeHoldName::Inertial => AttitudeHoldMode::Inertial,
    }))
}

/// Relative states must end at a vehicle with an absolute state.
fn reject_cycles(
    src: &SourceFile<'_>,
    list: &Located<Vec<VehicleEntry>>,
    vehicles: &[MissionVehicle],
) -> Result<(), MissionError> {
    let next = |i: usize| match vehicles[i].initial_state {
        InitialState::Relative { to, .. } => Some(to),
        _ => None,
    };
    for start in 0..vehicles.len() {
        let mut chain = vec![start];
        let mut at = start;
        while let Some(to) = next(at) {
            if chain.contains(&to) {
                chain.push(to);
                let names: Vec<&str> = chain.iter().map(|&k| vehicles[k].name.as_str()).collect();
                let span = list.value[start]
                    .initial_state
                    .value
                    .relative
                    .as_ref()
                    .map_or(list.value[start].initial_state.span.clone(), |r| {
                        r.value.to.span.clone()
                    });
                return Err(src
                    .at(
                        span,
                        format!("vehicles[{start}].initial_state.relative.to"),
                        format!("relative states form a cycle: {}", names.join(" -> ")),
                        Some(
                            "a chain of relative states that ends at a vehicle given by \
                             elements or eci"
                                .to_string(),
                        ),
                    )
                    .into());
            }
            chain.push(to);
            at = to;
        }
    }
    Ok(())
}

//! Vehicle file -> [`VehicleModel`]: parse (`crate::file`), convert the file's coordinates to
//! body axes (`[frame]`), derive the dry mass properties, check every value, resolve tank
//! references.
//!
//! Checks: names valid and unique per kind; masses, thrusts, Isp, limits and gains positive;
//! inertia positive definite and physically realisable (triangle inequality of the principal
//! moments); unit vectors within 1e-6 of norm 1 (rejected with their norm, never normalised);
//! docking `up` normal to `axis`, the docking mechanism's data (`load/docking.rs`); tanks
//! referenced by engines and jets exist; at most [`MAX_TANKS`] tanks and [`MAX_GIMBALLED`]
//! gimballed engines; `[attitude_control]` limits, capacity, bandwidth positive and damping in
//! (0, 2] (`load/attitude_control.rs`).

mod attitude_control;
mod docking;
mod frame;
mod mass;
mod propulsion;
mod sensors;

use crate::check;
use crate::diag::{Diagnostic, SourceFile};
use crate::error::VehicleError;
use crate::file::{DragSection, VehicleFile};
use crate::model::{Drag, MAX_GIMBALLED, MAX_TANKS, VehicleModel};
use frame::FileFrame;
use std::path::Path;

/// Read and resolve a vehicle file.
pub fn load_vehicle(path: &Path) -> Result<VehicleModel, VehicleError> {
    let text = std::fs::read_to_string(path).map_err(|source| VehicleError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    load_vehicle_str(&text, path)
}

/// Resolve a vehicle file's text; `path` is used in messages only.
pub fn load_vehicle_str(text: &str, path: &Path) -> Result<VehicleModel, VehicleError> {
    let src = SourceFile::new(path, text);
    let file: VehicleFile = toml::from_str(text).map_err(|e| src.from_toml(&e))?;
    Ok(resolve(&src, &file)?)
}

/// Check a parsed vehicle file and build the model.
pub fn resolve(src: &SourceFile<'_>, file: &VehicleFile) -> Result<VehicleModel, Box<Diagnostic>> {
    let name = check::name(src, &file.vehicle.name, "vehicle.name")?;
    let frame = FileFrame::new(src, &file.frame)?;
    let tanks = mass::tanks(src, &frame, &file.tanks)?;
    if tanks.len() > MAX_TANKS {
        let extra = &file.tanks[MAX_TANKS].name;
        return Err(src.at(
            extra.span.clone(),
            format!("tanks[{MAX_TANKS}].name"),
            format!("too many tanks: {} listed", tanks.len()),
            Some(format!("at most {MAX_TANKS} tanks")),
        ));
    }
    let dry = mass::dry_mass(src, &frame, &file.mass, &tanks)?;
    let engines = propulsion::engines(src, &frame, &file.engines, &tanks)?;
    let gimballed = engines.iter().filter(|e| e.gimbal.is_some()).count();
    if gimballed > MAX_GIMBALLED {
        let (i, extra) = file
            .engines
            .iter()
            .enumerate()
            .filter(|(_, e)| e.gimbal.is_some())
            .nth(MAX_GIMBALLED)
            .map(|(i, e)| (i, e.name.span.clone()))
            .unwrap_or((0, 0..0));
        return Err(src.at(
            extra,
            format!("engines[{i}].gimbal"),
            format!("too many gimballed engines: {gimballed}"),
            Some(format!("at most {MAX_GIMBALLED} gimballed engines")),
        ));
    }
    let jets = propulsion::jets(src, &frame, &file.jet_groups, &file.jets, &tanks)?;
    let docking = match &file.docking {
        Some(d) => Some(docking::docking_port(src, &frame, d)?),
        None => None,
    };
    let drag = drag(src, &file.drag)?;
    let sensors = sensors::sensors(src, &frame, &file.sensors)?;
    let docking_lights = match &file.docking_lights {
        Some(l) => Some(sensors::docking_lights(src, &frame, l)?),
        None => None,
    };
    let radar_cross_section_m2 = match &file.radar_signature {
        Some(r) => Some(check::positive(
            src,
            &r.cross_section,
            "radar_signature.cross_section",
            "radar cross-section",
        )?),
        None => None,
    };
    Ok(VehicleModel {
        name,
        description: file.vehicle.description.clone(),
        dry,
        tanks,
        engines,
        jets,
        docking,
        drag,
        sensors,
        docking_lights,
        radar_cross_section_m2,
        attitude_control: match &file.attitude_control {
            Some(a) => Some(attitude_control::attitude_control(src, a)?),
            None => None,
        },
    })
}

fn drag(src: &SourceFile<'_>, d: &DragSection) -> Result<Drag, Box<Diagnostic>> {
    let cd = check::finite(src, &d.cd, "drag.cd")?;
    if cd <= 0.0 {
        return Err(src.at(
            d.cd.span.clone(),
            "drag.cd",
            format!("drag coefficient {cd} is not positive"),
            Some("cd > 0 (about 2.2 for a satellite in free-molecular flow)".to_string()),
        ));
    }
    Ok(Drag {
        cd,
        area_m2: check::positive(src, &d.area, "drag.area", "reference area")?,
    })
}

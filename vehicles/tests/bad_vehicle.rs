//! Bad vehicle input: one located diagnostic each (file, line, column, key path, message,
//! expected), never a panic. Each case edits the shipped orbiter file.

use std::path::{Path, PathBuf};
use vehicles::diag::Diagnostic;
use vehicles::error::VehicleError;
use vehicles::load::load_vehicle_str;

fn good() -> String {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("orbiter.toml");
    match std::fs::read_to_string(&path) {
        Ok(s) => s,
        Err(e) => panic!("{}: {e}", path.display()),
    }
}

fn path() -> &'static Path {
    Path::new("vehicles/orbiter.toml")
}

fn edit(from: &str, to: &str) -> String {
    let g = good();
    assert!(g.contains(from), "{from:?} not in orbiter.toml");
    g.replacen(from, to, 1)
}

fn locate(text: &str, needle: &str) -> (usize, usize) {
    let at = match text.find(needle) {
        Some(i) => i,
        None => panic!("{needle:?} not in the text"),
    };
    let before = &text[..at];
    let line = before.matches('\n').count() + 1;
    (line, at - before.rfind('\n').map_or(0, |i| i + 1) + 1)
}

fn diag(text: &str) -> Diagnostic {
    match load_vehicle_str(text, path()) {
        Ok(_) => panic!("accepted"),
        Err(VehicleError::Invalid(d)) => *d,
        Err(e) => panic!("{e}"),
    }
}

fn case(text: &str, needle: &str, key: &str, message: &str, expected: &str) {
    let d = diag(text);
    assert_eq!(d.file, path());
    assert_eq!((d.line, d.column), locate(text, needle), "{d}");
    assert_eq!(d.key_path, key, "{d}");
    assert!(d.message.contains(message), "{d}");
    assert!(
        d.expected.as_deref().unwrap_or("").contains(expected),
        "{d}"
    );
}

#[test]
fn regress_bad_vehicle_non_unit_direction() {
    let t = edit(
        "direction = [-0.978710525, 0.101847729",
        "direction = [-0.97871, 0.1018",
    );
    case(
        &t,
        "[-0.97871, 0.1018",
        "engines[0].direction",
        "is not a unit vector: its norm is 0.999994626",
        "norm within 1e-6 of 1",
    );
}

#[test]
fn regress_bad_vehicle_unknown_tank() {
    let t = edit("tank = \"rcs_aft\"", "tank = \"rcs_back\"");
    case(
        &t,
        "\"rcs_back\"",
        "jets[6].tank",
        "unknown tank \"rcs_back\"",
        "one of: oms_left, oms_right, rcs_forward, rcs_aft",
    );
}

#[test]
fn regress_bad_vehicle_negative_mass() {
    let t = edit("mass = \"327359 lb\"", "mass = \"-3 lb\"");
    case(
        &t,
        "\"-3 lb\"",
        "mass.mass",
        "mass -1.360777 kg is not positive",
        "mass > 0",
    );
}

#[test]
fn regress_bad_vehicle_left_handed_frame() {
    let t = edit(
        "body_axes = [\"-x\", \"+y\", \"-z\"]",
        "body_axes = [\"-x\", \"+y\", \"+z\"]",
    );
    case(
        &t,
        "[\"-x\", \"+y\", \"+z\"]",
        "frame.body_axes",
        "left-handed",
        "right-handed",
    );
}

#[test]
fn regress_bad_vehicle_impossible_inertia() {
    let t = edit("xx = \"2.60e6 slug ft^2\"", "xx = \"60e6 slug ft^2\"");
    case(
        &t,
        "{ xx = \"60e6",
        "mass.inertia",
        "violate the triangle inequality",
        "positive definite",
    );
}

#[test]
fn regress_bad_vehicle_unit_of_wrong_dimension_in_group_default() {
    let t = edit("isp = \"289 s\"", "isp = \"289 lbf\"");
    case(
        &t,
        "\"289 lbf\"",
        "jet_groups.primary.isp",
        "\"lbf\" is a unit of force, not of time",
        "a time: s, ms, min, h, d",
    );
}

#[test]
fn regress_bad_vehicle_tanks_outweigh_loaded_mass() {
    let t = edit("propellant = \"10830 kg\"", "propellant = \"200000 kg\"");
    case(
        &t,
        "\"327359 lb\"  #",
        "mass.mass",
        "is not more than the",
        "a loaded mass above the tanks' total",
    );
}

#[test]
fn regress_bad_vehicle_duplicate_jet_name() {
    let t = edit("name = \"F1L\"", "name = \"F2F\"");
    case(
        &t,
        "\"F2F\"  # left",
        "jets[1].name",
        "duplicate jet name \"F2F\"",
        "a jet name used once",
    );
}

#[test]
fn regress_bad_vehicle_too_many_tanks() {
    let extra =
        "[[tanks]]\nname = \"extra\"\npropellant = \"1 kg\"\nposition = [0, 0, 0]\n\n# OMPS";
    let t = edit("# OMPS", extra);
    case(
        &t,
        "\"extra\"",
        "tanks[4].name",
        "too many tanks: 5 listed",
        "at most 4 tanks",
    );
}

#[test]
fn regress_bad_vehicle_docking_up_not_normal() {
    let t = edit("up = [-1, 0, 0]", "up = [0, 0, 1]");
    case(
        &t,
        "[0, 0, 1]  # roll",
        "docking.up",
        "not normal to the docking axis",
        "normal to docking.axis",
    );
}

#[test]
fn regress_bad_vehicle_gimbal_axis_along_thrust() {
    let t = edit("pitch_axis = [0, 1, 0]", "pitch_axis = [-1, 0, 0]");
    case(
        &t,
        "[-1, 0, 0], yaw",
        "engines[0].gimbal.pitch_axis",
        "from the thrust direction",
        "at least 60 deg from the engine direction",
    );
}

#[test]
fn regress_bad_vehicle_missing_table() {
    let start = good().find("[drag]").unwrap_or(0);
    let t = good()[..start].to_string();
    let d = diag(&t);
    assert_eq!(d.key_path, "drag");
    assert_eq!((d.line, d.column), (1, 1), "{d}");
    assert!(
        d.message.contains("missing key \"drag\" at the top level"),
        "{d}"
    );
}

#[test]
fn regress_bad_vehicle_mutations_never_panic() {
    let good = good();
    let chars: Vec<(usize, char)> = good.char_indices().collect();
    let mut errors = 0;
    for (n, &(i, c)) in chars.iter().enumerate().step_by(5) {
        let replacement = ["", "\"", "]", "=", "9", "-", "q", "}"][n % 8];
        let text = format!("{}{}{}", &good[..i], replacement, &good[i + c.len_utf8()..]);
        match std::panic::catch_unwind(|| load_vehicle_str(&text, path())) {
            Err(_) => panic!("panic at byte {i} with {replacement:?}"),
            Ok(Ok(_)) => {}
            Ok(Err(_)) => errors += 1,
        }
    }
    assert!(errors > 100, "only {errors} mutations were rejected");
}

// Sensors (vehicles::sensors, issue 4): bad error figures are located like the rest.

#[test]
fn regress_bad_vehicle_negative_sensor_sigma() {
    let t = edit("range_noise = \"10 m\"", "range_noise = \"-10 m\"");
    case(
        &t,
        "\"-10 m\"",
        "sensors.radar.range_noise",
        "range noise sigma -10 m is negative",
        "range noise sigma >= 0",
    );
}

#[test]
fn regress_bad_vehicle_star_tracker_fov_over_180_deg() {
    let t = edit("fov_width = \"17 deg\"", "fov_width = \"190 deg\"");
    case(
        &t,
        "\"190 deg\"",
        "sensors.star_tracker.fov_width",
        "field of view width 190 deg is more than 180 deg",
        "field of view width above 0 and at most 180 deg",
    );
}

#[test]
fn regress_bad_vehicle_gyro_bias_of_wrong_dimension() {
    let t = edit("bias = \"0.01 deg/h\"", "bias = \"0.01 deg\"");
    case(
        &t,
        "\"0.01 deg\"",
        "sensors.imu.gyro.bias",
        "\"deg\" is a unit of angle, not of angular rate",
        "an angular rate: rad/s, deg/s, deg/h",
    );
}

#[test]
fn regress_bad_vehicle_negative_scale_factor() {
    let t = edit("scale_factor_ppm = 5", "scale_factor_ppm = -5");
    case(
        &t,
        "-5  #",
        "sensors.imu.gyro.scale_factor_ppm",
        "scale-factor sigma -5 is negative",
        "scale-factor sigma >= 0",
    );
}

#[test]
fn regress_bad_vehicle_radar_min_range_above_max() {
    let t = edit("min_range = \"100 ft\"", "min_range = \"13 nmi\"");
    case(
        &t,
        "\"13 nmi\"",
        "sensors.radar.min_range",
        "minimum range 24076 m is not below the maximum range 22224 m",
        "min_range < max_range",
    );
}

#[test]
fn regress_bad_vehicle_duplicate_star_tracker_head() {
    let t = edit("name = \"mmos_2\"", "name = \"mmos_1\"");
    case(
        &t,
        "\"mmos_1\"  # seed Table B-1 sensor 2",
        "sensors.star_tracker.heads[1].name",
        "duplicate star tracker head name \"mmos_1\" (also entry 0)",
        "a star tracker head name used once",
    );
}

#[test]
fn regress_bad_vehicle_docking_operating_cone_over_90_deg() {
    let t = edit("operating_cone = \"30 deg\"", "operating_cone = \"95 deg\"");
    case(
        &t,
        "\"95 deg\"",
        "sensors.docking_sensor.operating_cone",
        "operating cone 95 deg is more than 90 deg",
        "operating cone above 0 and at most 90 deg",
    );
}

#[test]
fn regress_bad_vehicle_unknown_sensor_key() {
    let t = edit("sunlit_only = true", "sunlit = true");
    let d = diag(&t);
    assert_eq!((d.line, d.column), locate(&t, "sunlit = true"), "{d}");
    assert_eq!(d.key_path, "sensors.horizon.sunlit", "{d}");
    assert!(d.message.contains("unknown key \"sunlit\""), "{d}");
    assert!(
        d.expected.as_deref().unwrap_or("").contains("sunlit_only"),
        "{d}"
    );
}

#[test]
fn regress_bad_vehicle_docking_lights_axes_not_normal() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("skylab.toml");
    let good = match std::fs::read_to_string(&path) {
        Ok(s) => s,
        Err(e) => panic!("{}: {e}", path.display()),
    };
    let from = "y_axis = [0, 1, 0]";
    assert!(good.contains(from));
    let t = good.replacen(from, "y_axis = [-1, 0, 0]", 1);
    let d = match load_vehicle_str(&t, Path::new("vehicles/skylab.toml")) {
        Ok(_) => panic!("accepted"),
        Err(VehicleError::Invalid(d)) => *d,
        Err(e) => panic!("{e}"),
    };
    assert_eq!((d.line, d.column), locate(&t, "[-1, 0, 0]  # Y_T"), "{d}");
    assert_eq!(d.key_path, "docking_lights.y_axis", "{d}");
    assert!(d.message.contains("y_axis is not normal to x_axis"), "{d}");
}

// Docking mechanism data ([docking.probe], [docking.drogue]): wrong units, negative and
// out-of-range values, missing keys and tables, located like the rest.

fn skylab_path() -> &'static Path {
    Path::new("vehicles/skylab.toml")
}

fn skylab_edit(from: &str, to: &str) -> String {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("skylab.toml");
    let good = match std::fs::read_to_string(&path) {
        Ok(s) => s,
        Err(e) => panic!("{}: {e}", path.display()),
    };
    assert!(good.contains(from), "{from:?} not in skylab.toml");
    good.replacen(from, to, 1)
}

fn skylab_case(text: &str, needle: &str, key: &str, message: &str, expected: &str) {
    let d = match load_vehicle_str(text, skylab_path()) {
        Ok(_) => panic!("accepted"),
        Err(VehicleError::Invalid(d)) => *d,
        Err(e) => panic!("{e}"),
    };
    assert_eq!(d.file, skylab_path());
    assert_eq!((d.line, d.column), locate(text, needle), "{d}");
    assert_eq!(d.key_path, key, "{d}");
    assert!(d.message.contains(message), "{d}");
    assert!(
        d.expected.as_deref().unwrap_or("").contains(expected),
        "{d}"
    );
}

#[test]
fn regress_bad_vehicle_probe_stiffness_of_wrong_dimension() {
    let t = edit(
        "attenuator_stiffness = \"5 kN/m\"",
        "attenuator_stiffness = \"5 kN\"",
    );
    case(
        &t,
        "\"5 kN\"",
        "docking.probe.attenuator_stiffness",
        "\"kN\" is a unit of force, not of stiffness",
        "a stiffness: N/m, kN/m, N/mm, lbf/in, lbf/ft",
    );
}

#[test]
fn regress_bad_vehicle_probe_negative_damping() {
    let t = edit(
        "attenuator_damping = \"2e4 N s/m\"",
        "attenuator_damping = \"-2e4 N s/m\"",
    );
    case(
        &t,
        "\"-2e4 N s/m\"",
        "docking.probe.attenuator_damping",
        "attenuator damping -20000 N s/m is negative",
        "attenuator damping >= 0",
    );
}

#[test]
fn regress_bad_vehicle_probe_zero_force_limit() {
    let t = edit(
        "attenuator_max_force = \"5 kN\"",
        "attenuator_max_force = \"0 kN\"",
    );
    case(
        &t,
        "\"0 kN\"",
        "docking.probe.attenuator_max_force",
        "largest attenuator force 0 N is not positive",
        "largest attenuator force > 0",
    );
}

#[test]
fn regress_bad_vehicle_probe_alignment_torque_of_wrong_dimension() {
    let t = edit(
        "alignment_max_torque = \"20 kN m\"",
        "alignment_max_torque = \"20 kN m/rad\"",
    );
    case(
        &t,
        "\"20 kN m/rad\"",
        "docking.probe.alignment_max_torque",
        "\"kN m/rad\" is a unit of angular stiffness, not of torque",
        "a torque: N m, kN m, lbf ft, lbf in",
    );
}

#[test]
fn regress_bad_vehicle_probe_capture_misalignment_over_90_deg() {
    let t = edit(
        "capture_misalignment = \"5 deg\"",
        "capture_misalignment = \"95 deg\"",
    );
    case(
        &t,
        "\"95 deg\"",
        "docking.probe.capture_misalignment",
        "capture misalignment 95 deg is more than 90 deg",
        "capture misalignment above 0 and at most 90 deg",
    );
}

#[test]
fn regress_bad_vehicle_probe_missing_key() {
    let t = edit("head_mass = \"5 kg\"", "# head mass removed");
    let d = diag(&t);
    assert_eq!(d.key_path, "docking.probe.head_mass", "{d}");
    assert_eq!((d.line, d.column), locate(&t, "[docking.probe]"), "{d}");
    assert!(
        d.message
            .contains("missing key \"head_mass\" in [docking.probe]"),
        "{d}"
    );
}

#[test]
fn regress_bad_vehicle_probe_without_mechanism_table() {
    let g = good();
    let (Some(start), Some(end)) = (g.find("[docking.probe]"), g.find("# Drag:")) else {
        panic!("no [docking.probe] table before # Drag:");
    };
    let t = format!("{}{}", &g[..start], &g[end..]);
    case(
        &t,
        "\"probe\"\nposition",
        "docking.probe",
        "a docking port of kind \"probe\" has no [docking.probe] table",
        "a [docking.probe] table",
    );
}

#[test]
fn regress_bad_vehicle_drogue_table_on_a_probe_port() {
    let t = skylab_edit("kind = \"drogue\"", "kind = \"probe\"");
    skylab_case(
        &t,
        "\"0.11 m\"",
        "docking.drogue",
        "[docking.drogue] given for a docking port of kind \"probe\"",
        "only [docking.probe] with kind = \"probe\"",
    );
}

#[test]
fn regress_bad_vehicle_drogue_socket_wider_than_mouth() {
    let t = skylab_edit("socket_radius = \"0.11 m\"", "socket_radius = \"0.5 m\"");
    skylab_case(
        &t,
        "\"0.5 m\"",
        "docking.drogue.socket_radius",
        "socket radius 0.5 m is not below the drogue mouth radius 0.41 m",
        "socket_radius < docking.radius",
    );
}

#[test]
fn regress_bad_vehicle_drogue_restitution_above_one() {
    let t = skylab_edit("restitution = 0.0", "restitution = 1.5");
    skylab_case(
        &t,
        "1.5  #",
        "docking.drogue.restitution",
        "restitution coefficient 1.5 is outside 0 to 1",
        "restitution coefficient from 0 to 1",
    );
}

#[test]
fn regress_bad_vehicle_drogue_negative_friction() {
    let t = skylab_edit("friction = 0.1", "friction = -0.1");
    skylab_case(
        &t,
        "-0.1  #",
        "docking.drogue.friction",
        "friction coefficient -0.1 is negative",
        "friction coefficient >= 0",
    );
}

/// The orbiter file with an `[attitude_control]` section whose `key` line is `line`.
fn with_attitude_control(key: &str, line: &str) -> String {
    let mut section = String::from("\n[attitude_control]\n");
    for (k, v) in [
        ("kind", "\"cmg\""),
        ("max_torque", "\"160 lbf ft\""),
        ("momentum_capacity", "\"6900 ft lbf s\""),
        ("bandwidth", "\"0.02 rad/s\""),
        ("damping", "0.7"),
    ] {
        if k == key {
            section.push_str(line);
        } else {
            section.push_str(&format!("{k} = {v}"));
        }
        section.push('\n');
    }
    format!("{}{section}", good())
}

#[test]
fn regress_bad_vehicle_attitude_control_damping() {
    let t = with_attitude_control("damping", "damping = 2.75");
    case(
        &t,
        "2.75",
        "attitude_control.damping",
        "damping ratio 2.75 is outside (0, 2]",
        "0 < damping <= 2",
    );
}

#[test]
fn regress_bad_vehicle_attitude_control_negative_torque() {
    let t = with_attitude_control("max_torque", "max_torque = \"-3 N m\"");
    case(
        &t,
        "\"-3 N m\"",
        "attitude_control.max_torque",
        "torque limit -3 N m is not positive",
        "torque limit > 0",
    );
}

#[test]
fn regress_bad_vehicle_attitude_control_unknown_kind() {
    let t = with_attitude_control("kind", "kind = \"wheel\"");
    let d = diag(&t);
    assert_eq!(d.key_path, "attitude_control.kind", "{d}");
    assert_eq!((d.line, d.column), locate(&t, "\"wheel\""), "{d}");
    assert!(d.to_string().contains("cmg"), "{d}");
}

//! `[sensors.*]` and `[docking_lights]` -> [`Sensors`] and [`DockingLights`]: mounts to
//! body axes, every error figure checked (sigmas not negative, fields of view and cones
//! within their geometric range, ranges ordered), located diagnostics as for the rest of the
//! file.

use super::frame::FileFrame;
use crate::check;
use crate::diag::{Diagnostic, SourceFile};
use crate::located::Located;
use crate::sensors::beacon::BeaconSpec;
use crate::sensors::docking_sensor::{DockingLights, DockingSensorSpec};
use crate::sensors::file::{
    AccelerometerSection, BeaconSection, DockingLightsSection, DockingSensorSection, GyroSection,
    HorizonSection, ImuSection, RadarSection, SensorsSection, StarTrackerSection,
};
use crate::sensors::horizon::HorizonSpec;
use crate::sensors::imu::{ImuSpec, TriadErrors};
use crate::sensors::radar::RadarSpec;
use crate::sensors::star_tracker::{StarTrackerHead, StarTrackerSpec};
use crate::sensors::{SensorMount, Sensors, mount_rotation};
use crate::units::{Angle, Length, Quantity, Vec3};

type Res<T> = Result<T, Box<Diagnostic>>;

/// A mount from a file position and `[gamma, delta, eta]` orientation.
fn mount(frame: &FileFrame, position: &Vec3<Length>, orientation: &Vec3<Angle>) -> SensorMount {
    let o = orientation.si();
    SensorMount {
        q_body_to_sensor: mount_rotation(o.x, o.y, o.z),
        position_body_m: frame.point(&position.si()),
    }
}

/// An angle in (0, max_deg].
fn angle_up_to(
    src: &SourceFile<'_>,
    q: &Located<Quantity<Angle>>,
    key: &str,
    what: &str,
    max_deg: f64,
) -> Res<f64> {
    let v = check::positive(src, q, key, what)?;
    at_most_deg(src, q, key, what, v, max_deg, "above 0 and at most")
}

/// An angle in [0, max_deg].
fn angle_within(
    src: &SourceFile<'_>,
    q: &Located<Quantity<Angle>>,
    key: &str,
    what: &str,
    max_deg: f64,
) -> Res<f64> {
    let v = check::non_negative(src, q, key, what)?;
    at_most_deg(src, q, key, what, v, max_deg, "from 0 to")
}

/// The upper bound shared by [`angle_up_to`] and [`angle_within`]; `range` words the
/// lower end of the valid interval in the message.
fn at_most_deg(
    src: &SourceFile<'_>,
    q: &Located<Quantity<Angle>>,
    key: &str,
    what: &str,
    v: f64,
    max_deg: f64,
    range: &str,
) -> Res<f64> {
    if v > max_deg.to_radians() * (1.0 + 1e-12) {
        return Err(src.at(
            q.span.clone(),
            key,
            format!(
                "{what} {} deg is more than {max_deg} deg",
                check::show(v.to_degrees())
            ),
            Some(format!("{what} {range} {max_deg} deg")),
        ));
    }
    Ok(v)
}

/// A plain number that is finite and not negative.
fn number_non_negative(src: &SourceFile<'_>, v: &Located<f64>, key: &str, what: &str) -> Res<f64> {
    let x = check::finite(src, v, key)?;
    if x < 0.0 {
        return Err(src.at(
            v.span.clone(),
            key,
            format!("{what} {} is negative", check::show(x)),
            Some(format!("{what} >= 0")),
        ));
    }
    Ok(x)
}

/// Check `[sensors]` and convert it to body axes.
pub(crate) fn sensors(src: &SourceFile<'_>, frame: &FileFrame, s: &SensorsSection) -> Res<Sensors> {
    Ok(Sensors {
        imu: s.imu.as_ref().map(|i| imu(src, frame, i)).transpose()?,
        star_tracker: s
            .star_tracker
            .as_ref()
            .map(|t| star_tracker(src, frame, t))
            .transpose()?,
        radar: s.radar.as_ref().map(|r| radar(src, frame, r)).transpose()?,
        docking_sensor: s
            .docking_sensor
            .as_ref()
            .map(|d| docking_sensor(src, frame, d))
            .transpose()?,
        horizon: s
            .horizon
            .as_ref()
            .map(|h| horizon(src, frame, h))
            .transpose()?,
        beacon: s.beacon.as_ref().map(|b| beacon(src, b)).transpose()?,
    })
}

fn gyro(src: &SourceFile<'_>, g: &GyroSection) -> Res<TriadErrors> {
    let k = |f: &str| format!("sensors.imu.gyro.{f}");
    Ok(TriadErrors {
        bias_sigma: check::non_negative(src, &g.bias, &k("bias"), "bias sigma")?,
        scale_factor_sigma: 1e-6
            * number_non_negative(
                src,
                &g.scale_factor_ppm,
                &k("scale_factor_ppm"),
                "scale-factor sigma",
            )?,
        misalignment_sigma_rad: angle_within(
            src,
            &g.misalignment,
            &k("misalignment"),
            "misalignment sigma",
            10.0,
        )?,
        random_walk: check::non_negative(
            src,
            &g.random_walk,
            &k("random_walk"),
            "angle random walk",
        )?,
        quantum: check::non_negative(src, &g.quantum, &k("quantum"), "quantum")?,
    })
}

fn accelerometer(src: &SourceFile<'_>, a: &AccelerometerSection) -> Res<TriadErrors> {
    let k = |f: &str| format!("sensors.imu.accelerometer.{f}");
    Ok(TriadErrors {
        bias_sigma: check::non_negative(src, &a.bias, &k("bias"), "bias sigma")?,
        scale_factor_sigma: 1e-6
            * number_non_negative(
                src,
                &a.scale_factor_ppm,
                &k("scale_factor_ppm"),
                "scale-factor sigma",
            )?,
        misalignment_sigma_rad: angle_within(
            src,
            &a.misalignment,
            &k("misalignment"),
            "misalignment sigma",
            10.0,
        )?,
        random_walk: check::non_negative(
            src,
            &a.random_walk,
            &k("random_walk"),
            "velocity random walk",
        )?,
        quantum: check::non_negative(src, &a.quantum, &k("quantum"), "quantum")?,
    })
}

fn imu(src: &SourceFile<'_>, frame: &FileFrame, i: &ImuSection) -> Res<ImuSpec> {
    Ok(ImuSpec {
        mount: mount(frame, &i.position, &i.orientation),
        gyro: gyro(src, &i.gyro)?,
        accel: accelerometer(src, &i.accelerometer)?,
    })
}

fn star_tracker(
    src: &SourceFile<'_>,
    frame: &FileFrame,
    t: &StarTrackerSection,
) -> Res<StarTrackerSpec> {
    let k = |f: &str| format!("sensors.star_tracker.{f}");
    if t.heads.value.is_empty() {
        return Err(src.at(
            t.heads.span.clone(),
            k("heads"),
            "a star tracker with no heads",
            Some("at least one head".to_string()),
        ));
    }
    let mut names: Vec<String> = Vec::new();
    let mut heads = Vec::with_capacity(t.heads.value.len());
    for (i, h) in t.heads.value.iter().enumerate() {
        let key = k(&format!("heads[{i}].name"));
        let name = check::name(src, &h.name, &key)?;
        check::unique(src, &h.name, &key, &names, "star tracker head")?;
        names.push(name.clone());
        heads.push(StarTrackerHead {
            name,
            mount: mount(frame, &h.position, &h.orientation),
        });
    }
    let fov = angle_up_to(
        src,
        &t.fov_width,
        &k("fov_width"),
        "field of view width",
        180.0,
    )?;
    let reacq = angle_up_to(
        src,
        &t.reacquisition_width,
        &k("reacquisition_width"),
        "reacquisition width",
        180.0,
    )?;
    if reacq > fov {
        return Err(src.at(
            t.reacquisition_width.span.clone(),
            k("reacquisition_width"),
            format!(
                "reacquisition width {} deg is wider than the field of view ({} deg)",
                check::show(reacq.to_degrees()),
                check::show(fov.to_degrees())
            ),
            Some("a reacquisition square inside the field of view".to_string()),
        ));
    }
    let mag = check::finite(src, &t.limiting_magnitude, &k("limiting_magnitude"))?;
    Ok(StarTrackerSpec {
        heads,
        fov_half_width_rad: fov / 2.0,
        limiting_magnitude: mag,
        noise_sigma_rad: angle_within(src, &t.noise, &k("noise"), "noise sigma", 10.0)?,
        sun_exclusion_rad: angle_within(
            src,
            &t.sun_exclusion,
            &k("sun_exclusion"),
            "Sun exclusion",
            180.0,
        )?,
        moon_exclusion_rad: angle_within(
            src,
            &t.moon_exclusion,
            &k("moon_exclusion"),
            "Moon exclusion",
            180.0,
        )?,
        earth_limb_margin_rad: angle_within(
            src,
            &t.earth_limb_margin,
            &k("earth_limb_margin"),
            "Earth-limb margin",
            90.0,
        )?,
        reacquisition_half_width_rad: reacq / 2.0,
        brightest_margin_mag: number_non_negative(
            src,
            &t.brightest_margin,
            &k("brightest_margin"),
            "brightest-star margin",
        )?,
    })
}

fn radar(src: &SourceFile<'_>, frame: &FileFrame, r: &RadarSection) -> Res<RadarSpec> {
    let k = |f: &str| format!("sensors.radar.{f}");
    let max_range_m = check::positive(src, &r.max_range, &k("max_range"), "maximum range")?;
    let min_range_m = check::non_negative(src, &r.min_range, &k("min_range"), "minimum range")?;
    if min_range_m >= max_range_m {
        return Err(src.at(
            r.min_range.span.clone(),
            k("min_range"),
            format!(
                "minimum range {} m is not below the maximum range {} m",
                check::show(min_range_m),
                check::show(max_range_m)
            ),
            Some("min_range < max_range".to_string()),
        ));
    }
    Ok(RadarSpec {
        mount: mount(frame, &r.position, &r.orientation),
        gimbal_limit_rad: angle_up_to(
            src,
            &r.gimbal_limit,
            &k("gimbal_limit"),
            "gimbal limit",
            90.0,
        )?,
        max_range_m,
        reference_cross_section_m2: match &r.reference_cross_section {
            Some(a) => Some(check::positive(
                src,
                a,
                &k("reference_cross_section"),
                "reference radar cross-section",
            )?),
            None => None,
        },
        min_range_m,
        range_noise_m: check::non_negative(
            src,
            &r.range_noise,
            &k("range_noise"),
            "range noise sigma",
        )?,
        range_noise_fraction: number_non_negative(
            src,
            &r.range_noise_fraction,
            &k("range_noise_fraction"),
            "range noise fraction",
        )?,
        range_bias_sigma_m: check::non_negative(
            src,
            &r.range_bias,
            &k("range_bias"),
            "range bias sigma",
        )?,
        range_rate_noise_mps: check::non_negative(
            src,
            &r.range_rate_noise,
            &k("range_rate_noise"),
            "range-rate noise sigma",
        )?,
        range_rate_bias_sigma_mps: check::non_negative(
            src,
            &r.range_rate_bias,
            &k("range_rate_bias"),
            "range-rate bias sigma",
        )?,
        angle_noise_rad: angle_within(
            src,
            &r.angle_noise,
            &k("angle_noise"),
            "angle noise sigma",
            10.0,
        )?,
        angle_bias_sigma_rad: angle_within(
            src,
            &r.angle_bias,
            &k("angle_bias"),
            "angle bias sigma",
            10.0,
        )?,
    })
}

fn docking_sensor(
    src: &SourceFile<'_>,
    frame: &FileFrame,
    d: &DockingSensorSection,
) -> Res<DockingSensorSpec> {
    let k = |f: &str| format!("sensors.docking_sensor.{f}");
    Ok(DockingSensorSpec {
        mount: mount(frame, &d.position, &d.orientation),
        fov_half_angle_rad: angle_up_to(
            src,
            &d.fov_half_angle,
            &k("fov_half_angle"),
            "field-of-view half-angle",
            90.0,
        )?,
        operating_cone_rad: angle_up_to(
            src,
            &d.operating_cone,
            &k("operating_cone"),
            "operating cone",
            90.0,
        )?,
        max_range_m: check::positive(src, &d.max_range, &k("max_range"), "maximum range")?,
        noise_sigma_rad: angle_within(src, &d.noise, &k("noise"), "noise sigma", 10.0)?,
    })
}

fn horizon(src: &SourceFile<'_>, frame: &FileFrame, h: &HorizonSection) -> Res<HorizonSpec> {
    let k = |f: &str| format!("sensors.horizon.{f}");
    let gamma = check::non_negative(
        src,
        &h.threshold_altitude,
        &k("threshold_altitude"),
        "threshold altitude",
    )?;
    if gamma > 200e3 {
        return Err(src.at(
            h.threshold_altitude.span.clone(),
            k("threshold_altitude"),
            format!(
                "threshold altitude {} m is above the atmosphere's horizon",
                check::show(gamma)
            ),
            Some("a threshold altitude from 0 to 200 km".to_string()),
        ));
    }
    Ok(HorizonSpec {
        mount: mount(frame, &h.position, &h.orientation),
        fov_half_angle_rad: angle_up_to(
            src,
            &h.fov_half_angle,
            &k("fov_half_angle"),
            "field-of-view half-angle",
            90.0,
        )?,
        threshold_altitude_m: gamma,
        threshold_altitude_sigma_m: check::non_negative(
            src,
            &h.threshold_altitude_noise,
            &k("threshold_altitude_noise"),
            "threshold altitude sigma",
        )?,
        noise_sigma_rad: angle_within(src, &h.noise, &k("noise"), "noise sigma", 10.0)?,
        sunlit_only: h.sunlit_only,
    })
}

fn beacon(src: &SourceFile<'_>, b: &BeaconSection) -> Res<BeaconSpec> {
    let k = |f: &str| format!("sensors.beacon.{f}");
    Ok(BeaconSpec {
        max_range_m: check::positive(src, &b.max_range, &k("max_range"), "maximum range")?,
        range_noise_m: check::non_negative(
            src,
            &b.range_noise,
            &k("range_noise"),
            "range noise sigma",
        )?,
        range_bias_sigma_m: check::non_negative(
            src,
            &b.range_bias,
            &k("range_bias"),
            "range bias sigma",
        )?,
        range_rate_noise_mps: check::non_negative(
            src,
            &b.range_rate_noise,
            &k("range_rate_noise"),
            "range-rate noise sigma",
        )?,
        range_rate_bias_sigma_mps: check::non_negative(
            src,
            &b.range_rate_bias,
            &k("range_rate_bias"),
            "range-rate bias sigma",
        )?,
    })
}

/// Check `[docking_lights]` and build the four sources in body axes.
pub(crate) fn docking_lights(
    src: &SourceFile<'_>,
    frame: &FileFrame,
    l: &DockingLightsSection,
) -> Res<DockingLights> {
    let rho = check::positive(src, &l.rho, "docking_lights.rho", "rho")?;
    let x = check::unit_vector(src, &l.x_axis, "docking_lights.x_axis")?;
    let y = check::unit_vector(src, &l.y_axis, "docking_lights.y_axis")?;
    let dot = x.dot(&y);
    if dot.abs() > check::UNIT_VECTOR_TOLERANCE {
        return Err(src.at(
            l.y_axis.span.clone(),
            "docking_lights.y_axis",
            format!("y_axis is not normal to x_axis: y_axis . x_axis = {dot:.9}"),
            Some("a unit vector normal to docking_lights.x_axis".to_string()),
        ));
    }
    Ok(DockingLights::new(
        rho,
        frame.point(&l.source_1.si()),
        frame.direction(&x),
        frame.direction(&y),
    ))
}

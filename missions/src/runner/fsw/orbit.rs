//! Orbit navigation in the loop (9.6.1.3, part1 digest section 4): ground-beacon range and
//! range rate and horizon-sensor angles update the orbiter's onboard inertial state.
//!
//! Every `[navigation.orbit] interval` of a coast (never during a burn, and never while the
//! relative filter estimates the orbiter: its option C/D state is then the orbiter's
//! state), the channel
//!
//! 1. hands gnc's [`OrbitNav`] the current onboard state and its W ([`InertialNav::w_at`]);
//! 2. interrogates the beacons whose pass the flight software predicts from its own state
//!    (elevation above the station's mask, gnc's `beacon_geometry` on the onboard Earth
//!    model), and incorporates each reply (range, then range rate: Potter scalar updates
//!    with the residual gate; replies that are missing, non-finite or out of range are
//!    rejected and counted);
//! 3. reads the horizon sensor when the flight software predicts a sunlit horizon inside
//!    its field (the measurement plane's azimuth phi is that of the navigated boresight),
//!    and incorporates psi;
//! 4. gives the updated state and W back to the inertial navigation.
//!
//! The beacon interrogator draws its noise for every station at every mark time, whether
//! or not it is interrogated, so its stream does not depend on the navigation.

use super::inertial::InertialNav;
use super::sensors::{Sensors, Truth, timed};
use super::telemetry::MarkEntry;
use crate::error::MissionError;
use crate::model::{NavigationSettings, OrbitNavSettings};
use gnc::io::HorizonSensorMount;
use gnc::nav::orbit::beacon::beacon_geometry;
use gnc::nav::orbit::{BeaconSite, EarthModel, OrbitNav, OrbitNavConfig, horizon_geometry};
use gnc::nav::{MarkCounters, MarkOutcome};
use nalgebra::{Vector3, Vector6};
use serde::Serialize;
use sim::time::SimTime;
use vehicles::sensors::Sky;
use vehicles::sensors::stations::GroundStation;

/// Orbit-navigation counters for the summary.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct OrbitCounts {
    /// Mark times at which the channel ran.
    pub mark_times: u64,
    /// Beacon replies processed.
    pub beacon_frames: u64,
    /// Beacon scalar marks (range, range rate) accepted and rejected.
    pub beacon_marks: MarkCounters,
    /// Horizon readings processed.
    pub horizon_frames: u64,
    /// Horizon marks accepted and rejected.
    pub horizon_marks: MarkCounters,
}

/// One scalar orbit mark, for the telemetry (`/nav/<vehicle>/orbit_marks`): the radar
/// marks' record with its source.
#[derive(Debug, Clone, Serialize)]
pub(crate) struct OrbitMark {
    /// "beacon" or "horizon".
    pub source: &'static str,
    /// The beacon's station identification (beacons only).
    pub station_id: Option<u32>,
    /// Quantity ("range" m, "range_rate" m/s, "psi" rad), measurement, residual before
    /// the update and its predicted sigma (accepted marks), outcome and reason.
    #[serde(flatten)]
    pub mark: MarkEntry,
}

impl OrbitMark {
    fn new(
        source: &'static str,
        station_id: Option<u32>,
        quantity: &'static str,
        measured: Option<f64>,
        out: &MarkOutcome,
    ) -> OrbitMark {
        let (residual, sigma) = match out {
            MarkOutcome::Accepted(p) => {
                (Some(p.residual), Some(p.residual_variance.max(0.0).sqrt()))
            }
            MarkOutcome::Rejected(_) => (None, None),
        };
        OrbitMark {
            source,
            station_id,
            mark: MarkEntry::new(quantity, measured, None, residual, sigma, Some(*out)),
        }
    }
}

/// The flight software's orbit navigation.
pub(crate) struct OrbitChannel {
    nav: OrbitNav,
    stations: Vec<GroundStation>,
    settings: OrbitNavSettings,
    horizon_mount: Option<(HorizonSensorMount, f64)>,
    next_mark: SimTime,
    /// Counters.
    pub counts: OrbitCounts,
}

fn nav_err(t_s: f64, what: &'static str) -> impl Fn(gnc::GncError) -> MissionError {
    move |source| MissionError::Navigation { t_s, what, source }
}

impl OrbitChannel {
    /// The channel of `nav.orbit`, or `None` when it is off. `stations`: the ground
    /// stations (their beacons); `gmst0_rad`: the Greenwich sidereal angle at mission time
    /// 0 (the onboard Earth model's A_Z); `sensors`: the orbiter's (its horizon-sensor
    /// mount and field are design data the flight software knows).
    pub fn new(
        nav: &NavigationSettings,
        stations: Vec<GroundStation>,
        gmst0_rad: f64,
        sensors: &Sensors,
        t0: (Vector3<f64>, Vector3<f64>),
    ) -> Result<Option<OrbitChannel>, MissionError> {
        let s = nav.orbit;
        if !s.enabled() {
            return Ok(None);
        }
        let sites = stations
            .iter()
            .map(|g| {
                let (lat, lon, radius) = g.geocentric();
                BeaconSite {
                    id: g.id,
                    lat_rad: lat,
                    lon_rad: lon,
                    radius_m: radius,
                }
            })
            .collect();
        let config = OrbitNavConfig {
            mu: nav.relative.mu,
            gravity: nav.relative.gravity,
            precision: nav.relative.precision,
            earth: EarthModel {
                a_z_rad: gmst0_rad,
                ..EarthModel::default()
            },
            sites,
            sigma_range_m: s.sigma_range_m,
            sigma_range_rate_mps: s.sigma_range_rate_mps,
            sigma_psi_rad: s.sigma_psi_rad,
            sigma_horizon_alt_m: s.sigma_horizon_altitude_m,
            gamma_h_m: s.horizon_altitude_m,
            k_sigma_edit: s.residual_gate,
            ..OrbitNavConfig::default()
        };
        let orbit = OrbitNav::new(config, 0.0, t0.0, t0.1)
            .map_err(nav_err(0.0, "start of orbit navigation"))?;
        let horizon_mount = if s.horizon {
            sensors
                .horizon
                .as_ref()
                .map(|h| (h.spec().mount, h.spec().fov_half_angle_rad))
        } else {
            None
        };
        Ok(Some(OrbitChannel {
            nav: orbit,
            stations,
            settings: s,
            horizon_mount,
            next_mark: SimTime::ZERO,
            counts: OrbitCounts::default(),
        }))
    }

    /// Automatic W reinitialisations of the orbit filter so far.
    pub fn w_reinits(&self) -> u64 {
        self.nav.reinit_count
    }

    /// Whether a mark time is due at `t`.
    pub fn due(&self, t: SimTime) -> bool {
        t >= self.next_mark
    }

    /// One mark time at `t`: measure, incorporate, hand the state back to `inertial`.
    /// Returns the marks taken.
    pub fn cycle(
        &mut self,
        t: SimTime,
        truth: &Truth,
        sky: &Sky,
        sensors: &mut Sensors,
        inertial: &mut InertialNav,
    ) -> Result<Vec<OrbitMark>, MissionError> {
        let mut marks = Vec::new();
        let t_s = t.secs();
        self.next_mark = t + self.settings.interval;
        self.counts.mark_times += 1;
        let st = inertial.state();
        let w = inertial.w_at(t_s)?;
        let x = Vector6::new(
            st.r_eci_m.x,
            st.r_eci_m.y,
            st.r_eci_m.z,
            st.v_eci_mps.x,
            st.v_eci_mps.y,
            st.v_eci_mps.z,
        );
        self.nav.set_state(t_s, x, w);
        let o = truth.orbiter;
        if self.settings.beacons
            && let Some(b) = sensors.beacon.as_mut()
        {
            // Every station's reply is drawn (the stream stays independent of the
            // navigation); the flight software interrogates those it predicts in view.
            let replies: Vec<_> = timed(&mut sensors.wall, || {
                self.stations
                    .iter()
                    .map(|g| b.interrogate(t_s, g, &o.r_eci, &o.v_eci, sky.gmst_rad))
                    .collect()
            });
            for (k, m) in replies.iter().enumerate() {
                let site = self.nav.config.sites[k];
                let g = beacon_geometry(
                    &self.nav.config.earth,
                    &site,
                    t_s,
                    &st.r_eci_m,
                    &st.v_eci_mps,
                );
                if g.elevation_rad.is_nan() || g.elevation_rad < self.stations[k].min_elevation_rad
                {
                    continue;
                }
                self.counts.beacon_frames += 1;
                let out = self.nav.incorporate_beacon(m);
                self.counts.beacon_marks.record(&out.range);
                self.counts.beacon_marks.record(&out.range_rate);
                let id = Some(m.station_id);
                marks.push(OrbitMark::new("beacon", id, "range", m.range_m, &out.range));
                marks.push(OrbitMark::new(
                    "beacon",
                    id,
                    "range_rate",
                    m.range_rate_mps,
                    &out.range_rate,
                ));
            }
        }
        if let (Some((mount, fov)), Some(h)) = (self.horizon_mount, sensors.horizon.as_mut()) {
            let x = self.nav.x();
            let r = Vector3::new(x[0], x[1], x[2]);
            let v = Vector3::new(x[3], x[4], x[5]);
            let q = st.q_eci_to_body;
            let x_m = mount.q_eci_to_sensor(&q).inverse() * Vector3::x();
            let uz = r.normalize();
            let uy = r.cross(&v).normalize();
            let ux = uy.cross(&uz);
            let phi = x_m.dot(&uy).atan2(x_m.dot(&ux));
            let predicted = horizon_geometry(
                &self.nav.config.earth,
                &r,
                &v,
                phi,
                self.nav.config.gamma_h_m,
            )
            .map(|g| (g.psi(&r, &x_m), g.r_ph_eci_m + r));
            // The reading is taken where the flight software expects a sunlit horizon in
            // the field (the sensor needs one); the sensor's own status decides the rest.
            if let Some((psi, horizon_eci)) = predicted
                && psi.abs() <= fov
                && horizon_eci.dot(&sky.sun_dir_eci) > 0.0
            {
                let m = timed(&mut sensors.wall, || {
                    h.sample(t_s, phi, &o.r_eci, &o.q_eci_to_body, sky)
                });
                self.counts.horizon_frames += 1;
                let out = self.nav.incorporate_horizon(&m, &mount, &q);
                self.counts.horizon_marks.record(&out);
                marks.push(OrbitMark::new("horizon", None, "psi", m.psi_rad, &out));
            }
        }
        let x = self.nav.x();
        inertial.set_orbit(
            Vector3::new(x[0], x[1], x[2]),
            Vector3::new(x[3], x[4], x[5]),
        );
        inertial.set_w(self.nav.w());
        Ok(marks)
    }
}

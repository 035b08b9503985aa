//! The columns of runs.csv and the row of one run.
//!
//! Columns, in order (`<v>` each vehicle of the mission, in mission order):
//!
//! * `run`, `seed`, `outcome` (`success` | `failure`; a docking mission succeeds only with
//!   a hard dock, `crate::mc::run`), `failure` (reason: a docking outcome, `nonfinite`,
//!   `integrator`, `run_error`, `initial_state`, `invalid_dispersion`, `panic`, `output`),
//!   `error` (the message);
//! * `sim_time_s`, `total_propellant_kg`, `total_dv_m_s`;
//! * per vehicle: `<v>.propellant_kg`, `<v>.dv_m_s` (sensed), `<v>.final_mass_kg`,
//!   `<v>.final_altitude_m`, `<v>.final_a_m`, `<v>.final_e`, `<v>.final_i_deg`,
//!   `<v>.final_rate_deg_s` (|body rate|), `<v>.final_att_lvlh_deg` (body attitude's angle
//!   from its LVLH frame);
//! * with a target: `rel.final_{range_m,range_rate_m_s,x_m,y_m,z_m}` (orbiter in the
//!   target's LVLH frame at the last sample) and `rel.min_range_m`, `rel.t_min_range_s`;
//! * with docking ports on both: `port.final_{axial_m,lateral_m,closing_speed_m_s,
//!   lateral_rate_m_s,misalignment_deg}`;
//! * always, empty where the run has no docking contact or no such phase ([`CONTACT`],
//!   [`NAV`]): contact conditions, capture, navigation errors at TPI and at contact;
//! * the final navigation errors of the orbiter's flight software and its accepted radar
//!   marks ([`NAV_FINAL`], empty without flight software);
//! * with a `[rendezvous]` sequence: `phase.<name>.duration_s` for each of its phases, in
//!   flight order (empty for a phase the run did not reach);
//! * `d.<path>...`: the drawn value of every dispersion (`crate::mc::apply::columns`).

use super::apply;
use super::csv::Cell;
use super::observe::Observer;
use super::spec::Dispersion;
use super::target::port_figures;
use crate::model::rendezvous::PHASES;
use crate::model::{Mission, Role};
use crate::summary::Summary;
use serde::{Deserialize, Serialize};

/// A column: its name and SI unit.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Column {
    /// Name (the header).
    pub name: String,
    /// SI unit ("" for none or text).
    pub unit: String,
}

/// The first five columns (identity, outcome, failure).
pub const LEAD: [&str; 5] = ["run", "seed", "outcome", "failure", "error"];

/// Contact-condition columns from the run's docking contact attempt (`summary.contact`; empty
/// when no attempt armed): first-contact time, closing speed, lateral miss and rate at the
/// probe, the larger tilt misalignment, the relative rate's magnitude, roll, the peak
/// interface load, and 1 when the attempt docked (else 0).
pub const CONTACT: [(&str, &str); 9] = [
    ("contact.time_s", "s"),
    ("contact.closing_speed_m_s", "m/s"),
    ("contact.lateral_miss_m", "m"),
    ("contact.lateral_rate_m_s", "m/s"),
    ("contact.misalignment_deg", "deg"),
    ("contact.angular_rate_deg_s", "deg/s"),
    ("contact.roll_deg", "deg"),
    ("contact.peak_load_n", "N"),
    ("contact.captured", ""),
];

/// Navigation-error columns at TPI and at contact: the error of the flight software's
/// relative position and velocity (target LVLH) at the start of the TPI phase, where TPI is
/// re-solved (`phases[TPI].nav_*_error_start_*`), and the docking navigation's hatch
/// position error at its last solution before the hand-over to contact
/// (`rendezvous.docking.nav_error_last_m`); empty where the run has no such phase.
pub const NAV: [(&str, &str); 3] = [
    ("nav.tpi_pos_err_m", "m"),
    ("nav.tpi_vel_err_m_s", "m/s"),
    ("nav.contact_pos_err_m", "m"),
];

/// Final navigation errors of the orbiter's flight software against truth (from the run
/// summary's `nav`; empty without flight software or in mode "truth" where they are zero):
/// (column, unit, JSON pointer into the summary's `nav`).
pub const NAV_FINAL: [(&str, &str, &str); 6] = [
    ("nav.final_pos_err_m", "m", "/inertial/position_error_m"),
    (
        "nav.final_vel_err_m_s",
        "m/s",
        "/inertial/velocity_error_m_s",
    ),
    (
        "nav.final_att_err_deg",
        "deg",
        "/inertial/attitude_error_deg",
    ),
    ("nav.final_rel_pos_err_m", "m", "/relative/position_error_m"),
    (
        "nav.final_rel_vel_err_m_s",
        "m/s",
        "/relative/velocity_error_m_s",
    ),
    ("nav.radar_marks", "", "/radar/marks/accepted"),
];

const VEHICLE: [(&str, &str); 9] = [
    ("propellant_kg", "kg"),
    ("dv_m_s", "m/s"),
    ("final_mass_kg", "kg"),
    ("final_altitude_m", "m"),
    ("final_a_m", "m"),
    ("final_e", ""),
    ("final_i_deg", "deg"),
    ("final_rate_deg_s", "deg/s"),
    ("final_att_lvlh_deg", "deg"),
];

const REL: [(&str, &str); 7] = [
    ("rel.final_range_m", "m"),
    ("rel.final_range_rate_m_s", "m/s"),
    ("rel.final_x_m", "m"),
    ("rel.final_y_m", "m"),
    ("rel.final_z_m", "m"),
    ("rel.min_range_m", "m"),
    ("rel.t_min_range_s", "s"),
];

const PORT: [(&str, &str); 5] = [
    ("port.final_axial_m", "m"),
    ("port.final_lateral_m", "m"),
    ("port.final_closing_speed_m_s", "m/s"),
    ("port.final_lateral_rate_m_s", "m/s"),
    ("port.final_misalignment_deg", "deg"),
];

/// The column layout of a batch.
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    /// Every column, in order.
    pub columns: Vec<Column>,
    has_target: bool,
    has_ports: bool,
    /// The rendezvous phases of the mission, in flight order (one duration column each).
    phases: Vec<&'static str>,
}

fn col(name: &str, unit: &str) -> Column {
    Column {
        name: name.to_string(),
        unit: unit.to_string(),
    }
}

impl Layout {
    /// The layout for a mission and its dispersions.
    pub fn new(mission: &Mission, dispersions: &[Dispersion]) -> Layout {
        let has_target = mission.vehicles.iter().any(|v| v.role == Role::Target);
        let has_ports = port_figures(mission);
        let mut columns: Vec<Column> = LEAD.iter().map(|n| col(n, "")).collect();
        columns.push(col("sim_time_s", "s"));
        columns.push(col("total_propellant_kg", "kg"));
        columns.push(col("total_dv_m_s", "m/s"));
        for v in &mission.vehicles {
            for (n, u) in VEHICLE {
                columns.push(col(&format!("{}.{n}", v.name), u));
            }
        }
        if has_target {
            columns.extend(REL.iter().map(|(n, u)| col(n, u)));
        }
        if has_ports {
            columns.extend(PORT.iter().map(|(n, u)| col(n, u)));
        }
        columns.extend(CONTACT.iter().chain(NAV.iter()).map(|(n, u)| col(n, u)));
        columns.extend(NAV_FINAL.iter().map(|(n, u, _)| col(n, u)));
        let phases: Vec<&'static str> = mission
            .rendezvous
            .as_ref()
            .map(|r| r.phases.iter().map(|&i| PHASES[i]).collect())
            .unwrap_or_default();
        columns.extend(
            phases
                .iter()
                .map(|p| col(&format!("phase.{p}.duration_s"), "s")),
        );
        for d in dispersions {
            columns.extend(
                apply::columns(d, mission)
                    .into_iter()
                    .map(|(n, u)| col(&n, u)),
            );
        }
        Layout {
            columns,
            has_target,
            has_ports,
            phases,
        }
    }

    /// Column names.
    pub fn names(&self) -> Vec<String> {
        self.columns.iter().map(|c| c.name.clone()).collect()
    }

    /// The row of a run. `flown` is the runner's summary and the observer, if the run flew;
    /// `failure` the reason and message if it failed; `draws` the dispersion values.
    pub fn row(
        &self,
        index: u64,
        seed: u64,
        flown: Option<(&Summary, &Observer)>,
        failure: Option<(&str, &str)>,
        draws: &[f64],
    ) -> Vec<Cell> {
        let mut row = vec![
            Cell::Num(index as f64),
            Cell::Text(seed.to_string()),
            Cell::Text(
                if failure.is_some() {
                    "failure"
                } else {
                    "success"
                }
                .to_string(),
            ),
            Cell::Text(failure.map(|f| f.0).unwrap_or("").to_string()),
            Cell::Text(failure.map(|f| f.1).unwrap_or("").to_string()),
        ];
        let n_fig = self.columns.len() - LEAD.len() - draws.len();
        match flown {
            Some((s, obs)) => row.extend(self.figures(s, obs)),
            None => row.extend(std::iter::repeat_n(Cell::Empty, n_fig)),
        }
        row.extend(draws.iter().map(|&x| Cell::Num(x)));
        row
    }

    fn figures(&self, s: &Summary, obs: &Observer) -> Vec<Cell> {
        let num = Cell::Num;
        let opt = |x: Option<f64>| x.map_or(Cell::Empty, Cell::Num);
        let mut out = vec![
            num(s.sim_time_s),
            num(s.vehicles.iter().map(|v| v.propellant_used_kg).sum()),
            num(s.vehicles.iter().map(|v| v.dv_sensed_m_s).sum()),
        ];
        for v in &s.vehicles {
            let f = &v.final_state;
            let el = f.elements.as_ref();
            let w = f.omega_body_rad_s;
            out.extend([
                num(v.propellant_used_kg),
                num(v.dv_sensed_m_s),
                num(v.final_mass_kg),
                num(f.altitude_m),
                opt(el.map(|e| e.a_m)),
                opt(el.map(|e| e.e)),
                opt(el.map(|e| e.i_deg)),
                num((w[0] * w[0] + w[1] * w[1] + w[2] * w[2])
                    .sqrt()
                    .to_degrees()),
                num(att_from_lvlh_deg(f)),
            ]);
        }
        if self.has_target {
            let rel = obs.last_relative;
            let range_rate = rel.map(|(r, v)| {
                if r.norm() > 0.0 {
                    r.dot(&v) / r.norm()
                } else {
                    0.0
                }
            });
            out.extend([
                opt(rel.map(|(r, _)| r.norm())),
                opt(range_rate),
                opt(rel.map(|(r, _)| r.x)),
                opt(rel.map(|(r, _)| r.y)),
                opt(rel.map(|(r, _)| r.z)),
                opt(obs.min_range.map(|m| m.0)),
                opt(obs.min_range.map(|m| m.1)),
            ]);
        }
        if self.has_ports {
            let p = obs.last_ports;
            out.extend([
                opt(p.map(|p| p.axial_m)),
                opt(p.map(|p| p.lateral_m)),
                opt(p.map(|p| p.closing_speed_m_s)),
                opt(p.map(|p| p.lateral_rate_m_s)),
                opt(p.map(|p| p.misalignment_deg)),
            ]);
        }
        // The docking contact attempt (`summary.contact`): empty when none armed.
        let c = s.contact.as_ref();
        let norm3 = |v: [f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        out.extend([
            opt(c.and_then(|c| c.first_contact_s)),
            opt(c.and_then(|c| c.closing_speed_m_s)),
            opt(c.and_then(|c| c.lateral_miss_m)),
            opt(c.and_then(|c| c.lateral_rate_m_s)),
            // The larger of the two tilt angles (about the drogue's up and side axes; the
            // seed's limit is per axis).
            opt(c
                .and_then(|c| c.misalignment_deg)
                .map(|m| m[0].abs().max(m[1].abs()))),
            opt(c.and_then(|c| c.relative_rate_deg_s).map(norm3)),
            opt(c.and_then(|c| c.roll_deg)),
            opt(c.map(|c| c.peak_load_n)),
            opt(c.map(|c| f64::from(u8::from(c.outcome == "docked")))),
        ]);
        let tpi = s.phases.iter().find(|p| p.name == "TPI");
        out.extend([
            opt(tpi.and_then(|p| p.nav_pos_error_start_m)),
            opt(tpi.and_then(|p| p.nav_vel_error_start_m_s)),
            opt(s
                .rendezvous
                .as_ref()
                .and_then(|r| r.docking.as_ref())
                .and_then(|d| d.nav_error_last_m)),
        ]);
        // Read through JSON so that the runner's navigation summary may grow freely.
        let nav = s.nav.as_ref().and_then(|n| serde_json::to_value(n).ok());
        for (_, _, pointer) in NAV_FINAL {
            let x = nav
                .as_ref()
                .and_then(|n| n.pointer(pointer))
                .and_then(|v| v.as_f64());
            out.push(opt(x));
        }
        // Phase durations (empty for a phase the run did not reach).
        for p in &self.phases {
            out.push(opt(s
                .phases
                .iter()
                .find(|r| r.name == *p)
                .map(|r| r.duration_s)));
        }
        out
    }
}

/// Angle (deg) of a vehicle's final body attitude from its own LVLH frame.
fn att_from_lvlh_deg(f: &crate::summary::FinalState) -> f64 {
    use nalgebra::{Quaternion, Rotation3, UnitQuaternion, Vector3};
    let [x, y, z, w] = f.q_eci_to_body_xyzw;
    let q = UnitQuaternion::from_quaternion(Quaternion::new(w, x, y, z));
    let lvlh = sim::frames::Lvlh::new(Vector3::from(f.r_eci_m), Vector3::from(f.v_eci_m_s));
    let q_lvlh_to_eci =
        UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(lvlh.c_lvlh_to_eci));
    (q * q_lvlh_to_eci).angle().to_degrees()
}

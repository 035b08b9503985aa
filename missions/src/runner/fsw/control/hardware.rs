//! What the flight software knows of its own vehicle: the jet table and the engine
//! geometry from the vehicle file (stored data, not truth), and its own estimate of the
//! propellant used, from the firing times it commanded.

use std::cell::RefCell;

use gnc::GncError;
use gnc::control::jet_select::{JetGroup, JetSelectConfig, JetSelector, JetSpec, JetTable};
use nalgebra::{Matrix3, Vector3};
use sim::body::MassProperties;
use vehicles::dynamics::mass_properties;
use vehicles::model::{MAX_TANKS, VehicleModel};
use vehicles::propulsion::{gimballed_direction, mass_flow};

/// The jet table of a vehicle, in the order of its jets (commands use the same indices).
#[must_use]
pub fn jet_table(model: &VehicleModel) -> JetTable {
    JetTable {
        jets: model
            .jets
            .iter()
            .map(|j| JetSpec {
                name: j.name.clone(),
                position_body_m: j.position_body_m,
                direction_body: j.direction_body,
                thrust_n: j.thrust_n,
                min_on_time_s: j.min_on_time_s,
                group: match j.group {
                    vehicles::model::JetGroup::Primary => JetGroup::Primary,
                    vehicles::model::JetGroup::Vernier => JetGroup::Vernier,
                },
            })
            .collect(),
    }
}

/// The flight software's mass model: the vehicle file's mass properties with the tanks
/// drained by the firings it commanded (mdot = F / (Isp g0) of each engine and jet).
#[derive(Debug, Clone)]
pub struct MassEstimate {
    tanks_kg: [f64; MAX_TANKS],
    /// The last selector built ([`MassEstimate::selector`]) and what it was built from: the
    /// jet table and the mass properties. A request whose mass properties are within
    /// [`SELECTOR_REBUILD`] of those gets it again unbuilt: the selection tables change
    /// appreciably only as the tanks deplete (`gnc::control::jet_select`: "rebuild the
    /// selector when they change appreciably"), not with every firing's few grams.
    selector_cache: RefCell<Option<SelectorCache>>,
}

/// A built jet selector with its inputs ([`MassEstimate::selector`]).
#[derive(Debug, Clone)]
struct SelectorCache {
    table: JetTable,
    built_from: MassProperties,
    selector: JetSelector,
}

/// How far the mass properties may move from those a selector was built from before it is
/// rebuilt (\[RECON\]): relative mass and inertia (largest element) changes, and the
/// centre of mass's displacement, m. 1e-4 of the orbiter is 14 kg of propellant; 1 mm of
/// c.g. against the jets' 12-18 m moment arms changes a translation set's torque balance by
/// under 1e-4 of its thrust moment.
const SELECTOR_REBUILD: (f64, f64) = (1e-4, 1e-3);

/// Whether mass properties `now` are within [`SELECTOR_REBUILD`] of `built`.
fn selector_still_valid(built: &MassProperties, now: &MassProperties) -> bool {
    let (rel, com_m) = SELECTOR_REBUILD;
    let i_scale = built.inertia_body_kg_m2.amax();
    (now.mass_kg - built.mass_kg).abs() <= rel * built.mass_kg
        && (now.com_body_m - built.com_body_m).norm() <= com_m
        && (now.inertia_body_kg_m2 - built.inertia_body_kg_m2).amax() <= rel * i_scale
}

impl MassEstimate {
    /// Full tanks as loaded at the start.
    #[must_use]
    pub fn new(initial_tanks_kg: [f64; MAX_TANKS]) -> Self {
        Self {
            tanks_kg: initial_tanks_kg,
            selector_cache: RefCell::new(None),
        }
    }

    /// Drain `tank` by `on_s` seconds at `thrust_n`, `isp_s`; returns the propellant
    /// charged, kg (mdot = F / (Isp g0)).
    fn drain(&mut self, tank: usize, thrust_n: f64, isp_s: f64, on_s: f64) -> f64 {
        let kg = mass_flow(thrust_n, isp_s) * on_s;
        let t = &mut self.tanks_kg[tank];
        *t = (*t - kg).max(0.0);
        kg
    }

    /// Charge `on_s` seconds of jet `j`; returns the propellant charged, kg.
    pub fn jet_fired(&mut self, model: &VehicleModel, j: usize, on_s: f64) -> f64 {
        let jet = &model.jets[j];
        self.drain(jet.tank, jet.thrust_n, jet.isp_s, on_s)
    }

    /// Charge `on_s` seconds of engine `e` at full thrust; returns the propellant charged, kg.
    pub fn engine_fired(&mut self, model: &VehicleModel, e: usize, on_s: f64) -> f64 {
        let eng = &model.engines[e];
        self.drain(eng.tank, eng.thrust_n, eng.isp_s, on_s)
    }

    /// Propellant left in tank `tank` by this bookkeeping, kg (0 for an unknown index).
    #[must_use]
    pub fn tank_kg(&self, tank: usize) -> f64 {
        self.tanks_kg.get(tank).copied().unwrap_or(0.0)
    }

    /// Mass properties now.
    #[must_use]
    pub fn properties(&self, model: &VehicleModel) -> MassProperties {
        mass_properties(model, &self.tanks_kg)
    }

    /// The jet selector for the current mass estimate.
    ///
    /// # Errors
    /// [`GncError`] from [`JetSelector::new`].
    pub fn selector(
        &self,
        model: &VehicleModel,
        table: &JetTable,
    ) -> Result<JetSelector, GncError> {
        let mp = self.properties(model);
        let mut cache = self.selector_cache.borrow_mut();
        if let Some(c) = cache.as_ref()
            && selector_still_valid(&c.built_from, &mp)
            && c.table == *table
        {
            return Ok(c.selector.clone());
        }
        let selector = JetSelector::new(
            table,
            mp.mass_kg,
            &mp.com_body_m,
            &mp.inertia_body_kg_m2,
            &JetSelectConfig::default(),
        )?;
        *cache = Some(SelectorCache {
            table: table.clone(),
            built_from: mp,
            selector: selector.clone(),
        });
        Ok(selector)
    }
}

/// Thrust force and moment about `cg` of engines `engines` at deflections
/// (pitch, yaw) per engine, full thrust.
fn engine_loads(
    model: &VehicleModel,
    engines: &[usize],
    defl: &[(f64, f64)],
    cg: &Vector3<f64>,
) -> (Vector3<f64>, Vector3<f64>) {
    let mut f = Vector3::zeros();
    let mut m = Vector3::zeros();
    for (&e, &(p, y)) in engines.iter().zip(defl) {
        let eng = &model.engines[e];
        let d = match &eng.gimbal {
            Some(g) => gimballed_direction(g, &eng.direction_body, p, y),
            None => eng.direction_body,
        };
        let fe = d * eng.thrust_n;
        f += fe;
        m += (eng.position_body_m - cg).cross(&fe);
    }
    (f, m)
}

/// Body direction of the resultant thrust of `engines` at the deflections (pitch, yaw) per
/// engine (full thrust; the vehicle file's engine geometry), or `None` when it vanishes.
pub(crate) fn thrust_direction_body(
    model: &VehicleModel,
    engines: &[usize],
    defl: &[(f64, f64)],
) -> Option<Vector3<f64>> {
    engine_loads(model, engines, defl, &Vector3::zeros())
        .0
        .try_normalize(0.0)
}

/// Trim of a burn (9.7.4.2 "trim estimates", delta_PEST, delta_YEST, delta_REST): the common
/// pitch, common yaw and differential ("roll") pitch deflections that put the resultant
/// thrust through the estimated centre of mass, found by Newton's method on the moment
/// (numerical Jacobian). One engine: its own pitch and yaw (roll is the ACPS's). Returns
/// (pitch, yaw, roll) in rad and the body direction of the resultant thrust.
#[must_use]
pub fn burn_trim(
    model: &VehicleModel,
    engines: &[usize],
    left: Option<usize>,
    cg: &Vector3<f64>,
) -> ((f64, f64, f64), Vector3<f64>) {
    let defl = |x: &Vector3<f64>| -> Vec<(f64, f64)> {
        engines
            .iter()
            .map(|&e| {
                let sgn = if Some(e) == left { -1.0 } else { 1.0 };
                let diff = if engines.len() == 2 { sgn * x[2] } else { 0.0 };
                (x[0] + diff, x[1])
            })
            .collect()
    };
    let moment = |x: &Vector3<f64>| engine_loads(model, engines, &defl(x), cg).1;
    let mut x = Vector3::zeros();
    let n = if engines.len() == 2 { 3 } else { 2 };
    // The moment axes the deflections act on: pitch (y), yaw (z), roll (x).
    let axes = [1usize, 2, 0];
    for _ in 0..8 {
        let m0 = moment(&x);
        let mut jac = Matrix3::identity();
        let h = 1e-6;
        for c in 0..n {
            let mut xp = x;
            xp[c] += h;
            let dm = (moment(&xp) - m0) / h;
            for (r, &ax) in axes.iter().enumerate().take(n) {
                jac[(r, c)] = dm[ax];
            }
        }
        let rhs = Vector3::new(
            m0[axes[0]],
            m0[axes[1]],
            if n == 3 { m0[axes[2]] } else { 0.0 },
        );
        let Some(inv) = jac.try_inverse() else { break };
        let step = inv * rhs;
        x -= step;
        let lim = engines
            .iter()
            .filter_map(|&e| model.engines[e].gimbal.map(|g| g.limit_rad))
            .fold(f64::INFINITY, f64::min);
        x = x.map(|v| v.clamp(-lim, lim));
        if step.norm() < 1e-12 {
            break;
        }
    }
    let f = engine_loads(model, engines, &defl(&x), cg).0;
    ((x[0], x[1], if n == 3 { x[2] } else { 0.0 }), f.normalize())
}

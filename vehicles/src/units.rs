//! Quantities with units, as written in vehicle and mission files.
//!
//! Every physical value in a file is either
//!
//! * a bare TOML number, taken as SI (`thrust = 44482.2`, N; angles in rad), or
//! * a string `"<number> <unit>"`: `"6000 lbf"`, `"6000lbf"`, `"1.5e3 N"`, `"-3 deg"`.
//!
//! A 3-vector is an array of exactly three such quantities:
//! `position = ["2399 in", "53 in", "502 in"]` or `position = [1.2, 0.0, -3.4]` (m). This is
//! the one vector form; `{ value = [...], unit = "in" }` is rejected with a message showing
//! it. Multiplication in a unit may be written with a space or `*` (`"kg m^2"`, `"kg*m^2"`).
//!
//! [`Quantity<D>`] and [`Vec3<D>`] deserialise (serde) straight to SI `f64`, checked against
//! the dimension `D` (a marker type such as [`Force`]): a unit of another dimension (`"10 s"`
//! for a force) is an error that names the expected dimension and lists its units.

use nalgebra::Vector3;
use schemars::{JsonSchema, Schema, SchemaGenerator, json_schema};
use serde::de::{self, Deserialize, Deserializer, IgnoredAny, SeqAccess, Visitor};
use std::borrow::Cow;
use std::fmt;
use std::marker::PhantomData;

/// One unit of a dimension: its symbol and its size in SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
    /// Symbol as written in files (multiplication written with a space).
    pub symbol: &'static str,
    /// Value of one unit in the SI unit of the dimension.
    pub to_si: f64,
}

const fn u(symbol: &'static str, to_si: f64) -> Unit {
    Unit { symbol, to_si }
}

/// Exact conversion factors (SI per unit). Sources: NIST SP 811 (2008), appendix B; the
/// international foot (0.3048 m) and avoirdupois pound (0.45359237 kg) are exact by
/// definition, standard gravity g0 = 9.80665 m/s^2 (CGPM 1901).
pub mod factor {
    /// Metres per inch (exact).
    pub const INCH: f64 = 0.0254;
    /// Metres per foot (exact).
    pub const FOOT: f64 = 0.3048;
    /// Metres per nautical mile (exact).
    pub const NAUTICAL_MILE: f64 = 1852.0;
    /// Kilograms per avoirdupois pound (exact).
    pub const POUND_MASS: f64 = 0.453_592_37;
    /// Newtons per pound-force: lb x g0 (exact).
    pub const POUND_FORCE: f64 = 4.448_221_615_260_5;
    /// Kilograms per slug: lbf s^2 / ft.
    pub const SLUG: f64 = POUND_FORCE / FOOT;
    /// Radians per degree.
    pub const DEGREE: f64 = std::f64::consts::PI / 180.0;
    /// Standard gravity g0 (m/s^2, exact by definition, CGPM 1901).
    pub const G0: f64 = 9.806_65;
}

/// A physical dimension: its name and the units a file may use for it.
pub trait Dimension {
    /// Name used in messages and the schema, with its article ("a force").
    const NAME: &'static str;
    /// Units accepted for this dimension; the first is the SI unit.
    const UNITS: &'static [Unit];
}

macro_rules! dimension {
    ($(#[$doc:meta])* $ty:ident, $name:literal, [$($sym:literal => $f:expr),+ $(,)?]) => {
        $(#[$doc])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub enum $ty {}
        impl Dimension for $ty {
            const NAME: &'static str = $name;
            const UNITS: &'static [Unit] = &[$(u($sym, $f)),+];
        }
    };
}

dimension!(
    /// Mass (SI: kg).
    Mass, "a mass", ["kg" => 1.0, "g" => 1e-3, "t" => 1e3, "lb" => factor::POUND_MASS,
    "lbm" => factor::POUND_MASS, "slug" => factor::SLUG]
);
dimension!(
    /// Length (SI: m).
    Length, "a length", ["m" => 1.0, "km" => 1e3, "cm" => 1e-2, "mm" => 1e-3,
    "ft" => factor::FOOT, "in" => factor::INCH, "nmi" => factor::NAUTICAL_MILE]
);
dimension!(
    /// Force (SI: N).
    Force, "a force", ["N" => 1.0, "kN" => 1e3, "lbf" => factor::POUND_FORCE]
);
dimension!(
    /// Time (SI: s).
    Time, "a time", ["s" => 1.0, "ms" => 1e-3, "min" => 60.0, "h" => 3600.0, "d" => 86_400.0]
);
dimension!(
    /// Speed (SI: m/s).
    Speed, "a speed", ["m/s" => 1.0, "km/s" => 1e3, "ft/s" => factor::FOOT]
);
dimension!(
    /// Plane angle (SI: rad).
    Angle, "an angle", ["rad" => 1.0, "deg" => factor::DEGREE,
    "arcmin" => factor::DEGREE / 60.0, "arcsec" => factor::DEGREE / 3600.0, "mrad" => 1e-3]
);
dimension!(
    /// Angular rate (SI: rad/s). `deg/h` is the usual unit of gyro bias.
    AngularRate, "an angular rate", ["rad/s" => 1.0, "deg/s" => factor::DEGREE,
    "deg/h" => factor::DEGREE / 3600.0]
);
dimension!(
    /// Angular acceleration (SI: rad/s^2).
    AngularAccel, "an angular acceleration", ["rad/s^2" => 1.0, "deg/s^2" => factor::DEGREE]
);
dimension!(
    /// Moment or product of inertia (SI: kg m^2).
    Inertia, "a moment of inertia", ["kg m^2" => 1.0,
    "slug ft^2" => factor::SLUG * factor::FOOT * factor::FOOT]
);
dimension!(
    /// Area (SI: m^2).
    Area, "an area", ["m^2" => 1.0, "ft^2" => factor::FOOT * factor::FOOT]
);
dimension!(
    /// Acceleration (SI: m/s^2). `ug` and `mg` are micro-g and milli-g of standard gravity
    /// g0 = 9.80665 m/s^2 (accelerometer bias), not masses.
    Acceleration, "an acceleration", ["m/s^2" => 1.0, "ft/s^2" => factor::FOOT,
    "ug" => factor::G0 * 1e-6, "mg" => factor::G0 * 1e-3]
);
dimension!(
    /// Angle random walk of a gyro, the white rate noise density (SI: rad/sqrt(s)); a gyro
    /// integrating it over dt has angle noise of that times sqrt(dt). 1 deg/sqrt(h) =
    /// (pi/180)/60 rad/sqrt(s); 1 deg/h/sqrt(Hz) = (pi/180)/3600 rad/sqrt(s).
    AngularRandomWalk, "an angle random walk", ["rad/sqrt(s)" => 1.0,
    "deg/sqrt(h)" => factor::DEGREE / 60.0, "deg/h/sqrt(Hz)" => factor::DEGREE / 3600.0]
);
dimension!(
    /// Velocity random walk of an accelerometer, the white specific-force noise density
    /// (SI: m/s/sqrt(s)); 1 ug/sqrt(Hz) = 9.80665e-6 m/s/sqrt(s).
    VelocityRandomWalk, "a velocity random walk", ["m/s/sqrt(s)" => 1.0,
    "m/s/sqrt(h)" => 1.0 / 60.0, "ft/s/sqrt(h)" => factor::FOOT / 60.0,
    "ug/sqrt(Hz)" => factor::G0 * 1e-6]
);
dimension!(
    /// Inverse time squared, e.g. a servo gain K of K / (s^2 + K K_R s + K) (SI: 1/s^2).
    InverseTimeSquared, "an inverse time squared", ["1/s^2" => 1.0, "s^-2" => 1.0]
);
dimension!(
    /// Torque or moment of force (SI: N m), e.g. a docking probe's largest alignment torque.
    Torque, "a torque", ["N m" => 1.0, "kN m" => 1e3,
    "lbf ft" => factor::POUND_FORCE * factor::FOOT, "lbf in" => factor::POUND_FORCE * factor::INCH]
);
dimension!(
    /// Translational stiffness, a spring rate (SI: N/m), e.g. a docking attenuator's.
    Stiffness, "a stiffness", ["N/m" => 1.0, "kN/m" => 1e3, "N/mm" => 1e3,
    "lbf/in" => factor::POUND_FORCE / factor::INCH, "lbf/ft" => factor::POUND_FORCE / factor::FOOT]
);
dimension!(
    /// Translational (viscous) damping coefficient, force per speed (SI: N s/m).
    Damping, "a damping coefficient", ["N s/m" => 1.0, "kN s/m" => 1e3,
    "lbf s/in" => factor::POUND_FORCE / factor::INCH,
    "lbf s/ft" => factor::POUND_FORCE / factor::FOOT]
);
dimension!(
    /// Angular (torsional) stiffness, torque per angle (SI: N m/rad).
    AngularStiffness, "an angular stiffness", ["N m/rad" => 1.0, "kN m/rad" => 1e3,
    "N m/deg" => 1.0 / factor::DEGREE,
    "lbf ft/rad" => factor::POUND_FORCE * factor::FOOT,
    "lbf ft/deg" => factor::POUND_FORCE * factor::FOOT / factor::DEGREE]
);
dimension!(
    /// Angular (viscous) damping coefficient, torque per angular rate (SI: N m s/rad).
    AngularDamping, "an angular damping coefficient", ["N m s/rad" => 1.0,
    "kN m s/rad" => 1e3, "N m s/deg" => 1.0 / factor::DEGREE,
    "lbf ft s/rad" => factor::POUND_FORCE * factor::FOOT,
    "lbf ft s/deg" => factor::POUND_FORCE * factor::FOOT / factor::DEGREE]
);

dimension!(
    /// Angular momentum (SI: N m s = kg m^2/s), e.g. a control moment gyro's storage
    /// capacity (Skylab's: about 2,300 ft lbf s per gyro).
    AngularMomentum, "an angular momentum", ["N m s" => 1.0, "kg m^2/s" => 1.0,
    "kN m s" => 1e3, "ft lbf s" => factor::POUND_FORCE * factor::FOOT,
    "lbf ft s" => factor::POUND_FORCE * factor::FOOT]
);

/// Every dimension's name and units, to recognise a unit of the wrong dimension.
const ALL_DIMENSIONS: &[(&str, &[Unit])] = &[
    (Mass::NAME, Mass::UNITS),
    (Length::NAME, Length::UNITS),
    (Force::NAME, Force::UNITS),
    (Time::NAME, Time::UNITS),
    (Speed::NAME, Speed::UNITS),
    (Angle::NAME, Angle::UNITS),
    (AngularRate::NAME, AngularRate::UNITS),
    (AngularAccel::NAME, AngularAccel::UNITS),
    (Inertia::NAME, Inertia::UNITS),
    (Area::NAME, Area::UNITS),
    (InverseTimeSquared::NAME, InverseTimeSquared::UNITS),
    (Acceleration::NAME, Acceleration::UNITS),
    (AngularRandomWalk::NAME, AngularRandomWalk::UNITS),
    (VelocityRandomWalk::NAME, VelocityRandomWalk::UNITS),
    (Torque::NAME, Torque::UNITS),
    (Stiffness::NAME, Stiffness::UNITS),
    (Damping::NAME, Damping::UNITS),
    (AngularStiffness::NAME, AngularStiffness::UNITS),
    (AngularDamping::NAME, AngularDamping::UNITS),
    (AngularMomentum::NAME, AngularMomentum::UNITS),
];

/// Why a quantity string could not be read. The `Display` form is one line,
/// `"<what went wrong>; expected <what is accepted>"`.
#[derive(Debug, Clone, PartialEq)]
pub enum UnitError {
    /// The text does not start with a number.
    NoNumber {
        /// The whole text.
        text: String,
        /// The dimension expected.
        dimension: &'static str,
        /// Its units.
        units: String,
    },
    /// A number but no unit.
    NoUnit {
        /// The whole text.
        text: String,
        /// The dimension expected.
        dimension: &'static str,
        /// Its units.
        units: String,
    },
    /// A unit nobody knows.
    UnknownUnit {
        /// The unit as written.
        unit: String,
        /// The dimension expected.
        dimension: &'static str,
        /// Its units.
        units: String,
    },
    /// A unit of another dimension.
    WrongDimension {
        /// The unit as written.
        unit: String,
        /// The dimension the unit belongs to.
        found: &'static str,
        /// The dimension expected.
        dimension: &'static str,
        /// Its units.
        units: String,
    },
    /// NaN or infinity.
    NotFinite {
        /// The dimension expected.
        dimension: &'static str,
    },
}

impl fmt::Display for UnitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            UnitError::NoNumber {
                text,
                dimension,
                units,
            } => write!(
                f,
                "\"{text}\" does not start with a number; expected {dimension}: \
                 a number (SI) or \"<number> <unit>\" with a unit of {units}"
            ),
            UnitError::NoUnit {
                text,
                dimension,
                units,
            } => write!(
                f,
                "\"{text}\" has no unit; expected {dimension} with a unit of {units} \
                 (or a bare number, in SI)"
            ),
            UnitError::UnknownUnit {
                unit,
                dimension,
                units,
            } => write!(f, "unknown unit \"{unit}\"; expected {dimension}: {units}"),
            UnitError::WrongDimension {
                unit,
                found,
                dimension,
                units,
            } => write!(
                f,
                "\"{unit}\" is a unit of {}, not of {}; expected {dimension}: {units}",
                strip_article(found),
                strip_article(dimension)
            ),
            UnitError::NotFinite { dimension } => {
                write!(
                    f,
                    "value is not finite; expected {dimension}, a finite number"
                )
            }
        }
    }
}

impl std::error::Error for UnitError {}

fn strip_article(name: &str) -> &str {
    name.strip_prefix("an ")
        .or_else(|| name.strip_prefix("a "))
        .unwrap_or(name)
}

/// The units of `D` as a comma-separated list ("N, kN, lbf").
pub fn unit_list<D: Dimension>() -> String {
    list_units(D::UNITS)
}

fn list_units(units: &[Unit]) -> String {
    units
        .iter()
        .map(|u| u.symbol)
        .collect::<Vec<_>>()
        .join(", ")
}

/// Canonical spelling of a unit: `*` and `·` become spaces, runs of spaces one space.
fn normalise_unit(unit: &str) -> String {
    unit.replace(['*', '\u{b7}'], " ")
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
}

/// Length in bytes of the number at the start of `s` (sign, digits, point, exponent).
fn number_prefix_len(s: &str) -> usize {
    let b = s.as_bytes();
    let mut i = 0;
    if i < b.len() && (b[i] == b'+' || b[i] == b'-') {
        i += 1;
    }
    let digits_start = i;
    while i < b.len() && b[i].is_ascii_digit() {
        i += 1;
    }
    if i < b.len() && b[i] == b'.' {
        i += 1;
        while i < b.len() && b[i].is_ascii_digit() {
            i += 1;
        }
    }
    let mantissa = &s[digits_start..i];
    if mantissa.is_empty() || mantissa == "." {
        return 0;
    }
    if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        let mut j = i + 1;
        if j < b.len() && (b[j] == b'+' || b[j] == b'-') {
            j += 1;
        }
        let exp_start = j;
        while j < b.len() && b[j].is_ascii_digit() {
            j += 1;
        }
        if j > exp_start {
            i = j;
        }
    }
    i
}

/// Parse `"<number> <unit>"` as a quantity of dimension `D`, returning SI.
pub fn parse_quantity<D: Dimension>(text: &str) -> Result<f64, UnitError> {
    let trimmed = text.trim();
    let n = number_prefix_len(trimmed);
    let units = || unit_list::<D>();
    if n == 0 {
        return Err(UnitError::NoNumber {
            text: text.to_string(),
            dimension: D::NAME,
            units: units(),
        });
    }
    let value: f64 = trimmed[..n].parse().map_err(|_| UnitError::NoNumber {
        text: text.to_string(),
        dimension: D::NAME,
        units: units(),
    })?;
    let unit = normalise_unit(&trimmed[n..]);
    if unit.is_empty() {
        return Err(UnitError::NoUnit {
            text: text.to_string(),
            dimension: D::NAME,
            units: units(),
        });
    }
    if let Some(found) = D::UNITS.iter().find(|u| u.symbol == unit) {
        let si = value * found.to_si;
        return if si.is_finite() {
            Ok(si)
        } else {
            Err(UnitError::NotFinite { dimension: D::NAME })
        };
    }
    let other = ALL_DIMENSIONS
        .iter()
        .find(|(_, us)| us.iter().any(|u| u.symbol == unit));
    Err(match other {
        Some((found, _)) => UnitError::WrongDimension {
            unit,
            found,
            dimension: D::NAME,
            units: units(),
        },
        None => UnitError::UnknownUnit {
            unit,
            dimension: D::NAME,
            units: units(),
        },
    })
}

/// A scalar of dimension `D`, held in SI. Deserialises from a bare number (SI) or a
/// `"<number> <unit>"` string.
pub struct Quantity<D> {
    si: f64,
    _dimension: PhantomData<fn() -> D>,
}

impl<D> Quantity<D> {
    /// From an SI value.
    pub const fn from_si(si: f64) -> Self {
        Quantity {
            si,
            _dimension: PhantomData,
        }
    }
    /// The value in SI units.
    pub const fn si(&self) -> f64 {
        self.si
    }
}

impl<D> Clone for Quantity<D> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<D> Copy for Quantity<D> {}
impl<D> PartialEq for Quantity<D> {
    fn eq(&self, other: &Self) -> bool {
        self.si == other.si
    }
}
impl<D: Dimension> fmt::Debug for Quantity<D> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} {}", self.si, D::UNITS[0].symbol)
    }
}

struct QuantityVisitor<D>(PhantomData<fn() -> D>);

impl<'de, D: Dimension> Visitor<'de> for QuantityVisitor<D> {
    type Value = Quantity<D>;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}: a number (in {}) or a string \"<number> <unit>\" with a unit of {}",
            D::NAME,
            D::UNITS[0].symbol,
            unit_list::<D>()
        )
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Self::Value, E> {
        if v.is_finite() {
            Ok(Quantity::from_si(v))
        } else {
            Err(E::custom(UnitError::NotFinite { dimension: D::NAME }))
        }
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Self::Value, E> {
        Ok(Quantity::from_si(v as f64))
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Self::Value, E> {
        Ok(Quantity::from_si(v as f64))
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<Self::Value, E> {
        parse_quantity::<D>(v)
            .map(Quantity::from_si)
            .map_err(E::custom)
    }
}

impl<'de, D: Dimension> Deserialize<'de> for Quantity<D> {
    fn deserialize<De: Deserializer<'de>>(deserializer: De) -> Result<Self, De::Error> {
        deserializer.deserialize_any(QuantityVisitor::<D>(PhantomData))
    }
}

/// Regular expression of a quantity string of dimension `D` (for editors).
fn quantity_pattern<D: Dimension>() -> String {
    let units: Vec<String> = D::UNITS
        .iter()
        .map(|u| {
            let mut p = String::new();
            for c in u.symbol.chars() {
                match c {
                    ' ' => p.push_str("[ *\u{b7}]+"),
                    '^' | '/' | '.' | '*' | '+' | '(' | ')' => {
                        p.push('\\');
                        p.push(c);
                    }
                    _ => p.push(c),
                }
            }
            p
        })
        .collect();
    format!(
        "^\\s*[-+]?(\\d+\\.?\\d*|\\.\\d+)([eE][-+]?\\d+)?\\s*({})\\s*$",
        units.join("|")
    )
}

fn quantity_schema<D: Dimension>() -> Schema {
    let description = format!(
        "{}: a number in {} (SI) or a string \"<number> <unit>\", unit one of {}",
        D::NAME,
        D::UNITS[0].symbol,
        unit_list::<D>()
    );
    let pattern = quantity_pattern::<D>();
    json_schema!({
        "description": description,
        "anyOf": [
            { "type": "number" },
            { "type": "string", "pattern": pattern }
        ]
    })
}

fn schema_stem<D: Dimension>() -> String {
    strip_article(D::NAME)
        .split_whitespace()
        .map(|w| {
            let mut c = w.chars();
            match c.next() {
                Some(first) => first.to_uppercase().collect::<String>() + c.as_str(),
                None => String::new(),
            }
        })
        .collect()
}

impl<D: Dimension> JsonSchema for Quantity<D> {
    fn schema_name() -> Cow<'static, str> {
        Cow::Owned(schema_stem::<D>())
    }

    fn json_schema(_generator: &mut SchemaGenerator) -> Schema {
        quantity_schema::<D>()
    }
}

/// A 3-vector of dimension `D`, in SI: an array of exactly three quantities.
pub struct Vec3<D> {
    si: [f64; 3],
    _dimension: PhantomData<fn() -> D>,
}

impl<D> Vec3<D> {
    /// From SI components.
    pub const fn from_si(si: [f64; 3]) -> Self {
        Vec3 {
            si,
            _dimension: PhantomData,
        }
    }
    /// The vector in SI units.
    pub fn si(&self) -> Vector3<f64> {
        Vector3::from(self.si)
    }
}

impl<D> Clone for Vec3<D> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<D> Copy for Vec3<D> {}
impl<D> PartialEq for Vec3<D> {
    fn eq(&self, other: &Self) -> bool {
        self.si == other.si
    }
}
impl<D: Dimension> fmt::Debug for Vec3<D> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{:?} {}", self.si, D::UNITS[0].symbol)
    }
}

struct Vec3Visitor<D>(PhantomData<fn() -> D>);

impl<D: Dimension> Vec3Visitor<D> {
    fn describe(f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let example = match D::UNITS.get(1) {
            Some(unit) => format!("[\"1 {0}\", \"2 {0}\", \"3 {0}\"]", unit.symbol),
            None => "[1, 2, 3]".to_string(),
        };
        write!(
            f,
            "an array of 3 components, each {} (a number in {} or a string with a unit of {}), \
             e.g. {example}",
            strip_article(D::NAME),
            D::UNITS[0].symbol,
            unit_list::<D>()
        )
    }
}

impl<'de, D: Dimension> Visitor<'de> for Vec3Visitor<D> {
    type Value = Vec3<D>;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        Self::describe(f)
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
        let mut si = [0.0; 3];
        for (i, slot) in si.iter_mut().enumerate() {
            match seq.next_element::<Quantity<D>>()? {
                Some(q) => *slot = q.si(),
                None => return Err(de::Error::invalid_length(i, &self)),
            }
        }
        let mut extra = 3;
        while seq.next_element::<IgnoredAny>()?.is_some() {
            extra += 1;
        }
        if extra > 3 {
            return Err(de::Error::invalid_length(extra, &self));
        }
        Ok(Vec3::from_si(si))
    }
}

impl<'de, D: Dimension> Deserialize<'de> for Vec3<D> {
    fn deserialize<De: Deserializer<'de>>(deserializer: De) -> Result<Self, De::Error> {
        deserializer.deserialize_any(Vec3Visitor::<D>(PhantomData))
    }
}

impl<D: Dimension> JsonSchema for Vec3<D> {
    fn schema_name() -> Cow<'static, str> {
        Cow::Owned(format!("{}Vector", schema_stem::<D>()))
    }

    fn json_schema(_generator: &mut SchemaGenerator) -> Schema {
        let item = quantity_schema::<D>();
        json_schema!({
            "description": format!("3-vector of {}: [x, y, z]", strip_article(D::NAME)),
            "type": "array",
            "items": item,
            "minItems": 3,
            "maxItems": 3
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn number_prefix() {
        assert_eq!(number_prefix_len("6000lbf"), 4);
        assert_eq!(number_prefix_len("1.5e3 N"), 5);
        assert_eq!(number_prefix_len("-3 deg"), 2);
        assert_eq!(number_prefix_len("2e N"), 1);
        assert_eq!(number_prefix_len(".5 m"), 2);
        assert_eq!(number_prefix_len("abc"), 0);
        assert_eq!(number_prefix_len("-."), 0);
    }

    #[test]
    fn unit_symbols_belong_to_one_dimension() {
        // A symbol in two dimensions would make the wrong-dimension message ambiguous.
        let mut seen: Vec<(&str, &str)> = Vec::new();
        for (name, units) in ALL_DIMENSIONS {
            for unit in *units {
                let clash = seen.iter().find(|(s, _)| *s == unit.symbol);
                assert!(clash.is_none(), "{} in {name} and {clash:?}", unit.symbol);
                assert_eq!(normalise_unit(unit.symbol), unit.symbol, "{}", unit.symbol);
                seen.push((unit.symbol, name));
            }
        }
    }

    #[test]
    fn mechanism_dimensions_convert() {
        let lbf_ft = factor::POUND_FORCE * factor::FOOT;
        assert_eq!(parse_quantity::<Stiffness>("5 kN/m"), Ok(5e3));
        assert_eq!(parse_quantity::<Damping>("2e4 N*s/m"), Ok(2e4));
        assert_eq!(parse_quantity::<Torque>("1 lbf ft"), Ok(lbf_ft));
        assert_eq!(
            parse_quantity::<AngularStiffness>("1 N m/deg"),
            Ok(180.0 / std::f64::consts::PI)
        );
        assert_eq!(
            parse_quantity::<AngularDamping>("3 N\u{b7}m\u{b7}s/rad"),
            Ok(3.0)
        );
        assert_eq!(parse_quantity::<AngularMomentum>("1 ft lbf s"), Ok(lbf_ft));
        assert_eq!(parse_quantity::<AngularMomentum>("2 kg m^2/s"), Ok(2.0));
        let e = parse_quantity::<Stiffness>("5 N m/rad").err();
        assert!(
            matches!(e, Some(UnitError::WrongDimension { found, .. }) if found == AngularStiffness::NAME)
        );
    }

    #[test]
    fn pattern_escapes() {
        let p = quantity_pattern::<Inertia>();
        assert!(p.contains("kg[ *\u{b7}]+m\\^2"), "{p}");
    }
}

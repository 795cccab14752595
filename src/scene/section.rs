//! The parameter sections of a scene (`[vehicle]`, `[soil]`, `[ground]`, `[solver]`): their
//! keys are the registry's ([`crate::model::registry`]), so a new parameter needs no edit
//! here. Values are kept as written ([`Value`]); [`super::Scene::compile`] converts them.

use std::collections::BTreeMap;
use std::fmt;
use std::marker::PhantomData;

use serde::de::{self, DeserializeSeed, MapAccess, Visitor};
use serde::ser::SerializeMap;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use super::quantity::Quantity;
use crate::model::registry::{self, Absent, Kind, Section};
use crate::units::Dimension;

/// One value of a parameter section, as written.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// A numeric parameter: a plain number (SI) or a number with a unit (or a word such as
    /// `"auto"` where the registry allows one).
    Quantity(Quantity),
    /// An integer parameter (`solver.nodes_per_panel`).
    Integer(i64),
    /// One of an option's allowed words (`solver.tension`).
    Word(&'static str),
    /// An on/off option.
    Flag(bool),
}

impl Value {
    /// The quantity, if this is one.
    #[must_use]
    pub fn quantity(&self) -> Option<&Quantity> {
        match self {
            Self::Quantity(q) => Some(q),
            _ => None,
        }
    }
}

impl Serialize for Value {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Self::Quantity(q) => q.serialize(s),
            Self::Integer(n) => s.serialize_i64(*n),
            Self::Word(w) => s.serialize_str(w),
            Self::Flag(b) => s.serialize_bool(*b),
        }
    }
}

/// Which section a [`Params`] is, and the text keys it takes besides parameters.
pub trait SectionKind {
    /// The registry's section.
    const SECTION: Section;
    /// Keys holding free text (`use`, `name`, `source`), in the order they are written.
    const TEXT: &'static [&'static str];
    /// Quantities that are not model parameters (a Mohr-Coulomb soil's `c`, `phi`, ...),
    /// with their dimension.
    const EXTRA: &'static [(&'static str, Dimension)] = &[];
    /// Keys whose values are kept as TOML and read by the scene compiler (the terrain of
    /// `[ground]`: `size`, `patch`, ...), written back as given, in this order (arrays of
    /// tables last).
    const RAW: &'static [&'static str] = &[];
}

/// Marker of `[vehicle]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct VehicleKeys;
/// Marker of `[soil]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct SoilKeys;
/// Marker of `[ground]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct GroundKeys;
/// Marker of `[solver]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct SolverKeys;

impl SectionKind for VehicleKeys {
    const SECTION: Section = Section::Vehicle;
    const TEXT: &'static [&'static str] = &["use", "name", "source"];
}
impl SectionKind for SoilKeys {
    const SECTION: Section = Section::Soil;
    const TEXT: &'static [&'static str] = &["use", "from", "name", "source"];
    const EXTRA: &'static [(&'static str, Dimension)] = &[
        ("c", Dimension::Pressure),
        ("phi", Dimension::Angle),
        ("k", Dimension::Length),
        ("saturation", Dimension::Pressure),
        ("reference_stress", Dimension::Pressure),
    ];
}
impl SectionKind for GroundKeys {
    const SECTION: Section = Section::Ground;
    const TEXT: &'static [&'static str] = &["soil_left", "soil_right", "heightfield"];
    const RAW: &'static [&'static str] = &["size", "height_range", "origin", "patch"];
}
impl SectionKind for SolverKeys {
    const SECTION: Section = Section::Solver;
    const TEXT: &'static [&'static str] = &[];
}

/// The text keys of section `s`.
#[must_use]
pub fn text_keys(s: Section) -> &'static [&'static str] {
    match s {
        Section::Vehicle => VehicleKeys::TEXT,
        Section::Soil => SoilKeys::TEXT,
        Section::Ground => GroundKeys::TEXT,
        Section::Solver => SolverKeys::TEXT,
    }
}

/// The TOML-valued keys of section `s` (`SectionKind::RAW`).
#[must_use]
pub fn raw_keys(s: Section) -> &'static [&'static str] {
    match s {
        Section::Vehicle => VehicleKeys::RAW,
        Section::Soil => SoilKeys::RAW,
        Section::Ground => GroundKeys::RAW,
        Section::Solver => SolverKeys::RAW,
    }
}

/// The names of the extra quantities of section `s` (a Mohr-Coulomb soil's `c`, `phi`).
#[must_use]
pub fn extra_keys(s: Section) -> Vec<&'static str> {
    let extra = match s {
        Section::Vehicle => VehicleKeys::EXTRA,
        Section::Soil => SoilKeys::EXTRA,
        Section::Ground => GroundKeys::EXTRA,
        Section::Solver => SolverKeys::EXTRA,
    };
    extra.iter().map(|(k, _)| *k).collect()
}

/// A parameter section as written: its text keys and its parameters by name (the key
/// without the section, `contact_length`).
///
/// A section may take values from elsewhere: a library file it `use`s, or a conversion
/// (`from = "mohr-coulomb"`). Those are *inherited*: they are values like any other, but
/// the section is written back without the ones still equal to what was inherited, so a
/// scene that uses a library file is saved with only its overrides.
#[derive(Clone, Debug, PartialEq)]
pub struct Params<S> {
    text: BTreeMap<&'static str, String>,
    values: BTreeMap<&'static str, Value>,
    extra: BTreeMap<&'static str, Quantity>,
    raw: BTreeMap<&'static str, toml::Value>,
    inherited_text: BTreeMap<&'static str, String>,
    inherited: BTreeMap<&'static str, Value>,
    kind: PhantomData<S>,
}

impl<S> Default for Params<S> {
    fn default() -> Self {
        Self {
            text: BTreeMap::new(),
            values: BTreeMap::new(),
            extra: BTreeMap::new(),
            raw: BTreeMap::new(),
            inherited_text: BTreeMap::new(),
            inherited: BTreeMap::new(),
            kind: PhantomData,
        }
    }
}

impl<S: SectionKind> Params<S> {
    /// The value of parameter `name`, if given.
    #[must_use]
    pub fn get(&self, name: &str) -> Option<&Value> {
        self.values.get(name)
    }

    /// Sets (or with `None` removes) parameter `name`; `false` for a name the registry
    /// does not have in this section.
    pub fn put(&mut self, name: &str, value: Option<Value>) -> bool {
        let Some(key) = registry::keys(S::SECTION).into_iter().find(|k| *k == name) else {
            return false;
        };
        match value {
            Some(v) => self.values.insert(key, v),
            None => self.values.remove(key),
        };
        true
    }

    /// The text key `key` (`name`, `source`), if given.
    #[must_use]
    pub fn text(&self, key: &str) -> Option<&str> {
        self.text.get(key).map(String::as_str)
    }

    /// Sets (or with `None` removes) the text key `key`; `false` for a key the section
    /// does not take.
    pub fn put_text(&mut self, key: &str, text: Option<String>) -> bool {
        let Some(k) = S::TEXT.iter().find(|t| **t == key) else {
            return false;
        };
        match text {
            Some(t) => self.text.insert(k, t),
            None => self.text.remove(k),
        };
        true
    }

    /// The TOML value of raw key `key` (`SectionKind::RAW`), if given.
    #[must_use]
    pub fn raw(&self, key: &str) -> Option<&toml::Value> {
        self.raw.get(key)
    }

    /// Sets (or with `None` removes) raw key `key`; `false` for a key the section does not
    /// take.
    pub fn put_raw(&mut self, key: &str, value: Option<toml::Value>) -> bool {
        let Some(k) = S::RAW.iter().find(|t| **t == key) else {
            return false;
        };
        match value {
            Some(v) => self.raw.insert(k, v),
            None => self.raw.remove(k),
        };
        true
    }

    /// The extra quantity `name` (`c`, `phi` of a Mohr-Coulomb soil), if given.
    #[must_use]
    pub fn extra(&self, name: &str) -> Option<&Quantity> {
        self.extra.get(name)
    }

    /// Every extra quantity given, with its dimension, in the section's order.
    #[must_use]
    pub fn extras(&self) -> Vec<(&'static str, Dimension, &Quantity)> {
        S::EXTRA
            .iter()
            .filter_map(|(k, d)| self.extra.get(k).map(|q| (*k, *d, q)))
            .collect()
    }

    /// Whether parameter or text key `name` holds what it inherited (from a `use`d file or
    /// a conversion), so that it is not written back.
    #[must_use]
    pub fn is_inherited(&self, name: &str) -> bool {
        match (self.values.get(name), self.inherited.get(name)) {
            (Some(v), Some(i)) => v == i,
            _ => matches!(
                (self.text.get(name), self.inherited_text.get(name)),
                (Some(t), Some(i)) if t == i
            ),
        }
    }

    /// Marks the current value of `name` (a parameter, a text key or an extra quantity)
    /// as inherited; `false` when it has none.
    pub fn inherit(&mut self, name: &str) -> bool {
        if let Some((k, v)) = self.values.get_key_value(name) {
            self.inherited.insert(k, v.clone());
            return true;
        }
        if let Some((k, t)) = self.text.get_key_value(name) {
            self.inherited_text.insert(k, t.clone());
            return true;
        }
        false
    }

    /// Forgets what was inherited (every value is then written back as given).
    pub fn forget_inherited(&mut self) {
        self.inherited.clear();
        self.inherited_text.clear();
    }
}

impl<S: SectionKind> Serialize for Params<S> {
    fn serialize<Se: Serializer>(&self, s: Se) -> Result<Se::Ok, Se::Error> {
        let mut map = s.serialize_map(None)?;
        for key in S::TEXT {
            if let Some(t) = self.text.get(key)
                && !self.is_inherited(key)
            {
                map.serialize_entry(key, t)?;
            }
        }
        for (key, _) in S::EXTRA {
            if let Some(q) = self.extra.get(key) {
                map.serialize_entry(key, q)?;
            }
        }
        for key in registry::keys(S::SECTION) {
            if let Some(v) = self.values.get(key)
                && !self.is_inherited(key)
            {
                map.serialize_entry(key, v)?;
            }
        }
        for key in S::RAW {
            if let Some(v) = self.raw.get(key) {
                map.serialize_entry(key, v)?;
            }
        }
        map.end()
    }
}

/// How one key of a section is read.
#[derive(Clone, Copy)]
enum Reader {
    Real,
    Integer,
    Words(&'static [&'static str]),
    Flag,
}

fn reader(section: Section, name: &str) -> Option<(&'static str, Reader)> {
    if let Some(p) = registry::section(section).find(|p| p.name() == name) {
        let r = match p.kind {
            Kind::Real => Reader::Real,
            Kind::Integer => Reader::Integer,
        };
        return Some((p.name(), r));
    }
    if let Some(c) = registry::CHOICES
        .iter()
        .find(|c| c.section() == Some(section) && c.name() == name)
    {
        return Some((c.name(), Reader::Words(c.values)));
    }
    registry::FLAGS
        .iter()
        .find(|f| f.section() == Some(section) && f.name() == name)
        .map(|f| (f.name(), Reader::Flag))
}

impl<'de> DeserializeSeed<'de> for Reader {
    type Value = Value;

    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<Value, D::Error> {
        match self {
            Self::Real => Quantity::deserialize(d).map(Value::Quantity),
            Self::Integer => i64::deserialize(d).map(Value::Integer),
            Self::Flag => bool::deserialize(d).map(Value::Flag),
            Self::Words(words) => d.deserialize_str(WordVisitor(words)),
        }
    }
}

struct WordVisitor(&'static [&'static str]);

impl Visitor<'_> for WordVisitor {
    type Value = Value;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "one of {}", self.0.join(", "))
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<Value, E> {
        self.0
            .iter()
            .find(|w| **w == v)
            .map(|w| Value::Word(w))
            .ok_or_else(|| E::unknown_variant(v, self.0))
    }
}

struct SectionVisitor<S>(PhantomData<S>);

impl<'de, S: SectionKind> Visitor<'de> for SectionVisitor<S> {
    type Value = Params<S>;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a table")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Params<S>, A::Error> {
        let mut out = Params::<S>::default();
        while let Some(key) = map.next_key::<String>()? {
            if let Some(text) = S::TEXT.iter().find(|t| **t == key) {
                out.text.insert(text, map.next_value::<String>()?);
            } else if let Some(raw) = S::RAW.iter().find(|t| **t == key) {
                out.raw.insert(raw, map.next_value::<toml::Value>()?);
            } else if let Some((name, _)) = S::EXTRA.iter().find(|(k, _)| *k == key) {
                out.extra.insert(name, map.next_value::<Quantity>()?);
            } else if let Some((name, r)) = reader(S::SECTION, &key) {
                out.values.insert(name, map.next_value_seed(r)?);
            } else {
                return Err(de::Error::custom(format!(
                    "unknown key `{key}` in [{}]",
                    S::SECTION.name()
                )));
            }
        }
        // A soil converted from Mohr-Coulomb data gets its constants after reading
        // (super::convert), which also refuses Mohr-Coulomb keys without `from`.
        let converted = out.text.contains_key("from") || !out.extra.is_empty();
        for p in registry::section(S::SECTION) {
            if matches!(p.absent, Absent::Required)
                && !out.values.contains_key(p.name())
                && !converted
            {
                return Err(de::Error::missing_field(p.name()));
            }
        }
        Ok(out)
    }
}

impl<'de, S: SectionKind> Deserialize<'de> for Params<S> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_map(SectionVisitor(PhantomData))
    }
}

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
    /// Keys holding free text (`name`, `source`).
    const TEXT: &'static [&'static str];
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
    const TEXT: &'static [&'static str] = &["name"];
}
impl SectionKind for SoilKeys {
    const SECTION: Section = Section::Soil;
    const TEXT: &'static [&'static str] = &["name", "source"];
}
impl SectionKind for GroundKeys {
    const SECTION: Section = Section::Ground;
    const TEXT: &'static [&'static str] = &[];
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

/// A parameter section as written: its text keys and its parameters by name (the key
/// without the section, `contact_length`).
#[derive(Clone, Debug, PartialEq)]
pub struct Params<S> {
    text: BTreeMap<&'static str, String>,
    values: BTreeMap<&'static str, Value>,
    kind: PhantomData<S>,
}

impl<S> Default for Params<S> {
    fn default() -> Self {
        Self {
            text: BTreeMap::new(),
            values: BTreeMap::new(),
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
}

impl<S: SectionKind> Serialize for Params<S> {
    fn serialize<Se: Serializer>(&self, s: Se) -> Result<Se::Ok, Se::Error> {
        let mut map = s.serialize_map(Some(self.text.len() + self.values.len()))?;
        for key in S::TEXT {
            if let Some(t) = self.text.get(key) {
                map.serialize_entry(key, t)?;
            }
        }
        for key in registry::keys(S::SECTION) {
            if let Some(v) = self.values.get(key) {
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
            } else if let Some((name, r)) = reader(S::SECTION, &key) {
                out.values.insert(name, map.next_value_seed(r)?);
            } else {
                return Err(de::Error::custom(format!(
                    "unknown key `{key}` in [{}]",
                    S::SECTION.name()
                )));
            }
        }
        for p in registry::section(S::SECTION) {
            if matches!(p.absent, Absent::Required) && !out.values.contains_key(p.name()) {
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

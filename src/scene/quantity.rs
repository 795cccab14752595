//! A quantity as written in a scene: a plain number (SI) or a string with a number and a
//! unit. Kept as written, so that a scene written back out says `"105 in"` again.

use std::fmt;

use serde::de::{self, Visitor};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::units::{self, Dimension, UnitError};

/// A quantity as the user wrote it.
#[derive(Clone, Debug, PartialEq)]
pub enum Quantity {
    /// A plain number, in SI units.
    Number(f64),
    /// A number with a unit, `"6.5 psi"` (or a word such as `"auto"` where one is allowed).
    Text(String),
}

impl Quantity {
    /// The value in SI for dimension `dim`.
    ///
    /// # Errors
    /// The text has no number, a unit of another dimension or an unknown unit.
    pub fn si(&self, dim: Dimension) -> Result<f64, UnitError> {
        match self {
            Self::Number(x) if x.is_finite() => Ok(*x),
            Self::Number(x) => Err(UnitError::NotFinite {
                text: x.to_string(),
            }),
            Self::Text(t) => units::parse_quantity(t, dim),
        }
    }

    /// Whether the quantity is the word `word` (e.g. `"auto"`), ignoring case and spaces.
    #[must_use]
    pub fn is_word(&self, word: &str) -> bool {
        matches!(self, Self::Text(t) if t.trim().eq_ignore_ascii_case(word))
    }

    /// A quantity with a unit: `Quantity::with_unit(5.0, "m/s")` is `"5 m/s"`.
    #[must_use]
    pub fn with_unit(value: f64, unit: &str) -> Self {
        Self::Text(format!("{} {unit}", units::tidy_number(value)))
    }
}

impl From<f64> for Quantity {
    fn from(x: f64) -> Self {
        Self::Number(x)
    }
}

impl From<&str> for Quantity {
    fn from(s: &str) -> Self {
        Self::Text(s.to_owned())
    }
}

impl fmt::Display for Quantity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Number(x) => write!(f, "{x}"),
            Self::Text(t) => f.write_str(t),
        }
    }
}

impl Serialize for Quantity {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Self::Number(x) => s.serialize_f64(*x),
            Self::Text(t) => s.serialize_str(t),
        }
    }
}

struct QuantityVisitor;

impl Visitor<'_> for QuantityVisitor {
    type Value = Quantity;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a number (SI) or a string with a number and a unit, such as \"105 in\"")
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Quantity, E> {
        Ok(Quantity::Number(v))
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Quantity, E> {
        Ok(Quantity::Number(v as f64))
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Quantity, E> {
        Ok(Quantity::Number(v as f64))
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<Quantity, E> {
        Ok(Quantity::Text(v.to_owned()))
    }
}

impl<'de> Deserialize<'de> for Quantity {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(QuantityVisitor)
    }
}

//! The scene section `[uncertainty]`: a distribution per registry key, in the key's own
//! units, and an optional `[uncertainty.correlation]` table; compiled into a
//! [`crate::uncertainty::Uncertainty`] about the scene's point values, with every error
//! placed at its file, line, column and key (`uncertainty.soil.a`).
//!
//! ```toml
//! [uncertainty]
//! "soil.a" = { normal = "0.3 psi", basis = "scatter of the shear tests" }
//! "vehicle.cg_height" = { uniform = ["0.8 m", "1.1 m"] }
//! "vehicle.yaw_inertia" = { relative = 0.2 }
//! "vehicle.sprocket_power" = { triangular = ["120 kW", "145 kW", "160 kW"] }
//! "vehicle.rolling_resistance" = { lognormal = 0.25 }
//!
//! [uncertainty.correlation]
//! "soil.a, soil.m" = 0.9
//! ```

use toml::{Table, Value as Toml};

use super::error::{ErrorKind, SceneError, nearest};
use super::quantity::Quantity;
use super::source::Origin;
use crate::model::Parameters;
use crate::model::registry::{self, Param};
use crate::uncertainty::{Correlation, Distribution, Entry, Uncertainty, UncertaintyError};
use crate::units::Dimension;

/// The distribution kinds, as written.
pub const KINDS: [&str; 5] = ["normal", "uniform", "relative", "triangular", "lognormal"];
/// The name of the correlation table inside `[uncertainty]`.
pub const CORRELATION: &str = "correlation";

/// Reads a quantity of `dim` from a TOML value (a plain number is SI).
fn quantity(v: &Toml, dim: Dimension) -> Result<f64, String> {
    let q = match v {
        Toml::Float(x) => Quantity::Number(*x),
        Toml::Integer(i) => Quantity::Number(*i as f64),
        Toml::String(s) => Quantity::Text(s.clone()),
        other => return Err(format!("expected a quantity, found a {}", other.type_str())),
    };
    q.si(dim).map_err(|e| e.to_string())
}

fn number(v: &Toml) -> Result<f64, String> {
    match v {
        Toml::Float(x) => Ok(*x),
        Toml::Integer(i) => Ok(*i as f64),
        other => Err(format!("expected a number, found a {}", other.type_str())),
    }
}

/// One entry's distribution; errors name the sub-field (`normal`, `uniform.1`).
fn distribution(p: &Param, t: &Table) -> Result<Distribution, (String, ErrorKind, String)> {
    let kinds: Vec<&String> = t.keys().filter(|k| k.as_str() != "basis").collect();
    let [kind] = kinds.as_slice() else {
        return Err((
            String::new(),
            ErrorKind::Type,
            format!(
                "expected exactly one of {} (and optionally basis = \"...\")",
                KINDS.join(", ")
            ),
        ));
    };
    let kind = kind.as_str();
    let v = &t[kind];
    let dim = p.dimension;
    let at = |sub: String, e: String| (sub, ErrorKind::Unit, e);
    let list = |n: usize| -> Result<Vec<f64>, (String, ErrorKind, String)> {
        let Toml::Array(items) = v else {
            return Err((
                kind.to_owned(),
                ErrorKind::Type,
                format!("expected a list of {n} quantities"),
            ));
        };
        if items.len() != n {
            return Err((
                kind.to_owned(),
                ErrorKind::Type,
                format!("expected {n} quantities, found {}", items.len()),
            ));
        }
        items
            .iter()
            .enumerate()
            .map(|(i, x)| quantity(x, dim).map_err(|e| at(format!("{kind}.{i}"), e)))
            .collect()
    };
    let pure = |v: &Toml| number(v).map_err(|e| (kind.to_owned(), ErrorKind::Type, e));
    Ok(match kind {
        "normal" => Distribution::Normal {
            std: quantity(v, dim).map_err(|e| at(kind.to_owned(), e))?,
        },
        "relative" => Distribution::Relative { fraction: pure(v)? },
        "lognormal" => Distribution::Lognormal { sigma: pure(v)? },
        "uniform" => {
            let b = list(2)?;
            Distribution::Uniform {
                low: b[0],
                high: b[1],
            }
        }
        "triangular" => {
            let b = list(3)?;
            Distribution::Triangular {
                low: b[0],
                mode: b[1],
                high: b[2],
            }
        }
        other => {
            let hint = nearest(other, &KINDS)
                .map_or_else(String::new, |s| format!("; did you mean `{s}`?"));
            return Err((
                other.to_owned(),
                ErrorKind::UnknownKey,
                format!(
                    "unknown distribution `{other}`: expected one of {}{hint}",
                    KINDS.join(", ")
                ),
            ));
        }
    })
}

/// The numeric parameter `key`, or the located error for a key that is none.
fn parameter(origin: &Origin, field: &str, key: &str) -> Result<&'static Param, SceneError> {
    if let Some(p) = registry::param(key) {
        return Ok(p);
    }
    let keys: Vec<&str> = registry::PARAMS.iter().map(|p| p.key).collect();
    let why = if registry::key(key).is_some() {
        format!("`{key}` is not numeric; only numeric parameters can be uncertain")
    } else {
        let hint = nearest(key, &keys).map_or_else(
            || "; keys are the dotted keys of --set, e.g. \"soil.a\"".to_owned(),
            |s| format!("; did you mean `{s}`?"),
        );
        format!("`{key}` is not a numeric parameter{hint}")
    };
    let mut e = origin.error(field, ErrorKind::UnknownKey, why);
    if let Some(p) = origin.key_place(field) {
        e.place = Some(p);
    }
    Err(e)
}

/// Compiles `[uncertainty]` (absent: nothing uncertain) about the point values `base`.
///
/// # Errors
/// An unknown or non-numeric key, an entry that is not one distribution, a quantity of the
/// wrong dimension, a negative width, bounds the wrong way round or excluding the value,
/// a correlation that is out of (-1, 1), names an undeclared key, or makes the matrix
/// invalid; each placed at `uncertainty.KEY`.
pub fn compile(
    section: Option<&Table>,
    origin: &Origin,
    base: &Parameters,
) -> Result<Uncertainty, SceneError> {
    let Some(section) = section else {
        return Ok(Uncertainty::none());
    };
    let mut entries = Vec::new();
    let mut correlations = Vec::new();
    let mut pair_fields = Vec::new();
    for (key, value) in section {
        let field = format!("uncertainty.{key}");
        if key == CORRELATION {
            let Toml::Table(pairs) = value else {
                return Err(origin.error(
                    &field,
                    ErrorKind::Type,
                    "expected a table of \"key_a, key_b\" = coefficient",
                ));
            };
            for (pair, rho) in pairs {
                let pf = format!("{field}.{pair}");
                let names: Vec<&str> = pair.split([',', ' ']).filter(|s| !s.is_empty()).collect();
                let [a, b] = names.as_slice() else {
                    return Err(origin.error(
                        &pf,
                        ErrorKind::Type,
                        format!("`{pair}`: expected two keys, \"key_a, key_b\""),
                    ));
                };
                let (a, b) = (parameter(origin, &pf, a)?, parameter(origin, &pf, b)?);
                let rho = number(rho).map_err(|e| origin.error(&pf, ErrorKind::Type, e))?;
                correlations.push(Correlation {
                    a: a.key,
                    b: b.key,
                    rho,
                });
                pair_fields.push(pf);
            }
            continue;
        }
        let p = parameter(origin, &field, key)?;
        let Toml::Table(t) = value else {
            return Err(origin.error(
                &field,
                ErrorKind::Type,
                format!(
                    "expected a table such as {{ normal = ... }}, one of {}",
                    KINDS.join(", ")
                ),
            ));
        };
        if let Some(b) = t.get("basis")
            && !b.is_str()
        {
            return Err(origin.error(
                &format!("{field}.basis"),
                ErrorKind::Type,
                "expected a string",
            ));
        }
        let d = distribution(p, t).map_err(|(sub, kind, msg)| {
            let f = if sub.is_empty() {
                field.clone()
            } else {
                format!("{field}.{sub}")
            };
            origin.error(&f, kind, msg)
        })?;
        entries.push(Entry {
            key: p.key,
            distribution: d,
        });
    }
    Uncertainty::new(entries, correlations.clone(), base).map_err(|e| {
        let field = match &e {
            UncertaintyError::UnknownKey(k) => format!("uncertainty.{k}"),
            UncertaintyError::Duplicate(k) | UncertaintyError::Misfit { key: k, .. } => {
                format!("uncertainty.{k}")
            }
            UncertaintyError::Correlation { pair, .. } => correlations
                .iter()
                .zip(&pair_fields)
                .find(|(c, _)| c.a == pair.0 && c.b == pair.1)
                .map_or_else(|| "uncertainty.correlation".to_owned(), |(_, f)| f.clone()),
        };
        let kind = match e {
            UncertaintyError::UnknownKey(_) => ErrorKind::UnknownKey,
            _ => ErrorKind::Value,
        };
        origin.error(&field, kind, e.to_string())
    })
}

/// The basis written beside each entry (`basis = "..."`), by key, for output.
#[must_use]
pub fn bases(section: Option<&Table>) -> Vec<(String, String)> {
    section
        .into_iter()
        .flatten()
        .filter_map(|(k, v)| {
            let b = v.as_table()?.get("basis")?.as_str()?;
            Some((k.clone(), b.to_owned()))
        })
        .collect()
}

//! One editable physical parameter: a drag value shown in the user's units (SI or US) that
//! also takes typed text with or without a unit ("6.5 psi", "105 in"; a plain number is in
//! the unit shown). Text that is not a finite quantity of the right dimension is refused
//! with the reason (a warning naming the field); the value is then left as it was.

use std::cell::RefCell;

use crate::units::{Dimension, System, UnitError, parse_quantity};

/// The units a parameter is shown in: one for SI, one for US customary, each accepted by
/// [`Dimension::factor`] for the parameter's dimension (e.g. kPa / psi for the soil's `A`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Units {
    /// Display unit in SI.
    pub si: &'static str,
    /// Display unit in US customary units.
    pub us: &'static str,
}

impl Units {
    /// The system's default display units of `dim` ([`System::unit`]).
    #[must_use]
    pub fn of(dim: Dimension) -> Self {
        Self {
            si: System::Si.unit(dim),
            us: System::Us.unit(dim),
        }
    }

    /// The unit shown in `system`.
    #[must_use]
    pub fn unit(self, system: System) -> &'static str {
        match system {
            System::Si => self.si,
            System::Us => self.us,
        }
    }
}

/// An editable parameter: what it is called, what it means, where it is stored.
#[derive(Clone, Copy, Debug)]
pub struct Param {
    /// Short label ("A", "contact length L").
    pub label: &'static str,
    /// Dotted name used in warnings and scene files (`soil.a`).
    pub field: &'static str,
    /// Meaning and the report's equation, shown as the tooltip.
    pub tip: &'static str,
    /// Physical dimension.
    pub dim: Dimension,
    /// Display units.
    pub units: Units,
}

/// Size in SI of one display unit of `p` in `system` (1 if the unit were unknown).
fn factor(p: &Param, system: System) -> f64 {
    p.dim.factor(p.units.unit(system)).unwrap_or(1.0)
}

/// `v` with six significant digits, trailing zeros removed ("6.5", "0.0130537", "73290").
#[must_use]
pub fn significant(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return if v == 0.0 { "0".into() } else { "-".into() };
    }
    #[allow(clippy::cast_possible_truncation)]
    let magnitude = v.abs().log10().floor() as i32;
    let decimals = usize::try_from((5 - magnitude).clamp(0, 12)).unwrap_or(0);
    let s = format!("{v:.decimals$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_owned()
    } else {
        s
    }
}

/// Reads typed text for `p`: a plain number in the unit shown, or a number with any unit
/// of the parameter's dimension. Returns the value in the display unit.
///
/// # Errors
/// The reason in words: not a number, not finite, a unit of another dimension, an unknown
/// unit.
pub fn parse_display(text: &str, p: &Param, system: System) -> Result<f64, String> {
    let t = text.trim();
    let accepted = p
        .dim
        .accepted()
        .into_iter()
        .filter(|u| !u.is_empty())
        .collect::<Vec<_>>()
        .join(", ");
    let shown = match p.units.unit(system) {
        "" => "a plain number".to_owned(),
        u => format!("a number in {u}"),
    };
    let si = match t.parse::<f64>() {
        Ok(v) if v.is_finite() => return Ok(v),
        Ok(_) => return Err(format!("`{t}` is not a finite number")),
        Err(_) => parse_quantity(t, p.dim).map_err(|e| match e {
            UnitError::Syntax { .. } => {
                format!("`{t}` is not a number; type {shown}, or a number with a unit ({accepted})")
            }
            UnitError::NotFinite { .. } => format!("`{t}` is not a finite number"),
            UnitError::WrongDimension {
                unit,
                found,
                expected,
                ..
            } => format!("`{unit}` is a unit of {found}, not of {expected}; accepted: {accepted}"),
            UnitError::UnknownUnit { unit, expected, .. } => {
                format!("unknown unit `{unit}` for a {expected}; accepted: {accepted}")
            }
        })?,
    };
    Ok(si / factor(p, system))
}

/// One grid row (label, drag value) for the SI value `si` of `p`, shown in `system`.
/// Returns the new SI value when the user changed what is shown; a typed text that cannot
/// be read adds "refused: field: reason" to `refusals` and changes nothing.
pub fn param_row(
    ui: &mut egui::Ui,
    p: &Param,
    si: f64,
    system: System,
    refusals: &mut Vec<String>,
) -> Option<f64> {
    let f = factor(p, system);
    let old = si / f;
    let mut shown = old;
    let error = RefCell::new(None::<String>);
    let label = ui.label(p.label).on_hover_text(p.tip);
    let unit = p.units.unit(system);
    let speed = if old == 0.0 { 0.01 } else { old.abs() * 0.005 };
    let response = ui
        .add(
            egui::DragValue::new(&mut shown)
                .speed(speed)
                .suffix(if unit.is_empty() {
                    String::new()
                } else {
                    format!(" {unit}")
                })
                .update_while_editing(false)
                .custom_formatter(|v, _| significant(v))
                .custom_parser(|t| match parse_display(t, p, system) {
                    Ok(v) => Some(v),
                    Err(e) => {
                        *error.borrow_mut() = Some(e);
                        None
                    }
                }),
        )
        .labelled_by(label.id)
        .on_hover_text(format!(
            "{}\n\ndrag, or click and type a value (a unit may be given: {})",
            p.tip,
            p.dim.accepted().join(", ")
        ));
    ui.end_row();
    if let Some(e) = error.into_inner() {
        refusals.push(format!("refused: {}: {e}", p.field));
        return None;
    }
    (response.changed() && significant(shown) != significant(old)).then_some(shown * f)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    const A: Param = Param {
        label: "A",
        field: "soil.a",
        tip: "",
        dim: Dimension::Pressure,
        units: Units {
            si: "kPa",
            us: "psi",
        },
    };

    #[test]
    fn typed_text_is_read_in_the_unit_shown_or_the_unit_given() {
        assert_eq!(parse_display("6.5", &A, System::Us), Ok(6.5));
        let v = parse_display("6.5 psi", &A, System::Si).unwrap_or(f64::NAN);
        assert!((v - 44.815_922).abs() < 1e-5, "{v}");
        assert!(parse_display("NaN", &A, System::Si).is_err());
        assert!(parse_display("inf", &A, System::Si).is_err());
        let e = parse_display("5 ft", &A, System::Si).unwrap_err();
        assert!(e.contains("length") && e.contains("psi"), "{e}");
        let e = parse_display("abc", &A, System::Us).unwrap_err();
        assert!(e.contains("a number in psi"), "{e}");
        let e = parse_display("5 furlongs", &A, System::Us).unwrap_err();
        assert!(e.contains("unknown unit `furlongs`"), "{e}");
    }

    #[test]
    fn significant_digits_are_tidy() {
        assert_eq!(significant(6.5), "6.5");
        assert_eq!(significant(73_290.0), "73290");
        assert_eq!(significant(0.013_053_7), "0.0130537");
        assert_eq!(significant(0.0), "0");
        assert_eq!(significant(-2.5), "-2.5");
        assert_eq!(significant(f64::NAN), "-");
    }
}

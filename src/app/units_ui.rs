//! Numbers shown in the user's system of units (SI or US, [`ViewState::units`]): every
//! panel formats through [`show`] and converts slider values through [`to_display`] and
//! [`from_display`], so that the switch changes every number at once. The simulation stays
//! in SI.
//!
//! [`ViewState::units`]: super::sandbox::ViewState::units

use crate::units::{Dimension, System};

/// `si` (an SI value of dimension `dim`) as "value unit" in `system`, with `digits`
/// decimals; a non-finite value shows as "-".
#[must_use]
pub fn show(system: System, si: f64, dim: Dimension, digits: usize) -> String {
    let v = system.value(si, dim);
    if !v.is_finite() {
        return "-".to_owned();
    }
    let unit = system.unit(dim);
    if unit.is_empty() {
        format!("{v:.digits$}")
    } else {
        format!("{v:.digits$} {unit}")
    }
}

/// `si` in the display unit of `dim` (for sliders and drag values).
#[must_use]
pub fn to_display(system: System, si: f64, dim: Dimension) -> f64 {
    system.value(si, dim)
}

/// A display value back in SI.
#[must_use]
pub fn from_display(system: System, shown: f64, dim: Dimension) -> f64 {
    shown * dim.factor(system.unit(dim)).unwrap_or(1.0)
}

/// The display unit of `dim` with a leading space (for slider suffixes), or "".
#[must_use]
pub fn suffix(system: System, dim: Dimension) -> String {
    let u = system.unit(dim);
    if u.is_empty() {
        String::new()
    } else {
        format!(" {u}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn display_round_trips_and_names_the_unit() {
        for sys in [System::Si, System::Us] {
            for dim in [
                Dimension::Speed,
                Dimension::Length,
                Dimension::Pressure,
                Dimension::Power,
                Dimension::Force,
            ] {
                let si = 1234.5;
                let back = from_display(sys, to_display(sys, si, dim), dim);
                assert!((back - si).abs() < 1e-9 * si, "{sys:?} {dim:?}");
            }
        }
        assert_eq!(show(System::Us, 0.3048, Dimension::Speed, 2), "1.00 ft/s");
        assert_eq!(show(System::Si, 1500.0, Dimension::Power, 1), "1.5 kW");
        assert_eq!(show(System::Si, f64::NAN, Dimension::Power, 1), "-");
    }
}

//! The report's calibration steps, as plain functions on numbers (no I/O; SI units):
//!
//! - [`soil`]: the six soil constants `A, M, N, C_d, Lambda, G` of Eqs. A1–A4 from
//!   direct-shear tests (report paragraphs 5–8 and Appendix B), each with its residual and,
//!   where the data define one, a standard uncertainty from the fit's Jacobian;
//! - [`fourier`]: the filtering of measured track-speed histories by a least-squares
//!   Fourier fit of their integral (report paragraph 11, Eq. 1).
//!
//! The building blocks: [`lsq`] (Levenberg–Marquardt with dual-number Jacobians),
//! [`envelope`] (A1), [`rate`] (`C_d`, and `Lambda` from A2 over rates), [`curves`]
//! (Kondner's A3 per curve, `G`, and `Lambda` from A4), [`profile`] (the one-parameter
//! profile that says when the data do not determine `Lambda`), [`linear`] (Householder
//! least squares for the Fourier fit).

pub mod curves;
pub mod envelope;
pub mod fourier;
pub mod linear;
pub mod lsq;
pub mod profile;
pub mod rate;
pub mod soil;

/// Why a calibration could not be done.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum CalibrateError {
    /// A value is out of range (negative, not finite) or inconsistent.
    #[error("{0}")]
    Data(String),
    /// The data do not determine a constant (too few normal stresses, no fast tests, ...).
    #[error("{0}")]
    NotIdentified(String),
}

/// A fitted constant with its fit quality.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Estimate {
    /// The value, SI.
    pub value: f64,
    /// Standard uncertainty, SI, where the fit defines one.
    pub std: Option<f64>,
    /// Root-mean-square residual of the data it was fitted to, SI (stress, Pa; for `G`,
    /// the scatter of the initial slopes, Pa/m).
    pub rms: f64,
    /// How it was obtained.
    pub method: &'static str,
}

//! Units at the edges: the report's psi, inches, feet, pounds and horsepower in SI.

/// One inch, m.
pub const IN: f64 = 0.0254;
/// One foot, m.
pub const FT: f64 = 0.3048;
/// One pound-force, N.
pub const LBF: f64 = 4.448_221_615_260_5;
/// One pound per square inch, Pa.
pub const PSI: f64 = LBF / (IN * IN);
/// One mechanical horsepower (550 ft lbf/s), W.
pub const HP: f64 = 550.0 * FT * LBF;
/// One foot per second, m/s.
pub const FT_PER_S: f64 = FT;
/// One mile per hour, m/s.
pub const MPH: f64 = 1609.344 / 3600.0;
/// One kilometre per hour, m/s.
pub const KM_PER_H: f64 = 1000.0 / 3600.0;
/// One degree, rad.
pub const DEG: f64 = std::f64::consts::PI / 180.0;

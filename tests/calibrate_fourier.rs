//! The Fourier filter (report paragraph 11, Eq. 1) as a library: coefficients recovered
//! from a series synthesised from the report's test-140 table, with noise added and
//! removed; crossings of the two tracks; bad CSV input placed by file, line and column.
//!
//! Eq. 1 and its integral are written out here, independently of the crate's
//! `FourierSeries`.

use std::path::{Path, PathBuf};

use tracksteer::calibrate::fourier::{crossings, filter, filtered_crossings, fit_distance};
use tracksteer::scene::table::{read_fourier, read_samples};
use tracksteer::units::FT;

const T: f64 = 60.0;

/// (`A_1..A_n`, `B_1..B_n`) of one track of test 140, ft/s and ft.
fn table(outer: bool) -> (Vec<f64>, Vec<f64>) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/fourier/test140.csv");
    let t = read_fourier(&path).expect("test 140 table");
    if outer {
        (t.outer_a, t.outer_b)
    } else {
        (t.inner_a, t.inner_b)
    }
}

/// Eq. 1, ft/s.
fn eq1(a: &[f64], b: &[f64], t: f64) -> f64 {
    let mut v = a[0];
    for i in 2..=a.len() {
        let w = std::f64::consts::TAU * (i - 1) as f64 / T;
        v += w * (b[i - 1] * (w * t).cos() - a[i - 1] * (w * t).sin());
    }
    v
}

/// The fitted integral: `A_1` t + Σ `A_i` cos + `B_i` sin (its own constant), ft.
fn distance(a: &[f64], b: &[f64], t: f64) -> f64 {
    let mut x = a[0] * t;
    for i in 2..=a.len() {
        let w = std::f64::consts::TAU * (i - 1) as f64 / T;
        x += a[i - 1] * (w * t).cos() + b[i - 1] * (w * t).sin();
    }
    x
}

fn times(rate: f64) -> Vec<f64> {
    let n = (T * rate).round() as usize;
    (0..=n).map(|k| k as f64 / rate).collect()
}

/// `SplitMix64` + Box–Muller.
struct Gauss(u64);
impl Gauss {
    fn normal(&mut self) -> f64 {
        let mut u = [0.0; 2];
        for x in &mut u {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^= z >> 31;
            *x = ((z >> 11) as f64 / (1u64 << 53) as f64).max(1e-300);
        }
        (-2.0 * u[0].ln()).sqrt() * (std::f64::consts::TAU * u[1]).cos()
    }
}

#[test]
fn exact_distance_gives_back_the_table() {
    for outer in [true, false] {
        let (a, b) = table(outer);
        let ts = times(10.0);
        let x: Vec<f64> = ts.iter().map(|&t| distance(&a, &b, t) * FT).collect();
        let fit = fit_distance(&ts, &x, a.len(), T).expect("fits");
        assert!((fit.series.mean / FT - a[0]).abs() < 1e-9);
        for i in 1..a.len() {
            assert!((fit.series.a[i - 1] / FT - a[i]).abs() < 1e-9, "A{}", i + 1);
            assert!((fit.series.b[i - 1] / FT - b[i]).abs() < 1e-9, "B{}", i + 1);
        }
        assert!(fit.rms_distance < 1e-9);
    }
}

/// Relative error of the trapezoid rule on a sampled sinusoid of phase step `x = w dt`:
/// `1 - (x/2) cot(x/2)`.
fn trapezoid(x: f64) -> f64 {
    1.0 - (x / 2.0) / (x / 2.0).tan()
}

#[test]
fn speed_samples_give_back_the_table_to_the_trapezoid_error() {
    let (a, b) = table(true);
    let dt = 0.05;
    let ts = times(1.0 / dt);
    let v: Vec<f64> = ts.iter().map(|&t| eq1(&a, &b, t) * FT).collect();
    let fit = filter(&ts, &v, 21, Some(T)).expect("fits");
    assert!(
        (fit.series.mean / FT - a[0]).abs() < 1e-6,
        "{}",
        fit.series.mean / FT
    );
    for i in 1..a.len() {
        let w = std::f64::consts::TAU * i as f64 / T;
        let amp = a[i].hypot(b[i]);
        let tol = 1.5 * trapezoid(w * dt) * amp + 1e-6;
        assert!((fit.series.a[i - 1] / FT - a[i]).abs() < tol, "A{}", i + 1);
        assert!((fit.series.b[i - 1] / FT - b[i]).abs() < tol, "B{}", i + 1);
    }
    // Default period: the span of the samples (here T).
    let fit2 = filter(&ts, &v, 21, None).expect("fits");
    assert_eq!(fit2.series.period, T);
}

#[test]
fn noise_is_added_and_filtered_out() {
    let (ao, bo) = table(true);
    let (ai, bi) = table(false);
    let dt = 0.05;
    let sigma = 0.5; // ft/s of instrument noise
    let ts = times(1.0 / dt);
    let mut g = Gauss(140);
    let clean_o: Vec<f64> = ts.iter().map(|&t| eq1(&ao, &bo, t)).collect();
    let clean_i: Vec<f64> = ts.iter().map(|&t| eq1(&ai, &bi, t)).collect();
    let noisy_o: Vec<f64> = clean_o
        .iter()
        .map(|v| (v + sigma * g.normal()) * FT)
        .collect();
    let noisy_i: Vec<f64> = clean_i
        .iter()
        .map(|v| (v + sigma * g.normal()) * FT)
        .collect();
    let fo = filter(&ts, &noisy_o, 21, Some(T)).expect("fits");
    let fi = filter(&ts, &noisy_i, 21, Some(T)).expect("fits");
    // Coefficient errors: a_k error ~ (2/(T w)) Σ eps_j sin(w t_j) dt, variance
    // 2 sigma^2 dt / (T w^2); allow 5 standard deviations plus the trapezoid error.
    for i in 1..ao.len() {
        let w = std::f64::consts::TAU * i as f64 / T;
        let sd = (2.0 * sigma * sigma * dt / (T * w * w)).sqrt();
        let tol = 5.0 * sd + 1.5 * trapezoid(w * dt) * ao[i].hypot(bo[i]);
        assert!((fo.series.a[i - 1] / FT - ao[i]).abs() < tol, "A{}", i + 1);
        assert!((fo.series.b[i - 1] / FT - bo[i]).abs() < tol, "B{}", i + 1);
    }
    // The filtered speed's error has variance (2n - 1) sigma^2 dt / T over the record.
    let expect = sigma * ((2.0 * 21.0 - 1.0) * dt / T).sqrt();
    let rms = (ts
        .iter()
        .zip(&clean_o)
        .map(|(&t, c)| (fo.speed(t) / FT - c).powi(2))
        .sum::<f64>()
        / ts.len() as f64)
        .sqrt();
    assert!(
        rms < 1.5 * expect && rms > 0.5 * expect,
        "{rms} vs {expect}"
    );
    // The reported misfit of measured and filtered speed is the noise.
    assert!(
        (fo.rms_speed / FT / sigma - 1.0).abs() < 0.1,
        "{}",
        fo.rms_speed / FT
    );
    // The noisy records cross often; the filtered ones as often as the clean series.
    let measured: Vec<(f64, f64, f64)> = ts
        .iter()
        .zip(noisy_o.iter().zip(&noisy_i))
        .map(|(&t, (o, i))| (t, *o, *i))
        .collect();
    let clean: Vec<(f64, f64, f64)> = (0..=6000)
        .map(|k| {
            let t = T * f64::from(k) / 6000.0;
            (t, eq1(&ao, &bo, t), eq1(&ai, &bi, t))
        })
        .collect();
    let n_clean = crossings(&clean).len();
    assert!(crossings(&measured).len() > 20 + n_clean);
    let filtered = filtered_crossings(&fo, &fi, 0.0, T, 6001);
    assert_eq!(filtered.len(), n_clean, "{filtered:?}");
}

#[test]
fn too_many_terms_for_the_samples_is_refused() {
    let ts: Vec<f64> = (0..30).map(f64::from).collect();
    let v = vec![1.0; 30];
    let e = filter(&ts, &v, 21, None).expect_err("30 samples, 42 unknowns");
    assert!(e.to_string().contains("42 unknowns"), "{e}");
    let e = filter(&ts, &v, 0, None).expect_err("no terms");
    assert!(e.to_string().contains("at least one term"), "{e}");
}

fn temp_csv(name: &str, text: &str) -> PathBuf {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("fourier-csvs");
    std::fs::create_dir_all(&dir).expect("temp dir");
    let p = dir.join(name);
    std::fs::write(&p, text).expect("write");
    p
}

#[test]
fn bad_speed_csvs_are_placed_by_line_and_column() {
    let cases = [
        (
            "missing.csv",
            "time (s),left (ft/s)\n0,1\n1,2\n",
            ":1:",
            "no column `right`",
        ),
        (
            "order.csv",
            "time (s),left (ft/s),right (ft/s)\n0,1,1\n2,1,1\n1,1,1\n",
            ":4:",
            "column `time`: times must increase",
        ),
        (
            "nan.csv",
            "time (s),left (ft/s),right (ft/s)\n0,1,1\n1,NaN,1\n",
            ":3:",
            "column `left`: `NaN` is not a finite number",
        ),
        (
            "empty.csv",
            "time (s),left (ft/s),right (ft/s)\n0,1,1\n1,,1\n",
            ":3:",
            "column `left`: missing value",
        ),
        (
            "unit.csv",
            "time (s),left (psi),right (ft/s)\n0,1,1\n",
            ":1:",
            "column `left`",
        ),
    ];
    for (name, text, line, msg) in cases {
        let p = temp_csv(name, text);
        let e = read_samples(&p, None).expect_err(name).to_string();
        assert!(
            e.contains(&format!("{name}{line}")) && e.contains(msg),
            "{name}: {e}"
        );
    }
}

//! `fit-soil` as a library: direct-shear tests synthesised from known constants (Table 2,
//! series 139-144 and 131-134) with seeded noise, fitted, and the constants recovered
//! within stated tolerances; degenerate inputs give clear errors.
//!
//! The synthesis writes the report's equations out here (A1, A2, A3 with the box's own G),
//! independently of the fitting code.

use tracksteer::calibrate::CalibrateError;
use tracksteer::calibrate::soil::{FitOptions, Rate, ShearTest, fit_soil};
use tracksteer::units::{IN, PSI};

/// `SplitMix64` and Box–Muller: a seeded standard normal stream.
struct Gauss(u64);
impl Gauss {
    fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        let u = (z >> 11) as f64 / (1u64 << 53) as f64;
        u.max(1e-300)
    }
    fn normal(&mut self) -> f64 {
        let (u, v) = (self.uniform(), self.uniform());
        (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
    }
}

/// Report units: psi, 1/psi, psi, s/in, psi/in.
#[derive(Clone, Copy)]
struct Truth {
    a: f64,
    m: f64,
    n: f64,
    c_d: f64,
    lambda: f64,
    g: f64,
}

const S139: Truth = Truth {
    a: 6.5,
    m: 4.94,
    n: 0.09,
    c_d: 1.75,
    lambda: 10.0,
    g: 270.0,
};
const S131: Truth = Truth {
    a: 5.4,
    m: 3.65,
    n: 0.23,
    c_d: 2.14,
    lambda: 10.0,
    g: 125.0,
};

/// The report's four normal stresses, psi (paragraph 6).
const SIGMAS: [f64; 4] = [0.54, 2.29, 4.11, 7.67];

/// A2 in psi with velocity in in/s (A1 at v = 0).
fn tau_m(t: &Truth, sigma: f64, v: f64) -> f64 {
    t.a + t.c_d * (1.0 - (-t.lambda * v).exp()) - t.m * (-t.n * sigma).exp()
}

struct Plan {
    replicates: usize,
    noise_psi: f64,
    /// Fast deformation velocities, in/s, cycled over the fast tests.
    fast_v: Vec<f64>,
    curve_points: usize,
    seed: u64,
}

fn synth(t: &Truth, p: &Plan) -> Vec<ShearTest> {
    let mut rng = Gauss(p.seed);
    let mut out = Vec::new();
    let mut k = 0;
    for rate in [Rate::Slow, Rate::Fast] {
        for &s in &SIGMAS {
            for _ in 0..p.replicates {
                let v = match rate {
                    Rate::Slow => 0.0,
                    Rate::Fast => p.fast_v[k % p.fast_v.len()],
                };
                if rate == Rate::Fast {
                    k += 1;
                }
                let tm = tau_m(t, s, v);
                // Curve to 0.6 in (15 % strain), A3 with the measured G.
                let curve: Vec<(f64, f64)> = (1..=p.curve_points)
                    .map(|j| {
                        let d = 0.6 * j as f64 / p.curve_points as f64;
                        let tau = t.g * tm * d / (tm + t.g * d) + p.noise_psi * rng.normal();
                        (d * IN, tau.max(0.0) * PSI)
                    })
                    .collect();
                out.push(ShearTest {
                    label: format!("synthetic:{}", out.len() + 1),
                    sigma: s * PSI,
                    tau: (tm + p.noise_psi * rng.normal()) * PSI,
                    rate,
                    velocity: (rate == Rate::Fast).then_some(v * IN),
                    initial_slope: None,
                    curve,
                });
            }
        }
    }
    out
}

fn plan(noise: f64, seed: u64) -> Plan {
    Plan {
        replicates: 3,
        noise_psi: noise,
        fast_v: vec![0.75],
        curve_points: 30,
        seed,
    }
}

#[test]
fn exact_tests_give_back_table_2() {
    for truth in [S139, S131] {
        let tests = synth(&truth, &plan(0.0, 1));
        let fit = fit_soil(&tests, &FitOptions::default()).expect("fits");
        let s = fit.soil();
        let rel = |got: f64, want: f64| ((got - want) / want).abs();
        assert!(rel(s.a / PSI, truth.a) < 1e-6, "A {}", s.a / PSI);
        assert!(rel(s.m / PSI, truth.m) < 1e-6, "M {}", s.m / PSI);
        assert!(rel(s.n * PSI, truth.n) < 1e-6, "N {}", s.n * PSI);
        // At 0.75 in/s the dynamic cohesion has reached 1 - exp(-7.5) of C_d; the envelope
        // difference is that, as the report's procedure measures it.
        let cd_seen = truth.c_d * (1.0 - (-truth.lambda * 0.75f64).exp());
        assert!(rel(s.c_d / PSI, cd_seen) < 1e-6, "C_d {}", s.c_d / PSI);
        assert!(rel(s.g * IN / PSI, truth.g) < 1e-6, "G {}", s.g * IN / PSI);
        // One rate: the fast curves sit on the rate plateau, Lambda is only bounded below.
        assert!(!fit.lambda.identified, "{:?}", fit.lambda);
        assert!(!fit.several_rates);
    }
}

#[test]
fn noisy_tests_recover_the_constants_within_their_uncertainty() {
    // 0.05 psi of scatter on each strength and curve point (about 1 % of the strengths).
    let truth = S139;
    let tests = synth(&truth, &plan(0.05, 7));
    let fit = fit_soil(&tests, &FitOptions::default()).expect("fits");
    let se = fit.slow.std_errors().expect("uncertainties");
    let s = fit.soil();
    // Within 4 standard uncertainties (a 1-in-16000 miss per constant if calibrated)...
    for (name, got, want, sd) in [
        ("A", s.a, truth.a * PSI, se[0]),
        ("M", s.m, truth.m * PSI, se[1]),
        ("N", s.n, truth.n / PSI, se[2]),
    ] {
        assert!(
            (got - want).abs() < 4.0 * sd,
            "{name}: {got} vs {want} +- {sd}"
        );
    }
    // ...and the uncertainties are the size a 12-test envelope with 0.05 psi scatter gives:
    // A within a few tenths of a psi, N within about a third.
    assert!(se[0] / PSI < 0.6 && se[2] * PSI < 0.04, "{se:?}");
    let cd_sd = fit.c_d.std.expect("C_d uncertainty");
    assert!((s.c_d / PSI - truth.c_d).abs() < 4.0 * cd_sd / PSI + 0.001);
    let g_sd = fit.g.std.expect("G uncertainty");
    assert!(
        (s.g - truth.g * PSI / IN).abs() < 4.0 * g_sd,
        "G {} +- {g_sd}",
        s.g
    );
    assert!(g_sd < 0.05 * truth.g * PSI / IN);
    // The residual of the envelope is the noise.
    assert!(
        (fit.slow.rms / PSI - 0.05).abs() < 0.03,
        "rms {}",
        fit.slow.rms / PSI
    );
    // Lambda: not identified by one rate; the report's 10 s/in is kept and consistent with
    // the data's lower bound.
    let l = &fit.lambda;
    assert!(!l.identified);
    let lo = l.lower.expect("a lower bound");
    assert!(
        lo < 10.0 / IN && lo > 0.5 / IN,
        "lower bound {} s/in",
        lo * IN
    );
    assert!((l.value * IN - 10.0).abs() < 1e-9);
}

#[test]
fn the_envelope_uncertainty_is_calibrated() {
    // Over 200 seeds, |A - A_true| < 1 standard uncertainty about 68 % of the time.
    let truth = S131;
    let mut inside = [0usize; 3];
    let runs = 200;
    for seed in 0..runs {
        let mut p = plan(0.05, 1000 + seed);
        p.curve_points = 5;
        let fit = fit_soil(&synth(&truth, &p), &FitOptions::default()).expect("fits");
        let se = fit.slow.std_errors().expect("se");
        let got = [fit.slow.a / PSI, fit.slow.m / PSI, fit.slow.n * PSI];
        let want = [truth.a, truth.m, truth.n];
        let sd = [se[0] / PSI, se[1] / PSI, se[2] * PSI];
        for k in 0..3 {
            if (got[k] - want[k]).abs() < sd[k] {
                inside[k] += 1;
            }
        }
    }
    for (k, n) in inside.iter().enumerate() {
        let frac = *n as f64 / runs as f64;
        // Binomial(200, 0.68) has sd 0.033; nonlinearity widens it a little.
        assert!((0.55..0.82).contains(&frac), "parameter {k}: {frac}");
    }
}

#[test]
fn several_rates_identify_lambda_by_a2() {
    // Fast tests from 0.02 to 0.5 in/s: Lambda v from 0.2 to 5, the rise of A2 is seen.
    let truth = S139;
    let mut p = plan(0.03, 11);
    p.fast_v = vec![0.02, 0.05, 0.1, 0.2, 0.5];
    p.replicates = 5;
    let fit = fit_soil(&synth(&truth, &p), &FitOptions::default()).expect("fits");
    assert!(fit.several_rates);
    let l = &fit.lambda;
    assert!(l.identified, "{l:?}");
    let sd = l.std.expect("Lambda uncertainty");
    assert!(
        (l.value - truth.lambda / IN).abs() < 4.0 * sd,
        "{} +- {}",
        l.value * IN,
        sd * IN
    );
    assert!(sd < 0.3 * truth.lambda / IN);
    let cd_sd = fit.c_d.std.expect("C_d uncertainty");
    assert!((fit.c_d.value / PSI - truth.c_d).abs() < 4.0 * cd_sd / PSI);
}

fn err(tests: &[ShearTest]) -> String {
    match fit_soil(tests, &FitOptions::default()) {
        Ok(_) => panic!("expected an error"),
        Err(e @ (CalibrateError::Data(_) | CalibrateError::NotIdentified(_))) => e.to_string(),
    }
}

#[test]
fn degenerate_test_sets_are_refused_with_reasons() {
    let all = synth(&S139, &plan(0.02, 3));
    // One normal stress only.
    let one: Vec<ShearTest> = all
        .iter()
        .filter(|t| (t.sigma / PSI - 4.11).abs() < 1e-9)
        .cloned()
        .collect();
    let e = err(&one);
    assert!(
        e.contains("three or more different normal stresses") && e.contains("found 1"),
        "{e}"
    );
    // No fast tests.
    let slow: Vec<ShearTest> = all
        .iter()
        .filter(|t| t.rate == Rate::Slow)
        .cloned()
        .collect();
    assert!(err(&slow).contains("no fast tests"), "{}", err(&slow));
    // No slow tests.
    let fast: Vec<ShearTest> = all
        .iter()
        .filter(|t| t.rate == Rate::Fast)
        .cloned()
        .collect();
    assert!(err(&fast).contains("no slow tests"));
    // A negative or NaN stress names the test.
    for bad in [-1.0, f64::NAN] {
        let mut t = all.clone();
        t[2].tau = bad;
        let e = err(&t);
        assert!(
            e.contains("synthetic:3") && e.contains("finite and >= 0"),
            "{e}"
        );
    }
    // No curves and no initial slopes: G cannot be read.
    let bare: Vec<ShearTest> = all
        .iter()
        .cloned()
        .map(|mut t| {
            t.curve.clear();
            t
        })
        .collect();
    assert!(err(&bare).contains("initial slopes"), "{}", err(&bare));
}

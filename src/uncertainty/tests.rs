use super::sobol::{saltelli, tornado};
use super::*;
use crate::model::steady::{self, SteadyDrive};
use crate::model::{Ground, Options};

fn base() -> Parameters {
    Parameters {
        vehicle: crate::presets::m113(),
        soil: crate::presets::soil_139_144(),
        ground: Ground::default(),
        options: Options::default(),
        track_soils: None,
        terrain: None,
    }
}

fn one(key: &'static str, d: Distribution) -> Uncertainty {
    Uncertainty::new(
        vec![Entry {
            key,
            distribution: d,
        }],
        Vec::new(),
        &base(),
    )
    .unwrap()
}

fn moments(v: &[f64]) -> (f64, f64) {
    let s = Stats::of(v).unwrap();
    (s.mean, s.std)
}

#[test]
fn sampled_moments_match_the_declared_distributions() {
    let b = base();
    let w = b.vehicle.weight;
    let n = 2000;
    let root_n = (n as f64).sqrt();
    for d in [
        Distribution::Normal { std: 0.05 * w },
        Distribution::Relative { fraction: 0.1 },
        Distribution::Uniform {
            low: 0.8 * w,
            high: 1.3 * w,
        },
        Distribution::Triangular {
            low: 0.7 * w,
            mode: 0.9 * w,
            high: 1.4 * w,
        },
        Distribution::Lognormal { sigma: 0.25 },
    ] {
        let u = one("vehicle.weight", d);
        let values: Vec<f64> = lhs(n, 1, 7, 0).iter().map(|r| u.values(r)[0]).collect();
        let (mean, std) = moments(&values);
        let (m0, s0) = d.mean_std(w);
        // Four standard errors of the mean and of the standard deviation (a Latin
        // hypercube does better than plain Monte Carlo; this bound is the plain one).
        assert!(
            (mean - m0).abs() < 4.0 * s0 / root_n,
            "{d:?}: mean {mean} vs {m0}"
        );
        assert!(
            (std - s0).abs() < 4.0 * s0 / (2.0 * root_n).sqrt() + 1e-3 * s0,
            "{d:?}: std {std} vs {s0}"
        );
        let s = Stats::of(&values).unwrap();
        // The median of the lognormal is the scene's value.
        if let Distribution::Lognormal { .. } = d {
            assert!((s.p50 / w - 1.0).abs() < 0.02, "{}", s.p50 / w);
        }
    }
}

#[test]
fn correlated_normals_have_the_declared_correlation() {
    let b = base();
    let (sa, sm) = (0.1 * b.soil.a, 0.1 * b.soil.m);
    let u = Uncertainty::new(
        vec![
            Entry {
                key: "soil.a",
                distribution: Distribution::Normal { std: sa },
            },
            Entry {
                key: "soil.m",
                distribution: Distribution::Normal { std: sm },
            },
        ],
        vec![Correlation {
            a: "soil.m",
            b: "soil.a",
            rho: -0.7,
        }],
        &b,
    )
    .unwrap();
    let n = 4000;
    let v: Vec<Vec<f64>> = lhs(n, 2, 3, 0).iter().map(|r| u.values(r)).collect();
    let (ma, mm) = (
        v.iter().map(|x| x[0]).sum::<f64>() / 4000.0,
        v.iter().map(|x| x[1]).sum::<f64>() / 4000.0,
    );
    let cov = v.iter().map(|x| (x[0] - ma) * (x[1] - mm)).sum::<f64>() / 3999.0;
    let r = cov / (sa * sm);
    // Standard error of r: (1 - rho^2) / sqrt(n) = 0.008.
    assert!((r + 0.7).abs() < 0.04, "{r}");
}

#[test]
fn bad_declarations_are_refused_with_the_key() {
    let b = base();
    let e = |key, distribution| Entry { key, distribution };
    let n = Distribution::Normal { std: 1.0 };
    let dup = Uncertainty::new(vec![e("soil.a", n), e("soil.a", n)], Vec::new(), &b);
    assert_eq!(dup.unwrap_err(), UncertaintyError::Duplicate("soil.a"));
    let outside = Distribution::Uniform {
        low: 0.0,
        high: 0.5,
    };
    let m = Uncertainty::new(vec![e("vehicle.cg_height", outside)], Vec::new(), &b);
    assert!(matches!(
        m,
        Err(UncertaintyError::Misfit {
            key: "vehicle.cg_height",
            ..
        })
    ));
    let r = |a, b2, rho| Correlation { a, b: b2, rho };
    let three = vec![e("soil.a", n), e("soil.m", n), e("soil.n", n)];
    let not_pd = vec![
        r("soil.a", "soil.m", 0.9),
        r("soil.m", "soil.n", 0.9),
        r("soil.a", "soil.n", -0.9),
    ];
    let err = Uncertainty::new(three.clone(), not_pd, &b).unwrap_err();
    assert!(err.to_string().contains("positive definite"), "{err}");
    let undeclared = Uncertainty::new(three, vec![r("soil.a", "soil.g", 0.5)], &b);
    assert!(undeclared.unwrap_err().to_string().contains("soil.g"));
}

#[test]
fn zero_widths_are_the_point_and_out_of_range_samples_are_counted() {
    let b = base();
    let zero = Uncertainty::new(
        vec![
            Entry {
                key: "soil.a",
                distribution: Distribution::Normal { std: 0.0 },
            },
            Entry {
                key: "vehicle.cg_height",
                distribution: Distribution::Uniform {
                    low: b.vehicle.cg_height,
                    high: b.vehicle.cg_height,
                },
            },
        ],
        Vec::new(),
        &b,
    )
    .unwrap();
    let called = std::sync::atomic::AtomicUsize::new(0);
    let out = propagate(
        &zero,
        &b,
        50,
        1,
        |_| {
            called.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            Ok(1.0)
        },
        &|| {},
    );
    assert_eq!(out, Outcome::Point);
    assert_eq!(called.into_inner(), 0);
    // cg_height 0.95 m with std 0.6 m: P(H < 0) = Phi(-1.58) = 5.7 %.
    let wide = one("vehicle.cg_height", Distribution::Normal { std: 0.6 });
    let Outcome::Samples(r) = propagate(&wide, &b, 1000, 1, |m| Ok(m.vehicle.cg_height), &|| {})
    else {
        panic!("not sampled");
    };
    let f = failures(&r);
    let out = f
        .out_of_range
        .get("vehicle.cg_height")
        .copied()
        .unwrap_or(0);
    assert!((40..=75).contains(&out), "{out}");
    assert_eq!(f.total(), out);
    assert!(r.iter().flatten().all(|h| *h >= 0.0));
    let share = wide.truncated_shares(&b)[0].1;
    assert!((share - 0.057).abs() < 0.005, "{share}");
}

#[test]
fn the_same_seed_gives_the_same_results_on_one_and_two_threads() {
    let b = base();
    let u = Uncertainty::new(
        vec![
            Entry {
                key: "soil.a",
                distribution: Distribution::Relative { fraction: 0.1 },
            },
            Entry {
                key: "vehicle.cg_height",
                distribution: Distribution::Uniform {
                    low: 0.8,
                    high: 1.1,
                },
            },
        ],
        Vec::new(),
        &b,
    )
    .unwrap();
    let drive = SteadyDrive::Tracks {
        left: 5.0,
        right: 4.0,
    };
    let run = |threads| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            propagate(
                &u,
                &b,
                12,
                42,
                |m| {
                    steady::solve(m, &drive, None)
                        .map(|s| s.solution.yaw_rate)
                        .map_err(|_| Failure::NoSolution)
                },
                &|| {},
            )
        })
    };
    let (one_thread, two) = (run(1), run(2));
    assert_eq!(one_thread, two);
    let Outcome::Samples(r) = one_thread else {
        panic!("not sampled")
    };
    // Twelve different samples, all solved (a right turn: r < 0).
    let v: Vec<f64> = r.into_iter().map(Result::unwrap).collect();
    assert!(v.iter().all(|x| *x < 0.0));
    assert!(v.windows(2).all(|w| w[0] != w[1]));
}

#[test]
fn linear_sobol_indices_match_their_closed_form() {
    // Y = sum a_i X_i, X_i uniform: S_i = S_Ti = a_i^2 / sum a_j^2.
    let a = [1.0, 2.0, 0.5, 3.0];
    let sum: f64 = a.iter().map(|x| x * x).sum();
    let r = saltelli(
        4,
        1024,
        5,
        400,
        |x| Ok(x.iter().zip(a).map(|(x, a)| a * x).sum()),
        &|| {},
    )
    .unwrap();
    for (i, ix) in r.indices.iter().enumerate() {
        let exact = a[i] * a[i] / sum;
        for (est, ci) in [(ix.first, ix.first_ci), (ix.total, ix.total_ci)] {
            assert!(
                ci[0] <= exact && exact <= ci[1],
                "{i}: {exact} not in {ci:?}"
            );
            assert!(ci[0] <= est && est <= ci[1]);
            assert!(ci[1] - ci[0] < 0.16, "{i}: {ci:?}");
        }
    }
    // A product has interactions: S_1 + S_2 < 1 < S_T1 + S_T2.
    let p = saltelli(2, 1024, 5, 100, |x| Ok(x[0] * x[1]), &|| {}).unwrap();
    let (s, t) = (
        p.indices[0].first + p.indices[1].first,
        p.indices[0].total + p.indices[1].total,
    );
    assert!(s < 1.0 && t > 1.0, "{s} {t}");
}

#[test]
fn failed_rows_are_redrawn_and_counted() {
    // Fails on a fifth of the cube (x0 < 0.2): rows are redrawn until they succeed.
    let r = saltelli(
        2,
        200,
        9,
        0,
        |x| {
            if x[0] < 0.2 {
                Err(Failure::NoSolution)
            } else {
                Ok(x[1])
            }
        },
        &|| {},
    )
    .unwrap();
    assert!(r.resampled > 40 && r.resampled < 160, "{}", r.resampled);
    assert!(r.failures.no_solution >= r.resampled);
    assert!(r.indices[1].first > 0.8);
}

#[test]
fn the_tornado_ranks_the_parameter_the_output_depends_on() {
    let b = base();
    let u = Uncertainty::new(
        vec![
            Entry {
                key: "vehicle.weight",
                distribution: Distribution::Relative { fraction: 0.1 },
            },
            Entry {
                key: "soil.a",
                distribution: Distribution::Uniform {
                    low: 0.8 * b.soil.a,
                    high: 2.0 * b.soil.a,
                },
            },
            Entry {
                key: "vehicle.cg_height",
                distribution: Distribution::Normal { std: 1.0 },
            },
        ],
        Vec::new(),
        &b,
    )
    .unwrap();
    let bars = tornado(&u, &b, |m| Ok(m.soil.a));
    assert_eq!(bars[0].key, "soil.a");
    // The 5 % and 95 % points of the uniform: 0.8 A + (0.05, 0.95) x 1.2 A.
    let [lo, hi] = bars[0].values;
    assert!((lo / b.soil.a - 0.86).abs() < 1e-12 && (hi / b.soil.a - 1.94).abs() < 1e-12);
    assert!((bars[0].swing() / b.soil.a - 1.08).abs() < 1e-12);
    assert_eq!(bars[1].swing(), 0.0);
    // 0.95 m - 1 m is out of range: that side fails and the bar goes last.
    assert_eq!(bars[2].key, "vehicle.cg_height");
    assert_eq!(
        bars[2].outputs[0],
        Err(Failure::OutOfRange("vehicle.cg_height"))
    );
}

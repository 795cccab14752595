//! `--samples N --seed S`: Monte Carlo over the scene's `[uncertainty]` for `steady`,
//! `limit` and `simulate` (the core is `tracksteer::uncertainty`); the shared options,
//! JSON objects and band tables.

use std::fmt::Write as _;

use anyhow::{Result, bail};
use serde_json::{Map, Value, json};
use tracksteer::model::{Model, Parameters, Solution};
use tracksteer::scene::Compiled;
use tracksteer::uncertainty::{self, Failure, Failures, Outcome, Stats, Uncertainty};
use tracksteer::units::{Dimension, System};

use super::output::{self, show, sig};
use super::progress;

/// Most samples of one run.
pub const MAX_SAMPLES: usize = 100_000;

/// The sampling options.
#[derive(Debug, Clone, clap::Args)]
pub struct Sampling {
    /// Monte Carlo over the scene's [uncertainty]: N samples (Latin hypercube), each a
    /// full solve; statistics beside the point result.
    #[arg(long, value_name = "N")]
    pub samples: Option<usize>,
    /// Seed of the sampler; the same seed gives the same results on any number of threads.
    #[arg(long, value_name = "S", default_value_t = 1)]
    pub seed: u64,
}

impl Sampling {
    /// The number of samples, if asked for, checked against the scene.
    pub fn samples(&self, c: &Compiled, file: &str) -> Result<Option<usize>> {
        let Some(n) = self.samples else {
            return Ok(None);
        };
        if !(2..=MAX_SAMPLES).contains(&n) {
            bail!("--samples {n}: must be in [2, {MAX_SAMPLES}]");
        }
        if c.uncertainty.entries().is_empty() {
            bail!(
                "{file}: --samples needs an [uncertainty] section declaring what is uncertain (see docs/scene.md)"
            );
        }
        Ok(Some(n))
    }
}

/// A scalar output of a steady state: its JSON key, how to show it, how to read it.
pub struct Output {
    /// The JSON key (as in `steady --json`).
    pub key: &'static str,
    /// Its dimension for display (`None`: shown as a number with `unit`).
    pub dim: Option<Dimension>,
    /// The unit written when `dim` is `None`.
    pub unit: &'static str,
    /// The value, SI (`None` where undefined, e.g. the radius in straight running).
    pub get: fn(&Model, &Solution) -> Option<f64>,
}

/// The scalar outputs of a steady state, in `steady --json` order.
pub const OUTPUTS: [Output; 13] = [
    Output {
        key: "v_x",
        dim: Some(Dimension::Speed),
        unit: "",
        get: |_, s| Some(s.velocity[0]),
    },
    Output {
        key: "v_y",
        dim: Some(Dimension::Speed),
        unit: "",
        get: |_, s| Some(s.velocity[1]),
    },
    Output {
        key: "yaw_rate",
        dim: None,
        unit: "rad/s",
        get: |_, s| Some(s.yaw_rate),
    },
    Output {
        key: "speed",
        dim: Some(Dimension::Speed),
        unit: "",
        get: |_, s| Some(s.speed()),
    },
    Output {
        key: "radius",
        dim: Some(Dimension::Length),
        unit: "",
        get: |_, s| s.radius(),
    },
    Output {
        key: "side_slip",
        dim: Some(Dimension::Angle),
        unit: "",
        get: |_, s| Some(s.side_slip()),
    },
    Output {
        key: "pivot_offset",
        dim: Some(Dimension::Length),
        unit: "",
        get: |_, s| s.centres.map(|c| c.pivot_offset),
    },
    Output {
        key: "steering_ratio",
        dim: Some(Dimension::Dimensionless),
        unit: "",
        get: |_, s| s.steering_ratio(),
    },
    Output {
        key: "lateral_accel_g",
        dim: None,
        unit: "g",
        get: |m, s| Some(s.lateral_accel_g(m.options.gravity)),
    },
    Output {
        key: "power_total",
        dim: Some(Dimension::Power),
        unit: "",
        get: |_, s| Some(s.power_total()),
    },
    Output {
        key: "power_diff",
        dim: Some(Dimension::Power),
        unit: "",
        get: |_, s| Some(s.power_diff()),
    },
    Output {
        key: "dissipation",
        dim: Some(Dimension::Power),
        unit: "",
        get: |_, s| Some(s.dissipation()),
    },
    Output {
        key: "sprocket_power_total",
        dim: Some(Dimension::Power),
        unit: "",
        get: |_, s| Some(s.sprocket_power_total()),
    },
];

impl Output {
    /// `si` in the display unit.
    pub fn show(&self, si: f64, sys: System) -> String {
        match self.dim {
            Some(d) => show(si, d, sys),
            None => format!("{} {}", sig(si), self.unit),
        }
    }
}

/// Runs `eval` on `n` samples of `u` about `base` with a progress bar (`what`).
pub fn run<T: Send>(
    u: &Uncertainty,
    base: &Parameters,
    n: usize,
    seed: u64,
    what: &str,
    eval: impl Fn(&Model) -> Result<T, Failure> + Sync,
) -> Outcome<T> {
    let pb = progress::bar(n as u64, what);
    let out = uncertainty::propagate(u, base, n, seed, eval, &|| pb.inc(1));
    pb.finish_and_clear();
    out
}

/// Statistics as JSON: `{mean, std, p05, p50, p95}`.
pub fn stats_json(s: &Stats) -> Value {
    json!({
        "mean": output::num(s.mean),
        "std": output::num(s.std),
        "p05": output::num(s.p05),
        "p50": output::num(s.p50),
        "p95": output::num(s.p95),
    })
}

/// The failures as JSON: `{out_of_range: {key: count}, no_solution, search_bound}`.
pub fn failures_json(f: &Failures) -> Value {
    json!({
        "out_of_range": f.out_of_range,
        "no_solution": f.no_solution,
        "search_bound": f.search_bound,
    })
}

/// The head of an `uncertainty` object: samples, seed, the uncertain parameters' keys,
/// failed, failures and each
/// distribution's declared share outside the valid range (`truncated`, nonzero only).
pub fn head(
    u: &Uncertainty,
    base: &Parameters,
    n: usize,
    seed: u64,
    f: &Failures,
) -> Map<String, Value> {
    let mut m = Map::new();
    m.insert("samples".into(), json!(n));
    m.insert("seed".into(), json!(seed));
    let keys: Vec<&str> = u.entries().iter().map(|e| e.key).collect();
    m.insert("parameters".into(), json!(keys));
    m.insert("failed".into(), json!(f.total()));
    // Every declared key and every outcome has its entry, so that CSV rows share columns.
    let mut failures = failures_json(f);
    if let Some(o) = failures
        .get_mut("out_of_range")
        .and_then(Value::as_object_mut)
    {
        for e in u.entries() {
            o.entry(e.key).or_insert(json!(0));
        }
    }
    m.insert("failures".into(), failures);
    let truncated: Map<String, Value> = u
        .truncated_shares(base)
        .into_iter()
        .filter(|(_, s)| *s > 0.0)
        .map(|(k, s)| (k.to_owned(), output::num(s)))
        .collect();
    m.insert("truncated".into(), Value::Object(truncated));
    m
}

/// One line saying what was sampled and what failed.
pub fn head_text(u: &Uncertainty, base: &Parameters, n: usize, seed: u64, f: &Failures) -> String {
    let keys: Vec<&str> = u.entries().iter().map(|e| e.key).collect();
    let mut s = format!(
        "uncertainty: {n} samples (Latin hypercube, seed {seed}) over {}",
        keys.join(", ")
    );
    if !u.correlations().is_empty() {
        let n = u.correlations().len();
        let _ = write!(s, ", {n} correlation{}", if n == 1 { "" } else { "s" });
    }
    if f.total() == 0 {
        s.push_str("; none failed\n");
    } else {
        let mut parts: Vec<String> = f
            .out_of_range
            .iter()
            .map(|(k, c)| format!("{c} with {k} out of range"))
            .collect();
        if f.no_solution > 0 {
            parts.push(format!("{} without a solution", f.no_solution));
        }
        if f.search_bound > 0 {
            parts.push(format!("{} at the search bound", f.search_bound));
        }
        let _ = writeln!(
            s,
            "; {} failed ({}), left out of the statistics",
            f.total(),
            parts.join(", ")
        );
    }
    let truncated: Vec<String> = u
        .truncated_shares(base)
        .into_iter()
        .filter(|(_, s)| *s > 0.0)
        .map(|(k, s)| format!("{k} {} %", sig(100.0 * s)))
        .collect();
    if !truncated.is_empty() {
        let _ = writeln!(
            s,
            "  declared distributions outside the valid range (truncated there): {}",
            truncated.join(", ")
        );
    }
    s
}

/// The header of a band table.
pub fn band_header(first: &str) -> String {
    format!(
        "{first:>22} {:>12} {:>12} {:>12} {:>12} {:>12}\n",
        "mean", "std", "p05", "p50", "p95"
    )
}

/// One row of a band table.
pub fn band_row(name: &str, s: &Stats, show: &dyn Fn(f64) -> String) -> String {
    format!(
        "{name:>22} {:>12} {:>12} {:>12} {:>12} {:>12}",
        show(s.mean),
        show(s.std),
        show(s.p05),
        show(s.p50),
        show(s.p95)
    )
}

/// The shares as JSON (every one of `all` and `failed` present, 0 when none) and as text
/// (`power 62 %, failed 1 %`, largest first).
pub fn shares(labels: &[Option<&str>], all: &[&str]) -> (Value, String) {
    let sh = uncertainty::shares(labels.iter().copied());
    let mut json: Map<String, Value> = sh
        .iter()
        .map(|(k, v)| (k.clone(), output::num(*v)))
        .collect();
    for k in all.iter().chain(&["failed"]) {
        json.entry(*k).or_insert(json!(0.0));
    }
    let mut v: Vec<(&String, &f64)> = sh.iter().collect();
    v.sort_by(|a, b| b.1.total_cmp(a.1));
    let text: Vec<String> = v
        .iter()
        .map(|(k, s)| format!("{k} {:.1} %", 100.0 * **s))
        .collect();
    (Value::Object(json), text.join(", "))
}

/// The statistics of every steady output over the samples.
pub struct SteadyBands {
    /// Samples asked for.
    pub samples: usize,
    /// The seed.
    pub seed: u64,
    /// Failed samples by kind.
    pub failures: Failures,
    /// Each output defined in some valid sample, with its statistics.
    pub stats: Vec<(&'static Output, Stats)>,
}

/// The steady drive `d` solved on `n` samples of the scene's uncertainty, each from the
/// point result's solution `point` when it converged (else from the kinematic guess).
/// Every width zero: the point result's own values.
pub fn steady_bands(
    c: &Compiled,
    d: &tracksteer::model::steady::SteadyDrive,
    point: &tracksteer::model::steady::Steady,
    n: usize,
    seed: u64,
) -> SteadyBands {
    let base = c.model.parameters();
    let start = point.converged.then_some(&point.solution);
    let eval = |m: &Model| match tracksteer::model::steady::solve(m, d, start) {
        Ok(s) if s.converged => Ok(OUTPUTS.iter().map(|o| (o.get)(m, &s.solution)).collect()),
        _ => Err(Failure::NoSolution),
    };
    let outcome: Outcome<Vec<Option<f64>>> =
        run(&c.uncertainty, &base, n, seed, "steady samples", eval);
    let (failures, stats) = match outcome {
        Outcome::Point => (
            Failures::default(),
            OUTPUTS
                .iter()
                .filter_map(|o| (o.get)(&c.model, &point.solution).map(|x| (o, Stats::point(x))))
                .collect(),
        ),
        Outcome::Samples(r) => {
            let f = uncertainty::failures(&r);
            let stats = OUTPUTS
                .iter()
                .enumerate()
                .filter_map(|(i, o)| {
                    let v: Vec<f64> = r.iter().flatten().filter_map(|x| x[i]).collect();
                    Stats::of(&v).map(|s| (o, s))
                })
                .collect();
            (f, stats)
        }
    };
    SteadyBands {
        samples: n,
        seed,
        failures,
        stats,
    }
}

impl SteadyBands {
    /// The `uncertainty` object: the head and each output's statistics by its key.
    pub fn json(&self, c: &Compiled) -> Value {
        let mut m = head(
            &c.uncertainty,
            &c.model.parameters(),
            self.samples,
            self.seed,
            &self.failures,
        );
        for (o, s) in &self.stats {
            m.insert(o.key.into(), stats_json(s));
        }
        Value::Object(m)
    }

    /// The head line and the band table.
    pub fn text(&self, c: &Compiled, sys: System) -> String {
        let mut s = head_text(
            &c.uncertainty,
            &c.model.parameters(),
            self.samples,
            self.seed,
            &self.failures,
        );
        s.push_str(&band_header("output"));
        for (o, st) in &self.stats {
            s.push_str(&band_row(o.key, st, &|x| o.show(x, sys)));
            s.push('\n');
        }
        s
    }
}

/// The criteria a speed limit can be governed by (their JSON names).
const CRITERIA: [&str; 7] = [
    "power",
    "slip-jump",
    "pivot-at-front",
    "radius-jump",
    "roll-over",
    "spin-out",
    "search-bound",
];

/// The statistics of a speed limit over the samples.
pub struct LimitBand {
    /// Failed samples by kind.
    pub failures: Failures,
    /// The speed limit's statistics, m/s (`None` when no sample gave one).
    pub speed: Option<Stats>,
    /// The governing criterion's shares (JSON and text), a `failed` share included.
    pub governing: (Value, String),
}

/// The speed-limit search `search` on `n` samples of `u` about `base`; each sample's
/// limit or its failure (a search that ends at the bound is [`Failure::SearchBound`]).
/// `point` is the point result (speed, criterion) for zero widths.
pub fn limit_band(
    u: &Uncertainty,
    base: &Parameters,
    n: usize,
    seed: u64,
    what: &str,
    point: Option<(f64, &'static str)>,
    search: impl Fn(&Model) -> Result<(f64, &'static str), Failure> + Sync,
) -> LimitBand {
    match run(u, base, n, seed, what, search) {
        Outcome::Point => LimitBand {
            failures: Failures::default(),
            speed: point.map(|(v, _)| Stats::point(v)),
            governing: shares(&[point.map(|(_, g)| g)], &CRITERIA),
        },
        Outcome::Samples(r) => {
            let v: Vec<f64> = r.iter().flatten().map(|(v, _)| *v).collect();
            let labels: Vec<Option<&str>> =
                r.iter().map(|x| x.as_ref().ok().map(|(_, g)| *g)).collect();
            LimitBand {
                failures: uncertainty::failures(&r),
                speed: Stats::of(&v),
                governing: shares(&labels, &CRITERIA),
            }
        }
    }
}

/// The failures of several runs together.
pub fn sum(all: &[&Failures]) -> Failures {
    let mut f = Failures::default();
    for x in all {
        for (k, c) in &x.out_of_range {
            *f.out_of_range.entry(k).or_insert(0) += c;
        }
        f.no_solution += x.no_solution;
        f.search_bound += x.search_bound;
    }
    f
}

#[cfg(test)]
mod tests {
    use super::CRITERIA;
    use tracksteer::model::limits::Criterion;

    #[test]
    fn every_criterion_has_its_share() {
        for c in [
            Criterion::Power,
            Criterion::SlipJump { track: 0 },
            Criterion::PivotAtFront,
            Criterion::RadiusJump,
            Criterion::RollOver,
            Criterion::SpinOut,
            Criterion::SearchBound,
        ] {
            assert!(CRITERIA.contains(&c.name()), "{}", c.name());
        }
        let (json, text) = super::shares(&[Some("power"), None], &CRITERIA);
        assert_eq!(json["power"], 0.5);
        assert_eq!(json["failed"], 0.5);
        assert_eq!(json["roll-over"], 0.0);
        assert!(!text.contains("roll-over"), "{text}");
    }
}

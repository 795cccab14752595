//! `--samples N --seed S`: Monte Carlo over the scene's `[uncertainty]` for `steady`,
//! `limit` and `simulate` (the core is `crate::uncertainty`); the shared options,
//! JSON objects and band tables.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use crate::model::{Model, Parameters};
use crate::scene::Compiled;
pub use crate::uncertainty::steady::{OUTPUTS, Output, SteadyBands};
use crate::uncertainty::{self, Failure, Failures, Outcome, Sampling as Draw, Stats, Uncertainty};
use crate::units::System;
use anyhow::{Result, bail};
use serde_json::{Map, Value, json};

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

/// `si` of output `o` in the display unit.
pub fn show_output(o: &Output, si: f64, sys: System) -> String {
    match o.dim {
        Some(d) => show(si, d, sys),
        None => format!("{} {}", sig(si), o.unit),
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
        let _ = writeln!(
            s,
            "; {} failed ({}), left out of the statistics",
            f.total(),
            f.kinds_text()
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
pub fn shares(sh: &BTreeMap<String, f64>, all: &[&str]) -> (Value, String) {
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

/// The steady drive `d` solved on `n` samples of the scene's uncertainty
/// ([`uncertainty::steady::steady_bands`]) with a progress bar.
pub fn steady_bands(
    c: &Compiled,
    d: &crate::model::steady::SteadyDrive,
    point: &crate::model::steady::Steady,
    n: usize,
    seed: u64,
) -> SteadyBands {
    let pb = progress::bar(n as u64, "steady samples");
    let run = Draw {
        done: &|| pb.inc(1),
        ..Draw::new(n, seed)
    };
    let b = uncertainty::steady::steady_bands(&c.uncertainty, &c.model, d, point, &run);
    pb.finish_and_clear();
    // Never stopped, so always computed.
    b.unwrap_or_else(|| SteadyBands {
        samples: n,
        seed,
        failures: Failures::default(),
        stats: Vec::new(),
    })
}

/// The `uncertainty` object of `steady` and its text.
pub trait SteadyBandsOut {
    /// The `uncertainty` object: the head and each output's statistics by its key.
    fn json(&self, c: &Compiled) -> Value;
    /// The head line and the band table.
    fn text(&self, c: &Compiled, sys: System) -> String;
}

impl SteadyBandsOut for SteadyBands {
    fn json(&self, c: &Compiled) -> Value {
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

    fn text(&self, c: &Compiled, sys: System) -> String {
        let mut s = head_text(
            &c.uncertainty,
            &c.model.parameters(),
            self.samples,
            self.seed,
            &self.failures,
        );
        s.push_str(&band_header("output"));
        for (o, st) in &self.stats {
            s.push_str(&band_row(o.key, st, &|x| show_output(o, x, sys)));
            s.push('\n');
        }
        s
    }
}

/// The statistics of a speed limit over the samples, with the governing shares as JSON
/// and text.
pub struct LimitBand {
    /// Failed samples by kind.
    pub failures: Failures,
    /// The speed limit's statistics, m/s (`None` when no sample gave one).
    pub speed: Option<Stats>,
    /// The governing criterion's shares (JSON and text), a `failed` share included.
    pub governing: (Value, String),
}

/// The speed-limit search `search` on `n` samples of `u` about `base`
/// ([`uncertainty::limit::limit_band`]) with a progress bar (`what`). `point` is the
/// point result (speed, criterion) for zero widths.
pub fn limit_band(
    u: &Uncertainty,
    base: &Parameters,
    n: usize,
    seed: u64,
    what: &str,
    point: Option<(f64, &'static str)>,
    search: impl Fn(&Model) -> Result<(f64, &'static str), Failure> + Sync,
) -> LimitBand {
    let pb = progress::bar(n as u64, what);
    let run = Draw {
        done: &|| pb.inc(1),
        ..Draw::new(n, seed)
    };
    let b = uncertainty::limit::limit_band(u, base, &run, point, search);
    pb.finish_and_clear();
    // Never stopped, so always computed.
    let b = b.unwrap_or_else(|| uncertainty::limit::LimitBand {
        failures: Failures::default(),
        speed: None,
        governing: BTreeMap::new(),
    });
    LimitBand {
        governing: shares(&b.governing, &uncertainty::limit::CRITERIA),
        failures: b.failures,
        speed: b.speed,
    }
}

#[cfg(test)]
mod tests {
    use crate::uncertainty::limit::CRITERIA;

    #[test]
    fn every_criterion_has_its_share() {
        let sh = crate::uncertainty::shares([Some("power"), None]);
        let (json, text) = super::shares(&sh, &CRITERIA);
        assert_eq!(json["power"], 0.5);
        assert_eq!(json["failed"], 0.5);
        assert_eq!(json["roll-over"], 0.0);
        assert!(!text.contains("roll-over"), "{text}");
    }
}

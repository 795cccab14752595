//! `figures --samples N`: each curve's 5-95 % band over the doubts its scene declares
//! (`[uncertainty]`, docs/scene.md), drawn as two lines beside the model's and written to
//! the CSV as the series `5 % of the doubts` and `95 % of the doubts`. The samples are the
//! commands' own (`simulate --samples`, `ratio-sweep`'s states through `steady --samples`,
//! `limit --samples` with the state at each sample's limit): Latin hypercube, seeded, the
//! same on any number of threads.

use crate::figure::{Series, Style};
use crate::uncertainty::{Failures, Stats};

/// What `--samples` and `--seed` ask for.
#[derive(Clone, Copy, Debug)]
pub struct Request {
    /// Samples per curve point.
    pub samples: usize,
    /// The sampler's seed.
    pub seed: u64,
}

/// The palette colour of the band's lines (violet, beside the model's blue).
const COLOUR: usize = 4;

/// The name of the band's lower line (the series in the CSV).
pub const LOW: &str = "5 % of the doubts";
/// The name of the band's upper line.
pub const HIGH: &str = "95 % of the doubts";

/// The band's two lines from per-point statistics (`x`, its statistics in the figure's
/// units through `unit`), leaving out points no sample defines.
pub fn lines(points: &[(f64, Option<Stats>)], unit: &dyn Fn(f64) -> f64) -> Vec<Series> {
    let line = |name: &str, legend: bool, pick: fn(&Stats) -> f64| Series {
        name: name.to_owned(),
        legend,
        points: points
            .iter()
            .filter_map(|(x, s)| s.as_ref().map(|s| (*x, unit(pick(s)))))
            .collect(),
        style: Style::Line,
        color: COLOUR,
    };
    vec![line(LOW, true, |s| s.p05), line(HIGH, true, |s| s.p95)]
}

/// Most sample paths a path figure draws (the CSV holds the same).
const MAX_PATHS: usize = 8;

/// Most points of one sample path (a path is thinned evenly, its last point kept): at
/// 900 px a few hundred points draw a smooth curve, and the CSV stays small.
const MAX_PATH_POINTS: usize = 300;

/// `band` put before `series`, so that it is drawn under the model's lines (drawn last).
pub fn beneath(series: &mut Vec<Series>, mut band: Vec<Series>) {
    band.append(series);
    *series = band;
}

/// The first [`MAX_PATHS`] sample paths (already in the figure's units) as lines, each
/// thinned to [`MAX_PATH_POINTS`], one legend entry; `of` is the number of samples.
pub fn paths(paths: Vec<Vec<(f64, f64)>>, of: usize) -> Vec<Series> {
    let shown = paths.len().min(MAX_PATHS);
    paths
        .into_iter()
        .take(MAX_PATHS)
        .enumerate()
        .map(|(k, p)| {
            let stride = p.len().div_ceil(MAX_PATH_POINTS).max(1);
            let last = p.last().copied();
            let mut points: Vec<(f64, f64)> = p.into_iter().step_by(stride).collect();
            if let Some(l) = last.filter(|l| points.last() != Some(l)) {
                points.push(l);
            }
            Series {
                name: format!("sample paths ({shown} of {of})"),
                legend: k == 0,
                points,
                style: Style::Line,
                color: COLOUR,
            }
        })
        .collect()
}

/// The index's words for a band drawn over `r.samples` samples with `failures`.
pub fn note(r: Request, failures: &Failures) -> String {
    format!(
        "band: 5-95 % over {} samples of the scene's `[uncertainty]` (seed {}); {}",
        r.samples,
        r.seed,
        failures.summary(r.samples)
    )
}

/// The index's words for a figure without a band, and why.
pub fn absent(why: &str) -> String {
    format!("no band: {why}")
}

#[cfg(test)]
mod tests {
    /// A long path is thinned to at most 300 points with its ends kept; at most eight
    /// paths are drawn, one of them in the legend.
    #[test]
    fn paths_are_thinned_and_capped() {
        let long: Vec<(f64, f64)> = (0..1001).map(|k| (f64::from(k), 0.0)).collect();
        let s = super::paths(vec![long; 12], 32);
        assert_eq!(s.len(), 8);
        assert_eq!(s.iter().filter(|x| x.legend).count(), 1);
        assert_eq!(s[0].name, "sample paths (8 of 32)");
        let p = &s[0].points;
        assert!(p.len() <= 301, "{}", p.len());
        assert_eq!((p[0].0, p[p.len() - 1].0), (0.0, 1000.0));
    }
}

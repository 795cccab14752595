//! The sandbox's uncertainty bands (the "uncertainty" switch): the scene's `[uncertainty]`
//! carried to what the sandbox shows, on background threads, never in a frame.
//!
//! - the steady readouts: [`STEADY_SAMPLES`] steady solves of the controls' drive
//!   ([`uncertainty::steady::steady_bands`], the code of `steady --samples`) on all cores;
//! - the Limits chart: per radius of [`limits_chart::radii`] the speed limit's band and the
//!   governing criterion's shares ([`uncertainty::limit::limit_band`], the code of
//!   `limit --samples`), radius after radius, on one low-priority thread;
//! - the transient run: a fan of at most [`FAN_PATHS`] sample paths from where the current
//!   drive began ([`Sim::anchor`]), on the same low-priority thread.
//!
//! Each is keyed by what it depends on; when the key changes the run under way is told to
//! stop (it checks between samples, and a fan path between output steps) and a new one
//! starts at once. The seed is the command line's default ([`SEED`]), so the steady bands
//! and each radius's band are those of `steady --samples 200` and `limit --samples N`
//! for the same model. Failed samples are counted and shown, never dropped silently.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, Sender, TryRecvError, channel};
use std::sync::{Arc, OnceLock};
use std::time::Instant;

use super::command::Control;
use super::limits_chart;
use super::sim::{Anchor, Sim, transient_options};
use crate::model::limits::{self, LimitOptions};
use crate::model::steady::Steady;
use crate::model::transient::Integrator;
use crate::model::{Model, Parameters, Turn};
use crate::overlay::trail;
use crate::uncertainty::limit::{LimitBand, limit_band, sample_limit};
use crate::uncertainty::steady::{SteadyBands, steady_bands};
use crate::uncertainty::{self, Failure, Failures, Outcome, Sampling, Uncertainty};

/// Samples of the steady readouts' bands.
pub const STEADY_SAMPLES: usize = 200;
/// Samples per radius of the Limits chart's band (20 radii: 1280 speed-limit searches).
pub const CHART_SAMPLES: usize = 64;
/// Sample paths of the transient fan (the most drawn).
pub const FAN_PATHS: usize = 32;
/// The seed of every band: the command line's default `--seed`.
pub const SEED: u64 = 1;
/// Output interval of a fan path, s of simulated time.
pub const FAN_INTERVAL: f64 = 0.25;
/// The first horizon of a fan for a run without a duration, s after its anchor; it
/// doubles when the run gets within a quarter of it, up to [`FAN_HORIZON_MAX`].
pub const FAN_HORIZON: f64 = 30.0;
/// The longest fan horizon, s.
pub const FAN_HORIZON_MAX: f64 = 960.0;

/// A finished (or partial) result of a [`Job`].
#[derive(Clone, Debug)]
pub struct Done<K, T> {
    /// What it was computed for.
    pub key: K,
    /// The value.
    pub value: T,
    /// Whether the computation finished (`false`: a partial result, more to come).
    pub complete: bool,
    /// Wall time from the start of the computation to this result, s.
    pub elapsed_s: f64,
}

struct Running<K, T> {
    key: K,
    stop: Arc<AtomicBool>,
    rx: Receiver<(T, bool)>,
    started: Instant,
}

impl<K: Clone, T> Running<K, T> {
    /// A result of this run, stamped with its key and the time since the run started.
    fn done(&self, value: T, complete: bool) -> Done<K, T> {
        Done {
            key: self.key.clone(),
            value,
            complete,
            elapsed_s: self.started.elapsed().as_secs_f64(),
        }
    }
}

/// A background computation keyed by its inputs: the newest result, and the run under way
/// (at most one; one for an older key is stopped when a new key arrives).
pub struct Job<K, T> {
    latest: Option<Done<K, T>>,
    running: Option<Running<K, T>>,
    /// Results received so far (the view's cache keys on it).
    pub received: u64,
    /// Runs stopped because their key changed.
    pub superseded: u64,
}

impl<K, T> Default for Job<K, T> {
    fn default() -> Self {
        Self {
            latest: None,
            running: None,
            received: 0,
            superseded: 0,
        }
    }
}

/// What a job's thread gets: where to send results (`true`: the last one) and the flag
/// that asks it to stop.
pub type Work<T> = Box<dyn FnOnce(&Sender<(T, bool)>, &AtomicBool) + Send>;

impl<K: Clone + PartialEq, T: Send + 'static> Job<K, T> {
    /// Collects what the run under way sent.
    pub fn poll(&mut self) {
        let mut finished = false;
        if let Some(r) = &self.running {
            loop {
                match r.rx.try_recv() {
                    Ok((value, complete)) => {
                        self.received += 1;
                        self.latest = Some(r.done(value, complete));
                        if complete {
                            finished = true;
                            break;
                        }
                    }
                    Err(TryRecvError::Empty) => break,
                    Err(TryRecvError::Disconnected) => {
                        finished = true;
                        break;
                    }
                }
            }
        }
        if finished {
            self.running = None;
        }
    }

    /// Collects results; then, for `key`, starts `work(key)` on a thread unless the newest
    /// result is complete for it or a run for it is under way; a run for another key is
    /// stopped. `None` stops whatever runs. Returns whether a run is under way.
    pub fn update(&mut self, key: Option<K>, work: impl FnOnce(&K) -> Work<T>) -> bool {
        self.poll();
        let Some(key) = key else {
            self.stop();
            return false;
        };
        if self
            .latest
            .as_ref()
            .is_some_and(|d| d.complete && d.key == key)
        {
            return false;
        }
        if self.running.as_ref().is_some_and(|r| r.key == key) {
            return true;
        }
        if self.running.is_some() {
            self.superseded += 1;
        }
        self.stop();
        let (tx, rx) = channel();
        let stop = Arc::new(AtomicBool::new(false));
        let w = work(&key);
        let flag = stop.clone();
        let spawned = std::thread::Builder::new()
            .name("tracksteer-bands".into())
            .spawn(move || w(&tx, &flag));
        if spawned.is_err() {
            return false;
        }
        self.running = Some(Running {
            key,
            stop,
            rx,
            started: Instant::now(),
        });
        true
    }

    /// Tells the run under way to stop and forgets it.
    pub fn stop(&mut self) {
        if let Some(r) = self.running.take() {
            r.stop.store(true, Ordering::Relaxed);
        }
    }

    /// The newest result if it is for `key` (complete or partial).
    #[must_use]
    pub fn for_key(&self, key: &K) -> Option<&Done<K, T>> {
        self.latest.as_ref().filter(|d| d.key == *key)
    }

    /// Whether a run is under way.
    #[must_use]
    pub fn pending(&self) -> bool {
        self.running.is_some()
    }

    /// Waits for the run under way to finish (tests, benchmarks).
    pub fn wait(&mut self) {
        let Some(r) = self.running.take() else {
            return;
        };
        while let Ok((value, complete)) = r.rx.recv() {
            self.received += 1;
            self.latest = Some(r.done(value, complete));
            if complete {
                break;
            }
        }
    }
}

/// One rayon thread at the lowest scheduling priority, shared by the chart's bands and the
/// fan, so that they take what the window leaves of the machine (`None` where no pool
/// could be built: they then run on the caller's thread).
fn low_priority_pool() -> Option<&'static rayon::ThreadPool> {
    static POOL: OnceLock<Option<rayon::ThreadPool>> = OnceLock::new();
    POOL.get_or_init(|| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .thread_name(|_| "tracksteer-low".into())
            .start_handler(|_| lower_priority())
            .build()
            .ok()
    })
    .as_ref()
}

/// Lowers the calling thread's priority to nice 19 (Linux: a thread's nice value is its
/// own; `renice` on its thread id, best effort, without unsafe code). Elsewhere nothing.
fn lower_priority() {
    #[cfg(target_os = "linux")]
    if let Ok(link) = std::fs::read_link("/proc/thread-self")
        && let Some(tid) = link.file_name().and_then(|t| t.to_str())
    {
        let _ = std::process::Command::new("renice")
            .args(["-n", "19", "-p", tid])
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .status();
    }
}

/// Runs `f` on the low-priority thread (or here, when there is none).
fn at_low_priority<R: Send>(f: impl FnOnce() -> R + Send) -> R {
    match low_priority_pool() {
        Some(p) => p.install(f),
        None => f(),
    }
}

/// What the steady bands depend on.
#[derive(Clone, Debug, PartialEq)]
pub struct SteadyKey {
    params: Parameters,
    uncertainty: Uncertainty,
    /// The steady drive (the controls).
    pub control: Control,
    /// Samples.
    pub samples: usize,
}

/// The steady readouts' bands, or why the declaration does not fit the edited model.
pub type SteadyResult = Result<SteadyBands, String>;

/// What the chart's bands depend on.
#[derive(Clone, Debug, PartialEq)]
pub struct ChartKey {
    params: Parameters,
    uncertainty: Uncertainty,
    /// Direction of the turns.
    pub turn: Turn,
    /// Samples per radius.
    pub samples: usize,
}

/// The band of one radius of the chart.
#[derive(Clone, Debug, PartialEq)]
pub struct RadiusBand {
    /// Radius of the CG path, m.
    pub radius: f64,
    /// The speed limit's statistics (m/s) and the governing shares.
    pub band: LimitBand,
}

/// The chart's bands so far (radius after radius; all of [`limits_chart::radii`] when
/// complete).
pub type ChartBands = Vec<RadiusBand>;

/// What the fan depends on.
#[derive(Clone, Debug, PartialEq)]
pub struct FanKey {
    anchor: Anchor,
    uncertainty: Uncertainty,
    /// Simulated time the paths run for from the anchor, s.
    pub horizon: f64,
    /// Samples (paths).
    pub samples: usize,
}

impl FanKey {
    /// Simulated time where the paths start, s.
    #[must_use]
    pub fn anchor_time(&self) -> f64 {
        self.anchor.state.time
    }
}

/// The fan of sample paths.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Fan {
    /// The CG paths on the ground of the samples that ran to the horizon (world frame, m),
    /// in sample order.
    pub paths: Vec<Vec<[f64; 3]>>,
    /// Samples that did not (counted by kind).
    pub failures: Failures,
}

/// The uncertainty switch and its three computations (view and I/O state, not
/// simulation).
pub struct Bands {
    /// The switch (off by default).
    pub on: bool,
    /// Samples of the steady bands.
    pub steady_samples: usize,
    /// Samples per radius of the chart's bands.
    pub chart_samples: usize,
    /// Paths of the fan.
    pub fan_samples: usize,
    /// The steady readouts' bands.
    pub steady: Job<SteadyKey, SteadyResult>,
    /// The Limits chart's bands.
    pub chart: Job<ChartKey, ChartBands>,
    /// The transient fan.
    pub fan: Job<FanKey, Fan>,
}

impl Default for Bands {
    fn default() -> Self {
        Self {
            on: false,
            steady_samples: STEADY_SAMPLES,
            chart_samples: CHART_SAMPLES,
            fan_samples: FAN_PATHS,
            steady: Job::default(),
            chart: Job::default(),
            fan: Job::default(),
        }
    }
}

/// Why the switch is off limits for `sim`: `Some` when the scene declares no
/// `[uncertainty]` (the hover text says so and names `scenes/report_doubts.toml`).
#[must_use]
pub fn unavailable(sim: &Sim) -> Option<&'static str> {
    sim.uncertainty().is_none().then_some(NO_UNCERTAINTY)
}

/// The switch's hover text when the scene declares nothing uncertain.
pub const NO_UNCERTAINTY: &str = "this scene has no [uncertainty] section: nothing is declared \
     uncertain, so there are no bands. scenes/report_doubts.toml declares the report's doubts \
     (the vehicle's assumed values, the soil's scatter); open it, or add an [uncertainty] \
     section to this scene (docs/scene.md)";

impl Bands {
    /// The key of the steady bands for `sim` (steady mode, switch on, a declaration that
    /// fits).
    #[must_use]
    pub fn steady_key(&self, sim: &Sim) -> Option<SteadyKey> {
        if !self.on || sim.mode() != super::Mode::Steady {
            return None;
        }
        let u = sim.uncertainty()?.ok()?;
        Some(SteadyKey {
            params: sim.model().parameters(),
            uncertainty: u,
            control: sim.control(),
            samples: self.steady_samples,
        })
    }

    /// The key of the chart's bands for `sim` (switch on, a declaration that fits).
    #[must_use]
    pub fn chart_key(&self, sim: &Sim) -> Option<ChartKey> {
        if !self.on {
            return None;
        }
        let u = sim.uncertainty()?.ok()?;
        Some(ChartKey {
            params: sim.model().parameters(),
            uncertainty: u,
            turn: sim.turn(),
            samples: self.chart_samples,
        })
    }

    /// The key of the fan for `sim` (transient mode, switch on, a declaration that fits,
    /// a run under way).
    #[must_use]
    pub fn fan_key(&self, sim: &Sim) -> Option<FanKey> {
        if !self.on || sim.mode() != super::Mode::Transient {
            return None;
        }
        let u = sim.uncertainty()?.ok()?;
        let anchor = sim.anchor()?.clone();
        let t0 = anchor.state.time;
        let horizon = if let Some(end) = sim.end_time() {
            (end - t0).max(0.0)
        } else {
            let mut h = FAN_HORIZON;
            while sim.time() - t0 > 0.75 * h && h < FAN_HORIZON_MAX {
                h *= 2.0;
            }
            h
        };
        Some(FanKey {
            anchor,
            uncertainty: u,
            horizon,
            samples: self.fan_samples,
        })
    }

    /// Keeps the three computations current for `sim` (the Limits chart's only while
    /// `chart_open`); returns whether one is under way (the window then repaints soon).
    pub fn update(&mut self, sim: &Sim, chart_open: bool) -> bool {
        let model = sim.model();
        let point = sim.steady().filter(|s| s.converged).cloned();
        let key = self.steady_key(sim).filter(|_| point.is_some());
        let mut busy = self
            .steady
            .update(key, |k| steady_work(model, k, point.clone()));
        let key = self.chart_key(sim).filter(|_| chart_open);
        busy |= self.chart.update(key, |k| chart_work(model, k));
        let key = self.fan_key(sim);
        busy |= self.fan.update(key, fan_work);
        busy
    }

    /// The steady bands for `sim`, if computed.
    #[must_use]
    pub fn steady_for(&self, sim: &Sim) -> Option<&Done<SteadyKey, SteadyResult>> {
        self.steady.for_key(&self.steady_key(sim)?)
    }

    /// The chart's bands for `sim` (possibly partial), if any.
    #[must_use]
    pub fn chart_for(&self, sim: &Sim) -> Option<&Done<ChartKey, ChartBands>> {
        self.chart.for_key(&self.chart_key(sim)?)
    }

    /// The fan for `sim`, if computed.
    #[must_use]
    pub fn fan_for(&self, sim: &Sim) -> Option<&Done<FanKey, Fan>> {
        self.fan.for_key(&self.fan_key(sim)?)
    }

    /// The declaration's problem with the edited model, if any (shown instead of bands).
    #[must_use]
    pub fn misfit(sim: &Sim) -> Option<String> {
        match sim.uncertainty() {
            Some(Err(e)) => Some(format!("[uncertainty] does not fit the values set: {e}")),
            _ => None,
        }
    }

    /// Waits for every computation under way (tests, benchmarks).
    pub fn wait(&mut self) {
        self.steady.wait();
        self.chart.wait();
        self.fan.wait();
    }
}

fn stopper(stop: &AtomicBool) -> impl Fn() -> bool + Sync + '_ {
    move || stop.load(Ordering::Relaxed)
}

fn steady_work(model: &Model, k: &SteadyKey, point: Option<Steady>) -> Work<SteadyResult> {
    let m = model.clone();
    let k = k.clone();
    Box::new(
        move |tx: &Sender<(SteadyResult, bool)>, stop: &AtomicBool| {
            let Some(point) = point else { return };
            let s = stopper(stop);
            let run = Sampling {
                stop: &s,
                ..Sampling::new(k.samples, SEED)
            };
            if let Some(b) = steady_bands(&k.uncertainty, &m, &k.control, &point, &run) {
                // The receiver may be gone (superseded or closed); nothing to do then.
                let _ = tx.send((Ok(b), true));
            }
        },
    )
}

fn chart_work(model: &Model, k: &ChartKey) -> Work<ChartBands> {
    let m = model.clone();
    let k = k.clone();
    Box::new(move |tx: &Sender<(ChartBands, bool)>, stop: &AtomicBool| {
        let opts = LimitOptions::default();
        let base = m.parameters();
        let s = stopper(stop);
        let run = Sampling {
            stop: &s,
            ..Sampling::new(k.samples, SEED)
        };
        let mut out: ChartBands = Vec::new();
        let radii = limits_chart::radii();
        for (i, &r) in radii.iter().enumerate() {
            // The point result is what zero widths report (and only then needed).
            let point = if k.uncertainty.is_zero_width() {
                sample_limit(limits::speed_limit(&m, r, k.turn, &opts)).ok()
            } else {
                None
            };
            let search = |sm: &Model| sample_limit(limits::speed_limit(sm, r, k.turn, &opts));
            let band = at_low_priority(|| limit_band(&k.uncertainty, &base, &run, point, search));
            let Some(band) = band else { return };
            out.push(RadiusBand { radius: r, band });
            if tx.send((out.clone(), i + 1 == radii.len())).is_err() {
                return;
            }
        }
    })
}

/// One sample's path from the anchor to the horizon, or why it has none.
fn fan_path(m: &Model, k: &FanKey, stop: &AtomicBool) -> Result<Vec<[f64; 3]>, Failure> {
    let a = &k.anchor;
    let mut it = Integrator::owned(m.clone(), a.drive.clone(), &a.state, transient_options())
        .map_err(|_| Failure::NoSolution)?;
    let t0 = a.state.time;
    let steps = (k.horizon / FAN_INTERVAL).ceil() as usize;
    let mut path = vec![trail::ground_point(m, &it.solution())];
    for i in 1..=steps {
        if stop.load(Ordering::Relaxed) {
            return Err(Failure::NoSolution);
        }
        let t = (t0 + i as f64 * FAN_INTERVAL).min(t0 + k.horizon);
        it.advance_to(t).map_err(|_| Failure::NoSolution)?;
        let p = trail::ground_point(m, &it.solution());
        if !p.iter().all(|x| x.is_finite()) {
            return Err(Failure::NoSolution);
        }
        path.push(p);
    }
    Ok(path)
}

fn fan_work(k: &FanKey) -> Work<Fan> {
    let k = k.clone();
    Box::new(move |tx: &Sender<(Fan, bool)>, stop: &AtomicBool| {
        let base = k.anchor.params.clone();
        let s = stopper(stop);
        let run = Sampling {
            stop: &s,
            ..Sampling::new(k.samples, SEED)
        };
        let eval = |m: &Model| fan_path(m, &k, stop);
        let out = at_low_priority(|| {
            uncertainty::propagate_until(
                &k.uncertainty,
                &base,
                run.samples,
                run.seed,
                eval,
                run.done,
                run.stop,
            )
        });
        let fan = match out {
            None => return,
            // Every width zero: the point run's own path is the trail; no fan to draw.
            Some(Outcome::Point) => Fan::default(),
            Some(Outcome::Samples(r)) => Fan {
                failures: uncertainty::failures(&r),
                paths: r.into_iter().flatten().collect(),
            },
        };
        let _ = tx.send((fan, true));
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_job_runs_once_per_key_and_a_new_key_stops_the_old_run() {
        let mut j: Job<u32, u32> = Job::default();
        let slow = |k: &u32| -> Work<u32> {
            let k = *k;
            Box::new(move |tx: &Sender<(u32, bool)>, stop: &AtomicBool| {
                while k == 1 && !stop.load(Ordering::Relaxed) {
                    std::thread::sleep(std::time::Duration::from_millis(1));
                }
                let _ = tx.send((k * 10, true));
            })
        };
        assert!(j.update(Some(1), slow));
        assert!(j.update(Some(1), slow), "the same key keeps its run");
        assert!(j.update(Some(2), slow));
        assert_eq!(j.superseded, 1);
        j.wait();
        assert_eq!(j.for_key(&2).map(|d| d.value), Some(20));
        assert!(j.for_key(&1).is_none());
        assert!(
            !j.update(Some(2), slow),
            "a complete result is not computed again"
        );
        assert!(!j.update(None, slow));
    }
}

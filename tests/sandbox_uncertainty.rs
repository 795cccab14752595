//! The sandbox's uncertainty switch under `egui_kittest`: disabled for a scene without
//! `[uncertainty]`; on `scenes/report_doubts.toml` the steady readouts' bands, the Limits
//! chart's bands with the governing shares, the transient fan drawn in the 3D view; zero
//! widths give the point result itself; a change of the inputs stops the run under way.
#![cfg(feature = "gui")]

mod common;
use common::harness_with;
#[path = "common/files.rs"]
mod files;

use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use tracksteer::app::bands::{self, SEED};
use tracksteer::app::ui::bands_ui::SWITCH;
use tracksteer::app::{App, Command, Mode, Sim};
use tracksteer::model::limits::{self, LimitOptions};
use tracksteer::uncertainty::limit::{limit_band, sample_limit};
use tracksteer::uncertainty::steady::OUTPUTS;
use tracksteer::uncertainty::{Sampling, Stats};

fn doubts() -> Sim {
    Sim::load(&files::scene("report_doubts.toml")).expect("report_doubts loads")
}

/// `report_doubts.toml` with every declared width zero (`relative = 0`), in a scratch file.
fn zero_width() -> Sim {
    let text = std::fs::read_to_string(files::scene("report_doubts.toml")).expect("read");
    let mut out = String::new();
    let mut inside = false;
    for line in text.lines() {
        if line.starts_with('[') {
            inside = line.trim() == "[uncertainty]";
        }
        if inside && line.starts_with('"') {
            let key = line.split('=').next().unwrap_or("").trim();
            out.push_str(key);
            out.push_str(" = { relative = 0 }\n");
        } else {
            out.push_str(line);
            out.push('\n');
        }
    }
    let dir = files::fresh_dir("uq-zero");
    let p = dir.join("zero.toml");
    std::fs::write(&p, out).expect("write");
    let sim = Sim::load(&p).expect("the zero-width scene loads");
    let u = sim.uncertainty().expect("declared").expect("fits");
    assert!(u.is_zero_width() && !u.entries().is_empty());
    sim
}

/// Turns the switch on by clicking it, and waits for the bands.
fn switch_on(h: &mut Harness<'static, App>) {
    h.step();
    h.state_mut().io.charts.wait();
    h.step();
    // The numbers panel's switch (the Limits window, when open, has the same one).
    h.query_all_by_label(SWITCH)
        .next()
        .expect("the switch")
        .click();
    h.step();
    assert!(h.state().io.bands.on, "the switch turns the bands on");
    settle(h);
}

/// Waits for every background computation, then lets the window settle.
fn settle(h: &mut Harness<'static, App>) {
    h.state_mut().io.charts.wait();
    h.state_mut().io.limit.wait();
    h.state_mut().io.bands.wait();
    h.step();
    h.state_mut().io.bands.wait();
    h.run();
}

fn ordered(s: &Stats, what: &str) {
    assert!(
        s.p05 <= s.p50 && s.p50 <= s.p95 && s.p05.is_finite() && s.p95.is_finite(),
        "{what}: {s:?}"
    );
}

#[test]
fn the_switch_is_disabled_for_a_scene_without_uncertainty() {
    let mut h = harness_with(Sim::default_scene().expect("default scene"));
    h.run();
    let node = h.get_by_label(SWITCH);
    assert!(node.accesskit_node().is_disabled(), "{node:?}");
    node.click();
    h.run();
    assert!(!h.state().io.bands.on);
    let why = bands::unavailable(&h.state().sim).expect("unavailable");
    assert!(why.contains("scenes/report_doubts.toml"), "{why}");
    // With a declaration the same switch is enabled.
    let mut h = harness_with(doubts());
    h.run();
    assert!(!h.get_by_label(SWITCH).accesskit_node().is_disabled());
    assert!(!h.state().io.bands.on, "off by default");
}

#[test]
fn report_doubts_gives_ordered_steady_bands_with_the_failures_counted() {
    let mut h = harness_with(doubts());
    switch_on(&mut h);
    let app = h.state();
    let d = app.io.bands.steady_for(&app.sim).expect("steady bands");
    eprintln!(
        "steady bands: {} samples in {:.0} ms (change to ready)",
        bands::STEADY_SAMPLES,
        1e3 * d.elapsed_s
    );
    let b = d.value.as_ref().expect("the declaration fits");
    assert_eq!((b.samples, b.seed), (bands::STEADY_SAMPLES, SEED));
    for key in ["speed", "radius", "yaw_rate", "power_total", "side_slip"] {
        let s = b.get(key).unwrap_or_else(|| panic!("{key} has a band"));
        ordered(s, key);
        assert_eq!(
            s.count + b.failures.total(),
            b.samples,
            "{key}: every sample counted"
        );
    }
    let p = b.get("power_total").expect("power");
    assert!(p.p95 > p.p05, "the doubts spread the power: {p:?}");
    // The numbers panel shows the ranges and the status line with the failures.
    let status = format!("5-95 % over {} samples (seed {SEED})", b.samples);
    let _ = h.get_by_label_contains(&status);
    let _ = h.get_by_label_contains(&b.failures.summary(b.samples));
    let power = tracksteer::app::ui::bands_ui::range_text("power total", b, app.view.units)
        .expect("power range");
    let _ = h.get_by_label(&power);
    // The report's scene is a radius drive: its speed is set, and says so.
    let speed =
        tracksteer::app::ui::bands_ui::range_text("speed", b, app.view.units).expect("speed range");
    assert_eq!(speed, "set by the drive");
    // The same as the library's own run of `steady --samples 200 --seed 1` from this state.
    let sim = &h.state().sim;
    let u = sim.uncertainty().expect("declared").expect("fits");
    let point = sim.steady().expect("steady");
    let again = tracksteer::uncertainty::steady::steady_bands(
        &u,
        sim.model(),
        &sim.control(),
        point,
        &Sampling::new(bands::STEADY_SAMPLES, SEED),
    )
    .expect("not stopped");
    assert_eq!(again.get("speed"), b.get("speed"));
    assert_eq!(again.failures, b.failures);
}

#[test]
fn zero_widths_give_the_point_result_exactly() {
    let mut h = harness_with(zero_width());
    switch_on(&mut h);
    let app = h.state();
    let sol = app.sim.solution();
    let b = app
        .io
        .bands
        .steady_for(&app.sim)
        .and_then(|d| d.value.as_ref().ok())
        .expect("bands");
    assert_eq!(b.failures.total(), 0);
    for o in &OUTPUTS {
        if let Some(x) = (o.get)(app.sim.model(), sol) {
            assert_eq!(b.get(o.key), Some(&Stats::point(x)), "{}", o.key);
        }
    }
    // The chart's band at zero width is each radius's point limit.
    h.state_mut().io.bands.chart_samples = 4;
    h.state_mut().io.charts_open = true;
    h.step();
    settle(&mut h);
    let app = h.state();
    let c = app.io.bands.chart_for(&app.sim).expect("chart bands");
    assert!(c.complete);
    let first = &c.value[0];
    let point = limits::speed_limit(
        app.sim.model(),
        first.radius,
        app.sim.turn(),
        &LimitOptions::default(),
    )
    .expect("a limit");
    assert_eq!(first.band.speed, Some(Stats::point(point.speed)));
    assert_eq!(first.band.governing.get(point.governing.name()), Some(&1.0));
}

#[test]
fn the_limits_chart_gets_a_band_and_the_governing_shares_per_radius() {
    let mut h = harness_with(doubts());
    switch_on(&mut h);
    h.state_mut().io.bands.chart_samples = 6;
    h.state_mut().io.charts_open = true;
    h.step();
    settle(&mut h);
    let app = h.state();
    let d = app.io.bands.chart_for(&app.sim).expect("chart bands");
    eprintln!(
        "chart bands: {} radii x 6 samples in {:.1} s",
        d.value.len(),
        d.elapsed_s
    );
    assert!(d.complete);
    assert_eq!(d.value.len(), tracksteer::app::limits_chart::RADII);
    let mut with = 0;
    for r in &d.value {
        let total: f64 = r.band.governing.values().sum();
        assert!((total - 1.0).abs() < 1e-12, "{:?}", r.band.governing);
        if let Some(s) = &r.band.speed {
            ordered(s, "speed limit");
            with += 1;
        }
    }
    assert!(with >= 15, "most radii have a band");
    // Each radius's band is `limit --samples 6 --seed 1` there: the same function.
    let sim = &app.sim;
    let u = sim.uncertainty().expect("declared").expect("fits");
    let r = d.value[3].radius;
    let opts = LimitOptions::default();
    let turn = sim.turn();
    let again = limit_band(
        &u,
        &sim.model().parameters(),
        &Sampling::new(6, SEED),
        None,
        |m| sample_limit(limits::speed_limit(m, r, turn, &opts)),
    )
    .expect("not stopped");
    assert_eq!(again, d.value[3].band);
    let _ = h.get_by_label_contains("band: 20 radii x 6 samples (seed 1)");
    // A change of the model stops the run under way and starts one for the new model.
    let before = h.state().io.bands.chart.superseded;
    h.state_mut().push(Command::SetParam {
        key: "soil.a",
        value: 6.0 * tracksteer::units::PSI,
    });
    h.step();
    h.state_mut().push(Command::SetParam {
        key: "soil.a",
        value: 6.2 * tracksteer::units::PSI,
    });
    h.step();
    assert_eq!(h.state().io.bands.chart.superseded, before + 1);
    let app = h.state();
    assert!(
        app.io.bands.chart_for(&app.sim).is_none(),
        "no band of another model is shown"
    );
}

#[test]
fn a_transient_run_draws_a_fan_of_sample_paths_in_the_view() {
    let mut h = harness_with(doubts());
    h.state_mut().io.bands.fan_samples = 8;
    h.state_mut().push(Command::SetMode(Mode::Transient));
    h.run();
    let lines_off = h.state_mut().draw_list().lines.len();
    switch_on(&mut h);
    let app = h.state();
    let d = app.io.bands.fan_for(&app.sim).expect("a fan");
    eprintln!("fan: {} paths in {:.1} s", d.value.paths.len(), d.elapsed_s);
    assert!(d.value.paths.len() + d.value.failures.total() == 8);
    assert!(d.value.paths.len() >= 6, "{:?}", d.value.failures);
    let ends: Vec<[f64; 3]> = d
        .value
        .paths
        .iter()
        .map(|p| *p.last().expect("points"))
        .collect();
    for p in &d.value.paths {
        assert!(p.len() > 10 && p.iter().flatten().all(|x| x.is_finite()));
    }
    let spread = ends
        .iter()
        .map(|e| (e[0] - ends[0][0]).hypot(e[1] - ends[0][1]))
        .fold(0.0, f64::max);
    assert!(spread > 0.5, "the paths spread: {spread} m");
    let points: usize = d.value.paths.iter().map(|p| 2 * (p.len() - 1)).sum();
    let lines_on = h.state_mut().draw_list().lines.len();
    assert_eq!(lines_on, lines_off + points, "the fan is drawn in the view");
    let _ = h.get_by_label_contains("fan: ");
    common::render(&mut h, "the fan");
}

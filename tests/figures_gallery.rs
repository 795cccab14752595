//! The figure gallery in `docs/figures/` is what `tracksteer figures` makes now: the same
//! files, the same index, every CSV's numbers within the solver's tolerance and every
//! picture drawn the same. After a deliberate change, look at the new figures and rewrite
//! the gallery with `UPDATE_FIGURES=1 cargo test --test figures_gallery`.

#[path = "common/cli.rs"]
mod cli;
#[path = "common/files.rs"]
mod files;

use std::collections::BTreeSet;
use std::path::Path;

/// The command that makes the gallery (with `--out docs/figures`): every figure with the
/// 5-95 % band of 32 samples of its scene's doubts.
const GALLERY_COMMAND: [&str; 5] = ["figures", "--samples", "32", "--seed", "1"];

/// The gallery's folder.
fn gallery() -> std::path::PathBuf {
    files::root().join("docs").join("figures")
}

/// The files the command writes (the catalog beside them is its input).
fn made(dir: &Path) -> BTreeSet<String> {
    std::fs::read_dir(dir)
        .expect("a folder")
        .map(|e| {
            e.expect("an entry")
                .file_name()
                .to_string_lossy()
                .into_owned()
        })
        .filter(|n| n != "catalog.toml")
        .collect()
}

/// Whether the file `name` has the extension `ext`.
fn is(name: &str, ext: &str) -> bool {
    Path::new(name).extension().is_some_and(|e| e == ext)
}

/// A CSV's lines: comment and header lines as text, data rows as their cells.
fn csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut head = Vec::new();
    let mut rows = Vec::new();
    for line in text.lines() {
        // The series name may hold commas (quoted): x and y are the last two cells.
        let mut cells: Vec<String> = line.rsplitn(3, ',').map(str::to_owned).collect();
        cells.reverse();
        if cells.len() == 3 && cells[1].parse::<f64>().is_ok() {
            rows.push(cells);
        } else {
            head.push(line.to_owned());
        }
    }
    (head, rows)
}

/// Two numbers agree to the solver's tolerance: 1e-6 relative, or 1e-9 of the column's
/// scale (a value near zero in a column of hundreds).
fn close(a: f64, b: f64, scale: f64) -> bool {
    (a - b).abs() <= 1e-6 * a.abs().max(b.abs()) + 1e-9 * scale
}

/// The RGB pixels of a PNG (palette pictures expanded) and its size.
fn pixels(path: &Path) -> (u32, u32, Vec<u8>) {
    let mut d = png::Decoder::new(std::io::BufReader::new(
        std::fs::File::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display())),
    ));
    d.set_transformations(png::Transformations::EXPAND);
    let mut r = d.read_info().expect("a PNG");
    let mut buf = vec![0; r.output_buffer_size().expect("a size")];
    let info = r.next_frame(&mut buf).expect("pixels");
    let ch = info.color_type.samples();
    let rgb = buf
        .chunks_exact(ch)
        .take(info.width as usize * info.height as usize)
        .flat_map(|p| [p[0], p[1], p[2]])
        .collect();
    (info.width, info.height, rgb)
}

#[test]
fn the_gallery_is_what_the_command_makes() {
    let dir = files::fresh_dir("figures-gallery");
    // From the top folder, as the index's commands are written (`scenes/...`).
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_tracksteer"))
        .args(GALLERY_COMMAND)
        .args(["--out", &dir.display().to_string()])
        .current_dir(files::root())
        .output()
        .expect("runs");
    cli::assert_exit(&out, 0);
    if std::env::var_os("UPDATE_FIGURES").is_some() {
        for name in made(&gallery()) {
            std::fs::remove_file(gallery().join(name)).expect("removes an old figure");
        }
        for name in made(&dir) {
            std::fs::copy(dir.join(&name), gallery().join(&name)).expect("copies a figure");
        }
        return;
    }
    let (want, got) = (made(&gallery()), made(&dir));
    assert_eq!(
        want, got,
        "docs/figures/ holds other files than the command writes; look at the figures and rerun with UPDATE_FIGURES=1"
    );
    assert!(got.iter().filter(|n| is(n, "png")).count() >= 40);
    let read = |d: &Path, n: &str| std::fs::read_to_string(d.join(n)).expect("the index");
    assert_eq!(
        read(&gallery(), "index.md"),
        read(&dir, "index.md"),
        "docs/figures/index.md is not the command's; rerun with UPDATE_FIGURES=1"
    );
    let mut pictures = 0;
    for name in &got {
        let (a, b) = (gallery().join(name), dir.join(name));
        if is(name, "csv") {
            let ((ha, ra), (hb, rb)) = (csv(&a), csv(&b));
            assert_eq!(ha, hb, "{name}: the header");
            assert_eq!(ra.len(), rb.len(), "{name}: the number of rows");
            let num = |s: &str| {
                s.parse::<f64>()
                    .unwrap_or_else(|e| panic!("{name}: {s}: {e}"))
            };
            for col in 1..3 {
                let scale = ra.iter().map(|r| num(&r[col]).abs()).fold(0.0, f64::max);
                for (x, y) in ra.iter().zip(&rb) {
                    assert_eq!(x[0], y[0], "{name}: the series");
                    let (p, q) = (num(&x[col]), num(&y[col]));
                    assert!(close(p, q, scale), "{name}: {p} committed, {q} now");
                }
            }
        } else if is(name, "png") {
            let ((wa, ha, pa), (wb, hb, pb)) = (pixels(&a), pixels(&b));
            assert_eq!((wa, ha), (wb, hb), "{name}: the size");
            let differ = pa
                .chunks_exact(3)
                .zip(pb.chunks_exact(3))
                .filter(|(p, q)| p.iter().zip(*q).any(|(x, y)| x.abs_diff(*y) > 24))
                .count();
            // A curve moved by a pixel changes a few hundred of the 540 000 pixels; a
            // stale figure (another curve, axis or label) changes thousands.
            assert!(
                differ <= 2_000,
                "{name}: {differ} pixels differ from the committed picture; look at both and rerun with UPDATE_FIGURES=1"
            );
            pictures += 1;
        }
    }
    assert!(pictures >= 40);
    // The gallery stays light: under 5 MB in all.
    let bytes: u64 = want
        .iter()
        .map(|n| std::fs::metadata(gallery().join(n)).expect("a file").len())
        .sum();
    assert!(bytes < 5_000_000, "docs/figures/ holds {bytes} bytes");
}

/// The rows `(series, x, y)` of a figure's CSV.
fn rows(path: &Path) -> Vec<(String, f64, f64)> {
    csv(path)
        .1
        .into_iter()
        .map(|r| {
            let num = |s: &str| s.parse::<f64>().expect("a number");
            (r[0].trim_matches('"').to_owned(), num(&r[1]), num(&r[2]))
        })
        .collect()
}

/// `figures --samples` draws the commands' own bands: Figure 93's is `simulate --samples`'s
/// speed band, Figure 110's the speed limit's band of `limit --samples` at the same radius
/// (the same seed, so the same samples); the path gets sample paths.
#[test]
fn the_bands_are_the_commands_own() {
    let dir = files::fresh_dir("figures-bands");
    let run = run_top;
    let out_dir = dir.display().to_string();
    let out = run(&[
        "figures",
        "--out",
        &out_dir,
        "--only",
        "fig093,fig096,fig110",
        "--samples",
        "6",
        "--seed",
        "3",
    ]);
    cli::assert_exit(&out, 0);
    let sim = run(&[
        "simulate",
        "scenes/test140_fourier.toml",
        "--samples",
        "6",
        "--seed",
        "3",
        "--json",
    ]);
    cli::assert_exit(&sim, 0);
    let v = cli::stdout_json(&sim);
    let p05 = v["uncertainty"]["bands"]["speed"]["p05"]
        .as_array()
        .expect("a band")
        .clone();
    let low: Vec<(String, f64, f64)> = rows(&dir.join("fig093.csv"))
        .into_iter()
        .filter(|r| r.0.starts_with("5 %"))
        .collect();
    assert_eq!(low.len(), p05.len());
    let ft = 0.3048;
    for (r, want) in low.iter().zip(&p05) {
        let want = want.as_f64().expect("a number");
        assert!(
            (r.2 * ft - want).abs() <= 1e-9 * want.abs().max(1.0),
            "{r:?} against {want}"
        );
    }
    let high: Vec<f64> = rows(&dir.join("fig093.csv"))
        .into_iter()
        .filter(|r| r.0.starts_with("95 %"))
        .map(|r| r.2)
        .collect();
    assert!(low.iter().zip(&high).all(|(l, h)| l.2 <= *h + 1e-12));
    // Figure 110 at 65 ft against `limit --samples`.
    let lim = run(&[
        "limit",
        "scenes/report_steady_R064ft.toml",
        "--radius",
        "65ft",
        "--samples",
        "6",
        "--seed",
        "3",
        "--json",
    ]);
    cli::assert_exit(&lim, 0);
    let want = cli::f(
        &cli::stdout_json(&lim)["limits"][0],
        "uncertainty.speed_limit.p05",
    );
    let at65 = rows(&dir.join("fig110.csv"))
        .into_iter()
        .find(|r| r.0.starts_with("5 %") && (r.1 - 65.0).abs() < 1e-9)
        .expect("the band at 65 ft");
    assert!((at65.2 * ft - want).abs() < 1e-9, "{at65:?} against {want}");
    assert!(
        rows(&dir.join("fig096.csv"))
            .iter()
            .any(|r| r.0.starts_with("sample paths"))
    );
}

/// Runs `tracksteer args...` from the top folder.
fn run_top(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_tracksteer"))
        .args(args)
        .current_dir(files::root())
        .output()
        .expect("runs")
}

/// With `--samples`, a figure without a band says why in the index; too few samples is
/// bad input.
#[test]
fn a_figure_without_a_band_says_why() {
    let dir = files::fresh_dir("figures-no-band");
    let out_dir = dir.display().to_string();
    let out = run_top(&[
        "figures",
        "--out",
        &out_dir,
        "--only",
        "fig092,fig093,fig011",
        "--samples",
        "3",
    ]);
    cli::assert_exit(&out, 0);
    let index = std::fs::read_to_string(dir.join("index.md")).expect("the index");
    let line = |n: &str| {
        index
            .lines()
            .find(|l| l.starts_with(&format!("| {n} |")))
            .unwrap_or_else(|| panic!("figure {n} in the index"))
            .to_owned()
    };
    assert!(
        line("93").contains("band: 5-95 % over 3 samples"),
        "{}",
        line("93")
    );
    assert!(
        line("92").contains("no band: the track speeds are the input"),
        "{}",
        line("92")
    );
    assert!(
        line("11").contains("no band: a soil file declares no doubts"),
        "{}",
        line("11")
    );
    // Too few samples is bad input.
    let bad = run_top(&["figures", "--out", &out_dir, "--samples", "1"]);
    cli::assert_exit(&bad, 2);
    assert!(
        cli::stderr(&bad).contains("--samples 1: must be in [2,"),
        "{}",
        cli::stderr(&bad)
    );
}

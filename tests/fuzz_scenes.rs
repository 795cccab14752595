//! In-process fuzzing of the scene path: the shipped scenes mutated (values, units, types,
//! keys, truncation, bytes) with a fixed seed, each mutant read, compiled and, when it
//! compiles, solved (a steady state, or a short transient run). The contract checked on
//! every case:
//!
//! - no panic;
//! - a refused scene names its file and either a place (line and column, or the `--set`
//!   argument) or the field concerned;
//! - a solve ends (the solvers' work budgets), and a result it calls converged is finite.
//!
//! `TRACKSTEER_FUZZ_CASES=N` runs N cases instead of the default (a longer run by hand).

use std::path::Path;

use tracksteer::model::steady;
use tracksteer::model::transient::{self, TransientOptions};
use tracksteer::scene::read::read_text;
use tracksteer::scene::{Scene, SceneDrive, SceneError};

/// splitmix64: a small, fixed, well-mixed generator (no dependency, same stream everywhere).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        usize::try_from(self.next() % (n.max(1) as u64)).unwrap_or(0)
    }
    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }
}

const NUMBERS: &[&str] = &[
    "0",
    "-1",
    "1e308",
    "-1e308",
    "5e-324",
    "1e-300",
    "nan",
    "inf",
    "-inf",
    "1e3",
    "0.001",
    "123456789012345678901234567890",
    "3",
    "-0.0",
    "2.5e2",
];
const UNITS: &[&str] = &[
    "m", "in", "ft", "psi", "kPa", "lbf", "N", "kW", "hp", "deg", "rad", "s", "Hz", "m/s", "ft/s",
    "s/in", "psi/in", "1/psi", "kg m^2", "furlong", "", "m/s/s", "%",
];
const VALUES: &[&str] = &[
    "true",
    "[]",
    "[1, 2]",
    "{}",
    "{ a = 1 }",
    "\"\"",
    "\"x\"",
    "1979-05-27",
    "'6.5'",
];

/// One mutation of `text`.
fn mutate(text: &str, rng: &mut Rng) -> Vec<u8> {
    let lines: Vec<&str> = text.lines().collect();
    let value_lines: Vec<usize> = lines
        .iter()
        .enumerate()
        .filter(|(_, l)| l.contains('=') && !l.trim_start().starts_with('#'))
        .map(|(i, _)| i)
        .collect();
    let mut out: Vec<String> = lines.iter().map(|l| (*l).to_owned()).collect();
    let i = *rng.pick(&value_lines);
    let (key, _) = out[i].split_once('=').map_or(("", ""), |(k, v)| (k, v));
    let key = key.to_owned();
    match rng.below(9) {
        // A number, with or without a unit.
        0 | 1 => {
            let n = rng.pick(NUMBERS);
            let u = rng.pick(UNITS);
            out[i] = if u.is_empty() || rng.below(3) == 0 {
                format!("{key}= {n}")
            } else {
                format!("{key}= \"{n} {u}\"")
            };
        }
        // A value of another type.
        2 => out[i] = format!("{key}= {}", rng.pick(VALUES)),
        // The key dropped.
        3 => {
            out.remove(i);
        }
        // The key misspelt.
        4 => out[i] = format!("{}x {}", key.trim_end(), out[i][key.len()..].to_owned()),
        // The line doubled.
        5 => {
            let l = out[i].clone();
            out.insert(i, l);
        }
        // A unit swapped for another.
        6 => {
            let u = rng.pick(UNITS);
            if let Some(q) = out[i].rfind(' ') {
                let (head, _) = out[i].split_at(q);
                out[i] = format!("{head} {u}\"");
            }
        }
        // Truncated somewhere.
        7 => {
            let joined = out.join("\n");
            let cut = rng.below(joined.len());
            return joined.as_bytes()[..cut].to_vec();
        }
        // Random bytes spliced in.
        _ => {
            let joined = out.join("\n");
            let mut bytes = joined.into_bytes();
            let at = rng.below(bytes.len());
            for _ in 0..=rng.below(4) {
                bytes.insert(at, rng.next() as u8);
            }
            return bytes;
        }
    }
    out.join("\n").into_bytes()
}

/// A refused scene must say where: its file, and a place or a field.
fn check_located(e: &SceneError, file: &str, case: usize) {
    assert_eq!(e.file, file, "case {case}: {e}");
    assert!(
        e.place.is_some() || e.field.is_some(),
        "case {case}: an error with neither place nor field: {e}"
    );
    let text = e.to_string();
    assert!(
        !text.contains("NaN") || text.to_ascii_lowercase().contains("nan"),
        "case {case}: {text}"
    );
}

fn finite_solution(s: &tracksteer::model::Solution) -> bool {
    s.velocity.iter().all(|v| v.is_finite())
        && s.yaw_rate.is_finite()
        && s.pose.iter().all(|v| v.is_finite())
        && s.power_total().is_finite()
        && s.tracks
            .iter()
            .all(|t| t.speed.is_finite() && t.tension.is_finite() && t.normal_load.is_finite())
}

#[test]
fn mutated_scenes_keep_the_contract() {
    let cases: usize = std::env::var("TRACKSTEER_FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(4_000);
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes");
    let mut scenes: Vec<_> = std::fs::read_dir(&dir)
        .expect("scenes/")
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    scenes.sort();
    let texts: Vec<(std::path::PathBuf, String)> = scenes
        .iter()
        .map(|p| (p.clone(), read_text(p).expect("a shipped scene reads")))
        .collect();
    let mut rng = Rng(0x7261_636b_7374_6565);
    let (mut refused, mut solved, mut unsolved) = (0, 0, 0);
    for case in 0..cases {
        let (path, text) = rng.pick(&texts);
        let bytes = mutate(text, &mut rng);
        let file = path.display().to_string();
        let Ok(text) = String::from_utf8(bytes) else {
            // Invalid UTF-8 is refused when the file is read (tests/cli_input.rs, and
            // scene::read's own tests place it by line and byte).
            refused += 1;
            continue;
        };
        let scene = match Scene::parse(&text, path, &[]) {
            Ok(s) => s,
            Err(e) => {
                check_located(&e, &file, case);
                refused += 1;
                continue;
            }
        };
        let compiled = match scene.compile() {
            Ok(c) => c,
            Err(e) => {
                check_located(&e, &file, case);
                refused += 1;
                continue;
            }
        };
        match &compiled.drive {
            SceneDrive::Steady(d) => match steady::solve(&compiled.model, d, None) {
                Ok(st) => {
                    assert!(
                        finite_solution(&st.solution),
                        "case {case}: a converged steady state is not finite:\n{text}"
                    );
                    solved += 1;
                }
                Err(_) => unsolved += 1,
            },
            SceneDrive::Transient(t) => {
                let opts = TransientOptions::default();
                match transient::simulate(&compiled.model, &t.drive, &t.initial, 0.5, 0.25, &opts) {
                    Ok(run) => {
                        assert!(
                            run.samples.iter().all(finite_solution),
                            "case {case}: a completed run is not finite:\n{text}"
                        );
                        solved += 1;
                    }
                    Err(_) => unsolved += 1,
                }
            }
        }
    }
    println!("{cases} cases: {refused} refused, {solved} solved, {unsolved} without a solution");
    assert!(
        refused > cases / 10 && solved > cases / 10,
        "the mutations are too tame or too wild"
    );
}

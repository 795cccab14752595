//! The README and the guide (`docs/guide/`) say what works, and it does: every command in
//! their `sh` blocks runs (each in a folder of its own, with the shipped scenes beside it)
//! and ends with the exit code its comment names (`# exit 3: ...`; else 0), having
//! written the files it names; every inline `tracksteer ...` span names a command; every
//! relative link of the project's Markdown resolves, to a file and to a heading.
//!
//! The sandbox's commands open the window for three frames
//! (`TRACKSTEER_QUIT_AFTER_FRAMES`) when there is a display; without one they must exit 2
//! naming `tracksteer render`. CI (`TRACKSTEER_REQUIRE_GPU=1`) starts Xvfb and requires
//! both the display and the GPU adapter.
#![cfg(unix)]

#[path = "common/files.rs"]
mod files;

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// The Markdown files whose commands are run.
fn command_files() -> Vec<PathBuf> {
    let mut v = vec![files::root().join("README.md")];
    v.extend(markdown_in(&files::root().join("docs").join("guide")));
    v
}

/// The `.md` files in `dir`, sorted.
fn markdown_in(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.expect("an entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    v.sort();
    v
}

/// The project's Markdown files whose links are checked.
fn linked_files() -> Vec<PathBuf> {
    let root = files::root();
    let mut v: Vec<PathBuf> = ["README.md", "ARCHITECTURE.md", "BENCHMARKS.md"]
        .iter()
        .map(|n| root.join(n))
        .collect();
    v.extend(markdown_in(&root.join("docs")));
    v.extend(markdown_in(&root.join("docs").join("guide")));
    v.extend(markdown_in(&root.join("docs").join("figures")));
    v.push(root.join("python").join("README.md"));
    v
}

/// A file's text with a name relative to the top folder, for messages.
fn read(path: &Path) -> (String, String) {
    let name = path
        .strip_prefix(files::root())
        .unwrap_or(path)
        .display()
        .to_string();
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{name}: {e}"));
    (name, text)
}

/// The lines (1-based number, text) of each fenced block of `lang` in `text`; lines that
/// end in `\` are joined with the next.
fn fenced(text: &str, lang: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    let mut inside: Option<bool> = None;
    let mut pending: Option<(usize, String)> = None;
    for (i, line) in text.lines().enumerate() {
        let t = line.trim_start();
        if let Some(rest) = t.strip_prefix("```") {
            inside = match inside {
                None => Some(rest.trim() == lang),
                Some(_) => None,
            };
            continue;
        }
        if inside != Some(true) {
            continue;
        }
        let (n, mut acc) = pending.take().unwrap_or((i + 1, String::new()));
        acc.push_str(line.trim_end_matches('\\'));
        if line.ends_with('\\') {
            acc.push(' ');
            pending = Some((n, acc));
        } else if !acc.trim().is_empty() {
            out.push((n, acc));
        }
    }
    out
}

/// `line` split at its first `#` comment outside quotes (a `#` that starts a word).
fn split_comment(line: &str) -> (&str, &str) {
    let mut quote: Option<char> = None;
    let mut prev = ' ';
    for (i, c) in line.char_indices() {
        match (quote, c) {
            (None, '"' | '\'') => quote = Some(c),
            (Some(q), _) if c == q => quote = None,
            (None, '#') if prev.is_whitespace() => return (line[..i].trim(), &line[i + 1..]),
            _ => {}
        }
        prev = c;
    }
    (line.trim(), "")
}

/// The exit code a comment names (`exit 3: ...`), else 0.
fn expected_exit(comment: &str) -> i32 {
    comment
        .split("exit ")
        .nth(1)
        .and_then(|r| r.chars().next())
        .and_then(|c| c.to_digit(10))
        .map_or(0, |d| i32::try_from(d).unwrap_or(0))
}

/// Programs in the documents' `sh` blocks that this test does not run, and why.
const NOT_RUN: &[(&str, &str)] = &[
    (
        "apt-get",
        "installs system packages (.ci/run installs what the build and tests need)",
    ),
    (
        "pip",
        ".ci/run installs ./python into a fresh venv, and pytest runs the guide's Python block",
    ),
    (
        "python3",
        "makes a venv for the Rerun SDK's decoder (network; not part of the build)",
    ),
    (
        "rerun",
        "the Rerun viewer, a program of its own (the recording it opens is made here)",
    ),
    (
        "Xvfb",
        "starts a virtual display (.ci/run starts one for this test)",
    ),
    ("export", "sets up the display"),
    ("unset", "sets up the display"),
];

/// One command of a document.
#[derive(Debug, Clone)]
struct Doc {
    place: String,
    line: String,
    exit: i32,
}

/// The words of `cmd` after its leading `NAME=value` assignments.
fn program_words(cmd: &str) -> Vec<&str> {
    cmd.split_whitespace()
        .skip_while(|w| {
            w.split_once('=').is_some_and(|(k, _)| {
                !k.is_empty() && k.chars().all(|c| c.is_ascii_uppercase() || c == '_')
            })
        })
        .collect()
}

/// `cargo run --release -- ARGS` and `cargo run --release` written as `tracksteer ARGS`.
fn as_tracksteer(cmd: &str) -> Option<String> {
    let words = program_words(cmd);
    let start = cmd.find(words.first()?)?;
    let (env, rest) = cmd.split_at(start);
    if let Some(args) = rest.strip_prefix("cargo run --release -- ") {
        return Some(format!("{env}tracksteer {args}"));
    }
    if rest.trim() == "cargo run --release" {
        return Some(format!("{env}tracksteer"));
    }
    rest.starts_with("tracksteer").then(|| cmd.to_owned())
}

/// Whether `w` names a scene file.
fn is_toml(w: &str) -> bool {
    Path::new(w).extension().is_some_and(|e| e == "toml")
}

/// Whether `tracksteer ARGS` opens the sandbox: no arguments, `sandbox`, or a scene.
fn is_sandbox(words: &[&str]) -> bool {
    match words.get(1) {
        None => true,
        Some(w) => *w == "sandbox" || is_toml(w),
    }
}

/// The files a command names as its output, relative to its folder.
fn outputs(words: &[&str]) -> Vec<String> {
    let mut v = Vec::new();
    for pair in words.windows(2) {
        if matches!(pair[0], "-o" | "--out" | ">") {
            v.push(pair[1].trim_matches('"').to_owned());
        }
    }
    v
}

/// A folder for one command: the top folder's `scenes` and `assets` linked in (read
/// only: no documented command writes there; one that writes `docs/figures` writes a
/// folder of its own here), and `bin/tracksteer` the binary under test.
fn workspace(k: usize) -> PathBuf {
    let dir = files::fresh_dir(&format!("docs-command-{k:02}"));
    for name in ["scenes", "assets"] {
        std::os::unix::fs::symlink(files::root().join(name), dir.join(name)).expect("links");
    }
    std::fs::create_dir(dir.join("bin")).expect("bin");
    std::os::unix::fs::symlink(
        env!("CARGO_BIN_EXE_tracksteer"),
        dir.join("bin").join("tracksteer"),
    )
    .expect("links the binary");
    for sub in ["home", "data", "config", "runtime"] {
        std::fs::create_dir(dir.join(sub)).expect("a folder");
    }
    dir
}

fn has_display() -> bool {
    ["DISPLAY", "WAYLAND_DISPLAY"]
        .iter()
        .any(|v| std::env::var_os(v).is_some_and(|s| !s.is_empty()))
}

fn require_gpu() -> bool {
    std::env::var_os("TRACKSTEER_REQUIRE_GPU").is_some_and(|v| v == "1")
}

/// Runs one command; `Err` says what went wrong, `Ok` what was done (or skipped).
fn run_one(k: usize, doc: &Doc, cmd: &str) -> Result<String, String> {
    let dir = workspace(k);
    let words = program_words(cmd);
    let sandbox = is_sandbox(&words);
    let bin = dir.join("bin");
    let path = format!(
        "{}:{}",
        bin.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let mut c = Command::new("sh");
    c.arg("-c")
        .arg(cmd)
        .current_dir(&dir)
        .env("PATH", path)
        .env("HOME", dir.join("home"))
        .env("XDG_DATA_HOME", dir.join("data"))
        .env("XDG_CONFIG_HOME", dir.join("config"))
        .env("XDG_RUNTIME_DIR", dir.join("runtime"))
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    std::fs::set_permissions(
        dir.join("runtime"),
        std::os::unix::fs::PermissionsExt::from_mode(0o700),
    )
    .map_err(|e| e.to_string())?;
    if sandbox && !cmd.contains("TRACKSTEER_QUIT_AFTER_FRAMES") {
        c.env("TRACKSTEER_QUIT_AFTER_FRAMES", "3");
    }
    let out = run_with_timeout(c, Duration::from_mins(10)).map_err(|e| format!("{e}"))?;
    let code = out.status.code().unwrap_or(-1);
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    let fail = |why: String| Err(format!("{why}\n  stderr: {}", stderr.trim()));
    if stderr.contains("panicked") {
        return fail("panicked".into());
    }
    if stdout.contains("NaN") {
        return fail("printed NaN".into());
    }
    if sandbox && !has_display() {
        if require_gpu() {
            return fail("no display here, and CI must open the sandbox: start Xvfb".into());
        }
        return if code == 2 && stderr.contains("no display") && stderr.contains("tracksteer render")
        {
            Ok("SKIPPED the window (no display): it exits 2 and names `tracksteer render`".into())
        } else {
            fail(format!(
                "without a display: exit {code}, not 2 with the alternatives"
            ))
        };
    }
    if !require_gpu() && code == 2 && stderr.contains("no GPU adapter") {
        return Ok("SKIPPED, no GPU adapter".into());
    }
    if code != doc.exit {
        return fail(format!("exit {code}, the document says {}", doc.exit));
    }
    if sandbox && !stderr.contains("sandbox: drew 3 frames") {
        return fail("the window did not say it drew its frames".into());
    }
    if sandbox && require_gpu() && !stderr.contains("(3D view drawn)") {
        return fail("the window opened without its 3D view".into());
    }
    if code == 0 {
        for o in outputs(&words) {
            if !dir.join(&o).exists() {
                return fail(format!(
                    "it names {o} as its output, which it did not write"
                ));
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    Ok(format!("exit {code}"))
}

/// `c` run to its end, killed after `limit`.
fn run_with_timeout(mut c: Command, limit: Duration) -> std::io::Result<std::process::Output> {
    let mut child = c.spawn()?;
    let start = Instant::now();
    // Drain the pipes on threads, so a chatty command cannot block on a full pipe.
    let mut so = child.stdout.take().expect("piped");
    let mut se = child.stderr.take().expect("piped");
    let t1 = std::thread::spawn(move || {
        let mut b = Vec::new();
        let _ = std::io::Read::read_to_end(&mut so, &mut b);
        b
    });
    let t2 = std::thread::spawn(move || {
        let mut b = Vec::new();
        let _ = std::io::Read::read_to_end(&mut se, &mut b);
        b
    });
    let status = loop {
        if let Some(s) = child.try_wait()? {
            break s;
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            return Err(std::io::Error::other(format!(
                "still running after {} s; killed",
                limit.as_secs()
            )));
        }
        std::thread::sleep(Duration::from_millis(50));
    };
    Ok(std::process::Output {
        status,
        stdout: t1.join().unwrap_or_default(),
        stderr: t2.join().unwrap_or_default(),
    })
}

/// The test targets `cargo test --test NAME` may name.
fn test_targets() -> BTreeSet<String> {
    std::fs::read_dir(files::root().join("tests"))
        .expect("tests/")
        .filter_map(|e| {
            let p = e.ok()?.path();
            if p.extension()? != "rs" {
                return None;
            }
            Some(p.file_stem()?.to_string_lossy().into_owned())
        })
        .collect()
}

/// What to do with one document line: run it (`Some(command)`), or check it and say why
/// it is not run (`None`), or fail.
fn classify(doc: &Doc) -> Result<Option<String>, String> {
    let (cmd, _) = split_comment(&doc.line);
    if let Some(t) = as_tracksteer(cmd) {
        return Ok(Some(t));
    }
    let words = program_words(cmd);
    let first = *words.first().ok_or("an empty command")?;
    if words.starts_with(&["cargo", "test"]) {
        // This is that run; a `--test NAME` must name a test target.
        if let Some(i) = words.iter().position(|w| *w == "--test") {
            let name = words.get(i + 1).ok_or("--test without a name")?;
            if !test_targets().contains(*name) {
                return Err(format!("`cargo test --test {name}`: no tests/{name}.rs"));
            }
        }
        return Ok(None);
    }
    let base = first.rsplit('/').next().unwrap_or(first);
    if NOT_RUN.iter().any(|(p, _)| *p == base) {
        return Ok(None);
    }
    Err(format!(
        "`{first}` is neither tracksteer, cargo run or cargo test, nor in NOT_RUN with its reason"
    ))
}

#[test]
fn every_command_of_the_readme_and_the_guide_runs() {
    let mut docs = Vec::new();
    for path in command_files() {
        let (name, text) = read(&path);
        for (n, line) in fenced(&text, "sh") {
            let exit = expected_exit(split_comment(&line).1);
            docs.push(Doc {
                place: format!("{name}:{n}"),
                line,
                exit,
            });
        }
        // Inline spans: a complete command on a shipped scene is run too.
        for (n, span) in inline_commands(&text) {
            if span.contains("scenes/") && !span.contains(['<', '[', '|']) && !span.contains("...")
            {
                docs.push(Doc {
                    place: format!("{name}:{n} (inline)"),
                    line: span,
                    exit: 0,
                });
            }
        }
    }
    assert!(docs.len() >= 40, "only {} commands found", docs.len());
    let mut jobs = Vec::new();
    let mut failures = Vec::new();
    for d in &docs {
        match classify(d) {
            Ok(Some(cmd)) => jobs.push((d.clone(), cmd)),
            Ok(None) => {}
            Err(e) => failures.push(format!("{}: {}: {e}", d.place, d.line)),
        }
    }
    assert!(jobs.len() >= 30, "only {} commands to run", jobs.len());
    let next = std::sync::atomic::AtomicUsize::new(0);
    let results = std::sync::Mutex::new(Vec::new());
    let workers = std::thread::available_parallelism().map_or(2, |n| n.get().min(4));
    std::thread::scope(|s| {
        for _ in 0..workers {
            s.spawn(|| {
                loop {
                    let k = next.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
                    let Some((d, cmd)) = jobs.get(k) else { break };
                    let t = Instant::now();
                    let r = run_one(k, d, cmd);
                    let secs = t.elapsed().as_secs_f64();
                    results.lock().expect("not poisoned").push((
                        d.place.clone(),
                        d.line.clone(),
                        r,
                        secs,
                    ));
                }
            });
        }
    });
    let mut results = results.into_inner().expect("not poisoned");
    results.sort_by(|a, b| a.0.cmp(&b.0));
    for (place, line, r, secs) in &results {
        match r {
            Ok(what) => eprintln!("{place}: {what} in {secs:.1} s: {line}"),
            Err(e) => failures.push(format!("{place}: {line}\n  {e}")),
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The lines of `text` outside fenced code blocks, with their 1-based numbers.
fn prose(text: &str) -> Vec<(usize, &str)> {
    let mut fence = false;
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        if line.trim_start().starts_with("```") {
            fence = !fence;
        } else if !fence {
            out.push((i + 1, line));
        }
    }
    out
}

/// The inline code spans of `text` (outside fenced blocks) that start with `tracksteer ` or
/// `cargo run --release -- `, with their line numbers.
fn inline_commands(text: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    for (n, line) in prose(text) {
        for (j, p) in line.split('`').enumerate() {
            if j % 2 == 1
                && (p.starts_with("tracksteer ") || p.starts_with("cargo run --release -- "))
            {
                out.push((n, p.to_owned()));
            }
        }
    }
    out
}

/// The commands `tracksteer --help` lists.
fn subcommands() -> BTreeSet<String> {
    let out = Command::new(env!("CARGO_BIN_EXE_tracksteer"))
        .arg("--help")
        .output()
        .expect("runs");
    let text = String::from_utf8_lossy(&out.stdout);
    text.lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .filter_map(|l| l.split_whitespace().next().map(str::to_owned))
        .collect()
}

#[test]
fn every_inline_command_names_a_command() {
    let commands = subcommands();
    assert!(
        commands.contains("steady") && commands.contains("figures"),
        "{commands:?}"
    );
    let mut bad = Vec::new();
    let mut seen = 0;
    for path in command_files() {
        let (name, text) = read(&path);
        for (n, span) in inline_commands(&text) {
            let words: Vec<&str> = span.split_whitespace().collect();
            let word = if words[0] == "cargo" {
                words.get(4)
            } else {
                words.get(1)
            };
            let Some(w) = word else { continue };
            seen += 1;
            let ok =
                commands.contains(*w) || is_toml(w) || w.starts_with('-') || w.starts_with('<');
            if !ok {
                bad.push(format!("{name}:{n}: `{span}`: `{w}` is not a command"));
            }
        }
    }
    assert!(seen >= 10, "only {seen} inline commands");
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

/// GitHub's anchor of a heading: lower case, punctuation dropped (but `-` and `_`),
/// spaces as hyphens.
fn slug(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter(|c| c.is_alphanumeric() || matches!(c, ' ' | '-' | '_'))
        .map(|c| if c == ' ' { '-' } else { c })
        .collect()
}

/// The anchors of `text`'s headings (a repeated heading's with `-1`, `-2`, ...).
fn anchors(text: &str) -> BTreeSet<String> {
    let mut seen = BTreeSet::new();
    for (_, line) in prose(text).into_iter().filter(|(_, l)| l.starts_with('#')) {
        let base = slug(line.trim_start_matches('#'));
        let mut a = base.clone();
        let mut k = 1;
        while seen.contains(&a) {
            a = format!("{base}-{k}");
            k += 1;
        }
        seen.insert(a);
    }
    seen
}

/// The link targets of `text` (`[..](target)`, `![..](target)`) outside code, with their
/// line numbers.
fn links(text: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    for (n, line) in prose(text) {
        // Drop inline code spans.
        let plain: String = line
            .split('`')
            .enumerate()
            .filter(|(j, _)| j % 2 == 0)
            .map(|(_, p)| p)
            .collect::<Vec<_>>()
            .join(" ");
        let mut rest = plain.as_str();
        while let Some(k) = rest.find("](") {
            let after = &rest[k + 2..];
            let Some(end) = after.find(')') else { break };
            out.push((n, after[..end].to_owned()));
            rest = &after[end..];
        }
    }
    out
}

#[test]
fn every_relative_link_resolves() {
    let mut bad = Vec::new();
    let mut checked = 0;
    for path in linked_files() {
        let (name, text) = read(&path);
        for (n, target) in links(&text) {
            if target.starts_with("http://")
                || target.starts_with("https://")
                || target.starts_with("mailto:")
            {
                continue;
            }
            checked += 1;
            let (file, anchor) = target
                .split_once('#')
                .map_or((target.as_str(), None), |(f, a)| (f, Some(a)));
            let dest = if file.is_empty() {
                path.clone()
            } else {
                path.parent().expect("a folder").join(file)
            };
            if !dest.exists() {
                bad.push(format!("{name}:{n}: ({target}): no such file"));
                continue;
            }
            if let Some(a) = anchor {
                let (_, t) = read(&dest);
                if !anchors(&t).contains(a) {
                    bad.push(format!(
                        "{name}:{n}: ({target}): no heading with the anchor #{a}"
                    ));
                }
            }
        }
    }
    assert!(checked >= 100, "only {checked} links checked");
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

/// The helpers find what they should: a fenced block's lines, comments outside quotes, the
/// exit code a comment names, and GitHub's anchors.
#[test]
fn the_helpers_read_markdown_as_github_does() {
    let md = "a\n```sh\ntracksteer steady x.toml \\\n  --us   # exit 3: no\n```\n```text\nnot <this>\n```\n";
    assert_eq!(
        fenced(md, "sh"),
        vec![(
            3,
            "tracksteer steady x.toml    --us   # exit 3: no".to_owned()
        )]
    );
    let (c, comment) = split_comment("tracksteer steady --set a=\"1 # 2\" # exit 3: why");
    assert_eq!(
        (c, expected_exit(comment)),
        ("tracksteer steady --set a=\"1 # 2\"", 3)
    );
    assert_eq!(expected_exit(" exit 0, a state"), 0);
    assert_eq!(slug("Uncertainty: `--samples`"), "uncertainty---samples");
    assert_eq!(slug("`[uncertainty]` (optional)"), "uncertainty-optional");
    assert_eq!(
        as_tracksteer("cargo run --release -- limit s.toml").as_deref(),
        Some("tracksteer limit s.toml")
    );
    assert_eq!(
        as_tracksteer("X=1 cargo run --release").as_deref(),
        Some("X=1 tracksteer")
    );
    assert!(is_sandbox(&["tracksteer"]) && is_sandbox(&["tracksteer", "scenes/a.toml"]));
    assert!(!is_sandbox(&["tracksteer", "render", "-o", "a.png"]));
    assert_eq!(
        outputs(&["tracksteer", "render", "-o", "a.png"]),
        vec!["a.png"]
    );
    assert_eq!(
        links("see [a](b.md#c) and `[not](this)` ![p](x.png)"),
        vec![(1, "b.md#c".to_owned()), (1, "x.png".to_owned())]
    );
}

//! `tracksteer figures`: the figures of GL-82-4 that the model can draw again, each a PNG
//! and the CSV of its data, and `index.md`: for every one of the report's 112 figures its
//! caption (from the scan, `docs/figures/catalog.toml`), what was drawn from which scene by
//! which command, and its status: regenerated, partial (what is missing) or lost (why).

mod bands;
mod soil;
mod steady;
mod steady_bands;
mod transient;

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context as _, Result, bail};
use serde::Deserialize;

use super::Outcome;
use crate::figure::Figure;
use crate::units::System;

/// Options of `figures`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Folder to write the PNGs, CSVs and index.md into (created if missing).
    #[arg(long, value_name = "DIR", default_value = "out/figures")]
    pub out: PathBuf,
    /// Only these figures, comma-separated (fig092,fig107 or 92,107); the index still lists
    /// every figure.
    #[arg(long, value_name = "FIGS")]
    pub only: Option<String>,
    /// Axes in SI units (m/s, m, kW, kPa, mm) instead of the report's US units (ft/s, ft,
    /// hp, psi, in).
    #[arg(long)]
    pub si: bool,
    /// The folder of the shipped scenes the figures are drawn from.
    #[arg(long, value_name = "DIR", default_value = "scenes")]
    pub scenes: PathBuf,
    /// Each curve's 5-95 % band over N samples of its scene's [uncertainty] (Latin
    /// hypercube; a figure whose scene declares no doubts says so in the index).
    #[arg(long, value_name = "N")]
    pub samples: Option<usize>,
    /// Seed of the sampler (with --samples).
    #[arg(long, value_name = "S", default_value_t = 1)]
    pub seed: u64,
}

/// What a figure shows, from the catalog.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Kind {
    TrackSpeeds,
    Speed,
    LateralAccel,
    Power,
    Trajectory,
    SteadyRadiusRatio,
    SteadyInnerSpeed,
    SteadyOuterSpeed,
    SteadyVehicleSpeed,
    SteadyPower,
    SteadyLateralAccel,
    SoilLoadDeformation,
    SoilPeakLoad,
    SoilEnvelope,
    SoilShearCurve,
    Schematic,
    Other,
}

impl Kind {
    /// In a title: "vehicle speed".
    fn what(self) -> &'static str {
        match self {
            Self::TrackSpeeds => "outer and inner track velocities (input)",
            Self::Speed => "vehicle speed",
            Self::LateralAccel => "lateral acceleration",
            Self::Power => "total power",
            Self::Trajectory => "path of the CG",
            Self::SteadyRadiusRatio => "turning radius against steering ratio",
            Self::SteadyInnerSpeed => "inner track velocity at the speed limit",
            Self::SteadyOuterSpeed => "outer track velocity at the speed limit",
            Self::SteadyVehicleSpeed => "vehicle speed limit",
            Self::SteadyPower => "power at the speed limit",
            Self::SteadyLateralAccel => "lateral acceleration at the speed limit",
            Self::SoilLoadDeformation => "load-deformation curves",
            Self::SoilPeakLoad => "peak shear load against normal load",
            Self::SoilEnvelope => "static failure envelope",
            Self::SoilShearCurve => "shear stress against shear displacement",
            Self::Schematic => "schematic",
            Self::Other => "figure",
        }
    }

    fn is_transient(self) -> bool {
        matches!(
            self,
            Self::TrackSpeeds | Self::Speed | Self::LateralAccel | Self::Power | Self::Trajectory
        )
    }

    fn is_steady(self) -> bool {
        matches!(
            self,
            Self::SteadyRadiusRatio
                | Self::SteadyInnerSpeed
                | Self::SteadyOuterSpeed
                | Self::SteadyVehicleSpeed
                | Self::SteadyPower
                | Self::SteadyLateralAccel
        )
    }
}

/// One figure of the report.
#[derive(Clone, Debug, Deserialize)]
pub struct Entry {
    /// Its number in the report.
    pub number: u32,
    /// Its caption as printed (or reconstructed: `printed = false`).
    pub caption: String,
    /// Whether the caption is in the scan.
    pub printed: bool,
    /// What it shows.
    pub kind: Kind,
    /// The field test (Figures 22-106).
    pub test: Option<u32>,
    /// The soil test series.
    pub series: Option<String>,
    /// How a lost caption was reconstructed, or what OCR junk was cleaned.
    pub note: Option<String>,
}

/// The report's figures (`docs/figures/catalog.toml`).
#[derive(Clone, Debug, Deserialize)]
pub struct Catalog {
    /// Figures 1-112 in order.
    #[serde(rename = "figure")]
    pub figures: Vec<Entry>,
}

/// The catalog, built from the scan and kept in `docs/figures/catalog.toml`.
static CATALOG: &str = include_str!("../../../docs/figures/catalog.toml");

impl Catalog {
    /// The shipped catalog.
    ///
    /// # Errors
    /// The embedded file does not parse (a build from a broken tree).
    pub fn shipped() -> Result<Self> {
        toml::from_str(CATALOG).context("docs/figures/catalog.toml")
    }
}

/// The axes' units.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Units {
    /// The report's: ft, ft/s, hp, psi, in.
    Us,
    /// SI.
    Si,
}

impl Units {
    fn system(self) -> System {
        match self {
            Self::Us => System::Us,
            Self::Si => System::Si,
        }
    }
}

/// A figure drawn.
pub struct Drawn {
    /// Its number in the report.
    pub number: u32,
    /// What is drawn.
    pub figure: Figure,
    /// The scene it is drawn from.
    pub scene: String,
    /// The command whose output holds the same data (or the equation it draws).
    pub command: String,
    /// Numbers the report prints that the figure shows, and the model's: `(what, report,
    /// model)`.
    pub marks: Vec<(String, String, String)>,
    /// With `--samples`: the band drawn (samples, seed, failures) or why there is none.
    pub band: Option<String>,
}

/// How much of a figure is drawn again. None is regenerated whole: every data figure of
/// the report set measurements beside the model, and the measurements are lost.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Status {
    /// The model's curves; what is missing.
    Partial(String),
    /// Nothing; why.
    Lost(String),
}

impl Status {
    fn word(&self) -> &'static str {
        match self {
            Self::Partial(_) => "partial",
            Self::Lost(_) => "lost",
        }
    }

    fn reason(&self) -> &str {
        match self {
            Self::Partial(r) | Self::Lost(r) => r,
        }
    }
}

/// What `figures` can say about `e` before drawing it (given the scenes folder).
fn status(e: &Entry, scenes: &Path) -> Status {
    if e.kind.is_transient() {
        let Some(test) = e.test else {
            return Status::Lost("the catalog names no test".into());
        };
        if !transient::scene_path(scenes, test).is_file() {
            return Status::Lost(format!(
                "no Fourier table survives for test {test} (docs/data/tests.toml), so its track speeds cannot be put in"
            ));
        }
        return Status::Partial(if e.kind == Kind::TrackSpeeds {
            "the filtered data (the Eq. 1 input) only: the field measurement is lost with the figure".into()
        } else {
            "the model's prediction only: the measured history is lost with the figure".into()
        });
    }
    if e.kind.is_steady() {
        return Status::Partial(steady::MISSING.into());
    }
    match e.kind {
        Kind::SoilEnvelope | Kind::SoilShearCurve => soil::status(e),
        Kind::SoilLoadDeformation | Kind::SoilPeakLoad => Status::Lost(
            "measured direct-shear data only, lost with the figure (the model draws envelopes and shear curves, Figures 11-13 and 17-19)".into(),
        ),
        Kind::Schematic => Status::Lost("a schematic diagram, not data".into()),
        _ => Status::Lost("lost in the scan; nothing the model computes".into()),
    }
}

/// The numbers asked for by `--only` (`fig092,107`).
fn only(text: &str, catalog: &Catalog) -> Result<Vec<u32>> {
    let mut out = Vec::new();
    for w in text.split(',').map(str::trim).filter(|w| !w.is_empty()) {
        let digits = w
            .strip_prefix("fig")
            .or_else(|| w.strip_prefix("Fig"))
            .unwrap_or(w);
        let n: u32 = digits
            .parse()
            .map_err(|_| anyhow::anyhow!("--only {w}: not a figure number (fig092 or 92)"))?;
        if !catalog.figures.iter().any(|e| e.number == n) {
            bail!("--only {w}: the report has Figures 1-112");
        }
        out.push(n);
    }
    if out.is_empty() {
        bail!("--only {text}: no figures named");
    }
    Ok(out)
}

/// The CSV of `f`: one row per point, `series,x,y` with the axes' labels (and units) as
/// the header.
fn csv(f: &Figure) -> String {
    let quote = |s: &str| {
        if s.contains([',', '"', '\n']) {
            format!("\"{}\"", s.replace('"', "\"\""))
        } else {
            s.to_owned()
        }
    };
    let mut out = format!("series,{},{}\n", quote(&f.x_label), quote(&f.y_label));
    for s in &f.series {
        for (x, y) in &s.points {
            let _ = writeln!(out, "{},{x},{y}", quote(&s.name));
        }
    }
    out
}

pub fn run(a: &Args) -> Result<Outcome> {
    let catalog = Catalog::shipped()?;
    let wanted_list = a.only.as_deref().map(|t| only(t, &catalog)).transpose()?;
    let wanted = |n: u32| wanted_list.as_ref().is_none_or(|w| w.contains(&n));
    let units = if a.si { Units::Si } else { Units::Us };
    if !a.scenes.is_dir() {
        bail!(
            "--scenes {}: not a folder (run from the repository's top folder, or give --scenes)",
            a.scenes.display()
        );
    }
    let request = match a.samples {
        None => None,
        Some(n) if (2..=super::uncertain::MAX_SAMPLES).contains(&n) => Some(bands::Request {
            samples: n,
            seed: a.seed,
        }),
        Some(n) => bail!(
            "--samples {n}: must be in [2, {}]",
            super::uncertain::MAX_SAMPLES
        ),
    };
    std::fs::create_dir_all(&a.out).with_context(|| format!("--out {}", a.out.display()))?;
    let mut drawn: Vec<Drawn> = Vec::new();
    let mut tests: Vec<u32> = catalog
        .figures
        .iter()
        .filter(|e| e.kind.is_transient() && wanted(e.number))
        .filter_map(|e| e.test)
        .filter(|t| transient::scene_path(&a.scenes, *t).is_file())
        .collect();
    tests.dedup();
    for t in tests {
        drawn.extend(transient::draw(
            &catalog, t, &a.scenes, units, &wanted, request,
        )?);
    }
    drawn.extend(steady::draw(&catalog, &a.scenes, units, &wanted, request)?);
    drawn.extend(soil::draw(&catalog, &a.scenes, units, &wanted)?);
    if request.is_some() {
        for d in drawn.iter_mut().filter(|d| d.band.is_none()) {
            d.band = Some(bands::absent(
                "a soil file declares no doubts (`[uncertainty]` belongs to a scene)",
            ));
        }
    }
    drawn.sort_by_key(|d| d.number);
    for d in &drawn {
        let png = a.out.join(format!("{}.png", d.figure.slug));
        super::plot::draw(&png, &d.figure)?;
        let path = a.out.join(format!("{}.csv", d.figure.slug));
        std::fs::write(&path, csv(&d.figure)).with_context(|| path.display().to_string())?;
    }
    let index = index(&catalog, &drawn, &a.scenes, units, request);
    let path = a.out.join("index.md");
    std::fs::write(&path, index).with_context(|| path.display().to_string())?;
    let counts = |w: &str| {
        catalog
            .figures
            .iter()
            .filter(|e| status(e, &a.scenes).word() == w)
            .count()
    };
    outln!(
        "{} figures drawn into {} (PNG and CSV each), and {}: of the report's {} figures the model draws {} in part (its side of the comparison), {} are lost",
        drawn.len(),
        a.out.display(),
        path.display(),
        catalog.figures.len(),
        counts("partial"),
        counts("lost")
    );
    Ok(Outcome::Done)
}

/// The figures drawn, a row of up to five for each scene they are drawn from (the soil
/// files together), each a thumbnail linking its full-size PNG.
fn gallery(s: &mut String, drawn: &[Drawn]) {
    if drawn.is_empty() {
        return;
    }
    let group = |d: &Drawn| {
        if d.scene.contains("soils/") {
            "the soils".to_owned()
        } else {
            Path::new(&d.scene)
                .file_stem()
                .map_or_else(String::new, |f| format!("`{}`", f.to_string_lossy()))
        }
    };
    let _ = writeln!(
        s,
        "## The figures drawn\n\n| from | | | | | |\n|---|---|---|---|---|---|"
    );
    let mut rest = drawn;
    while let Some(first) = rest.first() {
        let g = group(first);
        let n = rest.iter().take_while(|d| group(d) == g).count();
        for (k, row) in rest[..n].chunks(5).enumerate() {
            let cells: Vec<String> = row
                .iter()
                .map(|d| {
                    format!(
                        "[![{}]({}.png)]({1}.png)<br>Figure {}",
                        d.figure.title.replace('|', "\\|"),
                        d.figure.slug,
                        d.number
                    )
                })
                .collect();
            let label = if k == 0 { g.as_str() } else { "" };
            let _ = writeln!(
                s,
                "| {label} | {} |{}",
                cells.join(" | "),
                " |".repeat(5 - row.len())
            );
        }
        rest = &rest[n..];
    }
    let _ = writeln!(s);
}

/// `index.md`: every figure, its caption, status, scene, command and files.
fn index(
    catalog: &Catalog,
    drawn: &[Drawn],
    scenes: &Path,
    units: Units,
    request: Option<bands::Request>,
) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# The figures of GL-82-4, drawn again\n\n\
         Made by `tracksteer figures{}` ({} units). Each figure the model can draw is a PNG and\n\
         the CSV of its data (`series,x,y`, the axes' units in the header). The captions are\n\
         the report's as printed in the scan, or reconstructed where the scan lost them\n\
         (marked *reconstructed*; `docs/figures/catalog.toml` says from what). The report's\n\
         measured data are lost with its figures: every figure here is the model's side of\n\
         the comparison.{}\n",
        match (units, request) {
            (Units::Us, None) => String::new(),
            (Units::Si, None) => " --si".to_owned(),
            (u, Some(r)) => format!(
                "{} --samples {} --seed {}",
                if u == Units::Si { " --si" } else { "" },
                r.samples,
                r.seed
            ),
        },
        match units {
            Units::Us => "the report's US",
            Units::Si => "SI",
        },
        if request.is_some() {
            " With `--samples`, each curve has the 5-95 % band of the doubts its scene\n\
             declares (`[uncertainty]`: assumed vehicle values, the scatter of the soil\n\
             constants, wider for a proxy series), drawn in violet under the model's line."
        } else {
            ""
        }
    );
    gallery(&mut s, drawn);
    let _ = writeln!(s, "## Every figure of the report\n");
    let _ = writeln!(s, "| figure | caption | status | drawn from |");
    let _ = writeln!(s, "|---|---|---|---|");
    for e in &catalog.figures {
        let st = status(e, scenes);
        let d = drawn.iter().find(|d| d.number == e.number);
        let caption = if e.printed {
            e.caption.clone()
        } else {
            format!("{} (*reconstructed*)", e.caption)
        };
        let files = d.map_or_else(String::new, |d| {
            let band = d.band.as_ref().map_or_else(String::new, |b| format!("; {b}"));
            format!(
                "[PNG]({0}.png), [CSV]({0}.csv): `tracksteer figures --only {0}`, from `{1}`; the same data: {2}{band}",
                d.figure.slug, d.scene, d.command
            )
        });
        let status = match (&st, d) {
            (Status::Lost(_), _) | (_, Some(_)) => format!("{}: {}", st.word(), st.reason()),
            (_, None) => format!(
                "{}: {} (not drawn in this run: `--only`)",
                st.word(),
                st.reason()
            ),
        };
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} |",
            e.number,
            caption.replace('|', "\\|"),
            status.trim_end_matches(": "),
            files
        );
    }
    let rebuilt: Vec<&Entry> = catalog
        .figures
        .iter()
        .filter(|e| !e.printed || e.note.is_some())
        .collect();
    if !rebuilt.is_empty() {
        let _ = writeln!(s, "\n## Captions reconstructed or cleaned\n");
        for e in rebuilt {
            let _ = writeln!(
                s,
                "- Figure {}: {}",
                e.number,
                e.note
                    .as_deref()
                    .unwrap_or("reconstructed from the pattern of its neighbours")
            );
        }
    }
    let marked: Vec<&Drawn> = drawn.iter().filter(|d| !d.marks.is_empty()).collect();
    if !marked.is_empty() {
        let _ = writeln!(
            s,
            "\n## What the report prints, against the model\n\n| figure | quantity | report | model |\n|---|---|---|---|"
        );
        for d in marked {
            for (what, report, model) in &d.marks {
                let _ = writeln!(s, "| {} | {what} | {report} | {model} |", d.number);
            }
        }
    }
    s
}

//! `heli-fmu campaign SPEC.toml` (issue 18): a Monte-Carlo campaign of the
//! packaged FMUs under uncertain Table 3 derivatives.
//!
//! The spec ([`spec`]) is checked in full first. Each run draws its parameters
//! from `(master seed, run index)` alone ([`random`], [`runner::sample`]), runs
//! through the FMU's C API with the main job's importer ([`runner`]) and
//! yields one CSV row ([`table`]); runs are spread over threads here, or over
//! a dask cluster in chunks ([`dask`]), and the rows are sorted by run index,
//! so the table is the same bytes wherever it was computed. The summary
//! ([`summary`]) and the figures ([`plots`]) are computed from the table.

pub mod dask;
pub mod metrics;
pub mod plots;
pub mod progress;
pub mod random;
pub mod runner;
pub mod spec;
pub mod split;
pub mod summary;
pub mod table;

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;

use crate::main_job::importer::Fmu;
use progress::Progress;
use runner::Fmus;
use spec::Spec;

/// Where the runs go.
pub enum Executor {
    /// Threads of this process.
    Local { jobs: usize },
    /// Chunks of `chunk` runs on the dask cluster at `scheduler`.
    Dask { scheduler: String, chunk: u64 },
}

/// Reads and checks a spec (`-`: standard input).
pub fn read_spec(path: &Path) -> Result<(Spec, String), String> {
    let text = if path == Path::new("-") {
        std::io::read_to_string(std::io::stdin()).map_err(|e| format!("reading the spec from stdin: {e}"))?
    } else {
        std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?
    };
    Ok((Spec::parse(&text)?, text))
}

/// Loads the FMUs a spec needs from `fmu_dir`, unpacked under `work_dir`.
pub fn load_fmus(spec: &Spec, fmu_dir: &Path, work_dir: &Path) -> Result<Fmus, String> {
    let load = |name: &str, wanted: bool| -> Result<Option<Fmu>, String> {
        if !wanted {
            return Ok(None);
        }
        Fmu::load(&fmu_dir.join(format!("{name}.fmu")), &work_dir.join(name)).map(Some)
    };
    let split = spec.system == "split";
    Ok(Fmus {
        helicopter: load("Helicopter", !split)?,
        plant: load("HelicopterPlant", split)?,
        controller: load("HelicopterController", split)?,
        turbulence: load("Turbulence", spec.scenario.turbulence.is_some())?,
    })
}

/// The rows of runs `first .. first + count`, sorted by run index, computed
/// on `jobs` threads. A run that fails, or panics, is a row with its error.
pub fn run_rows(fmus: &Fmus, spec: &Spec, first: u64, count: u64, jobs: usize, progress: &Progress) -> Vec<String> {
    let next = AtomicU64::new(first);
    let end = first + count;
    let rows = Mutex::new(Vec::with_capacity(count as usize));
    std::thread::scope(|scope| {
        for _ in 0..jobs.max(1) {
            scope.spawn(|| {
                let mut mine = Vec::new();
                loop {
                    let index = next.fetch_add(1, Ordering::Relaxed);
                    if index >= end {
                        break;
                    }
                    let sample = runner::sample(spec, index);
                    let result =
                        std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| runner::run(fmus, spec, &sample)))
                            .unwrap_or_else(|_| Err("the run panicked".to_string()));
                    mine.push((index, table::row(&sample, &result)));
                    progress.advance(1);
                }
                rows.lock().expect("no thread panics holding the lock").extend(mine);
            });
        }
    });
    let mut rows = rows.into_inner().expect("the threads are done");
    rows.sort_by_key(|(index, _)| *index);
    rows.into_iter().map(|(_, row)| row).collect()
}

/// What a campaign wrote.
pub struct Outputs {
    pub csv: PathBuf,
    pub summary: PathBuf,
    pub plots: Vec<PathBuf>,
    pub runs: u64,
    pub seconds: f64,
}

/// Runs the whole campaign of `spec` and writes `runs.csv`, `summary.md` and
/// the figures into `out_dir`.
pub fn run(
    spec: &Spec,
    spec_text: &str,
    fmu_dir: &Path,
    out_dir: &Path,
    executor: &Executor,
) -> Result<Outputs, String> {
    std::fs::create_dir_all(out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let started = std::time::Instant::now();
    let progress = Progress::new(spec.runs);
    let rows = match executor {
        Executor::Local { jobs } => {
            let work = out_dir.join(".unpacked");
            let fmus = load_fmus(spec, fmu_dir, &work)?;
            let rows = run_rows(&fmus, spec, 0, spec.runs, *jobs, &progress);
            drop(fmus);
            let _ = std::fs::remove_dir_all(&work);
            rows
        }
        Executor::Dask { scheduler, chunk } => dask::run(spec, spec_text, fmu_dir, scheduler, *chunk, &progress)?,
    };
    progress.finish();
    let seconds = started.elapsed().as_secs_f64();
    let mut csv_text = table::header(spec);
    csv_text.push('\n');
    // Consumed row by row: the rows and the text are not both held in full.
    for row in rows {
        csv_text.push_str(&row);
        csv_text.push('\n');
    }
    let csv = out_dir.join("runs.csv");
    std::fs::write(&csv, &csv_text).map_err(|e| format!("{}: {e}", csv.display()))?;
    let parsed = summary::Table::parse(&csv_text);
    let summary_path = out_dir.join("summary.md");
    let title = format!("Campaign: {} runs, master seed {}", spec.runs, spec.master_seed);
    std::fs::write(&summary_path, summary::markdown(&parsed, &title))
        .map_err(|e| format!("{}: {e}", summary_path.display()))?;
    let plots = plots::write(&parsed, out_dir)?;
    Ok(Outputs { csv, summary: summary_path, plots, runs: spec.runs, seconds })
}

/// The hidden `campaign-chunk` subcommand, a dask task's body: the rows of
/// runs `first .. first + count` on stdout, one per line (no header).
pub fn chunk(spec: &Spec, fmu_dir: &Path, first: u64, count: u64, jobs: usize) -> Result<String, String> {
    if first.checked_add(count).is_none_or(|end| end > spec.runs) {
        return Err(format!("runs {first}..{} are outside the spec's {} runs", first.saturating_add(count), spec.runs));
    }
    let work = std::env::temp_dir().join(format!("heli-fmu-chunk-{}-{first}", std::process::id()));
    let fmus = load_fmus(spec, fmu_dir, &work)?;
    let rows = run_rows(&fmus, spec, first, count, jobs, &Progress::hidden());
    drop(fmus);
    let _ = std::fs::remove_dir_all(&work);
    let mut out = String::new();
    for row in rows {
        out.push_str(&row);
        out.push('\n');
    }
    Ok(out)
}

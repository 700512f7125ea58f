//! `heli-fmu campaign SPEC.toml` (issue 18): a Monte-Carlo campaign of the
//! packaged FMUs under uncertain Table 3 derivatives.
//!
//! The spec ([`spec`]) is checked in full first. Each run draws its parameters
//! from `(master seed, run index)` alone ([`random`], [`runner::sample`]), runs
//! through the FMU's C API with the main job's importer ([`runner`]) and
//! yields one CSV row ([`table`]); runs are spread over threads here, or over
//! a dask cluster in chunks ([`dask`]), and the rows are written to the table
//! file in run index order as they complete ([`table_file`]), so the table is
//! the same bytes wherever it was computed, and a stopped campaign continues
//! where it stopped. The summary ([`summary`]) and the figures ([`plots`]) are
//! computed from the table file, a few columns at a time.

pub mod cpu;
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
pub mod table_file;

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::Mutex;

use crate::main_job::importer::Fmu;
use progress::Progress;
use runner::{Fmus, Worker};
use spec::Spec;
use table_file::{Manifest, TableWriter};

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

/// The FMU files a spec needs, `(file name, path in fmu_dir)`.
pub fn fmu_files(spec: &Spec, fmu_dir: &Path) -> Vec<(String, PathBuf)> {
    let split = spec.system == "split";
    let names = [
        ("Helicopter", !split),
        ("HelicopterPlant", split),
        ("HelicopterController", split),
        ("Turbulence", spec.scenario.turbulence.is_some()),
    ];
    names
        .iter()
        .filter(|(_, wanted)| *wanted)
        .map(|(name, _)| (format!("{name}.fmu"), fmu_dir.join(format!("{name}.fmu"))))
        .collect()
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

/// Runs `first .. first + count` on `jobs` threads, each with its own
/// [`Worker`] (instances reused from run to run), handing every row to
/// `sink(run index, row)` as it completes, in any order. A run that fails,
/// or panics, is a row with its error; an error of the sink stops the runs.
pub fn run_rows(
    fmus: &Fmus,
    spec: &Spec,
    first: u64,
    count: u64,
    jobs: usize,
    progress: &Progress,
    sink: &(dyn Fn(u64, String) -> Result<(), String> + Sync),
) -> Result<(), String> {
    let next = AtomicU64::new(first);
    let end = first + count;
    let failed = AtomicBool::new(false);
    let error = Mutex::new(None);
    std::thread::scope(|scope| {
        for _ in 0..jobs.max(1) {
            scope.spawn(|| {
                let mut worker = Worker::new(fmus, spec);
                while !failed.load(Ordering::Relaxed) {
                    let index = next.fetch_add(1, Ordering::Relaxed);
                    if index >= end {
                        break;
                    }
                    let sample = runner::sample(spec, index);
                    let result = worker.run(&sample);
                    if let Err(e) = sink(index, table::row(&sample, &result)) {
                        failed.store(true, Ordering::Relaxed);
                        error.lock().expect("no thread panics holding the lock").get_or_insert(e);
                        break;
                    }
                    progress.advance(1);
                }
            });
        }
    });
    match error.into_inner().expect("the threads are done") {
        Some(e) => Err(e),
        None => Ok(()),
    }
}

/// What a campaign wrote.
pub struct Outputs {
    pub csv: PathBuf,
    pub summary_path: PathBuf,
    pub summary: summary::Summary,
    pub plots: Vec<PathBuf>,
    pub runs: u64,
    /// Rows the table already held (a resumed campaign).
    pub resumed: u64,
    /// Wall and CPU seconds (this process, all threads) of the runs.
    pub seconds: f64,
    pub cpu_seconds: Option<f64>,
}

/// Runs the campaign of `spec` and writes `runs.csv`, `summary.md` and the
/// figures into `out_dir`. A table that a stopped campaign of the same spec,
/// FMUs and runner left in `out_dir` is continued (`fresh`: discarded).
pub fn run(
    spec: &Spec,
    spec_text: &str,
    fmu_dir: &Path,
    out_dir: &Path,
    executor: &Executor,
    fresh: bool,
) -> Result<Outputs, String> {
    std::fs::create_dir_all(out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let runner = std::env::current_exe().map_err(|e| format!("cannot locate this executable: {e}"))?;
    let files = fmu_files(spec, fmu_dir);
    let manifest = Manifest::new(spec_text, &runner, &files)?;
    let (writer, resumed) = TableWriter::open(out_dir, &table::header(spec), &manifest, spec.runs, fresh)?;
    let writer = Mutex::new(writer);
    let started = std::time::Instant::now();
    let cpu_started = cpu::seconds();
    let progress = Progress::new(spec.runs, resumed);
    let left = spec.runs - resumed;
    let push = |index: u64, row: String| writer.lock().map_err(|_| "a thread panicked".to_string())?.push(index, row);
    match executor {
        Executor::Local { jobs } if left > 0 => {
            let work = out_dir.join(".unpacked");
            let fmus = load_fmus(spec, fmu_dir, &work)?;
            run_rows(&fmus, spec, resumed, left, *jobs, &progress, &push)?;
            drop(fmus);
            let _ = std::fs::remove_dir_all(&work);
        }
        Executor::Dask { scheduler, chunk } if left > 0 => {
            let mut payload = vec![(runner_name(&runner), runner.clone())];
            payload.extend(files.iter().cloned());
            dask::run(spec_text, &payload, scheduler, *chunk, resumed, spec.runs, &progress, &push)?;
        }
        _ => {}
    }
    progress.finish();
    let seconds = started.elapsed().as_secs_f64();
    let cpu_seconds = cpu::seconds().zip(cpu_started).map(|(end, start)| end - start);
    let csv = writer.into_inner().map_err(|_| "a thread panicked".to_string())?.finish()?;
    let table = summary::Table::open(&csv)?;
    let summary = summary::Summary::of(&table)?;
    let summary_path = out_dir.join("summary.md");
    let title = format!("Campaign: {} runs, master seed {}", spec.runs, spec.master_seed);
    std::fs::write(&summary_path, summary::markdown(&summary, &title))
        .map_err(|e| format!("{}: {e}", summary_path.display()))?;
    let plots = plots::write(&table, &summary, out_dir)?;
    Ok(Outputs { csv, summary_path, summary, plots, runs: spec.runs, resumed, seconds, cpu_seconds })
}

/// The runner's file name on a worker (`heli-fmu`, `heli-fmu.exe`).
fn runner_name(runner: &Path) -> String {
    runner.file_name().map_or_else(|| "heli-fmu".to_string(), |n| n.to_string_lossy().into_owned())
}

/// The hidden `campaign-chunk` subcommand, a dask task's body: the rows of
/// runs `first .. first + count` on stdout, one per line (no header), in order.
pub fn chunk(spec: &Spec, fmu_dir: &Path, first: u64, count: u64, jobs: usize) -> Result<String, String> {
    if first.checked_add(count).is_none_or(|end| end > spec.runs) {
        return Err(format!("runs {first}..{} are outside the spec's {} runs", first.saturating_add(count), spec.runs));
    }
    let work = std::env::temp_dir().join(format!("heli-fmu-chunk-{}-{first}", std::process::id()));
    let fmus = load_fmus(spec, fmu_dir, &work)?;
    let rows = Mutex::new(Vec::with_capacity(count as usize));
    let push = |index: u64, row: String| {
        rows.lock().map_err(|_| "a thread panicked".to_string())?.push((index, row));
        Ok(())
    };
    let result = run_rows(&fmus, spec, first, count, jobs, &Progress::hidden(), &push);
    drop(fmus);
    let _ = std::fs::remove_dir_all(&work);
    result?;
    let mut rows = rows.into_inner().map_err(|_| "a thread panicked".to_string())?;
    rows.sort_by_key(|(index, _)| *index);
    let mut out = String::new();
    for (_, row) in rows {
        out.push_str(&row);
        out.push('\n');
    }
    Ok(out)
}

/// The hidden `campaign-steps` subcommand (BENCHMARKS.md): the CPU seconds
/// of `steps` steps of run 0 on instances initialised once.
pub fn time_steps(spec: &Spec, fmu_dir: &Path, steps: u64) -> Result<Option<f64>, String> {
    let work = std::env::temp_dir().join(format!("heli-fmu-steps-{}", std::process::id()));
    let fmus = load_fmus(spec, fmu_dir, &work)?;
    let result = Worker::new(&fmus, spec).time_steps(steps);
    drop(fmus);
    let _ = std::fs::remove_dir_all(&work);
    result
}

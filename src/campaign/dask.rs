//! Scale-out on dask.distributed: `--scheduler tcp://HOST:PORT`.
//!
//! Why a subprocess and not pyo3: the runner stays one Rust function, called
//! the same way locally and on a worker (`heli-fmu campaign-chunk`), the
//! crate needs no Python to build, and a chunk runs in its own process, so a
//! crash in it cannot take the worker down. heli-fmu starts the dask client
//! (`scripts/campaign_dask.py`, compiled in) with the Python of `HELI_PYTHON`
//! (default `python3`), reads the rows it prints, checks that every run came
//! back exactly once and sorts them by run index.

use std::io::{BufRead, BufReader, Write};
use std::path::Path;
use std::process::{Command, Stdio};

use super::progress::Progress;
use super::spec::Spec;
use super::table::index_of_row;

const DRIVER: &str = include_str!("../../scripts/campaign_dask.py");

pub fn run(
    spec: &Spec,
    spec_text: &str,
    fmu_dir: &Path,
    scheduler: &str,
    chunk: u64,
    progress: &Progress,
) -> Result<Vec<String>, String> {
    let python = std::env::var("HELI_PYTHON").unwrap_or_else(|_| "python3".to_string());
    let exe = std::env::current_exe().map_err(|e| format!("cannot locate this executable: {e}"))?;
    let fmu_dir = fmu_dir.canonicalize().map_err(|e| format!("{}: {e}", fmu_dir.display()))?;
    let mut child = Command::new(&python)
        .arg("-c")
        .arg(DRIVER)
        .arg("--scheduler")
        .arg(scheduler)
        .arg("--exe")
        .arg(&exe)
        .arg("--fmu-dir")
        .arg(&fmu_dir)
        .arg("--runs")
        .arg(spec.runs.to_string())
        .arg("--chunk")
        .arg(chunk.max(1).to_string())
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot start the dask driver with {python} (set HELI_PYTHON): {e}"))?;
    child
        .stdin
        .take()
        .expect("piped")
        .write_all(spec_text.as_bytes())
        .map_err(|e| format!("sending the spec to the dask driver: {e}"))?;
    let stderr = child.stderr.take().expect("piped");
    let errors = std::thread::spawn(move || std::io::read_to_string(stderr).unwrap_or_default());
    let mut rows: Vec<(u64, String)> = Vec::with_capacity(spec.runs as usize);
    for line in BufReader::new(child.stdout.take().expect("piped")).lines() {
        let line = line.map_err(|e| format!("reading the dask driver's output: {e}"))?;
        if line.is_empty() {
            continue;
        }
        rows.push((index_of_row(&line)?, line));
        progress.advance(1);
    }
    let status = child.wait().map_err(|e| format!("waiting for the dask driver: {e}"))?;
    let stderr = errors.join().unwrap_or_default();
    if !status.success() {
        let last = stderr.lines().rev().find(|l| !l.trim().is_empty()).unwrap_or("").trim().to_string();
        return Err(match status.code() {
            Some(3) | Some(4) => last,
            _ => format!("the dask campaign failed ({status}): {last}"),
        });
    }
    rows.sort_by_key(|(index, _)| *index);
    for (expected, (index, _)) in rows.iter().enumerate() {
        if *index != expected as u64 {
            return Err(format!(
                "the cluster returned run {index} where run {expected} was expected (lost or duplicated rows)"
            ));
        }
    }
    if rows.len() as u64 != spec.runs {
        return Err(format!("the cluster returned {} rows for {} runs", rows.len(), spec.runs));
    }
    Ok(rows.into_iter().map(|(_, row)| row).collect())
}

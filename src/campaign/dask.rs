//! Scale-out on dask.distributed: `--scheduler tcp://HOST:PORT`.
//!
//! Why a subprocess and not pyo3: the runner stays one Rust function, called
//! the same way locally and on a worker (`heli-fmu campaign-chunk`), the
//! crate needs no Python to build, and a chunk runs in its own process, so a
//! crash in it cannot take the worker down. heli-fmu starts the dask client
//! (`scripts/campaign_dask.py`, compiled in) with the Python of `HELI_PYTHON`
//! (default `python3`), hands it the runner and the FMU files to send to the
//! workers (which share no disk with the client), and passes each row it
//! prints to the table writer, which checks that every run comes back
//! exactly once and writes them in run order.

use std::io::{BufRead, BufReader, Write};
use std::path::PathBuf;
use std::process::{Command, Stdio};

use super::progress::Progress;
use super::table::index_of_row;

const DRIVER: &str = include_str!("../../scripts/campaign_dask.py");

/// Runs `first .. runs` on the cluster at `scheduler` in chunks of `chunk`,
/// sending `payload` (`(name on the worker, path here)`, the runner first)
/// to every worker, and hands every row to `sink`.
#[allow(clippy::too_many_arguments)]
pub fn run(
    spec_text: &str,
    payload: &[(String, PathBuf)],
    scheduler: &str,
    chunk: u64,
    first: u64,
    runs: u64,
    progress: &Progress,
    sink: &(dyn Fn(u64, String) -> Result<(), String> + Sync),
) -> Result<(), String> {
    let python = std::env::var("HELI_PYTHON").unwrap_or_else(|_| "python3".to_string());
    let mut command = Command::new(&python);
    command
        .arg("-c")
        .arg(DRIVER)
        .arg("--scheduler")
        .arg(scheduler)
        .arg("--runs")
        .arg(runs.to_string())
        .arg("--first")
        .arg(first.to_string())
        .arg("--chunk")
        .arg(chunk.max(1).to_string())
        .arg("--spec-bytes")
        .arg(spec_text.len().to_string())
        .arg("--runner")
        .arg(&payload[0].0);
    for (name, path) in payload {
        let path = path.canonicalize().map_err(|e| format!("{}: {e}", path.display()))?;
        command.arg("--payload").arg(format!("{name}={}", path.display()));
    }
    let mut child = command
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot start the dask driver with {python} (set HELI_PYTHON): {e}"))?;
    // The spec, then stdin stays open until the end: the driver exits when it closes (we died).
    let mut stdin = child.stdin.take().expect("piped");
    stdin.write_all(spec_text.as_bytes()).map_err(|e| format!("sending the spec to the dask driver: {e}"))?;
    stdin.flush().map_err(|e| format!("sending the spec to the dask driver: {e}"))?;
    let stderr = child.stderr.take().expect("piped");
    let errors = std::thread::spawn(move || std::io::read_to_string(stderr).unwrap_or_default());
    let mut failure = None;
    for line in BufReader::new(child.stdout.take().expect("piped")).lines() {
        let line = match line {
            Ok(line) => line,
            Err(e) => {
                failure = Some(format!("reading the dask driver's output: {e}"));
                break;
            }
        };
        if line.is_empty() {
            continue;
        }
        if let Err(e) = index_of_row(&line).and_then(|index| sink(index, line)) {
            failure = Some(e);
            break;
        }
        progress.advance(1);
    }
    if failure.is_some() {
        let _ = child.kill();
    }
    drop(stdin);
    let status = child.wait().map_err(|e| format!("waiting for the dask driver: {e}"))?;
    let stderr = errors.join().unwrap_or_default();
    if let Some(failure) = failure {
        return Err(failure);
    }
    if !status.success() {
        let last = stderr.lines().rev().find(|l| !l.trim().is_empty()).unwrap_or("").trim().to_string();
        return Err(match status.code() {
            Some(3) | Some(4) | Some(5) => last,
            _ => format!("the dask campaign failed ({status}): {last}"),
        });
    }
    Ok(())
}

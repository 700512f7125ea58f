"""Campaign throughput (issue 18, BENCHMARKS.md "Campaign throughput").

Runs per second on campaigns/bench_turbulence.toml (2,000 steps of 0.01 s,
digital Bryson controller at 100 Hz, Dryden turbulence, +-20 % on every
derivative) for
  (a) fmpy + dask.bag, as in fmpy's parameter-variation example: per run,
      simulate_fmu of Turbulence.fmu, then of Helicopter.fmu with the gusts as
      its input, on dask's multiprocessing scheduler with 2 processes;
  (b) heli-fmu campaign --jobs 1;  (c) --jobs 2;
  (d) heli-fmu campaign --scheduler on a 2-worker LocalCluster;
then how the cost grows from 10^2 to 10^N runs (time, peak RSS), --jobs 2.
(a') and the "runs per CPU second" of (b), (c) compare the CPU each run costs,
which a busy machine disturbs less than the wall clock.

  .venv/bin/python benches/campaign_throughput.py [--max-exp 5] [--fmpy-runs 40]
"""

import argparse
import os
import pathlib
import re
import subprocess
import sys
import tempfile
import time

import numpy as np

REPO = pathlib.Path(__file__).resolve().parents[1]
EXE = REPO / "target" / "release" / "heli-fmu"
FMU_DIR = REPO / "target" / "fmu"
SPEC = (REPO / "campaigns" / "bench_turbulence.toml").read_text()


def with_runs(n):
    return re.sub(r"(?m)^runs = \d+", f"runs = {n}", SPEC)


def ours(runs, *extra):
    """(seconds of the runs as heli-fmu reports them, peak RSS in MiB of the whole
    command, its CPU seconds user + system)."""
    with tempfile.TemporaryDirectory() as tmp:
        spec = pathlib.Path(tmp) / "spec.toml"
        spec.write_text(with_runs(runs))
        done = subprocess.run(["/usr/bin/time", "-f", "PEAK_KB %M CPU %U %S", str(EXE), "campaign", str(spec),
                               "--fmu-dir", str(FMU_DIR), "--out", tmp + "/out", *extra],
                              capture_output=True, text=True, env=dict(os.environ, HELI_PYTHON=sys.executable))
        if done.returncode != 0:
            raise RuntimeError(done.stderr)
        seconds = float(re.search(r"runs in ([0-9.]+) s", done.stdout).group(1))
        m = re.search(r"PEAK_KB (\d+) CPU ([0-9.]+) ([0-9.]+)", done.stderr)
        return seconds, int(m.group(1)) / 1024, float(m.group(2)) + float(m.group(3))


def fmpy_run(index):
    """One run the fmpy way (the gust recorded from Turbulence.fmu, replayed into Helicopter.fmu)."""
    import contextlib
    import io
    from fmpy import simulate_fmu
    rng = np.random.default_rng(index)
    turbulence = simulate_fmu(str(FMU_DIR / "Turbulence.fmu"), stop_time=20.0, step_size=0.01,
                              output_interval=0.01, start_values={"seed": index + 1, "wind_20ft": 30.0},
                              output=["u_gust", "v_gust", "w_gust"])
    start = {f"scale_{n}": float(rng.uniform(0.8, 1.2)) for n in NAMES}
    start.update({"controller_type": 2, "weights": 2, "sample_period": 0.01, "control_delay": 1,
                  "u_ref": 10.0, "noise_seed": index + 1})
    with contextlib.redirect_stdout(io.StringIO()):  # fmpy names every input the signal lacks
        result = simulate_fmu(str(FMU_DIR / "Helicopter.fmu"), stop_time=20.0, step_size=0.01,
                              output_interval=0.01, start_values=start, input=turbulence,
                              output=["u", "delta_lat", "delta_lon", "delta_ped", "delta_col"])
    return float(np.abs(result["delta_lon"]).max())


NAMES = ["Xu", "Yv", "Lb", "Ma", "Zw", "Nr", "Zcol", "Nped", "Alon", "Blat"]


def fmpy_dask(runs):
    import dask.bag as db
    t0 = time.perf_counter()
    db.from_sequence(range(runs), npartitions=2 * 4).map(fmpy_run).compute(scheduler="processes", num_workers=2)
    return time.perf_counter() - t0


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--max-exp", type=int, default=5)
    parser.add_argument("--fmpy-runs", type=int, default=40)
    parser.add_argument("--runs", type=int, default=2000)
    args = parser.parse_args()
    print(f"## campaign throughput, {os.cpu_count()} cores, load average {os.getloadavg()}, {args.runs} runs for (b)-(d), "
          f"{args.fmpy_runs} for (a)")
    a = args.fmpy_runs / fmpy_dask(args.fmpy_runs)
    print(f"(a) fmpy + dask.bag, 2 processes: {a:.1f} runs/s")
    cpu0 = time.process_time()
    for index in range(5):
        fmpy_run(index)
    print(f"(a') fmpy alone, one process: {5 / (time.process_time() - cpu0):.2f} runs per CPU second")
    seconds, _, cpu = ours(args.runs, "--jobs", "1")
    b = args.runs / seconds
    print(f"(b) heli-fmu campaign --jobs 1:    {b:.1f} runs/s  ({b / a:.1f}x (a)); "
          f"{args.runs / cpu:.1f} runs per CPU second")
    seconds, _, cpu = ours(args.runs, "--jobs", "2")
    c = args.runs / seconds
    print(f"(c) heli-fmu campaign --jobs 2:    {c:.1f} runs/s  ({c / b:.2f}x (b)); "
          f"{args.runs / cpu:.1f} runs per CPU second")
    from distributed import LocalCluster
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0") as cluster:
        ours(40, "--scheduler", cluster.scheduler_address, "--chunk", "20")  # warm the workers
        d = args.runs / ours(args.runs, "--scheduler", cluster.scheduler_address, "--chunk", "100")[0]
    print(f"(d) heli-fmu campaign, dask 2 workers: {d:.1f} runs/s  ({d / c:.2f}x (c))")
    print(f"load average after the runs: {os.getloadavg()}")
    print("## cost against the number of runs (--jobs 2)")
    for e in range(2, args.max_exp + 1):
        seconds, peak, cpu = ours(10 ** e, "--jobs", "2")
        print(f"10^{e} runs: {seconds:.2f} s ({10 ** e / seconds:.0f} runs/s), {cpu:.1f} CPU s, "
              f"peak RSS {peak:.0f} MiB, load average {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    main()

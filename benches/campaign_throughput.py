"""Campaign cost per run (issues 18, 25; BENCHMARKS.md "Campaign throughput").

Two scenarios, in one run of this script:
  A  campaigns/bench_digital.toml: 10 s runs at 100 Hz (1,000 steps), digital Bryson
     controller, no turbulence, noise off, +-30 % on every derivative;
  B  campaigns/bench_turbulence.toml: 20 s runs (2,000 steps), digital Bryson,
     Dryden turbulence from Turbulence.fmu, sensor noise, +-20 % on every derivative.
For each, the CPU time per run (user + system; a busy machine stretches the wall
clock far more than the CPU time) of
  (1) heli-fmu campaign --jobs 1 and (2) --jobs 2 (as the campaign reports it:
      getrusage over the runs, all threads);
  (3) the run's steps alone: `heli-fmu campaign-steps` steps the instances of
      run 0, initialised once, through the same step code for many runs' worth
      of steps;
  (4) fmpy on the same runs (the scales of the campaign's first rows): A with
      simulate_fmu of Helicopter.fmu; B with fmpy's FMU2Slave coupling
      Helicopter.fmu and Turbulence.fmu in a Python loop (gusts read, set,
      both stepped, the outputs read, every step), time.process_time per run.
With --base DIR, also the CPU time per run of the heli-fmu in DIR (a build of an
earlier commit, its FMUs in DIR/fmu; the whole command, as it reports none).
Then (--million) the peak memory of a 10^6-run campaign of short runs (A with
0.1 s runs, 10 steps), by GNU time.

  .venv/bin/python benches/campaign_throughput.py [--runs 2000] [--fmpy-runs 20] [--million] [--base DIR]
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
SCENARIOS = {"A": REPO / "campaigns" / "bench_digital.toml", "B": REPO / "campaigns" / "bench_turbulence.toml"}


def spec_text(scenario, runs):
    return re.sub(r"(?m)^runs = \d+", f"runs = {runs}", SCENARIOS[scenario].read_text())


def campaign(text, out, *extra, timed=False):
    """(CPU seconds of the runs as heli-fmu reports them, peak RSS in MiB or None, the table's path,
    wall seconds of the runs, wall seconds of the whole command)."""
    spec = pathlib.Path(out).with_suffix(".toml")
    spec.write_text(text)
    prefix = ["/usr/bin/time", "-f", "PEAK_KB %M"] if timed else []
    start = time.perf_counter()
    done = subprocess.run(prefix + [str(EXE), "campaign", str(spec), "--fmu-dir", str(FMU_DIR), "--out", str(out),
                                    "--fresh", *extra], capture_output=True, text=True)
    whole = time.perf_counter() - start
    if done.returncode != 0:
        raise RuntimeError(done.stderr)
    cpu = float(re.search(r"([0-9.]+) CPU s for the runs", done.stdout).group(1))
    runs = float(re.search(r"runs in ([0-9.]+) s", done.stdout).group(1))
    peak = re.search(r"PEAK_KB (\d+)", done.stderr)
    return cpu, (int(peak.group(1)) / 1024 if peak else None), pathlib.Path(out) / "runs.csv", runs, whole


def base_campaign(base, text, out):
    """CPU seconds (user + system) of a whole `campaign --jobs 1` of the heli-fmu in `base`
    (a build of an earlier commit, with its FMUs in base/fmu), which reports no CPU time itself."""
    spec = pathlib.Path(out).with_suffix(".toml")
    spec.write_text(text)
    done = subprocess.run(["/usr/bin/time", "-f", "CPU %U %S", str(base / "heli-fmu"), "campaign", str(spec),
                           "--fmu-dir", str(base / "fmu"), "--out", str(out), "--jobs", "1"],
                          capture_output=True, text=True, check=True)
    user, system = re.search(r"CPU ([0-9.]+) ([0-9.]+)", done.stderr).groups()
    return float(user) + float(system)


def steps_alone(text, tmp, steps):
    spec = pathlib.Path(tmp) / "steps.toml"
    spec.write_text(text)
    done = subprocess.run([str(EXE), "campaign-steps", str(spec), "--fmu-dir", str(FMU_DIR), "--steps", str(steps)],
                          capture_output=True, text=True, check=True)
    return float(re.search(r"in ([0-9.]+) CPU s", done.stdout).group(1))


def rows(table, count):
    lines = table.read_text().splitlines()
    header = lines[0].split(",")
    return [dict(zip(header, line.split(","))) for line in lines[1:count + 1]]


def start_values(row):
    start = {name: float(value) for name, value in row.items() if name.startswith("scale_")}
    start.update({"controller_type": 2, "weights": 2, "sample_period": 0.01, "control_delay": 1, "u_ref": 10.0})
    return start


OUTPUTS = ["u", "v", "p", "q", "phi", "theta", "a", "b", "w", "r", "r_fb", "c", "d",
           "delta_lat", "delta_lon", "delta_ped", "delta_col"]


def fmpy_a(row):
    """Scenario A's run the fmpy way: simulate_fmu with the row's start values."""
    from fmpy import simulate_fmu
    simulate_fmu(str(FMU_DIR / "Helicopter.fmu"), start_time=0.0, stop_time=10.0, step_size=0.01,
                 output_interval=0.01, start_values=start_values(row), output=OUTPUTS + ["saturated_channels"])


class Coupled:
    """Scenario B the fmpy way: both FMUs as FMU2Slave, coupled in a Python loop."""

    def __init__(self, tmp):
        from fmpy import extract, read_model_description
        self.parts = {}
        for name in ("Helicopter", "Turbulence"):
            path = str(FMU_DIR / f"{name}.fmu")
            md = read_model_description(path)
            self.parts[name] = (md, extract(path, unzipdir=os.path.join(tmp, name)),
                                {v.name: v.valueReference for v in md.modelVariables})

    def run(self, row, index):
        from fmpy.fmi2 import FMU2Slave
        (hmd, hdir, hvr), (tmd, tdir, tvr) = self.parts["Helicopter"], self.parts["Turbulence"]
        heli = FMU2Slave(guid=hmd.guid, unzipDirectory=hdir, modelIdentifier=hmd.coSimulation.modelIdentifier,
                         instanceName=f"run{index}")
        gusts = FMU2Slave(guid=tmd.guid, unzipDirectory=tdir, modelIdentifier=tmd.coSimulation.modelIdentifier,
                          instanceName=f"turbulence{index}")
        heli.instantiate()
        gusts.instantiate()
        start = start_values(row)
        start.pop("u_ref")
        start["noise_seed"] = int(row["noise_seed"])
        # sim::noise::TYPICAL_SENSOR_NOISE, as the campaign sets it.
        for k, sigma in enumerate([0.1, 0.1, 0.005, 0.005, 0.002, 0.002, 0.001, 0.001, 0.1, 0.005, 0.001, 0.001,
                                   0.001]):
            start[f"noise_std[{k + 1}]"] = sigma
        ints = {n: int(v) for n, v in start.items() if n in ("controller_type", "weights", "control_delay", "noise_seed")}
        heli.setInteger([hvr[n] for n in ints], list(ints.values()))
        reals = {n: v for n, v in start.items() if n not in ints}
        heli.setReal([hvr[n] for n in reals], list(reals.values()))
        gusts.setInteger([tvr["seed"]], [int(row["turbulence_seed"])])
        gusts.setReal([tvr["wind_20ft"]], [30.0])
        for fmu in (heli, gusts):
            fmu.setupExperiment(startTime=0.0, stopTime=20.0)
            fmu.enterInitializationMode()
        heli.setReal([hvr["u_ref"]], [10.0])
        for fmu in (heli, gusts):
            fmu.exitInitializationMode()
        gust_out = [tvr[n] for n in ("u_gust", "v_gust", "w_gust")]
        gust_in = [hvr[n] for n in ("u_gust", "v_gust", "w_gust")]
        outputs = [hvr[n] for n in OUTPUTS]
        saturated = [hvr["saturated_channels"]]
        for n in range(2000):
            t = n * 0.01
            heli.setReal(gust_in, gusts.getReal(gust_out))
            heli.doStep(t, 0.01)
            gusts.doStep(t, 0.01)
            heli.getReal(outputs)
            heli.getInteger(saturated)
        heli.terminate()
        gusts.terminate()
        heli.freeInstance()
        gusts.freeInstance()


def per_run_cpu(function, items):
    function(*items[0])  # warm-up (imports, first load)
    start = time.process_time()
    for item in items[1:]:
        function(*item)
    return (time.process_time() - start) / (len(items) - 1)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=2000)
    parser.add_argument("--fmpy-runs", type=int, default=20)
    parser.add_argument("--million", action="store_true")
    parser.add_argument("--base", help="a folder with the heli-fmu and fmu/ of an earlier build, to compare")
    args = parser.parse_args()
    print(f"## campaign cost per run, {os.cpu_count()} cores, load average {os.getloadavg()}, "
          f"{args.runs} campaign runs, {args.fmpy_runs} fmpy runs")
    with tempfile.TemporaryDirectory() as tmp:
        for scenario, steps in (("A", 1000), ("B", 2000)):
            text = spec_text(scenario, args.runs)
            one, _, table, _, _ = campaign(text, f"{tmp}/{scenario}1", "--jobs", "1")
            two, _, _, _, _ = campaign(text, f"{tmp}/{scenario}2", "--jobs", "2")
            alone = steps_alone(text, tmp, steps * args.runs)
            sample = rows(table, args.fmpy_runs + 1)
            if scenario == "A":
                fmpy = per_run_cpu(fmpy_a, [(row,) for row in sample])
            else:
                coupled = Coupled(tmp)
                fmpy = per_run_cpu(coupled.run, [(row, k) for k, row in enumerate(sample)])
            one, two, alone = one / args.runs, two / args.runs, alone / args.runs
            print(f"{scenario}: per run, CPU ms: campaign --jobs 1 {one * 1e3:.3f}, --jobs 2 {two * 1e3:.3f}, "
                  f"its {steps} steps alone {alone * 1e3:.3f}, fmpy {fmpy * 1e3:.2f}; "
                  f"campaign/steps {one / alone:.2f} (--jobs 1), {two / alone:.2f} (--jobs 2); "
                  f"fmpy/campaign {fmpy / one:.1f}x (--jobs 1)", flush=True)
            if args.base:
                before = base_campaign(pathlib.Path(args.base), text, f"{tmp}/{scenario}base") / args.runs
                print(f"{scenario}: the base build, whole command --jobs 1: {before * 1e3:.3f} CPU ms per run "
                      f"({before / one:.1f}x this build's runs)", flush=True)
        print(f"load average after the runs: {os.getloadavg()}")
        if args.million:
            text = (spec_text("A", 10 ** 6).replace("stop_time = 10.0", "stop_time = 0.1")
                    .replace("transient = 5.0", "transient = 0.0"))
            cpu, peak, table, runs, whole = campaign(text, f"{tmp}/million", "--jobs", "2", timed=True)
            print(f"10^6 runs of 0.1 s (A, 10 steps), --jobs 2: {whole:.1f} s wall in all, of which the runs "
                  f"{runs:.1f} s ({cpu:.1f} CPU s) and the summary and figures {whole - runs:.1f} s; "
                  f"peak RSS {peak:.0f} MiB; table {table.stat().st_size / 2 ** 20:.0f} MiB", flush=True)


if __name__ == "__main__":
    main()

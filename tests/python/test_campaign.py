"""`heli-fmu campaign` (issue 18): the table is the same bytes with 1 or 4
threads and on a dask LocalCluster with one worker killed mid-chunk; bad
specs fail before any run; one run's metrics recomputed through fmpy."""

import os
import pathlib
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from conftest import REPO

EXE = pathlib.Path(os.environ.get("HELI_EXE", REPO / "target" / "release" / "heli-fmu"))

SMALL = """
runs = 24
master_seed = 11
[scenario]
stop_time = 4.0
transient = 1.0
[scenario.commands]
u_ref = 10.0
[scenario.turbulence]
wind_20ft = 30.0
[scales]
"*" = { uniform = [0.8, 1.2] }
Ma = { normal = [1.0, 0.1] }
"""


@pytest.fixture(scope="module")
def fmu_dir(fmu_path):
    if not EXE.is_file():
        pytest.fail(f"{EXE} is missing: build it with `cargo build --release --bins`")
    return pathlib.Path(fmu_path).parent


def campaign(fmu_dir, spec_text, out, *extra, check=True):
    spec = out.with_suffix(".toml")
    out.parent.mkdir(parents=True, exist_ok=True)
    spec.write_text(spec_text)
    env = dict(os.environ, HELI_PYTHON=sys.executable)
    done = subprocess.run([str(EXE), "campaign", str(spec), "--fmu-dir", str(fmu_dir), "--out", str(out), *extra],
                          capture_output=True, text=True, env=env, timeout=600)
    if check:
        assert done.returncode == 0, done.stderr
    return done


def test_same_table_with_one_and_four_threads(fmu_dir, tmp_path):
    campaign(fmu_dir, SMALL, tmp_path / "one", "--jobs", "1")
    campaign(fmu_dir, SMALL, tmp_path / "four", "--jobs", "4")
    one = (tmp_path / "one" / "runs.csv").read_bytes()
    assert one == (tmp_path / "four" / "runs.csv").read_bytes()
    lines = one.decode().splitlines()
    assert len(lines) == 25
    assert [int(l.split(",")[0]) for l in lines[1:]] == list(range(24))
    assert all(",ok,," in l for l in lines[1:]), "every run must complete"
    summary = (tmp_path / "one" / "summary.md").read_text()
    assert "loses stability" in summary and "Most influential derivatives" in summary
    assert (tmp_path / "one" / "histograms.png").stat().st_size > 10_000


@pytest.mark.parametrize("spec_text, message", [
    ("runs = 0\nmaster_seed = 1\n", "runs: 0"),
    ("runs = 3\nmaster_seed = 1\n[scales]\nXq = { uniform = [0.9, 1.1] }\n", "scales.Xq: unknown derivative"),
    ("runs = 3\nmaster_seed = 1\n[scales]\nXu = { normal = [1.0, -0.2] }\n", "sigma must be finite and >= 0"),
])
def test_bad_specs_fail_before_any_run(fmu_dir, tmp_path, spec_text, message):
    done = campaign(fmu_dir, spec_text, tmp_path / "bad", check=False)
    assert done.returncode != 0
    assert message in done.stderr
    assert not (tmp_path / "bad" / "runs.csv").exists()


def test_an_unreachable_scheduler_fails_before_any_run(fmu_dir, tmp_path):
    pytest.importorskip("distributed")
    done = campaign(fmu_dir, SMALL, tmp_path / "nowhere", "--scheduler", "tcp://127.0.0.1:9", check=False)
    assert done.returncode != 0
    assert "cannot reach the dask scheduler at tcp://127.0.0.1:9" in done.stderr
    assert not (tmp_path / "nowhere" / "runs.csv").exists()


def test_dask_with_a_worker_killed_mid_chunk_gives_the_same_table(fmu_dir, tmp_path):
    distributed = pytest.importorskip("distributed")
    # Long runs (60 s at 0.01 s) in chunks of 3, so that a chunk is in flight when the worker dies.
    spec = SMALL.replace("stop_time = 4.0", "stop_time = 60.0")
    campaign(fmu_dir, spec, tmp_path / "local", "--jobs", "2")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=":0") as cluster, distributed.Client(cluster) as client:
        env = dict(os.environ, HELI_PYTHON=sys.executable)
        out = tmp_path / "dask"
        (tmp_path / "dask.toml").write_text(spec)
        proc = subprocess.Popen([str(EXE), "campaign", str(tmp_path / "dask.toml"), "--fmu-dir", str(fmu_dir),
                                 "--out", str(out), "--scheduler", cluster.scheduler_address, "--chunk", "3"],
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
        pids = client.run(os.getpid)
        killed = None
        deadline = time.monotonic() + 60
        while killed is None and time.monotonic() < deadline:
            busy = {w: keys for w, keys in client.processing().items()
                    if any("heli-chunk" in str(k) for k in keys)}
            if busy:
                worker = sorted(busy)[0]
                time.sleep(0.2)  # into the chunk
                os.kill(pids[worker], signal.SIGKILL)
                killed = worker
            time.sleep(0.05)
        assert killed is not None, "no chunk was ever in flight"
        stdout, stderr = proc.communicate(timeout=300)
        assert proc.returncode == 0, stderr
    assert (out / "runs.csv").read_bytes() == (tmp_path / "local" / "runs.csv").read_bytes()


def test_one_run_recomputed_through_fmpy(fmu_dir, tmp_path):
    """Run 0 of a campaign without noise and turbulence, replayed by fmpy with the
    row's scales; max |delta| and the RMS error of u computed here from fmpy's trace."""
    from fmpy import simulate_fmu
    spec = """
runs = 2
master_seed = 4
[scenario]
stop_time = 6.0
transient = 2.0
noise = false
[scenario.commands]
u_ref = 10.0
[scales]
"*" = { uniform = [0.7, 1.3] }
"""
    campaign(fmu_dir, spec, tmp_path / "replay", "--jobs", "1")
    lines = (tmp_path / "replay" / "runs.csv").read_text().splitlines()
    header = lines[0].split(",")
    row = dict(zip(header, lines[1].split(",")))
    start = {name: float(value) for name, value in row.items() if name.startswith("scale_")}
    start.update({"controller_type": 2, "weights": 2, "sample_period": 0.01, "control_delay": 1, "u_ref": 10.0})
    result = simulate_fmu(str(fmu_dir / "Helicopter.fmu"), start_time=0.0, stop_time=6.0, step_size=0.01,
                          output_interval=0.01, start_values=start,
                          output=["u", "delta_lat", "delta_lon", "delta_ped", "delta_col"])
    t = result["time"]
    after = t > 1e-9  # the campaign records after each step
    for channel in ("lat", "lon", "ped", "col"):
        expected = np.abs(result[f"delta_{channel}"][after]).max()
        assert float(row[f"max_abs_delta_{channel}"]) == pytest.approx(expected, rel=1e-9, abs=1e-15)
    window = t >= 2.0 - 1e-9
    rms = np.sqrt(np.mean((result["u"][window] - 10.0) ** 2))
    assert float(row["rms_error_u"]) == pytest.approx(rms, rel=1e-9)


def test_the_split_system_flies_like_the_monolith(fmu_dir, tmp_path):
    """HelicopterPlant + HelicopterController (+ Turbulence) under the campaign's
    Jacobi master against Helicopter.fmu (digital, one sample of delay): with the
    same scales, noise and turbulence the states agree at every step (README,
    "Use it in your co-simulation"), so the tables agree."""
    campaign(fmu_dir, SMALL, tmp_path / "monolith", "--jobs", "2")
    campaign(fmu_dir, 'system = "split"\n' + SMALL, tmp_path / "split", "--jobs", "2")
    monolith = (tmp_path / "monolith" / "runs.csv").read_text().splitlines()
    split = (tmp_path / "split" / "runs.csv").read_text().splitlines()
    assert len(split) == len(monolith) == 25
    header = monolith[0].split(",")
    for a, b in zip(monolith[1:], split[1:]):
        ra, rb = dict(zip(header, a.split(","))), dict(zip(header, b.split(",")))
        assert rb["status"] == "ok", rb["error"]
        for name in header:
            if name in ("status", "error") or not ra[name]:
                assert ra[name] == rb[name], name
            else:
                assert float(rb[name]) == pytest.approx(float(ra[name]), rel=1e-9, abs=1e-12), name


def test_a_failing_run_is_a_row_with_its_error(fmu_dir, tmp_path):
    """tauf scaled to 0 is refused by the FMU when it is set (the physical rows
    divide by it): every run fails, and every run is still a row."""
    spec = "runs = 3\nmaster_seed = 2\n[scenario]\nstop_time = 1.0\ntransient = 0.5\n[scales]\ntauf = { fixed = 0 }\n"
    campaign(fmu_dir, spec, tmp_path / "failing", "--jobs", "2")
    lines = (tmp_path / "failing" / "runs.csv").read_text().splitlines()
    assert [l.split(",")[:2] for l in lines[1:]] == [[str(k), "error"] for k in range(3)]
    assert all("scale_tauf = 0" in l for l in lines[1:]), lines[1]
    assert "3 failed" in (tmp_path / "failing" / "summary.md").read_text()

"""`heli-fmu campaign` (issues 18, 25): the table is the same bytes with 1 or 4
threads; bad specs fail before any run; one run's metrics recomputed through
fmpy; a campaign whose client was killed continues into the same table and
gives the same bytes, and a table of another spec or FMU is refused. The dask
cluster tests are in test_campaign_cluster.py."""

import os
import pathlib
import shutil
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


# ------------------------------------------------------------- issue 25: resume
#: 400 runs of 60 s with turbulence: long enough (a few seconds on one thread)
#: to kill the client in the middle.
LONG = SMALL.replace("runs = 24", "runs = 400").replace("stop_time = 4.0", "stop_time = 60.0")


@pytest.fixture(scope="module")
def uninterrupted(fmu_dir, tmp_path_factory):
    """The table of LONG run in one go (two threads)."""
    out = tmp_path_factory.mktemp("uninterrupted") / "out"
    campaign(fmu_dir, LONG, out, "--jobs", "2")
    return out


def rows_in(path):
    try:
        return path.read_bytes().count(b"\n") - 1
    except FileNotFoundError:
        return -1


@pytest.mark.parametrize("sig", [signal.SIGKILL, signal.SIGINT])
def test_a_killed_campaign_continues_into_the_same_table(fmu_dir, tmp_path, uninterrupted, sig):
    """The client killed mid-run (SIGKILL, or Ctrl-C's SIGINT) leaves a partial
    table; the same command continues it without running its rows again, and
    the finished table is the bytes of the uninterrupted run."""
    out = tmp_path / "out"
    spec = out.with_suffix(".toml")
    spec.write_text(LONG)
    command = [str(EXE), "campaign", str(spec), "--fmu-dir", str(fmu_dir), "--out", str(out), "--jobs", "1"]
    proc = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 120
    while rows_in(out / "runs.csv") < 20 and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.02)
    proc.send_signal(sig)
    proc.communicate(timeout=60)
    assert proc.returncode != 0, "the campaign finished before it could be killed: make LONG longer"
    partial = (out / "runs.csv").read_bytes()
    whole = partial[:partial.rfind(b"\n") + 1]  # a torn last line is dropped
    done = whole.count(b"\n") - 1
    assert 20 <= done < 400, done
    finished = campaign(fmu_dir, LONG, out, "--jobs", "1")
    assert f"{done} of 400 runs were done" in finished.stdout, finished.stdout
    assert f"{400 - done} runs in" in finished.stdout, finished.stdout
    table = (out / "runs.csv").read_bytes()
    assert table.startswith(whole), "the rows already there are kept as they were"
    assert table == (uninterrupted / "runs.csv").read_bytes()
    assert (out / "summary.md").read_bytes() == (uninterrupted / "summary.md").read_bytes()


def partial_copy(uninterrupted, destination, rows, torn):
    """The uninterrupted folder with a table cut after `rows` rows and `torn`
    bytes of the next one (a client killed while writing it)."""
    shutil.copytree(uninterrupted, destination)
    lines = (uninterrupted / "runs.csv").read_bytes().splitlines(keepends=True)
    cut = b"".join(lines[:rows + 1]) + lines[rows + 1][:torn]
    (destination / "runs.csv").write_bytes(cut)
    return cut


@pytest.mark.parametrize("torn", [0, 1, 37])
def test_a_torn_last_line_is_run_again(fmu_dir, tmp_path, uninterrupted, torn):
    out = tmp_path / "out"
    partial_copy(uninterrupted, out, 370, torn)
    done = campaign(fmu_dir, LONG, out, "--jobs", "2")
    assert "370 of 400 runs were done" in done.stdout, done.stdout
    assert (out / "runs.csv").read_bytes() == (uninterrupted / "runs.csv").read_bytes()


def test_a_finished_table_is_not_run_again(fmu_dir, tmp_path, uninterrupted):
    out = tmp_path / "out"
    shutil.copytree(uninterrupted, out)
    (out / "summary.md").unlink()
    done = campaign(fmu_dir, LONG, out, "--jobs", "2")
    assert "400 of 400 runs were done" in done.stdout and "\n0 runs in" in done.stdout, done.stdout
    assert (out / "summary.md").read_bytes() == (uninterrupted / "summary.md").read_bytes()


def test_a_table_of_another_spec_or_fmu_is_refused(fmu_dir, tmp_path, uninterrupted):
    """Never mixed in: the message names what differs, the table is left as it
    was, and --fresh starts again."""
    out = tmp_path / "out"
    cut = partial_copy(uninterrupted, out, 100, 5)
    other_seed = LONG.replace("master_seed = 11", "master_seed = 12")
    refused = campaign(fmu_dir, other_seed, out, "--jobs", "2", check=False)
    assert refused.returncode != 0
    assert "the spec differs" in refused.stderr and "--fresh" in refused.stderr, refused.stderr
    assert (out / "runs.csv").read_bytes() == cut
    # Another Turbulence.fmu: the same archive with one more entry.
    other_fmus = tmp_path / "fmus"
    shutil.copytree(fmu_dir, other_fmus)
    import zipfile
    with zipfile.ZipFile(other_fmus / "Turbulence.fmu", "a") as archive:
        archive.writestr("documentation/note.txt", "changed")
    refused = campaign(other_fmus, LONG, out, "--jobs", "2", check=False)
    assert refused.returncode != 0
    assert "the Turbulence.fmu differs" in refused.stderr, refused.stderr
    assert (out / "runs.csv").read_bytes() == cut
    fresh = campaign(fmu_dir, other_seed.replace("runs = 400", "runs = 5"), out, "--jobs", "2", "--fresh")
    assert "continued" not in fresh.stdout
    assert rows_in(out / "runs.csv") == 5

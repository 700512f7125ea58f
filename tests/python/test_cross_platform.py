"""linux64 against win64 (issue 16, items 2 and 3): the same harness, `heli-fmu`
built for each platform, drives the packaged FMUs of ``target/fmu/`` through the
binary of its own platform — natively on Linux, the win64 DLL under Wine
(``scripts/wine.sh``) — and the results are compared here:

- the main job's scenarios (the paper's, the digital ones, the co-simulated
  system; ``heli-fmu run-fmus``): every CSV value bit for bit where no libm
  function is involved, else within 1e-12 of the column's largest magnitude;
- one FMU state across platforms (``state-save`` / ``state-resume``): a blob
  serialised half way through scenario 5b by one binary is restored by the
  other in a fresh instance, which must continue as the uninterrupted run does;
- a blob of another FMU or of another layout version is refused, with a message.

Needs the release FMUs (``scripts/release.sh``), the win64 harness
``target/x86_64-pc-windows-gnu/release/heli-fmu.exe`` and Wine; scripts/test.sh
provides all three. ``HELI_PLATFORMS`` without win64 skips this file, saying so.
"""

from __future__ import annotations

import csv
import functools
import os
import pathlib
import subprocess

import pytest

from conftest import REPO

PLATFORMS = os.environ.get("HELI_PLATFORMS", "linux64 win64 darwin64").split()
pytestmark = pytest.mark.skipif("win64" not in PLATFORMS, reason="HELI_PLATFORMS excludes win64")

TARGET = REPO / "target"
FMUS = TARGET / "fmu"
OUT = TARGET / "cross-platform"
HOST_EXE = TARGET / "release" / "heli-fmu"
WIN_EXE = TARGET / "x86_64-pc-windows-gnu" / "release" / "heli-fmu.exe"
WINE = os.environ.get("HELI_WINE", str(REPO / "scripts" / "wine.sh"))
RELATIVE_TOLERANCE = 1e-12

#: Runs that must agree bit for bit: no measurement noise, no turbulence, no
#: input computed with a libm function. (Their only libm calls are ln and exp in
#: the scaling of the CARE's sign iteration at initialization; both runtimes gave
#: the same gain here, so these runs are held to identity.)
BIT_FOR_BIT = {
    "s1_open_loop_forward", "s2_forward_state_error_noise_off", "s2_forward_state_error_noise_off_long",
    "s3_forward_feedforward_noise_off", "s4_axial_climb_state_error_noise_off",
    "s4_axial_climb_feedforward_noise_off",
}
#: Every other run draws Gaussian measurement noise by Marsaglia's polar method
#: (src/sim/noise.rs), whose ln rounds differently in glibc and in Windows' C
#: runtime for some arguments; a one-ulp difference in one noise sample then moves
#: the rest of the run. Scenario 5d adds cos (the 1-cosine gust, computed by the
#: harness), the system s6 the Dryden filters' exp and powf and the turbulence's own
#: polar-method noise. They must agree within RELATIVE_TOLERANCE of each column's
#: largest magnitude.


def _run(args: list[str]) -> subprocess.CompletedProcess:
    return subprocess.run(args, capture_output=True, text=True, timeout=1800)


def _require_tools():
    missing = [str(p) for p in (HOST_EXE, WIN_EXE, FMUS / "Helicopter.fmu") if not p.is_file()]
    assert not missing, f"missing {missing}: scripts/test.sh builds them (scripts/release.sh, cargo build --target x86_64-pc-windows-gnu)"


def _host(*args: str) -> subprocess.CompletedProcess:
    return _run([str(HOST_EXE), *args])


def _win(*args: str) -> subprocess.CompletedProcess:
    return _run([WINE, str(WIN_EXE), *args])


def _ok(result: subprocess.CompletedProcess, what: str) -> subprocess.CompletedProcess:
    assert result.returncode == 0, f"{what} failed ({result.returncode}):\n{result.stdout[-3000:]}\n{result.stderr[-3000:]}"
    return result


@functools.cache
def _scenario_runs() -> tuple[pathlib.Path, pathlib.Path]:
    _require_tools()
    linux, win = OUT / "linux64" / "paper", OUT / "win64" / "paper"
    _ok(_host("run-fmus", str(FMUS), str(linux)), "linux64 run-fmus")
    _ok(_win("run-fmus", str(FMUS), str(win)), "win64 run-fmus (Wine)")
    return linux, win


def _read(path: pathlib.Path) -> tuple[list[str], list[list[float]]]:
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], [[float(v) for v in row] for row in rows[1:]]


def _compare(a: pathlib.Path, b: pathlib.Path) -> tuple[bool, float]:
    """(bit for bit, largest difference relative to its column's largest magnitude)."""
    header_a, rows_a = _read(a)
    header_b, rows_b = _read(b)
    assert header_a == header_b and len(rows_a) == len(rows_b), f"{a.name}: different columns or lengths"
    identical = a.read_bytes() == b.read_bytes()
    worst = 0.0
    for column in range(len(header_a)):
        xs = [r[column] for r in rows_a]
        ys = [r[column] for r in rows_b]
        scale = max(max(abs(x) for x in xs), max(abs(y) for y in ys))
        if scale > 0:
            worst = max(worst, max(abs(x - y) for x, y in zip(xs, ys)) / scale)
    return identical, worst


def test_scenarios_agree_between_linux64_and_win64():
    linux, win = _scenario_runs()
    names = sorted(p.name for p in linux.glob("*.csv"))
    assert len(names) >= 15, f"only {names} in {linux}"
    assert names == sorted(p.name for p in win.glob("*.csv")), "the two runs wrote different CSV files"
    assert BIT_FOR_BIT <= {n.removesuffix(".csv") for n in names}, "a run of BIT_FOR_BIT is missing"
    report, failures = [], []
    for name in names:
        identical, worst = _compare(linux / name, win / name)
        report.append(f"{name}: {'bit for bit' if identical else f'max rel. difference {worst:.2e}'}")
        if name.removesuffix(".csv") in BIT_FOR_BIT:
            if not identical:
                failures.append(report[-1] + " (must be bit for bit)")
        elif worst > RELATIVE_TOLERANCE:
            failures.append(report[-1])
    print("\n".join(report))
    assert not failures, "linux64 and win64 disagree:\n" + "\n".join(failures)


def test_state_moves_between_linux64_and_win64_and_continues_identically():
    _require_tools()
    out = OUT / "state"
    out.mkdir(parents=True, exist_ok=True)
    runs = {}
    for platform, call in (("linux64", _host), ("win64", _win)):
        blob, rest = out / f"{platform}.blob", out / f"{platform}_uninterrupted.csv"
        _ok(call("state-save", str(FMUS), str(blob), str(rest)), f"{platform} state-save")
        runs[platform] = (blob, rest)
    for saver, resumer, call in (("linux64", "win64", _win), ("win64", "linux64", _host),
                                 ("linux64", "linux64", _host), ("win64", "win64", _win)):
        blob, uninterrupted = runs[saver]
        resumed = out / f"{saver}_blob_resumed_on_{resumer}.csv"
        _ok(call("state-resume", str(FMUS), str(blob), str(resumed)), f"{resumer} state-resume of a {saver} blob")
        # Against the uninterrupted run of the resuming platform: bit for bit.
        _, own = runs[resumer]
        assert resumed.read_bytes() == own.read_bytes(), (
            f"a {saver} blob resumed on {resumer} does not continue as {resumer}'s uninterrupted run")
        identical, worst = _compare(resumed, uninterrupted)
        assert identical or worst <= RELATIVE_TOLERANCE, (
            f"{saver} blob on {resumer} vs {saver}'s own run: {worst:.2e}")
    # The two platforms' blobs: same layout, same length.
    assert runs["linux64"][0].stat().st_size == runs["win64"][0].stat().st_size


def test_win64_refuses_a_blob_of_another_layout_version_or_of_another_fmu():
    _require_tools()
    out = OUT / "state"
    blob = out / "linux64.blob"
    if not blob.is_file():
        _ok(_host("state-save", str(FMUS), str(blob), str(out / "linux64_uninterrupted.csv")), "linux64 state-save")
    data = bytearray(blob.read_bytes())
    assert data[:8] == b"HELIFMU\0", "the blob starts with the magic bytes of src/codec.rs"
    version = int.from_bytes(data[8:12], "little")
    other_version = out / "other_version.blob"
    other_version.write_bytes(bytes(data[:8]) + (version + 1).to_bytes(4, "little") + bytes(data[12:]))
    result = _win("state-resume", str(FMUS), str(other_version), str(out / "refused.csv"))
    assert result.returncode != 0
    assert f"format version {version + 1}, this FMU reads version {version}" in result.stderr, result.stderr[-2000:]
    # The identity (the GUID) is a length-prefixed string after the version.
    length = int.from_bytes(data[12:16], "little")
    guid = data[16:16 + length]
    foreign = "{00000000-0000-0000-0000-000000000000}".encode()
    assert len(foreign) == length and foreign != guid
    body = bytes(data[:16]) + foreign + bytes(data[16 + length:-8])
    other_fmu = out / "other_fmu.blob"
    # A correct checksum (FNV-1a 64 of everything before it, little-endian), so
    # that the identity check, not the corruption check, refuses it.
    other_fmu.write_bytes(body + _fnv1a64(body).to_bytes(8, "little"))
    result = _win("state-resume", str(FMUS), str(other_fmu), str(out / "refused.csv"))
    assert result.returncode != 0
    assert f"belongs to another model (GUID {foreign.decode()}), this is {guid.decode()}" in result.stderr, \
        result.stderr[-2000:]


def _fnv1a64(data: bytes) -> int:
    """FNV-1a, 64 bit, as published (offset basis 0xcbf29ce484222325, prime 0x100000001b3)."""
    h = 0xCBF29CE484222325
    for byte in data:
        h = ((h ^ byte) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h

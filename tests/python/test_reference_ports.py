"""The Reference FMUs' models written anew on fmukit (reference/<model>/)
against the Reference FMUs v0.0.39 themselves: every case of
reference/data/cases.json is run in fmpy on the port, by the same script that
made the committed results from the Reference FMUs
(reference/data/make_reference_data.py), and the two CSV files must be the
same bytes: every value printed with 17 significant digits, so bit for bit.

Where the arithmetic differs, the case is listed in TOLERANT with the reason
and compared to 1e-12 relative instead. Variables a port has beyond the
Reference FMU (BEYOND_THE_REFERENCE) are recorded too; their columns are
taken out of the port's CSV before the comparison, and their own tests check
them.

The ports are bundled by scripts/bundle_reference_ports.sh into
target/reference-fmu/{2.0,3.0}/ (REFERENCE_FMUS names another folder).
"""
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "reference" / "data"
CASES = json.loads((DATA / "cases.json").read_text())["cases"]
# Cases the Reference FMUs refused (fmi3GetContinuousStates with nx = 0 in fmpy's Euler).
NOT_GENERATED = json.loads((DATA / "cases.json").read_text())["not_generated"]

# "<Model>/<case>": why the port's arithmetic differs from the Reference FMU's.
TOLERANT = {}

# "<Model>": the variables the port declares beyond the Reference FMU v0.0.39 (and where they are checked).
BEYOND_THE_REFERENCE = {
    # reference/feedthrough/tests/arrays.rs, tests/python/test_feedthrough_arrays.py
    "Feedthrough": {"Float64_array_input", "Float64_array_output"},
}


def fmus_folder():
    folder = os.environ.get("REFERENCE_FMUS")
    if folder:
        return Path(folder)
    return ROOT / "target" / "reference-fmu"


def ported(model):
    folder = fmus_folder()
    return (folder / "2.0" / f"{model}.fmu").exists() or (folder / "3.0" / f"{model}.fmu").exists()


@pytest.fixture(scope="module")
def port_results(tmp_path_factory):
    """Every case on the ports, written by the reference script into a temporary folder."""
    out = tmp_path_factory.mktemp("port-results")
    models = sorted({c["model"] for c in CASES if ported(c["model"])})
    if not models:
        pytest.skip(f"no ported FMU in {fmus_folder()}: run scripts/bundle_reference_ports.sh")
    # The ids of cases.json only: the script would also try the cases it could not
    # generate from the Reference FMUs (`not_generated`), and stop when a port runs one.
    ids = [c["id"] for c in CASES if c["model"] in models]
    subprocess.run(
        [sys.executable, str(DATA / "make_reference_data.py"), "--fmus", str(fmus_folder()), "--out", str(out),
         "--only", *ids],
        check=True, capture_output=True, text=True,
    )
    return out


def numbers(line):
    return [field for field in line.split(",")]


def raw_fields(line):
    """The fields of one CSV line as written (quotes kept): commas inside quotes do not split."""
    fields, start, quoted = [], 0, False
    for i, c in enumerate(line):
        if c == '"':
            quoted = not quoted
        elif c == "," and not quoted:
            fields.append(line[start:i])
            start = i + 1
    fields.append(line[start:])
    return fields


def without_columns(text, names):
    """The CSV `text` without the columns whose (quoted) header is one of `names`."""
    lines = text.split("\n")
    header = raw_fields(lines[0])
    keep = [i for i, name in enumerate(header) if name.strip('"') not in names]
    assert len(keep) == len(header) - len(names), f"expected the columns {sorted(names)} in {header}"
    return "\n".join(",".join(raw_fields(line)[i] for i in keep) if line else line for line in lines)


@pytest.mark.parametrize("case", CASES, ids=[c["id"] for c in CASES])
def test_port_equals_the_reference_fmu(case, port_results):
    if not ported(case["model"]):
        pytest.skip(f"{case['model']} is not ported")
    ours = (port_results / case["file"]).read_text()
    theirs = (DATA / case["file"]).read_text()
    beyond = BEYOND_THE_REFERENCE.get(case["model"], set())
    if beyond and case["edition"] == "3.0":
        ours = without_columns(ours, beyond)
    if case["id"] not in TOLERANT:
        assert ours == theirs, f"{case['id']}: the port's results differ from the Reference FMU's"
        return
    our_lines, their_lines = ours.splitlines(), theirs.splitlines()
    assert len(our_lines) == len(their_lines) and our_lines[0] == their_lines[0]
    for ours_line, theirs_line in zip(our_lines[1:], their_lines[1:]):
        for a, b in zip(numbers(ours_line), numbers(theirs_line)):
            try:
                x, y = float(a), float(b)
            except ValueError:
                assert a == b
                continue
            assert abs(x - y) <= 1e-12 * max(abs(x), abs(y), 1e-300), f"{case['id']}: {a} vs {b}"


def twin_columns(text, names):
    """The rows of a CSV text restricted to the columns `names`, in that order."""
    lines = text.splitlines()
    header = [field.strip('"') for field in lines[0].split(",")]
    keep = [header.index(name) for name in names]
    return [[fields[k] for k in keep] for fields in (line.split(",") for line in lines[1:])]


@pytest.fixture(scope="module")
def refused_results(tmp_path_factory):
    """The cases the Reference FMUs refused, on the ports, by the reference script."""
    out = tmp_path_factory.mktemp("refused-results")
    ids = [c["id"] for c in NOT_GENERATED if ported(c["model"])]
    if ids:
        subprocess.run(
            [sys.executable, str(DATA / "make_reference_data.py"), "--fmus", str(fmus_folder()), "--out", str(out),
             "--only", *ids],
            check=True, capture_output=True, text=True,
        )
    return out


@pytest.mark.parametrize("case", NOT_GENERATED, ids=[c["id"] for c in NOT_GENERATED])
def test_port_runs_what_the_reference_fmu_refused_as_its_fmi2_twin(case, refused_results):
    """FMI 3.0 allows fmi3GetContinuousStates with nContinuousStates = 0, which the
    Reference FMUs without continuous states refuse; a port that answers it must give
    what the FMI 2.0 Reference FMU gave in the same case, on the columns both share."""
    if not ported(case["model"]):
        pytest.skip(f"{case['model']} is not ported")
    ours = refused_results / f"{case['id']}.csv"
    if not ours.exists():
        pytest.skip(f"{case['id']}: the port refuses it too")
    twin = DATA / f"{case['id'].replace('/fmi3_', '/fmi2_')}.csv"
    ours_text, twin_text = ours.read_text(), twin.read_text()
    ours_header = [field.strip('"') for field in ours_text.splitlines()[0].split(",")]
    twin_header = [field.strip('"') for field in twin_text.splitlines()[0].split(",")]
    shared = [name for name in ours_header if name in twin_header]
    assert "time" in shared and len(shared) > 1
    assert twin_columns(ours_text, shared) == twin_columns(twin_text, shared), f"{case['id']} differs from {twin.name}"

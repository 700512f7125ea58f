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

"""The Feedthrough port's array pair beyond the Reference FMU (reference/feedthrough):
fmpy reads `Float64_array_input` (value reference 35, 2 x 3) and
`Float64_array_output` (36) from the FMI 3.0 description and simulates them, the
output equal to the input element by element. No reference CSV covers them
(upstream v0.0.39's Feedthrough has no array); the expected values are the
literals here.

The FMU is bundled by scripts/bundle_reference_ports.sh into
target/reference-fmu/3.0/Feedthrough.fmu (REFERENCE_FMUS names another folder).
"""
import os
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

ROOT = Path(__file__).resolve().parents[2]
FOLDER = Path(os.environ.get("REFERENCE_FMUS", ROOT / "target" / "reference-fmu"))
FMU3 = FOLDER / "3.0" / "Feedthrough.fmu"
FMU2 = FOLDER / "2.0" / "Feedthrough.fmu"

START = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]
VALUES = [-0.0, 5e-324, 1.7976931348623157e308, -1.5, 0.1, -7.25]


@pytest.fixture(scope="module")
def fmu3():
    if not FMU3.exists():
        pytest.skip(f"{FMU3} is missing: run scripts/bundle_reference_ports.sh")
    return str(FMU3)


def test_fmpy_reads_the_arrays_from_the_fmi3_description(fmu3):
    variables = {v.name: v for v in read_model_description(fmu3).modelVariables}
    array_in, array_out = variables["Float64_array_input"], variables["Float64_array_output"]
    assert (array_in.valueReference, array_in.causality, array_in.type) == (35, "input", "Float64")
    assert (array_out.valueReference, array_out.causality, array_out.type) == (36, "output", "Float64")
    assert tuple(array_in.shape) == (2, 3) and tuple(array_out.shape) == (2, 3)
    assert [float(s) for s in array_in.start.split()] == START


def test_fmi2_has_no_arrays():
    if not FMU2.exists():
        pytest.skip(f"{FMU2} is missing: run scripts/bundle_reference_ports.sh")
    names = {v.name for v in read_model_description(str(FMU2)).modelVariables}
    assert not {"Float64_array_input", "Float64_array_output"} & names


@pytest.mark.parametrize("fmi_type", ["CoSimulation", "ModelExchange"])
def test_the_output_array_follows_the_input_array_in_fmpy(fmu3, fmi_type):
    names = ["Float64_array_input", "Float64_array_output"]
    default = simulate_fmu(fmu3, fmi_type=fmi_type, output_interval=0.5, output=names)
    expected = np.array(START).reshape(2, 3)
    for row in default:
        assert np.array_equal(row["Float64_array_input"], expected)
        assert np.array_equal(row["Float64_array_output"], expected)
    changed = simulate_fmu(fmu3, fmi_type=fmi_type, output_interval=0.5, output=names,
                           start_values={"Float64_array_input": VALUES})
    expected_bits = np.array(VALUES).reshape(2, 3).view(np.uint64)
    assert len(changed) >= 5
    for row in changed:
        assert np.array_equal(np.asarray(row["Float64_array_output"]).view(np.uint64), expected_bits)

"""The initial states (issue 24) in fmpy: the 13 state outputs of
``HelicopterPlant.fmu`` and ``Helicopter.fmu`` declare ``initial="exact"``,
start 0 (FMI 2.0.5 §2.2.7, FMI 3.0.2 §2.4.7.4), and the states start where
the importer sets them, in Co-Simulation and Model Exchange, both editions.

- The plant's free response from a perturbed start against scipy: with the
  controls and gusts at 0 the plant is x' = A x, so x(t) = expm(A t) x0, A
  built from ``data/table3.csv`` by ``conftest.reference_matrices`` (not by the
  code under test). Co-Simulation to 1e-9 of the largest |x|, Model Exchange
  (CVode) to 1e-6.
- The monolith (digital, Bryson, delay 1, u_ref = 10 ft/s) from the same
  perturbed start: Model Exchange reproduces Co-Simulation to 1e-6 of each
  state's largest |x| (docs/MODEL_EXCHANGE.md), and the first sample is the
  perturbed state in both.

Split = monolith from a perturbed start, bit for bit: ``tests/initial_states.rs``
(both editions through the C ABI), ``tests/main_job.rs`` (the main job's
master) and, in libcosim, ``test_system.py``.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg
from fmpy import read_model_description, simulate_fmu

from conftest import PACKAGE_HINT, REPO, STATES

FMU_DIR = REPO / "target" / "fmu"
#: A perturbed start: every state off trim (ft/s, rad/s, rad).
PERTURBED = {s: 0.02 * (k + 1) * (1 if k % 2 == 0 else -1) for k, s in enumerate(STATES)}
STOP = 2.0
H = 0.01


def _path(edition: str, identifier: str) -> str:
    path = FMU_DIR / ("fmi3" if edition == "3.0" else "") / f"{identifier}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: {PACKAGE_HINT}", pytrace=False)
    return str(path)


def _run(path: str, fmi_type: str, start_values: dict, stop: float = STOP, **options):
    """The states on the output grid k*H (Model Exchange records events twice: the
    first row at each grid time is kept; the states are continuous there)."""
    result = simulate_fmu(path, fmi_type=fmi_type, start_time=0.0, stop_time=stop, output_interval=H,
                          start_values=start_values, output=STATES, **options)
    grid = np.arange(round(stop / H) + 1) * H
    rows = [int(np.flatnonzero(np.abs(result["time"] - t) < 1e-9)[0]) for t in grid]
    return result[rows]


@pytest.mark.parametrize("edition", ["2.0", "3.0"])
def test_the_state_outputs_are_exact_with_start_zero(edition):
    for identifier in ("HelicopterPlant", "Helicopter"):
        md = read_model_description(_path(edition, identifier))
        variables = {v.name: v for v in md.modelVariables}
        for s in STATES:
            v = variables[s]
            assert (v.causality, v.variability, v.initial, float(v.start)) == ("output", "continuous", "exact", 0.0)


@pytest.mark.parametrize("edition", ["2.0", "3.0"])
@pytest.mark.parametrize("fmi_type", ["CoSimulation", "ModelExchange"])
def test_the_plant_s_free_response_from_a_perturbed_start_is_expm(data_dir, reference, edition, fmi_type):
    A, _ = reference.matrices(data_dir, "forward", "paper")  # the plant's start values
    x0 = np.array([PERTURBED[s] for s in STATES])
    options = {"relative_tolerance": 1e-10} if fmi_type == "ModelExchange" else {}
    result = _run(_path(edition, "HelicopterPlant"), fmi_type, PERTURBED, **options)
    times = result["time"]
    got = np.column_stack([result[s] for s in STATES])
    np.testing.assert_array_equal(got[0], x0)
    expected = np.array([scipy.linalg.expm(A * t) @ x0 for t in times])
    scale = np.abs(expected).max()
    worst = np.abs(got - expected).max() / scale
    tolerance = 1e-9 if fmi_type == "CoSimulation" else 1e-6
    assert worst <= tolerance, f"FMI {edition} {fmi_type}: {worst:.2e} of the largest |x| from expm(A t) x0"
    assert np.abs(got[-1] - x0).max() > 0.01, "the open loop moved"


DIGITAL = {"controller_type": 2, "weights": 2, "control_delay": 1, "sample_period": 0.01, "u_ref": 10.0}


@pytest.mark.parametrize("edition", ["2.0", "3.0"])
def test_the_monolith_from_a_perturbed_start_in_model_exchange_and_co_simulation(edition):
    path = _path(edition, "Helicopter")
    start = {**DIGITAL, **PERTURBED}
    cs = _run(path, "CoSimulation", start)
    me = _run(path, "ModelExchange", start, relative_tolerance=1e-10)
    x0 = np.array([PERTURBED[s] for s in STATES])
    for result in (cs, me):
        np.testing.assert_array_equal(np.array([result[s][0] for s in STATES]), x0)
    for s in STATES:
        scale = max(np.abs(cs[s]).max(), 1e-2)
        worst = np.abs(me[s] - cs[s]).max() / scale
        assert worst <= 1e-6, f"FMI {edition}: {s} differs by {worst:.2e} of its largest |x| (ME against CS)"
    # The perturbed start matters: the run differs from the one from trim.
    trim = _run(path, "CoSimulation", DIGITAL)
    assert abs(trim["theta"][50] - cs["theta"][50]) > 1e-4

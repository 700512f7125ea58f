"""The co-simulated system (issue 11): ``HelicopterSystem.ssp`` — Turbulence →
HelicopterPlant ⇄ HelicopterController — is valid SSP 1.0, runs in a real
co-simulation engine (libcosim, through libcosimpy's SSP loader), and gives
exactly what the monolithic ``Helicopter.fmu`` gives in digital mode with the
same parameters, one sample of delay and the recorded gusts.

Why split and monolith agree: the controller samples its input x(t_k) at t_k and
its command acts from t_{k+1} (control_delay = 1); libcosim's fixed-step master
transfers the plant's output at t_k to the controller before the step from t_k
and the controller's output at t_{k+1} to the plant after it, so the plant sees
on [t_k, t_{k+1}) the command computed from x(t_{k-1}) — in the monolith the
same command is in flight on the same interval. The gusts sampled at t_k are
held over [t_k, t_{k+1}) by both. The plant FMU and the monolith step the same
exact discretisation of the same matrices, so the agreement is to rounding.
"""

from __future__ import annotations

import pathlib
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest

from conftest import STATES
from ssp_schema import check_libcosim_compatible, osp_step_size, validate_ssd

STEP = 0.01
STEPS = 2000  # 20 s, the system's DefaultExperiment
COMPONENTS = {"Turbulence": "Turbulence.fmu", "Plant": "HelicopterPlant.fmu", "Controller": "HelicopterController.fmu"}


@pytest.fixture(scope="module")
def ssp_path(fmu_path) -> pathlib.Path:
    path = pathlib.Path(fmu_path).parent / "HelicopterSystem.ssp"
    if not path.is_file():
        pytest.fail(f"{path} does not exist: `cargo run --release -- package` writes it", pytrace=False)
    return path


def test_the_system_is_valid_ssp_1_0_and_fit_for_libcosim(ssp_path):
    info = validate_ssd(ssp_path)
    check_libcosim_compatible(ssp_path)
    assert osp_step_size(info) == pytest.approx(STEP)
    with zipfile.ZipFile(ssp_path) as z:
        names = set(z.namelist())
    for fmu in COMPONENTS.values():
        assert f"resources/{fmu}" in names
    ssd = ET.fromstring(zipfile.ZipFile(ssp_path).read("SystemStructure.ssd"))
    connections = {(c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector"))
                   for c in ssd.iter() if c.tag.endswith("}Connection")}
    expected = {("Turbulence", f"{a}_gust", "Plant", f"{a}_gust") for a in "uvw"}
    expected |= {("Plant", s, "Controller", s) for s in STATES}
    expected |= {("Controller", f"delta_{c}", "Plant", f"delta_{c}") for c in ("lat", "lon", "ped", "col")}
    assert connections == expected


# libcosim is a C++ library that aborts on some inputs: run it in a child
# interpreter so that a crash is this test's failure, not pytest's.
LIBCOSIM_SCRIPT = r"""
import sys
import numpy as np
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

log_output_level(CosimLogLevel.WARNING)
ssp, steps, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
# Optional: the Plant's initial states "name=value,..." (its state outputs' start values).
initial = dict(item.split("=") for item in sys.argv[5].split(",")) if len(sys.argv) > 5 else {}
execution = CosimExecution.from_ssp_file(ssp)  # the step size: the SSD's OSP annotation
series = CosimObserver.create_time_series(buffer_size=steps + 10)
assert execution.add_observer(observer=series)
watched = {"Plant": sys.argv[4].split(","), "Controller": ["delta_lat", "delta_lon", "delta_ped", "delta_col"],
           "Turbulence": ["u_gust", "v_gust", "w_gust"]}
refs = {}
for instance, names in watched.items():
    index = execution.slave_index_from_instance_name(instance)
    variables = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    for name in names:
        assert series.start_time_series(index, variables[name], CosimVariableType.REAL), name
        refs[f"{instance}.{name}"] = (index, variables[name])
    if instance == "Plant":
        for name, value in initial.items():
            assert execution.real_initial_value(index, variables[name], float(value)), name
# The observer records the initial values (step 0) and after each step but the
# last: one step more than needed.
assert execution.step(step_count=steps + 1)
data = {}
for key, (index, vr) in refs.items():
    t, step, values = series.time_series_real_samples(index, vr, from_step=0, sample_count=steps + 2)
    t, values = t[:steps + 1], values[:steps + 1]
    data[key] = np.array(values)
    data["t"] = np.array(t) * 1e-9
np.savez(out, **data)
print("DONE")
"""


def run_libcosim(ssp_path, out, steps: int = STEPS, initial: dict | None = None) -> dict:
    arguments = [sys.executable, "-c", LIBCOSIM_SCRIPT, str(ssp_path), str(steps), str(out), ",".join(STATES)]
    if initial:
        arguments.append(",".join(f"{name}={value!r}" for name, value in initial.items()))
    proc = subprocess.run(arguments, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0 and "DONE" in proc.stdout, (
        f"the libcosim run died (exit {proc.returncode})\nstdout:\n{proc.stdout[-3000:]}\nstderr:\n{proc.stderr[-3000:]}")
    data = dict(np.load(out))
    assert len(data["t"]) == steps + 1
    np.testing.assert_allclose(data["t"], np.arange(steps + 1) * STEP, rtol=0, atol=1e-12)
    return data


@pytest.fixture(scope="module")
def libcosim_run(ssp_path, tmp_path_factory):
    return run_libcosim(ssp_path, tmp_path_factory.mktemp("system") / "libcosim.npz")


def ssv_parameters(ssp_path: pathlib.Path, element: str) -> dict[str, tuple[str, str]]:
    """The parameter values an element gets, read from the package's .ssv as an importer reads them."""
    root = ET.fromstring(zipfile.ZipFile(ssp_path).read(f"resources/{element}.ssv"))
    out = {}
    for parameter in root.iter():
        if parameter.tag.endswith("}Parameter"):
            (value,) = list(parameter)
            out[parameter.get("name")] = (value.tag.split("}")[1], value.get("value"))
    return out


def monolith(fmu_path: str, parameters: dict, gusts: np.ndarray, steps: int, initial: dict | None = None) -> np.ndarray:
    """Helicopter.fmu stepped through fmpy's low-level API with `parameters`, the
    digital controller, the gust at t_k set before the step from t_k, and the
    initial states `initial` (the state outputs' start values)."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave
    md = read_model_description(fmu_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu_path), modelIdentifier="Helicopter",
                      instanceName="monolith")
    slave.instantiate()
    for name, (kind, value) in parameters.items():
        if kind == "Real":
            slave.setReal([vr[name]], [float(value)])
        elif kind == "Integer":  # also the Enumerations of the monolith: same item values
            slave.setInteger([vr[name]], [int(value)])
        else:
            slave.setBoolean([vr[name]], [value == "true"])
    slave.setInteger([vr["controller_type"]], [2])  # digital: the split controller's kind
    for name, value in (initial or {}).items():
        slave.setReal([vr[name]], [value])
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    state_vrs = [vr[s] for s in STATES]
    gust_vrs = [vr[g] for g in ("u_gust", "v_gust", "w_gust")]
    x = np.zeros((steps + 1, len(STATES)))
    x[0] = slave.getReal(state_vrs)
    for k in range(steps):
        slave.setReal(gust_vrs, list(gusts[k]))
        slave.doStep(k * STEP, STEP)
        x[k + 1] = slave.getReal(state_vrs)
    slave.terminate()
    slave.freeInstance()
    return x


def test_split_and_monolith_agree_at_every_step(fmu_path, ssp_path, libcosim_run):
    parameters = {**ssv_parameters(ssp_path, "Plant"), **ssv_parameters(ssp_path, "Controller")}
    assert parameters["control_delay"] == ("Integer", "1") and parameters["weights"] == ("Integer", "2")
    gusts = np.column_stack([libcosim_run[f"Turbulence.{a}_gust"] for a in "uvw"])
    split = np.column_stack([libcosim_run[f"Plant.{s}"] for s in STATES])
    mono = monolith(fmu_path, parameters, gusts, STEPS)
    scale = np.abs(split).max(axis=0)
    assert np.all(scale > 0), "a state never moved: the system did not run"
    difference = np.abs(mono - split) / scale
    worst = np.unravel_index(difference.argmax(), difference.shape)
    assert difference.max() <= 1e-9, (f"split and monolith differ by {difference.max():.3e} (state "
                                      f"{STATES[worst[1]]} at t = {worst[0] * STEP:.2f} s)")


def test_split_and_monolith_agree_from_a_perturbed_start(fmu_path, ssp_path, tmp_path):
    """Issue 24: the Plant's initial states set in libcosim (real_initial_value on
    its state outputs, initial = exact), the monolith given the same: the same
    agreement as from trim, and both start at the perturbed state."""
    initial = {"u": 2.0, "w": -1.0, "theta": 0.05, "p": 0.02, "r": -0.01}
    steps = 500
    run = run_libcosim(ssp_path, tmp_path / "perturbed.npz", steps=steps, initial=initial)
    parameters = {**ssv_parameters(ssp_path, "Plant"), **ssv_parameters(ssp_path, "Controller")}
    gusts = np.column_stack([run[f"Turbulence.{a}_gust"] for a in "uvw"])
    split = np.column_stack([run[f"Plant.{s}"] for s in STATES])
    mono = monolith(fmu_path, parameters, gusts, steps, initial=initial)
    x0 = np.array([initial.get(s, 0.0) for s in STATES])
    np.testing.assert_array_equal(split[0], x0)
    np.testing.assert_array_equal(mono[0], x0)
    scale = np.abs(split).max(axis=0)
    difference = np.abs(mono - split) / np.where(scale > 0, scale, 1.0)
    worst = np.unravel_index(difference.argmax(), difference.shape)
    assert difference.max() <= 1e-9, (f"split and monolith differ by {difference.max():.3e} (state "
                                      f"{STATES[worst[1]]} at t = {worst[0] * STEP:.2f} s)")


def test_the_gusts_are_moderate_dryden_turbulence(libcosim_run):
    # MIL-F-8785C at 100 ft, W20 = 50.6 ft/s: sigma_w = 5.06 ft/s, sigma_u = sigma_v = sigma_w / (0.177 +
    # 0.000823 h)^0.4 = 8.60 ft/s. Over 20 s only a few scale lengths (L_u = 505 ft at 49.2 ft/s) pass, so
    # only the order of magnitude is checked here (the spectra are in test_turbulence_psd.py).
    w = libcosim_run["Turbulence.w_gust"]
    assert 0.2 * 5.06 < w.std() < 3 * 5.06
    assert np.all(np.isfinite(w))


def test_the_controls_reach_the_plant_one_step_later(libcosim_run):
    # libcosim's fixed-step master: the plant's input on [t_k, t_k+1) is the controller's output at t_k.
    delta = libcosim_run["Controller.delta_lon"]
    assert delta[0] == 0.0, "c_-1 = 0: nothing is in flight at the start"
    assert np.any(delta[1:] != 0.0)

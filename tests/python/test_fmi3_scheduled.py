"""Scheduled Execution of ``target/fmu/fmi3/HelicopterControllerSE.fmu`` in fmpy (issue 24).

The scheduler's loop of docs/FMI3.md, beside ``HelicopterPlant.fmu`` in
Co-Simulation (FMI 3.0 or FMI 2.0): at each tick t_k = k*T the controller's
clocked inputs are set to the plant's outputs x(t_k) (and the references),
``fmi3ActivateModelPartition(sample, t_k)`` is called, the controller's outputs
(the command computed at t_(k-1): one sample of delay) become the plant's
controls, and the plant steps to t_(k+1). Against ``Helicopter.fmu`` of the
same edition (controller_type digital, weights bryson, control_delay 1, same
sample period): the plant's states equal the monolith's bit for bit at every
sample, with u_ref = 10 ft/s from t0, from t = 1 s, from a perturbed initial
state (the state outputs' start values, set on plant and monolith), and with
the sensor noise on and the same seed.

Also: the clock and the clocked variables as declared (fmpy 0.3.32 does not
read a Clock's intervalDecimal: the XML is read here), and the refusals
(a repeated or earlier activation, one off the grid or skipping a tick,
fmi3DoStep, a wrong clock): each an error with a message that changes
nothing (the serialised FMU state byte for byte).
"""

from __future__ import annotations

import zipfile
from ctypes import byref
from xml.etree import ElementTree

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3ScheduledExecution, FMU3Slave, fmi3Boolean, fmi3False, fmi3Float64

from conftest import CONTROL_OUTPUTS, PACKAGE_HINT, REPO, STATES

FMU_DIR = REPO / "target" / "fmu"
SE = FMU_DIR / "fmi3" / "HelicopterControllerSE.fmu"
T = 0.01
#: heli_fmu::sim::noise::TYPICAL_SENSOR_NOISE, state order.
NOISE_STD = [0.1, 0.1, 0.005, 0.005, 0.002, 0.002, 0.001, 0.001, 0.1, 0.005, 0.001, 0.001, 0.001]
#: A perturbed start: every state off trim.
PERTURBED = [0.02 * (k + 1) * (1 if k % 2 == 0 else -1) for k in range(13)]


def _path(relative: str):
    path = FMU_DIR / relative
    if not path.is_file():
        pytest.fail(f"{path} is missing: {PACKAGE_HINT}", pytrace=False)
    return path


@pytest.fixture(scope="module")
def unpacked():
    cache = {}

    def get(relative: str):
        if relative not in cache:
            path = _path(relative)
            md = read_model_description(str(path))
            cache[relative] = (md, extract(str(path)), {v.name: v for v in md.modelVariables})
        return cache[relative]
    return get


class Messages(list):
    def __call__(self, *args):
        # FMI 3.0: (env, status, category, message); FMI 2.0 through fmpy: (env, name, status, category, message)
        status, message = (args[1], args[3]) if len(args) == 4 else (args[2], args[4])
        self.append((int(status), message.decode() if isinstance(message, bytes) else str(message)))


def _make(kind: str, md, unzipdir, messages: Messages):
    if kind == "se":
        fmu = FMU3ScheduledExecution(guid=md.guid, unzipDirectory=unzipdir,
                                     modelIdentifier=md.scheduledExecution.modelIdentifier, instanceName="se")
        # loggingOn: with fmi3False an FMI 3.0 instance logs nothing, errors included (§2.3.1).
        fmu.instantiate(loggingOn=True, logMessage=messages)
    elif kind == "cs3":
        fmu = FMU3Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier,
                        instanceName="cs3")
        fmu.instantiate(loggingOn=True, logMessage=messages)
    else:
        fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier,
                        instanceName="cs2")
        fmu.instantiate()
    return fmu


class Fmu:
    """One FMU of either edition behind the calls the loop needs."""

    def __init__(self, relative: str, kind: str, unpacked, messages: Messages):
        self.md, unzipdir, self.vars = unpacked(relative)
        self.kind = kind
        self.fmu = _make(kind, self.md, unzipdir, messages)
        self.time = 0.0

    def vr(self, name: str) -> int:
        return self.vars[name].valueReference

    def set(self, names, values):
        vrs = [self.vr(n) for n in names]
        if self.kind == "cs2":
            self.fmu.setReal(vrs, list(values))
        else:
            self.fmu.setFloat64(vrs, list(values))

    def set_int(self, name: str, value: int):
        v = self.vars[name]
        if self.kind == "cs2":
            self.fmu.setInteger([v.valueReference], [value])
        elif v.type == "Enumeration":
            self.fmu.setInt64([v.valueReference], [value])
        else:
            self.fmu.setInt32([v.valueReference], [value])

    def get(self, names):
        vrs = [self.vr(n) for n in names]
        return list(self.fmu.getReal(vrs) if self.kind == "cs2" else self.fmu.getFloat64(vrs))

    def enter(self):
        if self.kind == "cs2":
            self.fmu.setupExperiment(startTime=0.0)
            self.fmu.enterInitializationMode()
        else:
            self.fmu.enterInitializationMode(startTime=0.0)

    def exit(self):
        self.fmu.exitInitializationMode()

    def step(self):
        self.fmu.doStep(currentCommunicationPoint=self.time, communicationStepSize=T)
        self.time += T


def fly(unpacked, edition: str, u_ref: float, command_from: float, x0, noise: bool, seconds: float):
    """The scheduler's loop beside the plant of `edition` ("2.0" or "3.0"),
    and the monolith of the same edition; returns (split states, monolith
    states, commands) per tick."""
    messages = Messages()
    folder, kind = ("fmi3/", "cs3") if edition == "3.0" else ("", "cs2")
    controller = Fmu("fmi3/HelicopterControllerSE.fmu", "se", unpacked, messages)
    plant = Fmu(f"{folder}HelicopterPlant.fmu", kind, unpacked, messages)
    mono = Fmu(f"{folder}Helicopter.fmu", kind, unpacked, messages)
    mono.set_int("controller_type", 2)
    mono.set_int("weights", 2)
    mono.set_int("control_delay", 1)
    mono.set(["sample_period"], [T])
    if x0 is not None:
        plant.set(STATES, x0)
        mono.set(STATES, x0)
    if noise:
        if kind == "cs2":
            mono.set([f"noise_std[{k + 1}]" for k in range(13)], NOISE_STD)
        else:  # FMI 3.0: the array noise_std, set whole
            mono.fmu.setFloat64([mono.vr("noise_std")], NOISE_STD)
        controller.fmu.setFloat64([controller.vr("noise_std")], NOISE_STD)
    for fmu in (controller, plant, mono):
        fmu.enter()
        fmu.exit()
    clock = controller.vr("sample")
    ticks = round(seconds / T)
    split, whole, commands = [], [], []
    for k in range(ticks + 1):
        t = k * T
        x = plant.get(STATES)
        split.append(x)
        whole.append(mono.get(STATES))
        if k == ticks:
            break
        u = u_ref if t >= command_from - 1e-12 else 0.0
        controller.set(STATES, x)
        controller.set(["u_ref"], [u])
        controller.fmu.activateModelPartition(clock, t)
        delta = controller.get(CONTROL_OUTPUTS)
        commands.append(delta)
        plant.set(CONTROL_OUTPUTS, delta)
        mono.set(["u_ref"], [u])
        plant.step()
        mono.step()
    errors = [m for s, m in messages if s >= 3]
    assert not errors, errors
    return np.array(split), np.array(whole), np.array(commands)


CASES = {
    "u_ref from t0": dict(u_ref=10.0, command_from=0.0, x0=None, noise=False),
    "u_ref from 1 s": dict(u_ref=10.0, command_from=1.0, x0=None, noise=False),
    "perturbed start": dict(u_ref=10.0, command_from=0.0, x0=PERTURBED, noise=False),
    "noise on, same seed": dict(u_ref=10.0, command_from=0.0, x0=PERTURBED, noise=True),
}


@pytest.mark.parametrize("edition", ["3.0", "2.0"])
@pytest.mark.parametrize("case", list(CASES))
def test_the_scheduler_loop_flies_the_monolith_bit_for_bit(unpacked, edition, case):
    split, whole, commands = fly(unpacked, edition, seconds=3.0, **CASES[case])
    differ = np.nonzero(np.any(split != whole, axis=1))[0]
    assert differ.size == 0, (f"{case}, plant FMI {edition}: the states differ from the monolith first at "
                              f"t = {differ[0] * T:.2f} s: {split[differ[0]]} vs {whole[differ[0]]}")
    x0 = CASES[case]["x0"]
    np.testing.assert_array_equal(split[0], np.zeros(13) if x0 is None else np.array(x0))
    assert np.all(commands[0] == 0.0), "the first activation outputs c_-1 = 0 (one sample of delay)"
    assert np.count_nonzero(np.any(commands != 0.0, axis=1)) > 150, "the commands moved"
    assert np.abs(split[-1]).max() > 0.1, "the states moved"


def test_the_clock_and_the_clocked_variables_as_declared(unpacked):
    md, _, variables = unpacked("fmi3/HelicopterControllerSE.fmu")
    assert md.scheduledExecution is not None and md.coSimulation is None and md.modelExchange is None
    # fmpy does not read a Clock's interval attributes: the XML itself.
    with zipfile.ZipFile(SE) as archive:
        root = ElementTree.fromstring(archive.read("modelDescription.xml"))
    (clock,) = root.findall("ModelVariables/Clock")
    attributes = clock.attrib
    assert (attributes["name"], attributes["causality"], attributes["variability"],
            attributes["intervalVariability"], float(attributes["intervalDecimal"]), attributes["priority"]) == (
        "sample", "input", "discrete", "constant", 0.01, "0")
    vr = attributes["valueReference"]
    assert "sample_period" not in variables and "control_delay" not in variables, "the interval is the clock's"
    clocked = {v.get("name"): v for v in root.find("ModelVariables") if v.get("causality") in ("input", "output")}
    assert set(clocked) == set(STATES) | {"u_ref", "v_ref", "w_ref", "r_ref", "phi_ref", "theta_ref"} | \
        set(CONTROL_OUTPUTS) | {"saturated_channels", "sample"}
    for name, element in clocked.items():
        if name != "sample":
            assert (element.get("variability"), element.get("clocks")) == ("discrete", vr), name
    # The outputs depend on the clock only: one sample of delay, no feedthrough of the same tick.
    outputs = {o.get("valueReference"): o.get("dependencies") for o in root.findall("ModelStructure/Output")}
    assert len(outputs) == 5 and set(outputs.values()) == {vr}


def test_refusals_change_nothing(unpacked):
    md, unzipdir, variables = unpacked("fmi3/HelicopterControllerSE.fmu")
    messages = Messages()
    se = _make("se", md, unzipdir, messages)
    clock = variables["sample"].valueReference
    se.enterInitializationMode(startTime=0.0)
    se.exitInitializationMode()

    def blob():
        state = se.getFMUState()
        data = bytes(se.serializeFMUState(state))
        se.freeFMUState(state)
        return data

    def refused(call, needle):
        before = blob()
        with pytest.raises(Exception):
            call()
        assert needle in messages[-1][1], messages[-1]
        assert blob() == before, f"a refusal changed the FMU state: {messages[-1][1]}"

    refused(lambda: se.activateModelPartition(clock, -T), "before startTime")
    refused(lambda: se.activateModelPartition(clock, T), "skips the tick")
    refused(lambda: se.activateModelPartition(clock, 0.5 * T), "is not a tick")
    se.activateModelPartition(clock, 0.0)  # the tick at the start time
    refused(lambda: se.activateModelPartition(clock, 0.0), "already activated")
    refused(lambda: se.activateModelPartition(clock, 1.5 * T), "is not a tick")
    refused(lambda: se.activateModelPartition(clock, 2 * T), "skips the tick")
    refused(lambda: se.activateModelPartition(clock + 1000, T), "not a clock")
    refused(lambda: se.activateModelPartition(clock, float("nan")), "not finite")
    flags = [fmi3Boolean() for _ in range(3)]
    last = fmi3Float64()
    refused(lambda: se.fmi3DoStep(se.component, 0.0, T, fmi3False, *(byref(f) for f in flags), byref(last)),
            "DoStep is a Co-Simulation function")
    se.activateModelPartition(clock, T)  # the refusals left the next tick as it was
    errors = [m for s, m in messages if s >= 3]
    assert len(errors) == 9, errors

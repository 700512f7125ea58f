"""Scheduled Execution of ``target/fmu/fmi3/HelicopterController.fmu`` in fmpy.

The controller's sample is an input clock (``intervalVariability`` constant,
``intervalDecimal`` = ``sample_period``); ``fmi3ActivateModelPartition`` at
each tick runs one sample. Checked against the same FMU in Co-Simulation,
sample by sample: the scheduler's activations at ``t_k`` give the outputs the
Co-Simulation steps to ``t_k`` give, bit for bit, with the same inputs held.
Also: the declaration of the clock, and the refusals (a time off the grid, a
skipped tick, a sample period other than the clock's, doStep).
"""

from __future__ import annotations

import zipfile
from xml.etree import ElementTree

import numpy as np
import pytest
from fmpy import extract, read_model_description
from ctypes import byref

from fmpy.fmi3 import FMU3ScheduledExecution, FMU3Slave, fmi3Boolean, fmi3False, fmi3Float64

from conftest import PACKAGE_HINT, REPO

FMU = REPO / "target" / "fmu" / "fmi3" / "HelicopterController.fmu"


@pytest.fixture(scope="module")
def controller():
    if not FMU.is_file():
        pytest.fail(f"{FMU} is missing: {PACKAGE_HINT}")
    md = read_model_description(str(FMU))
    return md, extract(str(FMU))


def _instance(kind, md, unzipdir, messages):
    def log(env, status, category, message):
        messages.append((status, message.decode()))

    cls = {"se": FMU3ScheduledExecution, "cs": FMU3Slave}[kind]
    identifier = (md.scheduledExecution if kind == "se" else md.coSimulation).modelIdentifier
    fmu = cls(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=identifier, instanceName=kind)
    # loggingOn: with fmi3False an FMI 3.0 instance logs nothing, errors included (§2.3.1).
    fmu.instantiate(loggingOn=True, logMessage=log)
    return fmu


def _vr(md, name):
    return next(v.valueReference for v in md.modelVariables if v.name == name)


def test_the_sample_is_a_constant_input_clock(controller):
    md, _ = controller
    assert md.scheduledExecution is not None and md.coSimulation is not None
    # fmpy does not read a Clock's interval attributes: the XML itself.
    with zipfile.ZipFile(FMU) as archive:
        root = ElementTree.fromstring(archive.read("modelDescription.xml"))
    clocks = root.findall("ModelVariables/Clock")
    assert len(clocks) == 1
    clock = clocks[0].attrib
    period = next(v for v in root.findall("ModelVariables/Float64") if v.get("name") == "sample_period")
    assert (clock["name"], clock["causality"], clock["variability"], clock["intervalVariability"]) == (
        "sample", "input", "discrete", "constant")
    assert float(clock["intervalDecimal"]) == float(period.get("start")) == 0.01


def test_activations_match_co_simulation_sample_by_sample(controller):
    md, unzipdir = controller
    messages = []
    se = _instance("se", md, unzipdir, messages)
    cs = _instance("cs", md, unzipdir, messages)
    clock = _vr(md, "sample")
    inputs = [v.valueReference for v in md.modelVariables if v.causality == "input" and v.type == "Float64"]
    outputs = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Float64"]
    # The 13 measured states and the 6 references; the 4 commands out.
    assert len(inputs) == 19 and len(outputs) == 4
    for fmu in (se, cs):
        fmu.enterInitializationMode(startTime=0.0)
        fmu.exitInitializationMode()
    se.activateModelPartition(clock, 0.0)  # the tick at startTime: taken by initialization
    assert se.getFloat64(outputs) == cs.getFloat64(outputs)
    rng = np.random.default_rng(17)
    period, moved = 0.01, False
    for k in range(1, 301):
        measured = list(rng.normal(scale=0.1, size=len(inputs)))
        se.setFloat64(inputs, measured)
        cs.setFloat64(inputs, measured)
        t = k * period
        se.activateModelPartition(clock, t)
        cs.doStep(currentCommunicationPoint=(k - 1) * period, communicationStepSize=period)
        a, b = se.getFloat64(outputs), cs.getFloat64(outputs)
        assert np.array_equal(np.array(a), np.array(b)), f"sample {k} at t = {t}: {a} != {b}"
        moved |= any(x != 0.0 for x in a)
    assert moved, "the commands responded to the measured states"
    errors = [m for s, m in messages if s >= 3]
    assert not errors, errors


def test_misuse_is_refused_with_a_message(controller):
    md, unzipdir = controller
    messages = []
    se = _instance("se", md, unzipdir, messages)
    clock = _vr(md, "sample")
    se.enterInitializationMode(startTime=0.0)
    se.exitInitializationMode()
    for time, needle in [(0.015, "not the next tick"), (0.02, "that is 0.01"), (float("nan"), "not finite")]:
        with pytest.raises(Exception):
            se.activateModelPartition(clock, time)
        assert needle in messages[-1][1], messages[-1]
    with pytest.raises(Exception):
        se.activateModelPartition(clock + 1000, 0.01)
    assert "not a clock" in messages[-1][1]
    flags = [fmi3Boolean() for _ in range(3)]
    last = fmi3Float64()
    with pytest.raises(Exception):
        se.fmi3DoStep(se.component, 0.0, 0.01, fmi3False, *(byref(f) for f in flags), byref(last))
    assert "DoStep is a Co-Simulation function" in messages[-1][1], messages[-1]
    se.activateModelPartition(clock, 0.01)  # the refusals changed nothing

    other = _instance("se", md, unzipdir, messages)
    other.enterInitializationMode(startTime=0.0)
    other.setFloat64([_vr(md, "sample_period")], [0.02])
    with pytest.raises(Exception):
        other.exitInitializationMode()
    assert "intervalDecimal = 0.01" in messages[-1][1], messages[-1]

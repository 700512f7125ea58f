"""Misuse of the C ABI through fmpy's low-level FMU2Slave (ctypes underneath):
wrong call order, bad value references, NULL pointers, bad step sizes and
values, corrupted FMU states, a wrong GUID.

Each case checks three things: the call returns fmi2Error (fmpy raises
FMICallException carrying the status), a message with status fmi2Error and a
declared log category reached the logger callback, and the process and library
survive — the same instance continues where the standard allows it (after
fmi2Error: fmi2Reset, then a full run), and a new instance runs normally.
A crash would kill the pytest process and fail the test command.
"""

from __future__ import annotations

import ctypes
import math
from ctypes import byref, c_double, c_int, c_size_t, c_uint, c_void_p, c_char_p

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from conftest import OUTPUTS, fmi2Error, fmi2OK

H = 0.01


def expect_error(log_sink, model_description, fn, *args, what=""):
    """Calls ``fn(*args)``; asserts fmi2Error and a logged error message."""
    mark = log_sink.mark()
    with pytest.raises(FMICallException) as info:
        fn(*args)
    assert info.value.status == fmi2Error, f"{what}: status {info.value.status}, expected fmi2Error (3)"
    assert_error_logged(log_sink, model_description, mark, what)


def assert_error_logged(log_sink, model_description, mark, what):
    new = log_sink.since(mark)
    errors = [r for r in new if r[1] == fmi2Error and r[3].strip()]
    assert errors, f"{what}: no fmi2Error message reached the logger (got {new})"
    declared = {c.name for c in model_description.logCategories}
    for _, _, category, message in errors:
        assert category in declared, f"{what}: message {message!r} has undeclared category {category!r}"
        assert message != "%s", f"{what}: the message is the bare format string"


def initialize(slave):
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()


def run_ok(slave, vr, steps=20, t0=0.0):
    """A valid run: u_ref = 10, ``steps`` steps; outputs must be finite."""
    slave.setReal([vr["u_ref"]], [10.0])
    for n in range(steps):
        slave.doStep(currentCommunicationPoint=t0 + n * H, communicationStepSize=H)
    y = slave.getReal([vr[n] for n in OUTPUTS])
    assert all(math.isfinite(v) for v in y), y
    return y


def recover(slave, vr):
    """After fmi2Error the standard allows fmi2Reset: the instance must run again."""
    slave.reset()
    initialize(slave)
    run_ok(slave, vr)


def unknown_vr(vr):
    return max(vr.values()) + 1000


# --------------------------------------------------------------------------- call order


def test_do_step_before_initialization(make_slave, log_sink, model_description, vr):
    s = make_slave()
    expect_error(log_sink, model_description, s.doStep, 0.0, H, what="fmi2DoStep in Instantiated")
    s.reset()  # after fmi2Error the standard allows fmi2Reset
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    expect_error(log_sink, model_description, s.doStep, 0.0, H, what="fmi2DoStep in InitializationMode")
    recover(s, vr)


def test_exit_initialization_without_enter(make_slave, log_sink, model_description, vr):
    s = make_slave()
    s.setupExperiment(startTime=0.0)
    expect_error(log_sink, model_description, s.exitInitializationMode,
                 what="fmi2ExitInitializationMode without Enter")
    recover(s, vr)


def test_set_fixed_parameter_after_initialization(make_slave, log_sink, model_description, vr):
    s = make_slave()
    for setter, name, value in [(s.setReal, "Q[1]", 1.0), (s.setReal, "noise_std[1]", 0.1),
                                (s.setInteger, "flight_condition", 1),
                                (s.setBoolean, "controller_enabled", False)]:
        initialize(s)
        expect_error(log_sink, model_description, setter, [vr[name]], [value],
                     what=f"setting fixed parameter {name} after initialization")
        recover(s, vr)
        s.reset()


def test_set_output_or_calculated_parameter_is_refused(make_slave, log_sink, model_description, vr):
    s = make_slave()
    for name in ("u", "delta_col", "K[1,1]", "eig_re[1]"):
        initialize(s)
        expect_error(log_sink, model_description, s.setReal, [vr[name]], [1.0],
                     what=f"fmi2SetReal of {name}")
        recover(s, vr)
        s.reset()


# --------------------------------------------------------------------------- value references and NULL


def test_unknown_value_reference(make_slave, log_sink, model_description, vr):
    s = make_slave()
    bad = unknown_vr(vr)
    expect_error(log_sink, model_description, s.getReal, [bad], what="fmi2GetReal unknown vr (instantiated)")
    s.reset()
    initialize(s)
    expect_error(log_sink, model_description, s.getReal, [vr["u"], bad], what="fmi2GetReal unknown vr")
    recover(s, vr)
    expect_error(log_sink, model_description, s.setReal, [bad], [1.0], what="fmi2SetReal unknown vr")
    recover(s, vr)
    expect_error(log_sink, model_description, s.getInteger, [bad], what="fmi2GetInteger unknown vr")
    recover(s, vr)
    expect_error(log_sink, model_description, s.getBoolean, [bad], what="fmi2GetBoolean unknown vr")
    recover(s, vr)


def test_null_arrays_with_nvr_positive(make_slave, log_sink, model_description, vr):
    s = make_slave()
    initialize(s)
    c = s.component
    vrs = (c_uint * 2)(vr["u"], vr["v"])
    reals = (c_double * 2)()
    ints = (c_int * 2)()
    cases = [
        ("fmi2GetReal(vr=NULL)", s.fmi2GetReal, (c, None, 2, reals)),
        ("fmi2GetReal(value=NULL)", s.fmi2GetReal, (c, vrs, 2, None)),
        ("fmi2GetReal(NULL, NULL)", s.fmi2GetReal, (c, None, 2, None)),
        ("fmi2SetReal(vr=NULL)", s.fmi2SetReal, (c, None, 1, reals)),
        ("fmi2SetReal(value=NULL)", s.fmi2SetReal, (c, (c_uint * 1)(vr["u_ref"]), 1, None)),
        ("fmi2GetInteger(NULL, NULL)", s.fmi2GetInteger, (c, None, 1, None)),
        ("fmi2SetInteger(NULL, NULL)", s.fmi2SetInteger, (c, None, 1, None)),
        ("fmi2GetBoolean(NULL, NULL)", s.fmi2GetBoolean, (c, None, 1, None)),
        ("fmi2SetBoolean(NULL, NULL)", s.fmi2SetBoolean, (c, None, 1, None)),
        ("fmi2GetString(NULL, NULL)", s.fmi2GetString, (c, None, 1, None)),
        ("fmi2SetString(NULL, NULL)", s.fmi2SetString, (c, None, 1, None)),
    ]
    for what, fn, args in cases:
        expect_error(log_sink, model_description, fn, *args, what=what)
        recover(s, vr)
    # nvr = 0 with NULL arrays is legal and returns fmi2OK
    for fn in (s.fmi2GetReal, s.fmi2SetReal, s.fmi2GetInteger, s.fmi2GetBoolean):
        assert fn(c, None, 0, None) == fmi2OK


def test_null_pointers_in_state_and_status_functions(make_slave, log_sink, model_description, vr):
    s = make_slave()
    initialize(s)
    c = s.component
    cases = [
        ("fmi2GetFMUstate(NULL)", s.fmi2GetFMUstate, (c, None)),
        ("fmi2SerializedFMUstateSize(size=NULL)", s.fmi2SerializedFMUstateSize, (c, None, None)),
        ("fmi2DeSerializeFMUstate(NULL, 8, NULL)", s.fmi2DeSerializeFMUstate, (c, None, 8, None)),
        ("fmi2GetRealStatus(value=NULL)", s.fmi2GetRealStatus, (c, 2, None)),
        ("fmi2GetBooleanStatus(value=NULL)", s.fmi2GetBooleanStatus, (c, 3, None)),
        ("fmi2GetStatus(value=NULL)", s.fmi2GetStatus, (c, 0, None)),
        ("fmi2GetIntegerStatus(value=NULL)", s.fmi2GetIntegerStatus, (c, 0, None)),
        ("fmi2GetStringStatus(value=NULL)", s.fmi2GetStringStatus, (c, 1, None)),
        ("fmi2GetDirectionalDerivative(NULL arrays)", s.fmi2GetDirectionalDerivative,
         (c, None, 1, None, 1, None, None)),
    ]
    for what, fn, args in cases:
        mark = log_sink.mark()
        with pytest.raises(FMICallException) as info:
            fn(*args)
        assert info.value.status == fmi2Error, f"{what}: status {info.value.status}"
        assert_error_logged(log_sink, model_description, mark, what)
        recover(s, vr)
    # fmi2FreeFMUstate: a pointer to a NULL state is ignored (FMI 2.0 §2.1.8) ...
    null_state = c_void_p()
    assert s.fmi2FreeFMUstate(s.component, byref(null_state)) == fmi2OK
    # ... and a NULL FMUstate* must not crash (fmi2OK or fmi2Error both acceptable).
    try:
        s.fmi2FreeFMUstate(s.component, None)
    except FMICallException as e:
        assert e.status == fmi2Error
    s.reset()
    initialize(s)
    run_ok(s, vr)


def test_null_component_returns_error_without_crash(make_slave, vr):
    s = make_slave()
    # No instance, hence no logger to report through: only the status is checked.
    for what, fn, args in [
        ("fmi2SetupExperiment(NULL)", s.fmi2SetupExperiment, (None, 0, 0.0, 0.0, 0, 0.0)),
        ("fmi2EnterInitializationMode(NULL)", s.fmi2EnterInitializationMode, (None,)),
        ("fmi2DoStep(NULL)", s.fmi2DoStep, (None, 0.0, H, 1)),
        ("fmi2GetReal(NULL)", s.fmi2GetReal, (None, (c_uint * 1)(vr["u"]), 1, (c_double * 1)())),
        ("fmi2Reset(NULL)", s.fmi2Reset, (None,)),
    ]:
        with pytest.raises(FMICallException) as info:
            fn(*args)
        assert info.value.status == fmi2Error, f"{what}: status {info.value.status}"
    s.fmi2FreeInstance(None)  # must be a no-op
    initialize(s)
    run_ok(s, vr)


# --------------------------------------------------------------------------- step size and time


@pytest.mark.parametrize("h", [0.0, -0.01, float("nan"), float("inf"), -float("inf")],
                         ids=["zero", "negative", "nan", "inf", "-inf"])
def test_bad_step_size(make_slave, log_sink, model_description, vr, h):
    s = make_slave()
    initialize(s)
    run_ok(s, vr, steps=3)
    expect_error(log_sink, model_description, s.doStep, 3 * H, h, what=f"fmi2DoStep(h = {h})")
    recover(s, vr)


@pytest.mark.parametrize("t", [5.0, -1.0, float("nan")], ids=["ahead", "behind", "nan"])
def test_communication_point_not_the_current_time(make_slave, log_sink, model_description, vr, t):
    s = make_slave()
    initialize(s)
    run_ok(s, vr, steps=3)  # the FMU is at t = 0.03
    expect_error(log_sink, model_description, s.doStep, t, H,
                 what=f"fmi2DoStep(currentCommunicationPoint = {t}) at t = 0.03")
    recover(s, vr)


def test_communication_point_equal_up_to_rounding_is_accepted(make_slave, vr):
    """fmpy and fmusim compute n*h: 0.1 + 0.01 rounding must not be an error."""
    s = make_slave()
    initialize(s)
    t = 0.0
    for n in range(1, 101):
        s.doStep(currentCommunicationPoint=t, communicationStepSize=H)
        t = t + H  # accumulated: differs from n*H in the last bits
    # and the n*h variant with its slightly varying step sizes
    for n in range(100, 200):
        s.doStep(currentCommunicationPoint=n * H, communicationStepSize=(n + 1) * H - n * H)


# --------------------------------------------------------------------------- bad values


@pytest.mark.parametrize("value", [float("nan"), float("inf"), -float("inf")], ids=["nan", "inf", "-inf"])
def test_non_finite_input_is_refused(make_slave, log_sink, model_description, vr, value):
    s = make_slave()
    initialize(s)
    run_ok(s, vr, steps=3)
    expect_error(log_sink, model_description, s.setReal, [vr["u_ref"]], [value],
                 what=f"fmi2SetReal(u_ref = {value})")
    recover(s, vr)


def _refused_at_set_or_init(s, log_sink, model_description, name, value):
    """A bad parameter may be refused by fmi2SetReal or, at the latest, by
    fmi2ExitInitializationMode; either way with fmi2Error and a message."""
    mark = log_sink.mark()
    s.setupExperiment(startTime=0.0)
    try:
        s.setReal([name], [value])
        s.enterInitializationMode()
        s.exitInitializationMode()
    except FMICallException as e:
        assert e.status == fmi2Error, f"{name} = {value}: status {e.status}"
    else:
        pytest.fail(f"parameter value {value} accepted through initialization")
    assert_error_logged(log_sink, model_description, mark, f"parameter = {value}")


@pytest.mark.parametrize("param,value", [("Q[1]", -1.0), ("Q[4]", float("nan")), ("R[1]", 0.0),
                                         ("R[2]", -1.0), ("R[3]", float("inf")),
                                         ("noise_std[2]", float("inf")), ("noise_period", float("nan"))])
def test_bad_parameter_values_are_refused(make_slave, log_sink, model_description, vr, param, value):
    s = make_slave()
    _refused_at_set_or_init(s, log_sink, model_description, vr[param], value)
    # After the error: reset gives back the start values, and the instance runs.
    s.reset()
    initialize(s)
    run_ok(s, vr)


def test_bad_enumeration_value_is_refused(make_slave, log_sink, model_description, vr):
    s = make_slave()
    mark = log_sink.mark()
    try:
        s.setInteger([vr["flight_condition"]], [3])
        initialize(s)
    except FMICallException as e:
        assert e.status == fmi2Error
    else:
        pytest.fail("flight_condition = 3 accepted")
    assert_error_logged(log_sink, model_description, mark, "flight_condition = 3")
    recover(s, vr)


def test_unknown_log_category_is_refused(make_slave, log_sink, model_description, vr):
    s = make_slave()
    declared = [c.name for c in model_description.logCategories]
    s.setDebugLogging(True, declared)  # all declared categories: fmi2OK
    with pytest.raises(FMICallException) as info:
        s.setDebugLogging(True, ["noSuchCategory"])
    assert info.value.status == fmi2Error
    s.reset()
    initialize(s)
    run_ok(s, vr)


# --------------------------------------------------------------------------- FMU state blobs


def test_corrupt_serialized_states_are_refused(make_slave, log_sink, model_description, vr):
    s = make_slave()
    initialize(s)
    run_ok(s, vr, steps=5)
    state = s.getFMUstate()
    blob = s.serializeFMUstate(state)
    s.freeFMUstate(state)
    assert len(blob) > 8
    rng = np.random.default_rng(12345)
    flipped = bytearray(blob)
    flipped[0] ^= 0xFF
    for what, bad in [("truncated by one byte", blob[:-1]), ("half", blob[: len(blob) // 2]),
                      ("tag flipped", bytes(flipped)), ("random bytes of the same size",
                                                        rng.integers(0, 256, len(blob), dtype=np.uint8).tobytes()),
                      ("one extra byte", blob + b"\0")]:
        expect_error(log_sink, model_description, s.deSerializeFMUstate, bad,
                     what=f"fmi2DeSerializeFMUstate({what})")
        recover(s, vr)
    # the genuine blob still restores: the time goes back to 0.05
    restored = s.deSerializeFMUstate(blob)
    s.setFMUstate(restored)
    s.freeFMUstate(restored)
    run_ok(s, vr, steps=5, t0=5 * H)


# --------------------------------------------------------------------------- GUID


def test_wrong_guid_returns_null(make_slave, log_sink, vr):
    mark = log_sink.mark()
    bad = make_slave(guid="{00000000-0000-0000-0000-000000000000}", instantiate=False)
    with pytest.raises(Exception, match="Failed to instantiate"):
        bad.instantiate(callbacks=bad._test_callbacks, loggingOn=True)
    assert not bad.component
    assert any(r[1] == fmi2Error for r in log_sink.since(mark)), "no error message for the wrong GUID"
    # the library is intact: a correct instance runs
    good = make_slave()
    initialize(good)
    run_ok(good, vr)


def test_fmu_type_must_be_one_the_fmu_offers(make_slave, model_description, unzipdir, log_sink):
    """Helicopter.fmu offers both interfaces: fmi2ModelExchange (0) gives an instance; an fmuType
    that is neither 0 nor 1 returns NULL with an error message."""
    assert model_description.modelExchange is not None and model_description.coSimulation is not None
    s = make_slave(instantiate=False)
    comp = s.fmi2Instantiate(b"me", 0, model_description.guid.encode(), b"", byref(s._test_callbacks), 0, 1)
    assert comp, "fmi2Instantiate(fmi2ModelExchange) refused"
    s.fmi2FreeInstance(comp)
    mark = log_sink.mark()
    comp = s.fmi2Instantiate(b"bad type", 7, model_description.guid.encode(), b"", byref(s._test_callbacks), 0, 1)
    assert not comp
    assert any(r[1] == fmi2Error for r in log_sink.since(mark)), "no error message for fmuType 7"


def test_null_resource_location_is_accepted(make_slave, model_description, vr):
    """fmusim passes fmuResourceLocation = NULL: the FMUs need no resources."""
    s = make_slave(instantiate=False)
    s.component = s.fmi2Instantiate(b"no resources", 1, model_description.guid.encode(), None,
                                    byref(s._test_callbacks), 0, 0)
    assert s.component, "fmi2Instantiate failed with fmuResourceLocation = NULL"
    initialize(s)
    run_ok(s, vr)


def test_only_a_missing_logger_is_refused(make_slave, model_description, vr, log_sink):
    """FMI 2.0.5 section 2.1.5: with canNotUseMemoryManagementFunctions = true (declared)
    allocateMemory and freeMemory are not used and may be NULL, and stepFinished may be NULL:
    fmusim 0.8 passes exactly that (and fmuResourceLocation = NULL), and the FMU runs. Without
    the callbacks or without a logger fmi2Instantiate returns NULL, silently (no one to tell)."""
    from fmpy.fmi2 import fmi2CallbackFunctions
    s = make_slave(instantiate=False)
    guid = model_description.guid.encode()
    assert not s.fmi2Instantiate(b"no callbacks", 1, guid, None, None, 0, 1), "functions = NULL accepted"
    full = s._test_callbacks
    mark = log_sink.mark()
    without_logger = fmi2CallbackFunctions()
    without_logger.allocateMemory = full.allocateMemory
    without_logger.freeMemory = full.freeMemory
    assert not s.fmi2Instantiate(b"no logger", 1, guid, None, byref(without_logger), 0, 1), "logger = NULL accepted"
    assert log_sink.since(mark) == [], "a message reached a logger that was not given"
    fmusim = fmi2CallbackFunctions()
    fmusim.logger = full.logger
    fmusim.componentEnvironment = full.componentEnvironment
    s.component = s.fmi2Instantiate(b"fmusim", 1, guid, None, byref(fmusim), 0, 0)
    assert s.component, "fmi2Instantiate refused fmusim's callbacks (NULL allocateMemory/freeMemory/stepFinished)"
    s._test_callbacks_keepalive = fmusim
    initialize(s)
    run_ok(s, vr)


def test_many_instances_after_misuse_still_work(make_slave, vr):
    """Last: the library survived everything above; independent instances agree."""
    results = []
    for k in range(5):
        s = make_slave(name=f"after-{k}")
        initialize(s)
        results.append(run_ok(s, vr, steps=50))
    assert all(r == results[0] for r in results)

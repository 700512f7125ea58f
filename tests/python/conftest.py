"""Shared fixtures of the Python tests of the packaged FMU.

The FMU under test is ``target/fmu/Helicopter.fmu`` (built by
``cargo run --release -- package``; ``scripts/test.sh`` does it before running
pytest). ``HELI_FMU`` overrides the path. A missing FMU fails every test that
needs it, with the command to build it; nothing is skipped silently.

The paper's data (``table3.csv``, ``lqr_weights.csv``) is read from the
repository's ``data/`` folder (sources and units: ``data/README.md``).

Everything the tests compare the FMU with is computed here from Table 3 alone
(numpy/scipy), never by the code under test.
"""

from __future__ import annotations

import csv
import os
import pathlib
import shutil
import tempfile
from ctypes import byref

import numpy as np
import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
PACKAGE_HINT = "build it with `cargo run --release -- package` (scripts/test.sh does it before pytest)"

#: State order of the paper's eq. (11) = names of the 13 state outputs.
STATES = ["u", "v", "p", "q", "phi", "theta", "a", "b", "w", "r", "r_fb", "c", "d"]
#: Control order of eq. (11) and the names of the applied-control outputs.
CONTROLS = ["lat", "lon", "ped", "col"]
CONTROL_OUTPUTS = ["delta_lat", "delta_lon", "delta_ped", "delta_col"]
OUTPUTS = STATES + CONTROL_OUTPUTS
#: Every output of Helicopter.fmu: the Real ones and the digital controller's Integer count.
ALL_OUTPUTS = OUTPUTS + ["saturated_channels"]
INPUTS = ["u_ref", "v_ref", "w_ref", "r_ref", "phi_ref", "theta_ref",
          "pilot_lat", "pilot_lon", "pilot_ped", "pilot_col"]

#: The paper's LQR weights (Section 4), state order.
PAPER_Q_DIAG = 100.0 * np.array([9e6, 4e2, 9e5, 28e6, 9e5, 1e-3, 1e-3, 1e6, 1e-3, 1e-3, 0.0, 0.0, 0.0])
PAPER_R_DIAG = np.ones(4)
G = 32.2  # ft/s^2, as in the paper

FLIGHT_COLUMNS = {"axial": "axial_flight", "forward": "forward_flight"}
#: Enumeration values pinned in the variable table.
FLIGHT_CONDITION = {"axial": 1, "forward": 2}
MODEL_VARIANT = {"paper": 1, "physical": 2}

fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal = range(5)


# --------------------------------------------------------------------------- paths


@pytest.fixture(scope="session")
def fmu_path() -> str:
    path = pathlib.Path(os.environ.get("HELI_FMU", REPO / "target" / "fmu" / "Helicopter.fmu"))
    if not path.is_file():
        pytest.fail(f"the FMU {path} does not exist: {PACKAGE_HINT}", pytrace=False)
    return str(path)


DATA_DIR = REPO / "data"


@pytest.fixture(scope="session")
def data_dir() -> pathlib.Path:
    """The repository's ``data/`` folder: the paper's tables as CSV."""
    if not (DATA_DIR / "table3.csv").is_file():
        pytest.fail(f"{DATA_DIR / 'table3.csv'} not found: it is part of the repository", pytrace=False)
    return DATA_DIR


#: Every FMU the package step writes in both editions, by modelIdentifier (beside Helicopter.fmu).
EVERY_FMU = ["Helicopter", "HelicopterPlant", "HelicopterController", "Turbulence"]
#: The FMUs of FMI 3.0 only (target/fmu/fmi3/): the controller as a Scheduled Execution partition.
FMI3_ONLY = ["HelicopterControllerSE"]


@pytest.fixture(scope="session", params=EVERY_FMU)
def every_fmu_path(request, fmu_path) -> str:
    """Each of the library's FMUs in turn (tests that hold for any FMU)."""
    path = pathlib.Path(fmu_path).parent / f"{request.param}.fmu"
    if not path.is_file():
        pytest.fail(f"the FMU {path} does not exist: {PACKAGE_HINT}", pytrace=False)
    return str(path)


@pytest.fixture(scope="session")
def model_description(fmu_path):
    from fmpy import read_model_description
    # not validating here: test_fmpy_validate_fmu_reports_no_problem reports schema
    # problems; the other tests then name precisely what they miss
    return read_model_description(fmu_path, validate=False)


@pytest.fixture(scope="session")
def variables(model_description) -> dict:
    """name -> fmpy ScalarVariable."""
    return {v.name: v for v in model_description.modelVariables}


@pytest.fixture(scope="session")
def vr(variables) -> dict:
    """name -> value reference."""
    return {name: v.valueReference for name, v in variables.items()}


@pytest.fixture(scope="session")
def unzipdir(fmu_path):
    from fmpy import extract
    d = tempfile.mkdtemp(prefix="heli-fmu-")
    extract(fmu_path, d)
    yield d
    shutil.rmtree(d, ignore_errors=True)


# --------------------------------------------------------------------------- FMU instances with a captured log


class LogSink:
    """Collects the messages the FMU sends through the logger callback (formatted by
    fmpy's native proxy, which expands the variadic arguments)."""

    def __init__(self):
        self.records: list[tuple[str, int, str, str]] = []

    def __call__(self, env, instance_name, status, category, message):
        dec = lambda b: b.decode("utf-8", "replace") if b is not None else ""
        self.records.append((dec(instance_name), int(status), dec(category), dec(message)))

    def mark(self) -> int:
        return len(self.records)

    def since(self, mark: int):
        return self.records[mark:]


#: fmpy's native logger proxy keeps ONE global pointer to the Python logger last
#: registered (addLoggerProxy), used by every instance. The ctypes thunks are
#: therefore never released, or a later log message would call freed memory.
_KEEP_ALIVE: list = []


@pytest.fixture
def log_sink():
    return LogSink()


@pytest.fixture
def make_slave(unzipdir, model_description, log_sink):
    """Factory of instantiated fmpy FMU2Slave objects whose log goes to ``log_sink``.

    ``make_slave(guid=..., logging_on=...)``; returns the slave (its ``component``
    is the fmi2Component). Instances are freed at teardown.
    """
    from fmpy.fmi2 import (FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE,
                           fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE)
    from fmpy import calloc, free
    from fmpy.logging import addLoggerProxy

    made = []

    def make(guid=None, logging_on=True, name="test", instantiate=True):
        slave = FMU2Slave(guid=model_description.guid if guid is None else guid,
                          unzipDirectory=unzipdir,
                          modelIdentifier=model_description.coSimulation.modelIdentifier,
                          instanceName=name)
        callbacks = fmi2CallbackFunctions()
        logger = fmi2CallbackLoggerTYPE(log_sink)
        _KEEP_ALIVE.append(logger)
        callbacks.logger = logger
        callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(callbacks))
        slave._test_callbacks = callbacks  # keep alive as long as the instance
        _KEEP_ALIVE.append(callbacks)
        made.append(slave)
        if instantiate:
            slave.instantiate(callbacks=callbacks, loggingOn=logging_on)
        return slave

    yield make
    for slave in made:
        if slave.component:
            slave.fmi2FreeInstance(slave.component)
            slave.component = None
        slave.freeLibrary()


# --------------------------------------------------------------------------- independent reference model


def _table3(data_dir: pathlib.Path) -> dict[str, dict[str, float]]:
    with open(data_dir / "table3.csv", newline="") as f:
        return {row["parameter"]: {k: float(v) for k, v in row.items() if k != "parameter"}
                for row in csv.DictReader(f)}


def reference_matrices(data_dir: pathlib.Path, flight: str, variant: str):
    """A (13x13), B (13x4) of eq. (11) from table3.csv, built independently of the
    Rust code following docs/MODEL.md (Mettler structure, the two variants)."""
    col = FLIGHT_COLUMNS[flight]
    t = {name: values[col] for name, values in _table3(data_dir).items()}
    si = {s: i for i, s in enumerate(STATES)}
    ci = {c: i for i, c in enumerate(CONTROLS)}
    A = np.zeros((13, 13))
    B = np.zeros((13, 4))

    def a(row, state, value):
        A[si[row], si[state]] += value

    def b(row, control, value):
        B[si[row], ci[control]] += value

    a("u", "u", t["Xu"]); a("u", "theta", -G); a("u", "a", t["Xa"])
    a("v", "v", t["Yv"]); a("v", "phi", G); a("v", "b", t["Yb"]); b("v", "ped", t["Yped"])
    a("p", "u", t["Lu"]); a("p", "v", t["Lv"]); a("p", "b", t["Lb"]); a("p", "w", t["Lw"])
    a("q", "u", t["Mu"]); a("q", "v", t["Mv"]); a("q", "a", t["Ma"]); a("q", "w", t["Mw"])
    b("q", "col", t["Mcol"])
    a("phi", "p", 1.0); a("theta", "q", 1.0)
    # tf a' = -a - tf q + Ab b + Ac c + Alat lat + Alon lon
    a("a", "a", -1.0); a("a", "q", -t["tauf"]); a("a", "b", t["Ab"]); a("a", "c", t["Ac"])
    b("a", "lat", t["Alat"]); b("a", "lon", t["Alon"])
    # tf b' = -b - tf p + Ba a + Bd d + Blat lat + Blon lon
    a("b", "b", -1.0); a("b", "p", -t["tauf"]); a("b", "a", t["Ba"]); a("b", "d", t["Bd"])
    b("b", "lat", t["Blat"]); b("b", "lon", t["Blon"])
    a("w", "a", t["Za"]); a("w", "b", t["Zb"]); a("w", "w", t["Zw"]); a("w", "r", t["Zr"])
    b("w", "col", t["Zcol"])
    a("r", "p", t["Np"]); a("r", "v", t["Nv"]); a("r", "w", t["Nw"]); a("r", "r", t["Nr"])
    a("r", "r_fb", t["Nrfb"]); b("r", "ped", t["Nped"]); b("r", "col", t["Ncol"])
    a("r_fb", "r", t["Kr"]); a("r_fb", "r_fb", t["Krfb"])
    # ts c' = -c - ts q + Clon lon ;  ts d' = -d - ts p + Dlat lat
    a("c", "c", -1.0); a("c", "q", -t["taus"]); b("c", "lon", t["Clon"])
    a("d", "d", -1.0); a("d", "p", -t["taus"]); b("d", "lat", t["Dlat"])
    if variant == "physical":
        for row, tau in (("a", t["tauf"]), ("b", t["tauf"]), ("c", t["taus"]), ("d", t["taus"])):
            A[si[row]] /= tau
            B[si[row]] /= tau
        a("u", "r", t["Xr"]); a("v", "r", t["Yr"]); a("w", "p", t["Zp"]); a("w", "q", t["Zq"])
    elif variant != "paper":
        raise ValueError(variant)
    return A, B


def reference_lqr(A, B, q_diag=PAPER_Q_DIAG, r_diag=PAPER_R_DIAG):
    """Continuous LQR gain K = R^-1 B^T P with P from scipy's CARE solver."""
    import scipy.linalg
    Q, R = np.diag(q_diag), np.diag(r_diag)
    P = scipy.linalg.solve_continuous_are(A, B, Q, R)
    return np.linalg.solve(R, B.T @ P), P


@pytest.fixture(scope="session")
def reference():
    """Access to the independent reference model: ``reference.matrices(flight, variant)``,
    ``reference.lqr(A, B)``."""
    class Reference:
        matrices = staticmethod(reference_matrices)
        lqr = staticmethod(reference_lqr)
    return Reference


@pytest.fixture(scope="session")
def paper_forward(data_dir):
    """(A, B) of the paper variant, forward flight (the FMU's defaults)."""
    return reference_matrices(data_dir, "forward", "paper")

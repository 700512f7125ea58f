#!/usr/bin/env python3
"""Regenerate the reference results of the Reference FMUs (modelica/Reference-FMUs v0.0.39).

Usage:

    python reference/data/make_reference_data.py --fmus DIR [--out DIR] [--only SUBSTRING ...]

DIR holds the Reference FMUs as DIR/2.0/<Model>.fmu and DIR/3.0/<Model>.fmu. The script runs
every case below with fmpy 0.3.32 (`fmpy.simulate_fmu`; for Clocks, fmpy's
`FMU3ScheduledExecution`) and writes

    <out>/<Model>/<case>.csv        one result per case
    <out>/Feedthrough/input_fmi2.csv, input_fmi3.csv   the input signals of the Feedthrough cases
    <out>/cases.json                every case: how it was run, what was recorded, which file

The CSV format (also described in cases.json under "csv_format"):
  * UTF-8, lines end with "\\n", fields separated by ",".
  * First line: the column names, each in double quotes. The first column is "time" (the
    simulation time as fmpy's simulation loop holds it), then the recorded variables in the
    order of cases.json's "columns" (model-description order).
  * Float64 and Float32 values: '%.17g' of the value as an IEEE double (a Float32 is widened
    exactly first), so that parsing the text gives back the same bits; 'nan', 'inf', '-inf'.
  * Integers of every width and Enumerations: decimal. Booleans and Clocks: true / false.
  * Strings: in double quotes, a double quote inside doubled (RFC 4180). Binary: lowercase hex.
  * Arrays (StateSpace): all elements in one field, separated by single spaces, in row-major
    order (the serialization order of FMI 3.0.2 §2.2.6.4, the order fmi3Get/SetFloat64 use).

Nothing here builds the FMUs: they are given. fmpy and numpy are the versions pinned in
tests/python/requirements.txt.
"""

import argparse
import copy
import ctypes
import hashlib
import json
import os
import platform
import shutil
import sys
from pathlib import Path

import numpy as np

import fmpy
import fmpy.simulation
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import fmi3Float64, fmi3IntervalQualifier, fmi3ValueReference
from fmpy.simulation import instantiate_fmu

FMPY_VERSION = "0.3.32"

# fmpy's simulateME uses this relative tolerance for CVode when none is given and the
# DefaultExperiment has none (fmpy/simulation.py, simulateME: `relative_tolerance = 1e-5`).
# None of the Reference FMUs declares a DefaultExperiment tolerance. CVodeSolver then sets
# the absolute tolerance of each state to relative_tolerance * nominal (all nominals are 1).
FMPY_DEFAULT_CVODE_RELATIVE_TOLERANCE = 1e-5

HERE = Path(__file__).resolve().parent

# ---------------------------------------------------------------------------------------------
# The models and their cases
# ---------------------------------------------------------------------------------------------

# Output interval of every case of a model, and why. Where the DefaultExperiment gives a
# stepSize it is that; where it does not, the value is chosen here and used in both editions
# (fmpy alone would pick the FMI 3.0 fixedInternalStepSize in FMI 3.0 and auto_interval() in
# FMI 2.0, i.e. different grids for the same model).
OUTPUT_INTERVALS = {
    "Dahlquist": (0.1, "DefaultExperiment stepSize"),
    "BouncingBall": (0.01, "DefaultExperiment stepSize"),
    "VanDerPol": (0.01, "DefaultExperiment stepSize"),
    "Stair": (0.2, "DefaultExperiment stepSize"),
    "Feedthrough": (0.1, "no DefaultExperiment stepSize; the FMI 3.0 fixedInternalStepSize (0.1)"),
    "Resource": (0.1, "no DefaultExperiment stepSize; chosen (stopTime / 10)"),
    "StateSpace": (0.1, "no DefaultExperiment stepSize; chosen (stopTime / 100)"),
    "Clocks": (1.0, "DefaultExperiment stepSize (the period of inClock1)"),
}

EDITIONS = {
    "2.0": ["Dahlquist", "BouncingBall", "VanDerPol", "Stair", "Feedthrough", "Resource"],
    "3.0": ["Dahlquist", "BouncingBall", "VanDerPol", "Stair", "Feedthrough", "Resource",
            "StateSpace", "Clocks"],
}

# Changed start values ("start" cases). Values are as fmpy's start_values takes them
# (arrays as flat row-major lists). Stair and Resource have nothing meaningful to change.
START_VALUES = {
    "Dahlquist": {"k": 2.0, "x": 0.5},
    "BouncingBall": {"e": 0.5},
    "VanDerPol": {"mu": 0.5},
    "Feedthrough": {
        "2.0": {
            "Float64_fixed_parameter": 1.25,
            "Float64_tunable_parameter": -2.5,
            "Float64_continuous_input": 3.0,
            "Float64_discrete_input": -4.5,
            "Int32_input": -7,
            "Boolean_input": True,
            "String_input": "changed start",
            "Enumeration_input": 2,
        },
        "3.0": {
            "Float32_continuous_input": 0.1,  # not a float32: the FMU holds 0.1f
            "Float32_discrete_input": -1.5,
            "Float64_fixed_parameter": 1.25,
            "Float64_tunable_parameter": -2.5,
            "Float64_continuous_input": 3.0,
            "Float64_discrete_input": -4.5,
            "Int8_input": -100,
            "UInt8_input": 200,
            "Int16_input": -30000,
            "UInt16_input": 60000,
            "Int32_input": -7,
            "UInt32_input": 4000000000,
            "Int64_input": -9000000000000000000,
            "UInt64_input": 18000000000000000000,
            "Boolean_input": True,
            "String_input": "changed start",
            "Binary_input": "deadbeef00",
            "Enumeration_input": 2,
        },
    },
    # Dimensions kept (m = n = r = 3); every matrix, x0 and u changed. x0 has no effect in
    # v0.0.39: setStartValues() sets x = x0 and then x = 0, and nothing else reads x0.
    "StateSpace": {
        "A": [-0.5, 0.25, 0.0, 0.125, -1.0, 0.5, 0.0, -0.25, -2.0],
        "B": [1.0, 0.5, 0.0, 0.0, 1.0, -0.5, 0.25, 0.0, 2.0],
        "C": [1.0, 0.0, 0.5, 0.0, 2.0, 0.0, -1.0, 0.0, 1.0],
        "D": [0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, -0.5],
        "x0": [1.0, -1.0, 0.5],
        "u": [0.5, -1.5, 2.0],
    },
}

# StateSpace with other dimensions ("structural" cases): m = n = r = 2, set in Configuration
# Mode. Equal dimensions on purpose: with m, n and r unequal, v0.0.39's calculateValues()
# (B's columns bounded by r instead of m) and getFloat64(B) (rows bounded by m, columns by n,
# while setFloat64(B) uses n rows and m columns) disagree with the model description.
STRUCTURAL = {
    "StateSpace": {
        "structural_parameters": {"m": 2, "n": 2, "r": 2},
        "start_values": {
            "A": [-1.0, 0.5, 0.25, -2.0],
            "B": [1.0, 0.0, 0.5, 1.0],
            "C": [1.0, -1.0, 0.0, 2.0],
            "D": [0.5, 0.0, 0.0, 0.5],
            "x0": [2.0, 3.0],
            "u": [1.0, -0.5],
        },
    },
}

# Input signals of the Feedthrough "input" cases: breakpoints and one value per breakpoint.
# fmpy (simulation.Input) interpolates continuous Float32/Float64 inputs linearly between the
# breakpoints and holds discrete inputs (value of the last breakpoint <= t; at a breakpoint
# after an event, the new value). String and Binary inputs cannot be driven by fmpy's Input
# (it has setters only for the numeric and Boolean types), so those cases set String_input
# (and Binary_input) by start values instead.
FEEDTHROUGH_INPUT_TIMES = [0.0, 0.5, 1.0, 1.5, 2.0]
FEEDTHROUGH_INPUT_SIGNALS = {
    "Float32_continuous_input": [0.0, 0.5, -1.75, 2.0, 0.3],
    "Float32_discrete_input": [0.1, 3.4028234663852886e38, -1.5, 1.401298464324817e-45, 7.0],
    "Float64_continuous_input": [0.0, 1.5, -2.25, 3.125, 0.1],
    "Float64_discrete_input": [0.25, 1e-300, -3.5e10, 6.02214076e23, -0.0],
    "Int8_input": [-128, 127, 0, -1, 42],
    "UInt8_input": [0, 255, 1, 128, 7],
    "Int16_input": [-32768, 32767, 0, -1, 1234],
    "UInt16_input": [0, 65535, 1, 32768, 4321],
    "Int32_input": [-2147483648, 2147483647, 0, -1, 123456789],
    "UInt32_input": [0, 4294967295, 1, 2147483648, 987654321],
    "Int64_input": [-9223372036854775808, 9223372036854775807, 0, -1, 1234567890123456789],
    "UInt64_input": [0, 18446744073709551615, 1, 9223372036854775808, 9876543210987654321],
    "Boolean_input": [False, True, False, True, True],
    "Enumeration_input": [1, 2, 1, 2, 2],
}
FEEDTHROUGH_INPUT_START_VALUES = {
    "2.0": {"String_input": "driven by a start value"},
    "3.0": {"String_input": "driven by a start value", "Binary_input": "00ff10ab"},
}

# The Clocks (Scheduled Execution) schedule: that of the model's own comment and of
# examples/scs_synchronous.c in Reference-FMUs v0.0.39. At each whole second t = 0 .. 9:
#   1. activate inClock1 (periodic, interval 1);
#   2. if t is 0, 1, 8 or 9: set input2 to CLOCKS_INPUT2[t], then activate inClock2;
#   3. if the countdown clock inClock3 reported fmi3IntervalChanged, activate it at
#      t + interval (the model gives interval 0 at t = 4, so at 4).
# After each activation: fmi3GetIntervalDecimal(inClock3), fmi3GetClock(outClock) and every
# Int32 variable are read and written as one row.
CLOCKS_TIMES = list(range(10))
CLOCKS_INPUT2 = {0: 3, 1: 5, 8: 7, 9: 11}

# FMI 3.0 Model Exchange with the Euler solver cannot run FMUs without continuous states in
# fmpy 0.3.32: fmpy's ForwardEuler calls fmi3GetContinuousStates(nx = 0) unconditionally, and
# the Reference FMUs compiled with MAX_CONTINUOUS_STATES = 0 return fmi3Error from it.
# The script tries each of them and records the error it got.
NO_CONTINUOUS_STATES = {"Stair", "Feedthrough", "Resource"}

EDITION_TAG = {"2.0": "fmi2", "3.0": "fmi3"}

INTERFACES = {
    "cs": ("CoSimulation", None),
    "me_euler": ("ModelExchange", "Euler"),
    "me_cvode": ("ModelExchange", "CVode"),
}


# ---------------------------------------------------------------------------------------------
# Recording String and Binary variables
# ---------------------------------------------------------------------------------------------

class RecorderWithStrings(fmpy.simulation.Recorder):
    """fmpy's Recorder, which also reads String and Binary variables at each sample.

    fmpy 0.3.32's Recorder records only numeric and Boolean types (its column types), so a
    String or Binary variable named in `output` is silently dropped. This subclass reads those
    with the same FMU instance at the same sample points (fmi2GetString, fmi3GetString,
    fmi3GetBinary), right after fmpy's own reads of the same sample.
    """

    last = None  # the recorder of the latest simulate_fmu call

    def __init__(self, fmu, modelDescription, variableNames=None, interval=None):
        super().__init__(fmu, modelDescription, variableNames, interval)
        names = set(variableNames or [])
        self.extra = [(v.name, v.valueReference, v.type) for v in modelDescription.modelVariables
                      if v.name in names and v.type in ("String", "Binary")]
        self.extra_rows = []
        RecorderWithStrings.last = self

    def sample(self, time, force=False):
        super().sample(time, force)
        row = {}
        for name, vr, type_ in self.extra:
            if type_ == "String":
                value = self.fmu.getString([vr])[0]
                row[name] = value.decode("utf-8") if isinstance(value, bytes) else value
            else:
                row[name] = self.fmu.getBinary([vr])[0]
        self.extra_rows.append(row)


fmpy.simulation.Recorder = RecorderWithStrings


# ---------------------------------------------------------------------------------------------
# CSV
# ---------------------------------------------------------------------------------------------

FLOAT_TYPES = {"Real", "Float64", "Float32"}
INT_TYPES = {"Integer", "Enumeration", "Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32",
             "Int64", "UInt64"}


def format_scalar(value, type_):
    if type_ in FLOAT_TYPES:
        return "%.17g" % float(value)
    if type_ in INT_TYPES:
        return str(int(value))
    if type_ in ("Boolean", "Clock"):
        return "true" if bool(value) else "false"
    if type_ == "String":
        return '"' + str(value).replace('"', '""') + '"'
    if type_ == "Binary":
        return bytes(value).hex()
    raise ValueError(f"no format for type {type_}")


def format_value(value, type_, shape):
    if shape:
        return " ".join(format_scalar(v, type_) for v in np.asarray(value).flatten())
    return format_scalar(value, type_)


def write_csv(path, columns, rows):
    """columns: [(name, type, shape)]; rows: [[value per column]]."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", encoding="utf-8", newline="\n") as f:
        f.write(",".join('"' + name.replace('"', '""') + '"' for name, _, _ in columns) + "\n")
        for row in rows:
            f.write(",".join(format_value(v, t, s) for v, (_, t, s) in zip(row, columns)) + "\n")


def split_csv_line(line):
    """Split one line of the format above (quoted fields may hold commas and "")."""
    fields, field, quoted, i = [], "", False, 0
    while i < len(line):
        c = line[i]
        if quoted:
            if c == '"' and i + 1 < len(line) and line[i + 1] == '"':
                field += '"'
                i += 1
            elif c == '"':
                quoted = False
            else:
                field += c
        elif c == '"':
            quoted = True
        elif c == ",":
            fields.append(field)
            field = ""
        else:
            field += c
        i += 1
    fields.append(field)
    return fields


# ---------------------------------------------------------------------------------------------
# Model descriptions
# ---------------------------------------------------------------------------------------------

def numpy_type(variable, fmi_version):
    t = variable.type
    if t == "Enumeration":
        return np.int32 if fmi_version == "2.0" else np.int64
    return {
        "Real": np.float64, "Integer": np.int32, "Boolean": np.bool_,
        "Float32": np.float32, "Float64": np.float64, "Int8": np.int8, "UInt8": np.uint8,
        "Int16": np.int16, "UInt16": np.uint16, "Int32": np.int32, "UInt32": np.uint32,
        "Int64": np.int64, "UInt64": np.uint64,
    }[t]


def recordable_variables(md):
    """Every model variable except 'time' (fmpy's own time column stands for it) and Clocks."""
    return [v for v in md.modelVariables if v.name != "time" and v.type != "Clock"]


def column_info(v):
    return {
        "name": v.name,
        "type": v.type,
        "valueReference": v.valueReference,
        "causality": v.causality,
        "variability": v.variability,
        "shape": list(v.shape) if v.shape else [],
    }


def typed_start_values(md, values):
    by_name = {v.name: v for v in md.modelVariables}
    return [{"name": name, "type": by_name[name].type, "value": value}
            for name, value in values.items()]


def sha256(path):
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


# ---------------------------------------------------------------------------------------------
# Running the cases
# ---------------------------------------------------------------------------------------------

def result_rows(result, variables, extra_rows):
    """Rows of [time, values...] from fmpy's structured result and the String/Binary reads."""
    rows = []
    for i in range(len(result)):
        row = [result["time"][i]]
        for v in variables:
            if v.type in ("String", "Binary"):
                row.append(extra_rows[i][v.name])
            else:
                row.append(result[v.name][i])
        rows.append(row)
    return rows


def csv_columns(variables):
    return [("time", "Float64", ())] + [(v.name, v.type, v.shape) for v in variables]


def read_input_csv(path, md):
    """Read an input CSV back into the structured array fmpy's `input=` takes."""
    lines = Path(path).read_text(encoding="utf-8").splitlines()
    names = split_csv_line(lines[0])
    by_name = {v.name: v for v in md.modelVariables}
    dtype = [("time", np.float64)] + [(n, numpy_type(by_name[n], md.fmiVersion)) for n in names[1:]]
    rows = []
    for line in lines[1:]:
        fields = split_csv_line(line)
        row = [float(fields[0])]
        for name, text in zip(names[1:], fields[1:]):
            t = by_name[name].type
            if t in FLOAT_TYPES:
                row.append(float(text))
            elif t == "Boolean":
                row.append({"true": True, "false": False}[text])
            else:
                row.append(int(text))
        rows.append(tuple(row))
    return np.array(rows, dtype=dtype)


def write_feedthrough_input(out, md, edition):
    variables = [v for v in md.modelVariables if v.name in FEEDTHROUGH_INPUT_SIGNALS]
    columns = [("time", "Float64", ())] + [(v.name, v.type, ()) for v in variables]
    rows = []
    for i, t in enumerate(FEEDTHROUGH_INPUT_TIMES):
        row = [t]
        for v in variables:
            value = FEEDTHROUGH_INPUT_SIGNALS[v.name][i]
            if v.type == "Float32":
                value = np.float32(value)  # the value the FMU can hold, written exactly
            row.append(value)
        rows.append(row)
    name = f"input_{EDITION_TAG[edition]}.csv"
    write_csv(out / "Feedthrough" / name, columns, rows)
    return f"Feedthrough/{name}", [v.name for v in variables]


def run_fmpy_case(fmu_path, md, interface, solver, interval, start_values, input_signals,
                  fmu_instance=None):
    fmi_type, _ = INTERFACES[interface]
    variables = recordable_variables(md)
    kwargs = dict(
        fmi_type=fmi_type,
        output_interval=interval,
        start_values=dict(start_values),
        output=[v.name for v in variables],
    )
    if solver is not None:
        kwargs["solver"] = solver
    if solver == "Euler":
        kwargs["step_size"] = interval
    if input_signals is not None:
        kwargs["input"] = input_signals
    if fmu_instance is not None:
        kwargs["fmu_instance"] = fmu_instance
        kwargs["model_description"] = md
    RecorderWithStrings.last = None
    result = simulate_fmu(str(fmu_path), **kwargs)
    recorder = RecorderWithStrings.last
    return variables, result_rows(result, variables, recorder.extra_rows)


def resized_state_space(md, sizes):
    """A copy of StateSpace's model description whose array shapes follow new m, n, r."""
    md = copy.deepcopy(md)
    by_name = {v.name: v for v in md.modelVariables}
    for name, value in sizes.items():
        by_name[name].start = str(value)
    m, n, r = sizes["m"], sizes["n"], sizes["r"]
    # Shapes as the model description declares them: A n x n, B n x m, C r x n, D r x m.
    shapes = {"A": (n, n), "B": (n, m), "C": (r, n), "D": (r, m), "x0": (n,), "u": (m,),
              "y": (r,), "x": (n,), "der(x)": (n,)}
    for name, shape in shapes.items():
        by_name[name].shape = shape
    md.numberOfContinuousStates = n
    return md


def run_structural_case(fmu_path, md, interface, solver, interval, spec):
    """StateSpace with other dimensions: fmpy instantiates, the script enters Configuration
    Mode and sets m, n, r, then hands the instance to simulate_fmu.

    fmpy's simulate_fmu alone cannot: it sets start values in the Instantiated state, where
    the FMU refuses structural parameters ("Structural variables can only be set in
    Configuration Mode or Reconfiguration Mode.")."""
    fmi_type, _ = INTERFACES[interface]
    unzipdir = extract(str(fmu_path))
    try:
        fmu = instantiate_fmu(unzipdir, md, fmi_type)
        fmu.enterConfigurationMode()
        sizes = spec["structural_parameters"]
        by_name = {v.name: v for v in md.modelVariables}
        fmu.setUInt64([by_name[name].valueReference for name in sizes], list(sizes.values()))
        fmu.exitConfigurationMode()
        resized = resized_state_space(md, sizes)
        variables, rows = run_fmpy_case(unzipdir, resized, interface, solver, interval,
                                        spec["start_values"], None, fmu_instance=fmu)
        fmu.freeInstance()
        return resized, variables, rows
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)


def run_clocks_case(fmu_path, md):
    """The Scheduled Execution run of Clocks (schedule: see CLOCKS_TIMES above)."""
    by_name = {v.name: v for v in md.modelVariables}
    ints = [v for v in md.modelVariables if v.type == "Int32"]
    in1, in2, in3 = (by_name[n].valueReference for n in ("inClock1", "inClock2", "inClock3"))
    out_clock = by_name["outClock"].valueReference
    input2 = by_name["input2"].valueReference
    unzipdir = extract(str(fmu_path))
    rows = []
    try:
        fmu = instantiate_fmu(unzipdir, md, "ScheduledExecution")
        fmu.enterInitializationMode(startTime=0.0)
        fmu.exitInitializationMode()

        def record(time, activation):
            intervals = (fmi3Float64 * 1)(0.0)
            qualifiers = (fmi3IntervalQualifier * 1)(0)
            fmu.getIntervalDecimal((fmi3ValueReference * 1)(in3), intervals, qualifiers)
            clock = fmu.getClock([out_clock])[0]
            values = fmu.getInt32([v.valueReference for v in ints])
            qualifier = int(qualifiers[0])
            interval = intervals[0] if qualifier == 2 else None  # 2: fmi3IntervalChanged
            rows.append([float(time), activation, qualifier, interval, bool(clock)] + values)
            return qualifier, interval

        record(0.0, "initialization")
        for t in CLOCKS_TIMES:
            countdown = record_after(fmu, in1, t, "inClock1", record)
            if t in CLOCKS_INPUT2:
                fmu.setInt32([input2], [CLOCKS_INPUT2[t]])
                changed = record_after(fmu, in2, t, "inClock2", record)
                countdown = changed if changed is not None else countdown
            if countdown is not None:
                record_after(fmu, in3, t + countdown, "inClock3", record)
        fmu.terminate()
        fmu.freeInstance()
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)
    columns = ([("time", "Float64", ()), ("activation", "String", ()),
                ("inClock3.qualifier", "Int32", ()), ("inClock3.interval", "Float64", ()),
                ("outClock", "Clock", ())] + [(v.name, "Int32", ()) for v in ints])
    return columns, ints, rows


def record_after(fmu, clock_vr, time, name, record):
    """Activate one model partition, record a row; return inClock3's interval if it changed."""
    fmu.activateModelPartition(clock_vr, float(time))
    qualifier, interval = record(time, name)
    return interval if qualifier == 2 else None


def write_clocks_csv(path, columns, rows):
    """Like write_csv, but the interval field is empty where the qualifier is not Changed."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", encoding="utf-8", newline="\n") as f:
        f.write(",".join('"' + name + '"' for name, _, _ in columns) + "\n")
        for row in rows:
            fields = []
            for v, (_, t, s) in zip(row, columns):
                fields.append("" if v is None else format_value(v, t, s))
            f.write(",".join(fields) + "\n")


# ---------------------------------------------------------------------------------------------
# The case list
# ---------------------------------------------------------------------------------------------

def planned_cases():
    """(model, edition, interface, variant) for every case, in the order of cases.json."""
    plan = []
    for edition, models in EDITIONS.items():
        for model in models:
            if model == "Clocks":
                plan.append((model, edition, "se", "default"))
                continue
            variants = ["default"]
            if model in START_VALUES:
                variants.append("start")
            if model == "Feedthrough":
                variants.append("input")
            if model in STRUCTURAL:
                variants.append("structural")
            for variant in variants:
                for interface in INTERFACES:
                    plan.append((model, edition, interface, variant))
    return plan


def start_values_for(model, edition, variant):
    if variant == "start":
        values = START_VALUES[model]
        return dict(values[edition]) if edition in values else dict(values)
    if variant == "input":
        return dict(FEEDTHROUGH_INPUT_START_VALUES[edition])
    if variant == "structural":
        return dict(STRUCTURAL[model]["start_values"])
    return {}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--fmus", required=True, type=Path,
                        help="folder with 2.0/<Model>.fmu and 3.0/<Model>.fmu")
    parser.add_argument("--out", type=Path, default=HERE,
                        help="where to write (default: the folder of this script)")
    parser.add_argument("--only", nargs="*", default=None,
                        help="run only the cases whose id contains one of these substrings "
                             "(cases.json is then not written)")
    args = parser.parse_args()

    if fmpy.__version__ != FMPY_VERSION:
        sys.exit(f"fmpy {FMPY_VERSION} is required, found {fmpy.__version__}")

    out = args.out
    cases, skipped, fmus = [], [], {}
    inputs = {}

    for model, edition, interface, variant in planned_cases():
        tag = EDITION_TAG[edition]
        case_id = f"{model}/{tag}_{interface}_{variant}"
        if args.only is not None and not any(s in case_id for s in args.only):
            continue
        fmu_path = args.fmus / edition / f"{model}.fmu"
        md = read_model_description(str(fmu_path))
        fmus.setdefault(f"{edition}/{model}.fmu", {
            "model": model,
            "fmiVersion": md.fmiVersion,
            "guid" if edition == "2.0" else "instantiationToken": md.guid,
            "generationTool": md.generationTool,
            "sha256": sha256(fmu_path),
        })
        interval, interval_source = OUTPUT_INTERVALS[model]
        experiment = md.defaultExperiment
        start_time = float(experiment.startTime) if experiment.startTime is not None else 0.0
        stop_time = float(experiment.stopTime)
        file_name = f"{case_id}.csv"
        print(case_id, flush=True)

        if interface == "se":
            columns, ints, rows = run_clocks_case(fmu_path, md)
            write_clocks_csv(out / file_name, columns, rows)
            cases.append({
                "id": case_id, "model": model, "edition": edition, "variant": variant,
                "interface": "ScheduledExecution", "solver": None,
                "start_time": 0.0, "stop_time": stop_time, "output_interval": interval,
                "output_interval_source": interval_source,
                "start_values": [], "structural_parameters": {}, "input_file": None,
                "schedule": {
                    "times": [float(t) for t in CLOCKS_TIMES],
                    "each_time": [
                        "fmi3ActivateModelPartition(inClock1, t)",
                        "if t in input2_before_inClock2: fmi3SetInt32(input2, value); "
                        "fmi3ActivateModelPartition(inClock2, t)",
                        "if inClock3's qualifier after an activation was fmi3IntervalChanged: "
                        "fmi3ActivateModelPartition(inClock3, t + interval)",
                    ],
                    "input2_before_inClock2": {str(float(t)): v for t, v in CLOCKS_INPUT2.items()},
                    "after_each_activation": [
                        "fmi3GetIntervalDecimal(inClock3) -> inClock3.qualifier, "
                        "inClock3.interval (written only when the qualifier is 2, "
                        "fmi3IntervalChanged; empty otherwise)",
                        "fmi3GetClock(outClock) -> outClock",
                        "fmi3GetInt32 of every Int32 variable",
                    ],
                    "calls_before": ["fmi3InstantiateScheduledExecution (fmpy: clockUpdate, "
                                     "lockPreemption, unlockPreemption are no-ops)",
                                     "fmi3EnterInitializationMode(startTime=0, no tolerance, "
                                     "no stop time)", "fmi3ExitInitializationMode",
                                     "one row 'initialization'"],
                    "calls_after": ["fmi3Terminate", "fmi3FreeInstance"],
                },
                "recorded_variables": ["inClock3 (interval)", "outClock"] + [v.name for v in ints],
                "columns": [{"name": n, "type": t, "shape": []} for n, t, _ in columns],
                "file": file_name, "rows": len(rows),
                "how": "fmpy.fmi3.FMU3ScheduledExecution driven by this script",
            })
            continue

        fmi_type, solver = INTERFACES[interface]
        start_values = start_values_for(model, edition, variant)
        input_file, input_signals, driven = None, None, []
        if variant == "input":
            if edition not in inputs:
                inputs[edition] = write_feedthrough_input(out, md, edition)
            input_file, driven = inputs[edition]
            input_signals = read_input_csv(out / input_file, md)

        if interface == "me_euler" and edition == "3.0" and model in NO_CONTINUOUS_STATES:
            try:
                variables, rows = run_fmpy_case(fmu_path, md, interface, solver, interval,
                                                start_values, input_signals)
            except FMICallException as error:
                skipped.append({"id": case_id, "model": model, "edition": edition,
                                "variant": variant, "interface": fmi_type, "solver": solver,
                                "reason": "fmpy's ForwardEuler calls fmi3GetContinuousStates "
                                          "with nx = 0, which this FMU (no continuous states) "
                                          "answers with fmi3Error",
                                "error": str(error)})
                print(f"  skipped: {error}", flush=True)
                continue
            if args.only is None:
                sys.exit(f"{case_id}: expected fmpy's Euler to fail, but it ran; add the case")
            # An FMU that answers the call (FMI 3.0 allows nContinuousStates = 0, as the
            # ports do): its result, which no Reference FMU result matches, for the test
            # to compare with the FMI 2.0 twin.
            write_csv(out / file_name, csv_columns(variables), rows)
            print(f"  ran, unlike the Reference FMU: {file_name}", flush=True)
            continue

        structural = {}
        if variant == "structural":
            structural = dict(STRUCTURAL[model]["structural_parameters"])
            md, variables, rows = run_structural_case(fmu_path, md, interface, solver, interval,
                                                      STRUCTURAL[model])
        else:
            variables, rows = run_fmpy_case(fmu_path, md, interface, solver, interval,
                                            start_values, input_signals)
        columns = csv_columns(variables)
        write_csv(out / file_name, columns, rows)

        fmpy_call = {
            "function": "fmpy.simulate_fmu",
            "fmi_type": fmi_type,
            "output_interval": interval,
            "start_values": "see start_values",
            "output": "see recorded_variables",
            "other arguments": "fmpy defaults: validate=True, start_time and stop_time from "
                               "the DefaultExperiment, record_events=True, "
                               "use_event_mode=False, early_return_allowed=False, "
                               "set_stop_time=True, set_input_derivatives=False",
        }
        if solver is not None:
            fmpy_call["solver"] = solver
        if solver == "Euler":
            fmpy_call["step_size"] = interval
        if input_file is not None:
            fmpy_call["input"] = f"the structured array read from {input_file}"
        case = {
            "id": case_id, "model": model, "edition": edition, "variant": variant,
            "interface": fmi_type, "solver": solver,
            "step_size": interval if solver == "Euler" else None,
            "relative_tolerance": (FMPY_DEFAULT_CVODE_RELATIVE_TOLERANCE if solver == "CVode"
                                   else None),
            "start_time": start_time, "stop_time": stop_time,
            "output_interval": interval, "output_interval_source": interval_source,
            "start_values": typed_start_values(md, start_values),
            "structural_parameters": structural,
            "input_file": input_file, "input_variables": driven,
            "recorded_variables": [v.name for v in variables],
            "columns": [{"name": "time", "type": "Float64", "valueReference": None,
                         "causality": "fmpy's simulation time", "variability": None,
                         "shape": []}] + [column_info(v) for v in variables],
            "file": file_name, "rows": len(rows),
            "fmpy_call": fmpy_call,
        }
        if variant == "structural":
            case["how"] = ("fmpy.simulation.instantiate_fmu, then fmi3EnterConfigurationMode, "
                           "fmi3SetUInt64(m, n, r), fmi3ExitConfigurationMode, then "
                           "simulate_fmu(fmu_instance=..., model_description=<array shapes "
                           "resized to m, n, r>)")
        cases.append(case)

    if args.only is not None:
        return

    a, b, c = ctypes.c_int(), ctypes.c_int(), ctypes.c_int()
    label = ctypes.create_string_buffer(32)
    from fmpy.sundials.sundials_version import SUNDIALSGetVersionNumber
    SUNDIALSGetVersionNumber(ctypes.byref(a), ctypes.byref(b), ctypes.byref(c), label, 32)

    document = {
        "about": "Reference results of the Reference FMUs v0.0.39 (modelica/Reference-FMUs, "
                 "BSD 2-Clause) run with fmpy; see README.md beside this file",
        "generator": {
            "script": "reference/data/make_reference_data.py",
            "fmpy": fmpy.__version__,
            "numpy": np.__version__,
            "python": platform.python_version(),
            "sundials_bundled_with_fmpy": f"{a.value}.{b.value}.{c.value}",
            "platform": f"{platform.system()} {platform.machine()}",
        },
        "csv_format": {
            "encoding": "UTF-8, lines end with \\n, fields separated by ','",
            "header": "the column names, each in double quotes; first column 'time'",
            "Float64, Float32": "'%.17g' of the value as an IEEE double (Float32 widened "
                                "exactly); nan, inf, -inf",
            "integers, Enumeration": "decimal",
            "Boolean, Clock": "true / false",
            "String": "in double quotes, inner double quotes doubled",
            "Binary": "lowercase hex",
            "arrays": "one field, elements separated by single spaces, row-major",
            "rows": "one per sample of fmpy's Recorder: Co-Simulation: the start and each "
                    "communication point; Model Exchange (record_events=True): each output "
                    "point, and at each event one row before and one after it (same time)",
        },
        "cvode": {
            "used_by": "cases with solver 'CVode' (fmpy.sundials.CVodeSolver)",
            "method": "BDF, dense linear solver (SUNDIALS bundled with fmpy)",
            "relative_tolerance": FMPY_DEFAULT_CVODE_RELATIVE_TOLERANCE,
            "absolute_tolerance": "relative_tolerance * nominal of each state (nominals 1)",
            "max_step": "(stop_time - start_time) / 50",
            "max_num_steps": 500,
            "no_continuous_states": "fmpy integrates one dummy state with derivative 0",
        },
        "euler": "fmpy.simulation.ForwardEuler: x += h * der(x) with h = step_size; a state "
                 "event is a sign change of an event indicator over the step, handled at the "
                 "step's end",
        "input_interpolation": "fmpy.simulation.Input: continuous Float32/Float64 inputs "
                               "linearly between breakpoints (w0 = (t1 - t)/(t1 - t0), "
                               "w1 = 1 - w0, v = w0*v0 + w1*v1 in float64, then cast); "
                               "discrete inputs hold the value of the last breakpoint <= t",
        "variants": {
            "default": "the model's start values, no input",
            "start": "changed start values (start_values), set by fmpy in Instantiated and "
                     "Initialization Mode as apply_start_values does",
            "input": "Feedthrough driven by input_file (String/Binary inputs by start_values, "
                     "which fmpy's Input cannot drive)",
            "structural": "StateSpace with m = n = r = 2 set in Configuration Mode, then "
                          "start_values",
        },
        "fmus": fmus,
        "cases": cases,
        "not_generated": skipped,
    }
    with open(out / "cases.json", "w", encoding="utf-8", newline="\n") as f:
        json.dump(document, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()

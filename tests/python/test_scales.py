"""The uncertainty scales (issue 18), checked against references built here
from data/table3.csv (conftest.reference_matrices) with the same factors:
a flown scale reaches the plant's exact step and eigenvalues, a design scale
reaches the LQR gain as scipy's CARE on the scaled model gives it."""

import csv
import pathlib
import shutil

import numpy as np
import pytest
import scipy.linalg
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from conftest import STATES, reference_lqr, reference_matrices

SCALES = {"Xu": 1.3, "Ma": 0.8, "Zcol": 1.7, "Lb": 0.9, "Alon": 1.15, "Nrfb": 0.75}


def scaled_data(data_dir, tmp_path, scales):
    """A copy of data/ whose table3.csv has every named row multiplied by its factor."""
    out = tmp_path / "data"
    out.mkdir()
    with open(data_dir / "table3.csv", newline="") as f:
        rows = list(csv.reader(f))
    for row in rows[1:]:
        if row[0] in scales:
            row[1:] = [repr(float(x) * scales[row[0]]) for x in row[1:]]
    with open(out / "table3.csv", "w", newline="") as f:
        csv.writer(f).writerows(rows)
    return out


def instance(fmu_path, tmp_path, name):
    path = pathlib.Path(fmu_path).with_name(f"{name}.fmu")
    md = read_model_description(str(path))
    unzipdir = extract(str(path), unzipdir=str(tmp_path / name))
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=name, instanceName=name)
    slave.instantiate()
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    return slave, vrs, unzipdir


@pytest.mark.parametrize("variant", ["paper", "physical"])
def test_flown_scales_reach_the_exact_step_and_the_eigenvalues(fmu_path, data_dir, tmp_path, variant):
    A, B = reference_matrices(scaled_data(data_dir, tmp_path, SCALES), "forward", variant)
    slave, vrs, unzipdir = instance(fmu_path, tmp_path, "HelicopterPlant")
    try:
        slave.setInteger([vrs["model_variant"]], [{"paper": 1, "physical": 2}[variant]])
        slave.setReal([vrs[f"scale_{n}"] for n in SCALES], list(SCALES.values()))
        slave.setupExperiment(startTime=0.0)
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        delta = np.array([0.01, 0.02, -0.01, 0.05])  # lat, lon, ped, col
        slave.setReal([vrs[f"delta_{c}"] for c in ("lat", "lon", "ped", "col")], list(delta))
        h = 0.05
        slave.doStep(0.0, h)
        x = np.array(slave.getReal([vrs[s] for s in STATES]))
        # Exact ZOH: expm([[A, B], [0, 0]] h) gives x(h) = Gamma delta from x(0) = 0.
        M = np.zeros((17, 17))
        M[:13, :13], M[:13, 13:] = A, B
        expected = scipy.linalg.expm(M * h)[:13, 13:] @ delta
        np.testing.assert_allclose(x, expected, rtol=1e-9, atol=1e-14)
        eig_re = np.sort(slave.getReal([vrs[f"eig_re[{k}]"] for k in range(1, 14)]))
        np.testing.assert_allclose(eig_re, np.sort(np.linalg.eigvals(A).real), rtol=1e-8, atol=1e-9)
    finally:
        slave.terminate()
        slave.freeInstance()
        shutil.rmtree(unzipdir, ignore_errors=True)


def test_design_scales_reach_the_gain_and_flown_scales_do_not(fmu_path, data_dir, tmp_path):
    A, B = reference_matrices(scaled_data(data_dir, tmp_path, SCALES), "forward", "paper")
    K_scaled, _ = reference_lqr(A, B)
    A0, B0 = reference_matrices(data_dir, "forward", "paper")
    K_nominal, _ = reference_lqr(A0, B0)
    assert np.abs(K_scaled - K_nominal).max() > 1e-3 * np.abs(K_nominal).max(), "the scales must matter"
    slave, vrs, unzipdir = instance(fmu_path, tmp_path, "Helicopter")
    try:
        slave.setReal([vrs[f"design_scale_{n}"] for n in SCALES], list(SCALES.values()))
        slave.setReal([vrs[f"scale_{n}"] for n in ("Xu", "Ma")], [0.5, 1.5])  # flown only: K unchanged
        slave.setupExperiment(startTime=0.0)
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        K = np.array(slave.getReal([vrs[f"K[{i},{j}]"] for i in range(1, 5) for j in range(1, 14)])).reshape(4, 13)
        scale = np.abs(K_scaled).max()
        np.testing.assert_allclose(K, K_scaled, rtol=1e-6, atol=1e-9 * scale)
    finally:
        slave.terminate()
        slave.freeInstance()
        shutil.rmtree(unzipdir, ignore_errors=True)

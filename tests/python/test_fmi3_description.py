"""The FMI 3.0 descriptions: the committed copies in ``modelDescription/fmi3/``
(``tests/description.rs`` keeps them equal to what fmukit renders from the tables) are
valid against the FMI 3.0.2 XML schemas in ``schemas/fmi3/`` and pass fmpy's
checks (schema, names, start values, causality/variability/initial, units,
ModelStructure), and the packaged ``target/fmu/fmi3/*.fmu`` carry them.

Beside ``test_fmu_validate.py``, which validates the FMI 2.0 FMUs."""

from __future__ import annotations

import pathlib
import zipfile

import pytest
from lxml import etree

REPO = pathlib.Path(__file__).resolve().parents[2]
SCHEMA = REPO / "schemas" / "fmi3" / "fmi3ModelDescription.xsd"
COPIES = REPO / "modelDescription" / "fmi3"
MODELS = ["Helicopter", "HelicopterPlant", "HelicopterController", "Turbulence", "HelicopterControllerSE"]
#: The FMI 3.0 arrays each FMU declares, with their dimensions.
ARRAYS = {
    "Helicopter": {"Q": [13], "R": [4], "x_max": [13], "delta_max": [4], "noise_std": [13], "K": [4, 13],
                   "Kd": [4, 17], "eig_re": [13], "eig_im": [13]},
    "HelicopterPlant": {"eig_re": [13], "eig_im": [13]},
    "HelicopterController": {"Q": [13], "R": [4], "x_max": [13], "delta_max": [4], "noise_std": [13],
                             "Kd": [4, 17]},
    "Turbulence": {"sigma": [3], "scale_length": [3]},
    "HelicopterControllerSE": {"Q": [13], "R": [4], "x_max": [13], "delta_max": [4], "noise_std": [13],
                               "Kd": [4, 17]},
}


@pytest.fixture(scope="module")
def schema() -> etree.XMLSchema:
    # The schema includes its siblings by relative schemaLocation: no network.
    return etree.XMLSchema(etree.parse(str(SCHEMA)))


@pytest.mark.parametrize("model", MODELS)
def test_committed_copy_is_valid_against_the_fmi3_schema(schema, model):
    document = etree.parse(str(COPIES / f"{model}.xml"))
    assert schema.validate(document), "\n".join(str(e) for e in schema.error_log)


@pytest.mark.parametrize("model", MODELS)
def test_fmpy_finds_no_problem_and_reads_the_arrays(model):
    from fmpy import read_model_description
    from fmpy.validation import validate_model_description
    md = read_model_description(str(COPIES / f"{model}.xml"), validate=True,
                                validate_variable_names=True, validate_model_structure=True)
    problems = validate_model_description(md, validate_variable_names=True, validate_model_structure=True)
    assert problems == [], "\n".join(problems)
    assert md.fmiVersion == "3.0" and md.instantiationToken
    arrays = {v.name: [int(d.start) for d in v.dimensions] for v in md.modelVariables if v.dimensions}
    assert arrays == ARRAYS[model]
    assert (md.modelExchange is not None) == (model in ("Helicopter", "HelicopterPlant"))
    # Scheduled Execution only for HelicopterControllerSE, which has no Co-Simulation (docs/FMI3.md).
    assert (md.scheduledExecution is not None) == (model == "HelicopterControllerSE")
    if model == "HelicopterControllerSE":
        assert md.coSimulation is None and md.scheduledExecution.modelIdentifier == model
        return
    cs = md.coSimulation
    assert cs.modelIdentifier == model and cs.hasEventMode and cs.mightReturnEarlyFromDoStep
    assert not cs.providesIntermediateUpdate


@pytest.mark.parametrize("model", MODELS)
def test_packaged_fmi3_fmu_carries_the_description(model):
    fmu = REPO / "target" / "fmu" / "fmi3" / f"{model}.fmu"
    if not fmu.is_file():
        pytest.fail(f"{fmu} missing: build it with `cargo run --release -- package`")
    with zipfile.ZipFile(fmu) as archive:
        assert archive.read("modelDescription.xml") == (COPIES / f"{model}.xml").read_bytes()
        assert f"binaries/x86_64-linux/{model}.so" in archive.namelist()
        assert "documentation/index.html" in archive.namelist()

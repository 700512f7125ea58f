"""OpenModelica's OMSimulator learns a system's master only from its own vendor
annotation in ``ssd:System`` (issue 16, item 5). The packaged
``HelicopterSystem.ssp`` must carry it, with the same step as the OSP annotation
libcosim reads, and stay valid against the SSP 1.0 schemas. (OMSimulator itself
is not run here; docs/COSIMULATION.md says so.)"""

from __future__ import annotations

from conftest import REPO
from ssp_schema import NS, osp_step_size, validate_ssd

SSP = REPO / "target" / "fmu" / "HelicopterSystem.ssp"
# targetNamespace of OMSimulator's schema/oms.xsd
OMS_NS = "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"


def test_system_carries_omsimulators_fixed_step_master():
    assert SSP.is_file(), f"{SSP} missing: build it with `cargo run --release -- package`"
    info = validate_ssd(SSP)  # the SSP 1.0 XSDs and the cross-file rules
    ns = dict(NS, oms=OMS_NS)
    annotations = info.ssd.getroot().findall("ssd:System/ssd:Annotations/ssc:Annotation", ns)
    openmodelica = [a for a in annotations if a.get("type") == "org.openmodelica"]
    assert len(openmodelica) == 1, f"annotations of ssd:System: {[a.get('type') for a in annotations]}"
    masters = openmodelica[0].findall("oms:Annotations/oms:SimulationInformation/oms:FixedStepMaster", ns)
    assert len(masters) == 1
    master = masters[0]
    # oms.xsd: description, stepSize and relativeTolerance are required.
    assert master.get("description") == "oms-ma"
    assert float(master.get("stepSize")) == osp_step_size(info) == 0.01
    assert float(master.get("relativeTolerance")) > 0

"""Spec-sheet tables: header and cell units normalised, typed by the ontology, provenance per row."""

from __future__ import annotations

import pytest

from services.extraction.spec_sheet import header_unit, parse_mapping, parse_spec_sheet
from services.ontology import get_ontology
from services.ontology.violations import ViolationError

MAPPING = """
label: Resource
columns: {Model: name, "Payload (lb)": payload_kg, "Reach [m]": reach_mm, Speed: max_speed_deg_s, Axes: dof}
aliases: [Code]
defaults: {kind: robot}
"""
SHEET = """Model,Code,Payload (lb),Reach [m],Speed,Axes
UR10,UR-10,22.0462,1.3,180 deg/s,6
KR 6,KR6,13.2,0.901,3.1416 rad/s,6
"""


def test_header_units() -> None:
    assert header_unit("Payload (lb)") == "lb" and header_unit("Reach [m]") == "m" and header_unit("Model") is None


def test_rows_become_nodes_in_ontology_units_with_provenance() -> None:
    ontology = get_ontology()
    batch = parse_spec_sheet(SHEET, parse_mapping(MAPPING, ontology), ontology, document_id="robots.csv")
    ur10, kr6 = batch.nodes
    assert ur10.id == "resource:ur10" and ur10.properties["payload_kg"] == pytest.approx(10.0, abs=1e-3)
    assert ur10.properties["reach_mm"] == pytest.approx(1300.0) and ur10.properties["dof"] == 6
    assert kr6.properties["max_speed_deg_s"] == pytest.approx(180.0, abs=1e-2)
    assert ur10.properties["aliases"] == ["UR-10"] and ur10.properties["kind"] == "robot"
    start, end = (int(x) for x in ur10.properties["provenance_spans"][0].split("#")[1].split("-"))
    assert SHEET[start:end].startswith("UR10,UR-10")
    assert ur10.properties["extractor"] == "spec-sheet/1"


def test_rows_resolve_to_known_nodes() -> None:
    ontology = get_ontology()
    known = [{"id": "resource:ur10_cb3", "label": "Resource", "properties": {"name": "UR10", "aliases": ["UR-10"]}}]
    batch = parse_spec_sheet(SHEET, parse_mapping(MAPPING, ontology), ontology, known_rows=known)
    assert [n.id for n in batch.nodes] == ["resource:ur10_cb3", "resource:kr_6"]


def test_bad_cells_and_mappings_name_their_path() -> None:
    ontology = get_ontology()
    with pytest.raises(ViolationError) as bad:
        parse_spec_sheet(
            SHEET.replace("22.0462", "heavy").replace("1.3", "5 kg"), parse_mapping(MAPPING, ontology), ontology
        )
    assert [v.path for v in bad.value.violations] == ["spec_sheet.csv[1].Payload (lb)", "spec_sheet.csv[1].Reach [m]"]
    with pytest.raises(ViolationError) as unknown:
        parse_mapping("label: Resource\ncolumns: {Model: colour}", ontology)
    assert unknown.value.violations[0].path == "mapping.columns.Model"

"""Imported once by the pool's fork server, so every worker forked from it starts warm:
the modules of the work (spaCy and the torch that thinc brings, PyTorch Geometric for the
encoder of the inductive embeddings, a few CPU-seconds that would otherwise fall on a
worker's first request and its time bound), the pint unit registry
and its conversions (about a second to build), the term matcher of the ontology
vocabulary, and one tiny run of each kind of work (first calls build lazy caches)."""

from __future__ import annotations

import torch

import services.embedding.model  # PyG: what loading a model's weights needs
import services.embedding.search  # imports lifecycle and inductive too
import services.quality.checks  # noqa: F401
from services.core.settings import Settings
from services.extraction.models import TextDocument
from services.extraction.service import plan_text
from services.extraction.spec_sheet import plan_spec_sheet

torch.set_num_threads(1)
_SETTINGS = Settings(env="test")
_TEXT = "The UR5 has a payload of 5 kg and a reach of 850 mm at 40 °C."
plan_text([TextDocument(id="warm", text=_TEXT)], [], _SETTINGS, True)
plan_spec_sheet(
    "Model,Name,Payload (lb),Reach [m]\nUR5,UR5,11,0.85\n",
    "label: Resource\ncolumns: {Model: model, Name: name, 'Payload (lb)': payload_kg, 'Reach [m]': reach_mm}\n",
    [],
    _SETTINGS,
)

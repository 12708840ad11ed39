"""Imported once by the pool's fork server, so every worker forked from it starts warm:
the modules of the work (spaCy and the torch that thinc brings), the pint unit registry
(about a second to build) and the term matcher of the ontology vocabulary."""

from __future__ import annotations

import torch

import services.embedding.service
import services.extraction.service
import services.extraction.spec_sheet
import services.quality.checks  # noqa: F401
from services.extraction import units
from services.extraction.pipeline import load_nlp, matcher_for
from services.ontology import get_ontology

torch.set_num_threads(1)
units.registry()
units.same_dimension("kg", "kg")
matcher_for(load_nlp(""), get_ontology(), [])

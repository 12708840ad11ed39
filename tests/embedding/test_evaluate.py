"""Link-prediction metrics on a toy graph small enough to rank by hand."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from services.embedding.evaluate import filtered_ranks, link_prediction, realistic_rank, summarise, translation_scorers


def test_realistic_rank_counts_half_of_the_ties() -> None:
    scores = np.array([0.9, 0.5, 0.5, 0.5, 0.1])
    assert realistic_rank(scores, 0) == 1.0
    assert realistic_rank(scores, 1) == 1 + 1 + 2 / 2  # one better, two tied
    assert realistic_rank(scores, 1, exclude=[0, 2]) == 1 + 0 + 1 / 2
    assert realistic_rank(scores, 4) == 5.0
    assert realistic_rank(np.zeros(4), 2) == 2.5  # all equal: the middle rank, no free credit


def test_summarise() -> None:
    out = summarise([1.0, 2.0, 4.0, 20.0])
    assert out["mrr"] == pytest.approx((1 + 0.5 + 0.25 + 0.05) / 4)
    assert (out["hits_at_1"], out["hits_at_3"], out["hits_at_10"]) == (0.25, 0.5, 0.75)


def test_toy_graph_filtered_both_directions_by_hand() -> None:
    # Four entities on a line, one relation r = +1: e0=0, e1=1, e2=2, e3=10.
    entities = torch.tensor([[0.0], [1.0], [2.0], [10.0]])
    relations = torch.tensor([[1.0]])
    test = np.array([[0, 0, 2]])  # (e0, r, e2): distance |0 + 1 - 2| = 1
    known = np.array([[0, 0, 1], [0, 0, 2]])  # (e0, r, e1) is also true
    tails, heads = translation_scorers(entities, relations, p_norm=1.0)
    # Tail: distances from 1 to [0,1,2,10] = [1,0,1,9]. e1 (0) is filtered out; e0 ties e2
    # at 1: rank 1 + 0 + 1/2 = 1.5. Head: distances from 2 - 1 = 1: [1,0,1,9]; e1 (0) is
    # better and not filtered ((e1, r, e2) is unknown), e2 ties e0: rank 1 + 1 + 1/2 = 2.5.
    assert filtered_ranks(tails, heads, test, known) == [1.5, 2.5]
    unfiltered = filtered_ranks(tails, heads, test, test)
    assert unfiltered == [2.5, 2.5]
    metrics = link_prediction(entities, relations, test, known, p_norm=1.0)
    assert metrics["mrr"] == pytest.approx((1 / 1.5 + 1 / 2.5) / 2)
    assert metrics["hits_at_1"] == 0.0 and metrics["hits_at_3"] == 1.0

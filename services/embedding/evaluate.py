"""Rank-based link-prediction metrics: filtered, both directions, realistic ties.

For each test triple (h, r, t) the tail is ranked against every node (h, r, ?) and the
head against every node (?, r, t). *Filtered*: other candidates that form a known true
triple (train, valid or test) are removed before ranking. *Realistic* tie handling: a
true candidate tied with k others gets rank ``1 + #better + k / 2``, the mean of the
optimistic and pessimistic ranks, so a model that scores everything equally earns no
credit. MRR is the mean of 1/rank, Hits@k the share of ranks <= k.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Callable, Sequence

import numpy as np
import torch

ScoreFn = Callable[[torch.Tensor, torch.Tensor], torch.Tensor]
"""(anchor node indices, relation indices) -> (B, num_nodes) scores; higher is better."""
HITS_AT = (1, 3, 10)


def realistic_rank(scores: np.ndarray, true_index: int, exclude: Sequence[int] = ()) -> float:
    """Realistic rank of ``scores[true_index]`` among candidates not in ``exclude``."""
    keep = np.ones(scores.shape[0], dtype=bool)
    keep[list(exclude)] = False
    keep[true_index] = False
    target = scores[true_index]
    others = scores[keep]
    return 1.0 + float((others > target).sum()) + float((others == target).sum()) / 2.0


def summarise(ranks: Sequence[float]) -> dict[str, float]:
    """MRR and Hits@1/3/10 of a list of ranks (empty list: zeros)."""
    array = np.asarray(ranks, dtype=np.float64)
    if array.size == 0:
        return {"mrr": 0.0, **{f"hits_at_{k}": 0.0 for k in HITS_AT}, "n_ranks": 0}
    out = {"mrr": float((1.0 / array).mean())}
    out.update({f"hits_at_{k}": float((array <= k).mean()) for k in HITS_AT})
    out["n_ranks"] = int(array.size)
    return out


def _filters(known: np.ndarray) -> tuple[dict[tuple[int, int], list[int]], dict[tuple[int, int], list[int]]]:
    tails: dict[tuple[int, int], list[int]] = defaultdict(list)
    heads: dict[tuple[int, int], list[int]] = defaultdict(list)
    for h, r, t in known.tolist():
        tails[(h, r)].append(t)
        heads[(r, t)].append(h)
    return tails, heads


def filtered_ranks(
    score_tails: ScoreFn,
    score_heads: ScoreFn,
    test: np.ndarray,
    known: np.ndarray,
    *,
    batch_size: int = 512,
) -> list[float]:
    """Both-direction filtered realistic ranks of every test triple (2 ranks each).

    ``score_tails(h, r)`` scores every node as the tail of (h, r, ?);
    ``score_heads(t, r)`` scores every node as the head of (?, r, t)."""
    true_tails, true_heads = _filters(known)
    ranks: list[float] = []
    test = np.asarray(test, dtype=np.int64).reshape(-1, 3)
    with torch.no_grad():
        for start in range(0, test.shape[0], batch_size):
            batch = test[start : start + batch_size]
            h, r, t = (torch.as_tensor(batch[:, i]) for i in range(3))
            tail_scores = score_tails(h, r).numpy()
            head_scores = score_heads(t, r).numpy()
            for row, (hi, ri, ti) in enumerate(batch.tolist()):
                ranks.append(realistic_rank(tail_scores[row], ti, true_tails[(hi, ri)]))
                ranks.append(realistic_rank(head_scores[row], hi, true_heads[(ri, ti)]))
    return ranks


def translation_scorers(
    entities: torch.Tensor, relations: torch.Tensor, p_norm: float = 2.0
) -> tuple[ScoreFn, ScoreFn]:
    """Score functions of TransE, -||h + e_r - t||_p (Eq. 2), over fixed embeddings."""

    def tails(h: torch.Tensor, r: torch.Tensor) -> torch.Tensor:
        return -torch.cdist(entities[h] + relations[r], entities, p=p_norm)

    def heads(t: torch.Tensor, r: torch.Tensor) -> torch.Tensor:
        return -torch.cdist(entities[t] - relations[r], entities, p=p_norm)

    return tails, heads


def link_prediction(
    entities: np.ndarray | torch.Tensor,
    relations: np.ndarray | torch.Tensor,
    test: np.ndarray,
    known: np.ndarray,
    *,
    p_norm: float = 2.0,
) -> dict[str, float]:
    """MRR and Hits@1/3/10 of TransE-style embeddings on ``test`` (filtered by ``known``)."""
    ent = torch.as_tensor(entities, dtype=torch.float32)
    rel = torch.as_tensor(relations, dtype=torch.float32)
    tails, heads = translation_scorers(ent, rel, p_norm)
    return summarise(filtered_ranks(tails, heads, test, known))

"""Fusion (Algorithm 1, line 33): fuse a configuration with those it conflicts with.

"Calculates the significance of different tasks, deciding the significant ranking of
different corresponding configurations" by PageRank (Eq. 5, damping d, to convergence),
"combined with the importance ranking of configuration and the obtained subgraphs" of
community detection (Louvain, Eq. 6):

- configurations in the same community describe the same kind of set-up: they fuse into
  the most important one (its values, with gaps filled from the others, serving all of
  their sub-tasks);
- a conflict across communities cannot be fused: Fusion returns None and the newcomer is
  left out (Algorithm 1, lines 34-36), the configurations already chosen stay.

Importance and communities are the cached whole-graph values (``ikg decompose refresh``)
when the request uses the default d and the cache is filled; otherwise they are computed
on the neighbourhood of the candidates with the request's d.
"""

from __future__ import annotations

from dataclasses import dataclass

from services.decomposition.analytics import EdgeList, louvain, pagerank
from services.decomposition.conflict import ConflictCheck
from services.decomposition.models import CandidateConfig, ConflictReport


@dataclass(frozen=True)
class Ranking:
    importance: dict[str, float]
    community: dict[str, int]
    source: str
    """``cache`` or ``neighbourhood``."""


def rank(candidates: list[CandidateConfig], graph: EdgeList, *, damping: float, default_damping: float) -> Ranking:
    """PageRank and Louvain community of every candidate configuration."""
    cached = all(c.pagerank is not None and c.community is not None for c in candidates)
    if cached and abs(damping - default_damping) < 1e-12:
        return Ranking(
            {c.node.id: float(c.pagerank or 0.0) for c in candidates},
            {c.node.id: int(c.community or 0) for c in candidates},
            "cache",
        )
    ranks = pagerank(graph, damping)
    communities = louvain(graph)
    missing = -1
    community = {}
    for c in candidates:
        if c.node.id in communities:
            community[c.node.id] = communities[c.node.id]
        else:  # not in the neighbourhood at all: a community of its own
            community[c.node.id] = missing
            missing -= 1
    return Ranking({c.node.id: ranks.get(c.node.id, 0.0) for c in candidates}, community, "neighbourhood")


def _merge(winner: CandidateConfig, others: list[CandidateConfig]) -> CandidateConfig:
    props = dict(winner.properties)
    for other in others:
        for key, value in other.properties.items():
            if props.get(key) is None and value is not None:
                props[key] = value
    subtasks = list(dict.fromkeys(winner.subtasks + [s for o in others for s in o.subtasks]))
    fit = max([winner.fit, *(o.fit for o in others)])  # it serves all their sub-tasks
    return winner.model_copy(update={"properties": props, "subtasks": subtasks, "fit": fit})


def fusion(
    cfg: CandidateConfig, conflicted: list[ConflictCheck], ranking: Ranking, rho: float
) -> tuple[CandidateConfig | None, list[ConflictReport]]:
    """Fusion(cfg, Conflicted_cfg): the fused configuration (None: cannot fuse) and reports."""
    members = [cfg] + [c.other for c in conflicted]
    winner = max(members, key=lambda c: (ranking.importance.get(c.node.id, 0.0), c.fit, c.node.id))
    same = [ranking.community[c.other.node.id] == ranking.community[cfg.node.id] for c in conflicted]
    fusable = all(same)
    reports = []
    for check, together in zip(conflicted, same, strict=True):
        if fusable:
            kept, note = winner.node.id, "same community: fused into the more important configuration"
        else:
            kept = check.other.node.id
            note = (
                "same community, but another conflict of this configuration cannot be fused"
                if together
                else "different communities: cannot be fused; the configuration chosen first is kept"
            )
        reports.append(
            ConflictReport(
                a=cfg.node.id,
                b=check.other.node.id,
                str_d=check.str_d,
                sem_d=check.sem_d,
                phi=check.phi,
                rho=rho,
                recorded=check.recorded,
                resolution="fused" if fusable else "unfusable",
                kept=kept,
                reason=f"{check.reason}; {note}",
            )
        )
    if not fusable:
        return None, reports
    return _merge(winner, [m for m in members if m.node.id != winner.node.id]), reports

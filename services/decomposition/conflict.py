"""Conflict (Algorithm 1, lines 31-32): does a configuration conflict with those found so far?

Eq. 4: phi = STR_D(cfg, cfgs) - SEM_D(cfg, cfgs); phi > rho means a conflict.

- STR_D is the weighted Dijkstra distance d between the two Configuration nodes in the
  IKG, on the bounded two-hop neighbourhood of the candidates: edge ``weight`` (default 1)
  times ln(1 + the larger end degree), so that going through a hub such as the resource
  every configuration uses counts as far; CONFLICTS_WITH edges are not walked. It is
  mapped to [0, 1) as d / (d + scale), and is 1 when they are not connected there;
- SEM_D is the cosine of their embeddings (Eq. 3).

So two configurations conflict when they are structurally apart and semantically unlike:
they describe set-ups that cannot both hold in one integrated configuration. The IKG can
also *record* a conflict (the paper's examples: two grippers picking and placing at the
same place and time): a CONFLICTS_WITH edge between them, or from one to a constraint
the other is CONSTRAINED_BY. A recorded conflict is a conflict whatever phi is.
"""

from __future__ import annotations

from dataclasses import dataclass

from services.decomposition.analytics import EdgeList, dijkstra, structural_distance
from services.decomposition.models import CandidateConfig
from services.decomposition.semantic import SemanticIndex


@dataclass(frozen=True)
class ConflictCheck:
    other: CandidateConfig
    str_d: float
    sem_d: float | None
    phi: float | None
    recorded: bool

    @property
    def reason(self) -> str:
        if self.recorded:
            return "recorded in the IKG (CONFLICTS_WITH)"
        return f"phi = STR_D - SEM_D = {self.phi:.3f} > rho"


@dataclass
class ConflictContext:
    graph: EdgeList
    recorded: set[frozenset[str]]
    index: SemanticIndex
    rho: float
    str_d_scale: float


async def measure(cfg: CandidateConfig, other: CandidateConfig, ctx: ConflictContext) -> ConflictCheck:
    """STR_D, SEM_D and phi of one pair (Eq. 4)."""
    d = dijkstra(ctx.graph, [cfg.node.id], [other.node.id])[(cfg.node.id, other.node.id)]
    str_d = round(structural_distance(d, ctx.str_d_scale), 4)
    sem = await ctx.index.cosine(cfg.node.id, other.node.id)
    sem_d = None if sem is None else round(sem, 4)
    phi = None if sem_d is None else round(str_d - sem_d, 4)
    return ConflictCheck(other, str_d, sem_d, phi, frozenset({cfg.node.id, other.node.id}) in ctx.recorded)


async def conflict(cfg: CandidateConfig, cfgs: list[CandidateConfig], ctx: ConflictContext) -> list[ConflictCheck]:
    """Conflict(cfg, CfgS): the members of CfgS that cfg conflicts with (empty: none)."""
    out = []
    for other in cfgs:
        if other.node.id == cfg.node.id:
            continue
        check = await measure(cfg, other, ctx)
        if check.recorded or (check.phi is not None and check.phi > ctx.rho):
            out.append(check)
    return out

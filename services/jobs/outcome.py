"""What one attempt at a job ended with: the runner's result, the worker's Celery result."""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any, Literal

Outcome = Literal["missing", "duplicate", "succeeded", "failed", "cancelled", "lost_claim"]
"""``missing``: no such Job; ``duplicate``: another attempt owns it or it is finished;
``lost_claim``: the job was handed to another worker while this attempt ran."""


@dataclass(frozen=True)
class AttemptOutcome:
    job_id: str
    outcome: Outcome
    state: str | None = None
    """The job's state a duplicate delivery found."""
    error: str | None = None
    checkpoint: str | None = None
    """A cancelled training's partial artifact (its run directory's ``policy.json``)."""
    policy_id: str | None = None
    configuration_id: str | None = None
    new_node_ids: tuple[str, ...] = ()
    """After a write-back: the Policy, its Configuration, the Job and the linked Task and
    Resources (what the Eq. 13 complement embeds)."""

    @property
    def succeeded(self) -> bool:
        return self.outcome == "succeeded"

    def to_dict(self) -> dict[str, Any]:
        """JSON for the Celery result: the fields that are set."""
        data = asdict(self)
        data["new_node_ids"] = list(self.new_node_ids)
        return {k: v for k, v in data.items() if v not in (None, [])}

"""The named layout of one agent's observation vector (paper section 3.2.1, o_i).

One table of fields, in order, that the environment concatenates, the baselines read
(``OBS["delta"]`` instead of ``x[24:27]``), the policy artifact records and docs/marl.md
documents. Positions are in the agent's own base frame, divided by ``POSITION_SCALE``.
"""

from __future__ import annotations

from dataclasses import dataclass

POSITION_SCALE = 0.85
"""Metres per observation unit: the UR5's 850 mm reach."""


@dataclass(frozen=True)
class ObsField:
    name: str
    width: int
    doc: str


OWN_FIELDS: tuple[ObsField, ...] = (
    ObsField("sin_q", 6, "sin of the 6 joint angles"),
    ObsField("cos_q", 6, "cos of the 6 joint angles"),
    ObsField("qdot", 6, "joint speeds / (180 deg/s)"),
    ObsField("flange", 3, "flange position"),
    ObsField("target", 3, "target position"),
    ObsField("delta", 3, "target minus flange"),
    ObsField("delta_10cm", 3, "target minus flange / 10 cm, clipped to +-1"),
    ObsField("delta_2cm", 3, "target minus flange / 2 cm, clipped to +-1"),
    ObsField("delta_cyl", 3, "radial offset, azimuth offset / pi, vertical offset"),
    ObsField("distance", 1, "flange-to-target distance"),
    ObsField("time_left", 1, "1 - step / horizon"),
)
"""The agent's own features, in order."""

NEIGHBOUR_WIDTH = 4
"""Each neighbour slot is ``(x, y, z, valid)`` of another arm's link point."""

ARM_FIELDS: tuple[ObsField, ...] = (
    ObsField("flange", 3, "its flange position"),
    ObsField("target", 3, "its target position"),
    ObsField("velocity", 3, "its flange velocity / max_flange_speed"),
    ObsField("valid", 1, "1 if the slot holds an arm"),
)
"""One neighbour-arm slot (``EnvConfig.n_neighbour_arms``), in the observer's base frame.
Ha et al. (CoRL 2020) let each arm observe its neighbours' goals: without them, which
arm should wait for which is not observable."""
ARM_WIDTH = sum(f.width for f in ARM_FIELDS)
RIGHT_OF_WAY_DOC = "per neighbour-arm slot: +1 if that arm has the right of way over the observer, -1 if not"


def _slices() -> dict[str, slice]:
    out: dict[str, slice] = {}
    start = 0
    for f in OWN_FIELDS:
        out[f.name] = slice(start, start + f.width)
        start += f.width
    return out


OBS: dict[str, slice] = _slices()
"""Field name -> slice of the observation vector."""
OWN_OBS = sum(f.width for f in OWN_FIELDS)


def obs_size_for(n_neighbour_points: int, n_neighbour_arms: int = 0, right_of_way: bool = False) -> int:
    """Observation length: own features, ``ARM_WIDTH`` numbers per neighbour-arm slot (one
    more with the right of way) and 4 per neighbour point slot."""
    return _points_start(n_neighbour_arms, right_of_way) + NEIGHBOUR_WIDTH * n_neighbour_points


def _points_start(n_neighbour_arms: int, right_of_way: bool) -> int:
    return OWN_OBS + (ARM_WIDTH + int(right_of_way)) * n_neighbour_arms


def layout_table(
    n_neighbour_points: int, n_neighbour_arms: int = 0, right_of_way: bool = False
) -> list[dict[str, object]]:
    """The layout as JSON rows (name, start, stop, doc): own fields, arm slots, the right
    of way, points."""
    rows: list[dict[str, object]] = [
        {"name": f.name, "start": OBS[f.name].start, "stop": OBS[f.name].stop, "doc": f.doc} for f in OWN_FIELDS
    ]
    arms_stop = OWN_OBS + ARM_WIDTH * n_neighbour_arms
    points_start = _points_start(n_neighbour_arms, right_of_way)
    if n_neighbour_arms:
        fields = ", ".join(f"{f.name} ({f.width})" for f in ARM_FIELDS)
        rows.append(
            {
                "name": "neighbour_arms",
                "start": OWN_OBS,
                "stop": arms_stop,
                "doc": f"{n_neighbour_arms} slots of the arms with the nearest bases: {fields}, zero padded",
            }
        )
    if n_neighbour_arms and right_of_way:
        rows.append({"name": "right_of_way", "start": arms_stop, "stop": points_start, "doc": RIGHT_OF_WAY_DOC})
    rows.append(
        {
            "name": "neighbours",
            "start": points_start,
            "stop": obs_size_for(n_neighbour_points, n_neighbour_arms, right_of_way),
            "doc": f"{n_neighbour_points} slots (x, y, z, valid) of other arms' link points "
            "within the observation radius of the shoulder, nearest first, zero padded",
        }
    )
    return rows

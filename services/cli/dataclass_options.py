"""CLI options generated from a config dataclass (cleanrl / tyro style).

Each field becomes ``--field-name`` with the field's docstring as help and the
dataclass default shown; typer shows and enforces the field's range. So a default and a range
live in the dataclass and nowhere else. Options
default to ``None`` (= "not given"): :meth:`OptionGroup.changes` returns only what the
user set, to apply with ``config.with_(**changes)`` on top of any base config (the
dataclass defaults, or one built from a spec file).
"""

from __future__ import annotations

import dataclasses
import inspect
import types
import typing
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal, get_args, get_origin

import typer

from services.core.dataclass_fields import field_docs, interval


def _strip_optional(tp: Any) -> Any:
    if get_origin(tp) in (typing.Union, types.UnionType):
        args = [a for a in get_args(tp) if a is not type(None)]
        if len(args) == 1:
            return args[0]
    return tp


def _choice_parser(choices: tuple[str, ...]) -> Callable[[str], str]:
    def parse(value: str) -> str:
        if value not in choices:
            raise typer.BadParameter(f"{value!r} is not one of {', '.join(choices)}")
        return value

    return parse


def _int_tuple(value: str) -> tuple[int, ...]:
    try:
        return tuple(int(v) for v in value.split(",") if v.strip())
    except ValueError as exc:
        raise typer.BadParameter(f"expected comma-separated integers, got {value!r}") from exc


def _range_options(cls: type, name: str, tp: Any) -> dict[str, Any]:
    """typer's ``min``/``max`` for a numeric field with a declared range (an open end is
    checked as closed here; the dataclass refuses the end value itself)."""
    if tp not in (int, float):
        return {}
    iv = interval(cls, name)
    low = iv.ge if iv.ge is not None else iv.gt
    high = iv.le if iv.le is not None else iv.lt
    return {k: v for k, v in (("min", low), ("max", high)) if v is not None}


def _cli_type(tp: Any) -> tuple[Any, dict[str, Any]]:
    """The annotation typer sees, plus extra ``typer.Option`` arguments."""
    tp = _strip_optional(tp)
    if get_origin(tp) is Literal:
        choices = tuple(str(c) for c in get_args(tp))
        return str, {"parser": _choice_parser(choices), "metavar": "|".join(choices)}
    if get_origin(tp) is tuple:
        return str, {"parser": _int_tuple, "metavar": "INT,INT,..."}
    if tp in (int, float, str, bool, Path):
        return tp, {}
    raise TypeError(f"no CLI mapping for {tp!r}")


@dataclass(frozen=True)
class OptionGroup:
    """The options of one config dataclass."""

    cls: type
    prefix: str = ""
    """Prepended to parameter names and flags (e.g. ``env_`` -> ``--env-horizon``)."""
    skip: frozenset[str] = frozenset()
    """Fields that get no option (nested configs, free-form dicts, ...)."""
    flags: Mapping[str, str] = field(default_factory=dict)
    """Field -> the flag to use instead of the generated one (e.g. ``--arms``)."""
    default_from: str | None = None
    """Where an option left out comes from, when not the dataclass default (e.g. "the
    policy artifact's"): shown in the help instead of the dataclass value."""

    def _fields(self) -> list[dataclasses.Field[Any]]:
        return [f for f in dataclasses.fields(self.cls) if f.init and f.name not in self.skip]

    def parameters(self) -> list[inspect.Parameter]:
        hints = typing.get_type_hints(self.cls)
        docs = field_docs(self.cls)
        params = []
        for f in self._fields():
            annotation, extra = _cli_type(hints[f.name])
            extra.update(_range_options(self.cls, f.name, _strip_optional(hints[f.name])))
            default = f.default if f.default is not dataclasses.MISSING else None
            shown = ",".join(map(str, default)) if isinstance(default, tuple) else default
            shown = self.default_from or shown
            flag = self.flag(f.name)
            decls = [flag] if annotation is not bool else [f"{flag}/--no-{flag[2:]}"]
            option = typer.Option(None, *decls, help=f"{docs.get(f.name, '')} (default: {shown})", **extra)
            params.append(
                inspect.Parameter(
                    self.prefix + f.name,
                    inspect.Parameter.KEYWORD_ONLY,
                    default=option,
                    annotation=annotation | None,
                )
            )
        return params

    def flag(self, name: str) -> str:
        return self.flags.get(name, "--" + (self.prefix + name).replace("_", "-"))

    def arguments(self, values: Mapping[str, Any], *, base: Any) -> list[str]:
        """The command-line arguments that turn ``base`` (an instance) into ``values``
        (field name -> value, as recorded in a result JSON): the inverse of
        :meth:`changes`, so a "reproduce" command is generated, never written by hand."""
        out: list[str] = []
        for f in self._fields():
            if f.name not in values:
                continue
            value, default = values[f.name], getattr(base, f.name)
            if isinstance(default, tuple):
                default = list(default)
            if isinstance(default, Path):
                default = str(default)
            if value == default:
                continue
            flag = self.flag(f.name)
            if isinstance(value, bool):
                out.append(flag if value else f"--no-{flag[2:]}")
            elif value is None:
                raise ValueError(f"{f.name}: no option sets it back to None (default {default!r})")
            elif isinstance(value, list | tuple):
                out += [flag, ",".join(map(str, value))]
            else:
                out += [flag, str(value)]
        return out

    def changes(self, values: Mapping[str, Any]) -> dict[str, Any]:
        """The fields the user set, by field name."""
        out = {}
        for f in self._fields():
            value = values.get(self.prefix + f.name)
            if value is not None:
                out[f.name] = value
        return out


def with_options(
    *groups: OptionGroup, extra: list[inspect.Parameter] | None = None
) -> Callable[[Callable[..., Any]], Callable[..., Any]]:
    """Give ``fn(**kwargs)`` a signature with ``extra`` parameters then every group's
    options, so typer generates them (``fn`` reads them from ``kwargs``)."""

    def decorate(fn: Callable[..., Any]) -> Callable[..., Any]:
        params = list(extra or [])
        for g in groups:
            params += g.parameters()
        fn.__signature__ = inspect.Signature(params)  # type: ignore[attr-defined]
        return fn

    return decorate

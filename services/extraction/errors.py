"""Errors of the extraction package, importable without loading spaCy (the API imports
these at start-up; spaCy, and the torch it pulls in, load on the first text request)."""

from __future__ import annotations


class ModelNotInstalled(RuntimeError):
    """The configured spaCy pipeline is not installed; we never download one at run time."""

"""Nothing a test session starts outlives it: not on success, not on Ctrl-C, not on SIGTERM.

The session tags its environment (``IKGTEST_SESSION``, which every child inherits: the
helpers that build a child's environment drop only ``IKG_*`` variables) and, when it
ends, stops every process that carries the tag or descends from it: the test Neo4j,
redis-server, Celery workers and their pool children, uvicorn servers. SIGTERM and
SIGHUP become a KeyboardInterrupt, so pytest tears its fixtures down as on Ctrl-C; the
sweep afterwards catches whatever a teardown cut short. The session also gets SIGTERM
when its parent dies (so stopping `make test` itself stops the tests).
"""

from __future__ import annotations

import ctypes
import os
import signal
import sys
import time
from collections.abc import Iterable
from pathlib import Path
from types import FrameType

TAG_VARIABLE = "IKGTEST_SESSION"
_PROC = Path("/proc")
_STOP_SIGNALS = (signal.SIGTERM, signal.SIGHUP)


def tag_session() -> str:
    """A tag unique to this session (pid and start time), set in ``os.environ``."""
    tag = f"{os.getpid()}:{time.time_ns()}"
    os.environ[TAG_VARIABLE] = tag
    return tag


def _pids() -> Iterable[int]:
    return (int(entry.name) for entry in _PROC.iterdir() if entry.name.isdigit())


def _stat(pid: int) -> tuple[str, int] | None:
    """(state, parent pid) of a live process, or None."""
    try:
        text = (_PROC / str(pid) / "stat").read_text()
    except OSError:
        return None
    fields = text.rsplit(")", 1)[1].split()  # the command name may hold spaces and parentheses
    return fields[0], int(fields[1])


def alive(pid: int) -> bool:
    stat = _stat(pid)
    return stat is not None and stat[0] not in ("Z", "X")


def tagged(tag: str) -> set[int]:
    """Live processes whose environment carries this session's tag."""
    needle = f"{TAG_VARIABLE}={tag}".encode()
    found = set()
    for pid in _pids():
        try:
            environ = (_PROC / str(pid) / "environ").read_bytes()
        except OSError:
            continue
        if needle in environ.split(b"\0") and alive(pid):
            found.add(pid)
    return found


def descendants(root: int) -> set[int]:
    """Live processes below ``root`` in the process tree."""
    children: dict[int, list[int]] = {}
    for pid in _pids():
        stat = _stat(pid)
        if stat is not None:
            children.setdefault(stat[1], []).append(pid)
    found: set[int] = set()
    stack = [root]
    while stack:
        for child in children.get(stack.pop(), []):
            if child not in found and alive(child):
                found.add(child)
                stack.append(child)
    return found


def leftovers(tag: str, root: int) -> set[int]:
    return (tagged(tag) | descendants(root)) - {os.getpid()}


def _signal_all(pids: Iterable[int], signum: signal.Signals) -> None:
    for pid in pids:
        try:
            os.kill(pid, signum)
        except ProcessLookupError:
            pass


def _reap_children() -> None:
    """Collect exited direct children, so they do not linger as zombies."""
    try:
        while os.waitpid(-1, os.WNOHANG)[0] > 0:
            pass
    except ChildProcessError:
        pass


def sweep(tag: str, root: int, *, grace_s: float = 45.0) -> set[int]:
    """SIGTERM every leftover (Neo4j shuts down cleanly on it), SIGKILL those still alive
    after ``grace_s``; returns what was found. Signals are blocked meanwhile, so a second
    Ctrl-C cannot cut the sweep short."""
    blocked = {signal.SIGINT, *_STOP_SIGNALS}
    previous = signal.pthread_sigmask(signal.SIG_BLOCK, blocked)
    try:
        found = leftovers(tag, root)
        _signal_all(found, signal.SIGTERM)
        deadline = time.monotonic() + grace_s
        while time.monotonic() < deadline and any(alive(pid) for pid in found):
            _reap_children()
            time.sleep(0.2)
        _signal_all([pid for pid in found if alive(pid)], signal.SIGKILL)
        _reap_children()
        return found
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, previous)


def stop_on_signals() -> None:
    """SIGTERM/SIGHUP raise KeyboardInterrupt in the session (pytest then tears down as on
    Ctrl-C); later ones are ignored so that the teardown is not interrupted again."""
    owner = os.getpid()

    def interrupt(signum: int, frame: FrameType | None) -> None:
        if os.getpid() != owner:  # a forked child that inherited the handler: die as asked
            signal.signal(signum, signal.SIG_DFL)
            os.kill(os.getpid(), signum)
            return
        for other in _STOP_SIGNALS:
            signal.signal(other, signal.SIG_IGN)
        raise KeyboardInterrupt(f"stopped by {signal.Signals(signum).name}: stopping the test services")

    for signum in _STOP_SIGNALS:
        signal.signal(signum, interrupt)
    _stop_with_parent()


def _stop_with_parent() -> None:
    """SIGTERM to this session when the process that started it dies: GNU make does not
    pass a SIGTERM on to its recipe, so `kill <make test>` would leave pytest running."""
    if not sys.platform.startswith("linux"):
        return
    pr_set_pdeathsig = 1
    ctypes.CDLL(None, use_errno=True).prctl(pr_set_pdeathsig, int(signal.SIGTERM))

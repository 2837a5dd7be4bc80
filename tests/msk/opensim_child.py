"""OpenSim in the tests: its bundled casadi clashes with ours once casadi is loaded (``libosimMoco.so: undefined
symbol ... casadi``), so in a full run ``import opensim`` fails after any static-optimisation test. Rather than
skip (which hid these checks in every full run), the test is run again in a fresh interpreter, where opensim is
imported before casadi; it skips only where OpenSim is not installed at all."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

__all__ = ["opensim_or_child"]

_CHILD = "MSK_TEST_OPENSIM_CHILD"


def opensim_or_child(request):
    """The opensim module, or None after the calling test has passed in a fresh interpreter (return then)."""
    try:
        import opensim
    except ImportError as exc:
        if "casadi" not in str(exc) or os.environ.get(_CHILD):
            pytest.skip(f"opensim not importable: {exc}")
    else:
        return opensim
    root = Path(request.config.rootpath)
    done = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", request.node.nodeid],
                          cwd=root, capture_output=True, text=True, timeout=600, env={**os.environ, _CHILD: "1"})
    assert done.returncode == 0, f"{request.node.nodeid} failed in a fresh interpreter:\n{done.stdout[-4000:]}"
    assert " passed" in done.stdout and "skipped" not in done.stdout, done.stdout[-2000:]
    return None

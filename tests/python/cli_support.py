"""What the command-line test files share: where the real data and the eikon
binary are, a fixture-ready check that skips with a message when either is
missing, and one way to run a command in a fresh process."""

import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
DATA = pathlib.Path(os.environ.get("EIKON_DATA_DIR", REPO.parent / "shared" / "data"))
CLI = os.environ.get("EIKON_CLI", "")


def require_cli(*paths):
    """The eikon binary, after skipping the caller unless it and every path in @p paths exist."""
    if not CLI or not os.access(CLI, os.X_OK):
        pytest.skip("the eikon command line is not available (set EIKON_CLI to the eikon binary)")
    for path in paths:
        if not pathlib.Path(path).exists():
            pytest.skip(f"real data not found: {path} (set EIKON_DATA_DIR)")
    return CLI


def eikon(cli, *args, timeout=300):
    """`eikon ARGS...` in a new process: its CompletedProcess (returncode, stdout, stderr as text)."""
    return subprocess.run([cli, *map(str, args)], capture_output=True, text=True, timeout=timeout)

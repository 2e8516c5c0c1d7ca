"""Shared fixtures of the Python-module tests: the module, the CLI executable built from the same
tree (LUDINGCAL_BIN, set by ctest), the source tree, and a runner that returns the CLI's JSON."""
import json
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("LUDINGCAL_SOURCE", pathlib.Path(__file__).resolve().parents[2]))
BIN = pathlib.Path(os.environ.get("LUDINGCAL_BIN", SOURCE / "build" / "ludingcal"))
CASES = sorted((SOURCE / "cases").glob("*.json"))

# Fields that measure time, not results (docs/cli.md: sweep "timing.seconds", fit
# "optimizer.seconds"); everything else must be identical.
TIMING_FIELDS = [("timing", "seconds"), ("optimizer", "seconds")]


def command_of(path):
    """The CLI command a case file is for: its name up to the first '-' (after a 'walkthrough-'
    prefix, docs/walkthrough-new-powder.md), 'synth' for *.synth.json."""
    name = path.name.removeprefix("walkthrough-")
    return "synth" if name.endswith(".synth.json") else name.split("-")[0]


def without_timing(doc):
    doc = {k: v for k, v in doc.items() if k != "arrays"}  # the module's NumPy extras
    doc = json.loads(json.dumps(doc))  # a deep copy
    for outer, inner in TIMING_FIELDS:
        if isinstance(doc.get(outer), dict):
            doc[outer].pop(inner, None)
    if isinstance(doc.get("pairs"), list):  # a fit of a TARGET with pairs: the same fields per block
        doc["pairs"] = [without_timing(b) if isinstance(b, dict) else b for b in doc["pairs"]]
    return doc


class Cli:
    def __init__(self, exe):
        self.exe = exe

    def run(self, *args):
        return subprocess.run([str(self.exe), *map(str, args)], capture_output=True, text=True, timeout=300)

    def json(self, *args):
        """The JSON result of a successful command (stdout), with -q."""
        r = self.run(*args, "-q")
        assert r.returncode == 0, r.stderr
        return json.loads(r.stdout)

    def error(self, *args):
        """The message of a refused input: exit 2, stderr without the "ludingcal: error: " prefix."""
        r = self.run(*args, "-q")
        assert r.returncode == 2, (r.returncode, r.stderr)
        line = r.stderr.strip().splitlines()[-1]
        prefix = "ludingcal: error: "
        assert line.startswith(prefix), line
        return line[len(prefix):]


@pytest.fixture(scope="session")
def cli():
    assert BIN.exists(), f"the ludingcal executable is not built: {BIN}"
    return Cli(BIN)


@pytest.fixture(scope="session")
def lc():
    import ludingcal
    return ludingcal


def load(path):
    with open(path) as f:
        return json.load(f)

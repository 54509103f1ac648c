# pytest set-up for the armkin Python tests: the module comes from PYTHONPATH (ctest sets it to
# the build's python/ directory); run by hand, the default build tree is used.
import os
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
if not any(os.path.isdir(os.path.join(p, "armkin")) for p in sys.path if p):
    sys.path.insert(0, os.path.join(ROOT, "build", "python"))

SANITIZED = os.environ.get("ARMKIN_SANITIZED") == "1"


def cli_binary():
    return os.environ.get("ARMKIN_BINARY", os.path.join(ROOT, "build", "bin", "armkin"))


def run_cli(*args):
    """Runs the armkin CLI; returns (exit code, stdout, stderr)."""
    env = dict(os.environ)
    env.pop("LD_PRELOAD", None)  # the CLI links its sanitizer runtimes itself
    p = subprocess.run([cli_binary(), *args], capture_output=True, text=True, env=env, timeout=600)
    return p.returncode, p.stdout, p.stderr


@pytest.fixture(scope="session")
def arm():
    import armkin
    return armkin.load()

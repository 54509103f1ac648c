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


def missing_is_failure_because():
    """The variable that makes a missing piece a failure ("" when none does): CI runs with CI=true
    and scripts/test.sh sets ARMKIN_REQUIRE_ALL=1. The same rule as tests/require.hpp."""
    for name in ("ARMKIN_REQUIRE_ALL", "CI"):
        v = os.environ.get(name, "")
        if v and v not in ("0", "false", "False", "FALSE"):
            return f"{name}={v}"
    return ""


def missing(why, allow_module_level=False):
    """A test that cannot run because a file of ../shared or a tool is missing: a skip on a
    developer's machine, a failure where everything must be there (missing_is_failure_because).
    Not for what a build legitimately lacks (the sanitized pass's peers): those stay skips."""
    because = missing_is_failure_because()
    if because:
        pytest.fail(f"{why} (a failure, not a skip: {because})", pytrace=False)
    pytest.skip(why, allow_module_level=allow_module_level)

# scripts/test.sh runs the suite on the package pip installed (ARMKIN_INSTALLED=1): make sure that
# is the armkin imported, not a build tree's.
if os.environ.get("ARMKIN_INSTALLED") == "1":
    import armkin as _armkin
    assert "site-packages" in _armkin.__file__, f"armkin imported from {_armkin.__file__}, not an installed package"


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


def so101_scene():
    """The embedded SO-101 scene: the installed package's copy, else the source tree's."""
    import armkin
    return armkin.default_model_path() or os.path.join(ROOT, "models", "so101", "scene.xml")


def peer(name):
    """A peer armkin is tested beside (requirements-peers.txt, requirements-lerobot.txt): imported,
    never skipped when missing (scripts/setup.sh installs them); the sanitized pass does not run
    the peers (ARMKIN_SANITIZED=1: skipped)."""
    if SANITIZED:
        pytest.skip("the sanitized pass does not run the peers")
    import importlib
    return importlib.import_module(name)


SHARED_URDF = os.path.join(ROOT, "..", "shared", "models", "so-arm100", "so101_new_calib.urdf")


@pytest.fixture(scope="session")
def meshless_urdf(tmp_path_factory):
    """The makers' SO-101 URDF without its <visual> and <collision> elements: the same joints,
    links and frames, for the peers that load the meshes it names (placo, LeRobot's class), which
    ../shared does not hold. Written to a temporary directory at each run."""
    import re
    with open(SHARED_URDF) as f:
        text = f.read()
    text = re.sub(r"<visual>.*?</visual>|<collision>.*?</collision>", "", text, flags=re.S)
    path = tmp_path_factory.mktemp("urdf") / "so101_new_calib.urdf"
    path.write_text(text)
    return str(path)

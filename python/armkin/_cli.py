"""The `armkin` command of an installed package: runs the C++ CLI installed inside the package
(armkin/bin/armkin), which links the libmujoco of the installed mujoco package through an
$ORIGIN-relative rpath. The binary replaces this process (exit codes and signals are its own)."""
import os
import sys

from . import _config


def binary():
    rel = _config.CLI_FROM_PACKAGE
    if rel is None:
        return None
    path = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), rel))
    return path if os.path.isfile(path) else None


def main():
    path = binary()
    if path is None:
        sys.stderr.write("armkin: error: this armkin package has no installed CLI (run build/bin/armkin in a "
                         "build tree)\n")
        return 2
    os.execv(path, ["armkin", *sys.argv[1:]])

"""One MuJoCo in the process: armkin's extension links the libmujoco that `import mujoco` loads,
whichever is imported first; armkin's FK equals mujoco.mj_kinematics in the same process."""
import json
import os
import subprocess
import sys

import pytest

from conftest import SANITIZED, missing

try:
    import mujoco  # noqa: F401
except ImportError:
    missing("the mujoco package is not installed (requirements.txt)", allow_module_level=True)
pytestmark = pytest.mark.skipif(SANITIZED, reason="the sanitized build links Debian's MuJoCo, not the mujoco package's")

# Run in a fresh interpreter: which libmujoco files are mapped, and armkin's FK against
# mj_kinematics on the same model file.
PROBE = r"""
import json, sys
import numpy as np
first, second = sys.argv[1:3]
__import__(first)
__import__(second)
import armkin, mujoco
maps = set()
with open("/proc/self/maps") as f:
    for line in f:
        path = line.split()[-1] if len(line.split()) >= 6 else ""
        if "libmujoco" in path:
            maps.add(path)
arm = armkin.load()
m = mujoco.MjModel.from_xml_path(arm.model_path)
d = mujoco.MjData(m)
adr = [m.jnt_qposadr[m.joint(n).id] for n in arm.joint_names]
sid = m.site(arm.end_frame).id
worst_p = worst_R = 0.0
for q in arm.random_poses(200, seed=5):
    d.qpos[adr] = q
    mujoco.mj_kinematics(m, d)
    p, R = arm.fk(q)
    worst_p = max(worst_p, float(np.linalg.norm(p - d.site_xpos[sid])))
    worst_R = max(worst_R, float(np.max(np.abs(R.ravel() - d.site_xmat[sid]))))
print(json.dumps({"maps": sorted(maps), "worst_p": worst_p, "worst_R": worst_R, "mujoco": mujoco.__version__,
                  "mj_version": int(mujoco.mj_version())}))
"""


@pytest.mark.parametrize("order", [("mujoco", "armkin"), ("armkin", "mujoco")])
def test_one_libmujoco_whichever_is_imported_first(order):
    p = subprocess.run([sys.executable, "-c", PROBE, *order], capture_output=True, text=True, timeout=300,
                       env=dict(os.environ))
    assert p.returncode == 0, p.stderr
    r = json.loads(p.stdout)
    assert len(r["maps"]) == 1, r["maps"]
    # The mapped library is the mujoco package's own file.
    assert os.path.realpath(r["maps"][0]).endswith(f"mujoco/libmujoco.so.{r['mujoco']}"), r["maps"]
    assert r["worst_p"] <= 1e-15 and r["worst_R"] <= 10 * 2.220446049250313e-16


def test_same_process_results_equal_mj_kinematics():
    import mujoco  # noqa: F401
    import numpy as np

    import armkin
    with open("/proc/self/maps") as f:
        libs = {line.split()[-1] for line in f if "libmujoco" in line}
    assert len(libs) == 1, libs
    m = mujoco.MjModel.from_xml_path(armkin.load().model_path)
    arm = armkin.from_mujoco(m)
    d = mujoco.MjData(m)
    adr = [m.jnt_qposadr[m.joint(n).id] for n in arm.joint_names]
    sid = m.site("gripperframe").id
    for q in arm.random_poses(100, seed=6):
        d.qpos[adr] = q
        mujoco.mj_kinematics(m, d)
        p, R = arm.fk(q)
        assert np.max(np.abs(p - d.site_xpos[sid])) <= 1e-15
        assert np.max(np.abs(R - d.site_xmat[sid].reshape(3, 3))) <= 10 * np.finfo(float).eps  # a few ulp

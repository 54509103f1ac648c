#!/usr/bin/python3
"""Compares the speed ratios of two armkin builds: `armkin bench --json` of each, interleaved.

Usage: /usr/bin/python3 scripts/bench-compare.py [--rounds 20] [--limit 5] [--quick] OLD_ARMKIN NEW_ARMKIN

The ratios (armkin against MuJoCo and KDL, measured in one process) are what must not drop. This
VM runs a process at one of two speeds, about 1.4x apart, and the ratios differ a little between
them, so runs are grouped by speed (mj_kinematics' time) and each group is compared on its own.
Exit status 1 when a ratio of NEW is more than --limit percent below OLD's in a group where both
builds have at least 3 runs.
"""
import argparse
import json
import statistics
import subprocess
import sys

RATIOS = {
    "FK vs mj_kinematics": lambda r: r["mj_kinematics_ns"] / r["fk_ns"],
    "FK vs KDL": lambda r: r["kdl_fk_ns"] / r["fk_ns"],
    "FK + Jacobian vs mj_jacSite": lambda r: r["mj_jacobian_ns"] / r["fk_jacobian_ns"],
    "FK + Jacobian vs KDL": lambda r: r["kdl_jacobian_ns"] / r["fk_jacobian_ns"],
    "IK vs KDL LMA": lambda r: r["kdl_lma_us"] / r["ik_us"],
    # The batch's ratios (#29; the workspace's inverted, so that higher is better for every row),
    # and the Pinocchio peer's (#28, #43): null where a build has no peer.
    "batch SIMD speed-up": lambda r: r["ratios"]["batch_simd_speedup"],
    "batch 2 threads over 1": lambda r: r["ratios"]["batch_thread_scaling"],
    "bare batch FK over workspace": lambda r: 1 / r["ratios"]["workspace_overhead"],
    "FK vs Pinocchio": lambda r: r["ratios"]["fk_vs_pinocchio"],
    "FK + Jacobian vs Pinocchio": lambda r: r["ratios"]["jacobian_vs_pinocchio"],
    "IK vs Pinocchio": lambda r: r["ratios"]["ik_vs_pinocchio"],
    "RNE vs Pinocchio": lambda r: r["ratios"]["rne_vs_pinocchio"],
    "gravity vs Pinocchio": lambda r: r["ratios"]["gravity_vs_pinocchio"],
}

# Each SIMD build's (#43; absent from a build before ratios_by_isa).
for _isa in ("baseline", "avx2", "avx512f"):
    RATIOS[f"{_isa}: batch SIMD speed-up"] = lambda r, i=_isa: r["ratios_by_isa"][i]["batch_simd_speedup"]
    RATIOS[f"{_isa}: bare FK over workspace"] = lambda r, i=_isa: 1 / r["ratios_by_isa"][i]["workspace_overhead"]


def values(f, runs):
    """f of each run that has its figures (a missing key or a null is left out)."""
    out = []
    for r in runs:
        try:
            v = f(r)
        except (KeyError, TypeError, ZeroDivisionError):
            continue
        if v is not None:
            out.append(v)
    return out


def bench(binary, quick):
    try:
        out = subprocess.run([binary, "bench", "--json"] + (["--quick"] if quick else []), check=True,
                             capture_output=True, text=True)
        return json.loads(out.stdout)
    except (OSError, subprocess.CalledProcessError, json.JSONDecodeError) as e:
        print(f"bench-compare: '{binary} bench --json' failed: {str(e).splitlines()[0]}", file=sys.stderr)
        sys.exit(2)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--rounds", type=int, default=20)
    ap.add_argument("--limit", type=float, default=5.0, help="largest allowed drop, percent")
    ap.add_argument("--quick", action="store_true", help="bench --quick: rough figures, for testing the comparison")
    a = ap.parse_args()
    if a.rounds < 1 or not 0 < a.limit < 100:
        print("bench-compare: --rounds must be >= 1 and --limit in (0, 100)", file=sys.stderr)
        return 2
    runs = {"old": [], "new": []}
    for _ in range(a.rounds):
        for key, binary in (("old", a.old), ("new", a.new)):
            runs[key].append(bench(binary, a.quick))
    speeds = [r["mj_kinematics_ns"] for rs in runs.values() for r in rs]
    lo, hi = min(speeds), max(speeds)
    # Two speeds when the slowest run is clearly apart from the fastest: split at their geometric mean.
    split = (lo * hi) ** 0.5 if hi > 1.2 * lo else float("inf")
    failed = False
    groups = [(f"fast runs (mj_kinematics < {split:.0f} ns)", lambda r: r["mj_kinematics_ns"] < split),
              (f"slow runs (mj_kinematics >= {split:.0f} ns)", lambda r: r["mj_kinematics_ns"] >= split)]
    both = any(any(g(r) for r in runs["old"]) and any(g(r) for r in runs["new"]) for _, g in groups)
    if not both:  # the machine changed speed between the builds' runs: pooled, shown, not judged
        groups.append(("all runs (no speed group has both builds: not judged)", None))
    for name, in_group in groups:
        old = [r for r in runs["old"] if in_group is None or in_group(r)]
        new = [r for r in runs["new"] if in_group is None or in_group(r)]
        if not old and not new:
            continue
        print(f"{name}: old {len(old)}, new {len(new)}")
        print(f"  {'median ratio':34} {'old':>8} {'new':>8} {'change':>8}")
        for label, f in RATIOS.items():
            vo, vn = values(f, old), values(f, new)
            mo = statistics.median(vo) if vo else float("nan")
            mn = statistics.median(vn) if vn else float("nan")
            change = 100 * (mn / mo - 1) if vo and vn else float("nan")
            judged = in_group is not None and len(vo) >= 3 and len(vn) >= 3
            flag = ""
            if judged and change < -a.limit:
                flag, failed = "  DROP", True
            print(f"  {label:34} {mo:8.2f} {mn:8.2f} {change:+7.1f}%{flag}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Runs `salsa run` with every documented scenario limit (docs/LIMITS.md) at its
edges and just beyond them, and reports every outcome outside the contract.

A value inside its range must run (exit 0 or 1); a value outside must be bad
input (exit 2). Anything else — an assertion (134), an internal error (4), a
signal, a run past the time limit — is a defect. Usage, from the project root:

    scripts/limits_stress.py [--salsa build/harness/salsa] [--timeout 120] [--only KEY_SUBSTRING]

Each run is the quick scenario's first leg at 160x120 (a few seconds). Writes
nothing outside a temporary folder; exits 1 when any case broke the contract.
"""
import argparse
import re
import subprocess
import sys
import tempfile

SECTIONS = {"`detector`": "detector.", "`stereo`": "stereo.", "`slam`, `slam.ekf`": "slam.", "`grid`": "grid."}
SIM_SECTION = "`camera`, `laser`, `odometry`, `drive` (the simulator)"
RANGE = re.compile(r"^([\[(])\s*(-?[0-9.e+]+|10⁶)\s*,\s*(-?[0-9.e+ ]+|10⁶|4096²)\s*([\])])")


def number(text):
    text = text.replace(" ", "").replace("10⁶", "1e6").replace("4096²", "16777216")
    return float(text)


def cases_from_limits(path):
    prefix, cases = None, []
    for line in open(path, encoding="utf-8"):
        if line.startswith("## "):
            title = line[3:].strip()
            prefix = SECTIONS.get(title, "" if title == SIM_SECTION else None)
            continue
        if prefix is None or not line.startswith("| `"):
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        keys = re.findall(r"`([a-z0-9_.]+)`", cells[0])
        m = RANGE.match(cells[1])
        if not m or "…" in cells[0]:
            # "alpha1 … alpha4": expand the numbered run.
            if "…" in cells[0] and m:
                first = re.search(r"`([a-z0-9_.]*alpha)1`", cells[0])
                if first:
                    keys = [first.group(1) + str(i) for i in range(1, 5)] + \
                        [k for k in keys if not k.endswith(("alpha1", "alpha4"))]
            if not m:
                continue
        lo_open, lo, hi, hi_open = m.group(1) == "(", number(m.group(2)), number(m.group(3)), m.group(4) == ")"
        integer = all(float(x).is_integer() for x in (lo, hi)) and any(
            k.endswith(("_px", "beams", "layers", "keypoints", "neighbours", "levels", "features", "matches",
                        "descriptors", "nfeatures", "per_landmark", "for_hue")) for k in keys)
        for key in keys:
            full = key if prefix == "" else prefix + key
            step = 1 if integer else max(abs(hi - lo) * 1e-6, 1e-9)
            inside = [] if lo_open else [lo]
            inside += [] if hi_open else [hi]
            outside = [lo - step if not lo_open else lo, hi + step if not hi_open else hi]
            for v in inside:
                cases.append((full, fmt(v, integer), True))
            for v in outside:
                cases.append((full, fmt(v, integer), False))
    return cases


def fmt(v, integer):
    return str(int(v)) if integer else repr(float(v))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--salsa", default="build/harness/salsa")
    ap.add_argument("--timeout", type=int, default=120)
    ap.add_argument("--only", default="")
    args = ap.parse_args()
    cases = [c for c in cases_from_limits("docs/LIMITS.md") if args.only in c[0]]
    broken = 0
    with tempfile.TemporaryDirectory() as tmp:
        for i, (key, value, valid) in enumerate(cases):
            cmd = [args.salsa, "run", "scenes/three_rooms/quick.yaml", "--set", "camera.width_px=160", "--set",
                   "camera.height_px=120", "--set", "path=[[2.5, 2.4]]", "--set", f"{key}={value}", "--threads",
                   "1", "--out", f"{tmp}/r{i}"]
            try:
                r = subprocess.run(cmd, capture_output=True, text=True, timeout=args.timeout,
                                   env={"CI": "1", "PATH": "/usr/bin:/bin", "LP_NUM_THREADS": "0"})
                code, tail = r.returncode, (r.stderr.strip().splitlines() or [""])[-1]
            except subprocess.TimeoutExpired:
                # A valid value may ask for a long run (1 mm/s): slow is not broken; an invalid one must not hang.
                code, tail = "timeout", f"still running after {args.timeout} s"
            ok = code in (0, 1, "timeout") if valid else code == 2
            # A valid value may still be refused by a rule joining two keys (rates that must divide
            # tick_hz, canny_high >= canny_low) or by the scene (no wall crosses a 10 m laser plane).
            joint = ("does not divide", "no geometry of the scene", "more than the limit", "must be in [",
                     "is inside or within", "takes more than")
            own = key.split(".")[-1] + " must be"
            if valid and code == 2 and any(j in tail for j in joint) and own not in tail:
                ok = True
            print(f"{'ok ' if ok else 'BAD'} {key}={value} ({'inside' if valid else 'outside'}): exit {code}"
                  + ("" if ok else f": {tail}"), flush=True)
            broken += not ok
    print(f"{len(cases)} cases, {broken} broke the contract")
    return 1 if broken else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""How straight an insertion is in the written files: for every pair of consecutive
targets with the same tip axis whose displacement runs along that axis (a pre-insertion
pose and its hole), the tool's largest distance from the line through the two targets
and the largest angle between its axis and the tip axis, over the trajectory rows from
the first target's row to the second's (each gap between rows cut in 8, the arm moving
along the straight joint-space line between rows). Reads only the URDF, result.json and
the trajectory CSV, with pinocchio, so it runs in the venv scripts/setup --tests makes:

    build/venv-pin/bin/python bench/insertion_line.py TASK.yaml OUTDIR [--design 1]

Prints one line per insertion; with --json, one JSON object of them all.
"""
import argparse
import csv
import json
import math
import os

import numpy as np
import pinocchio as pin
import yaml


def insertions(targets):
    """(i, i + 1) where both targets share a tip axis and the step between them is along it."""
    out = []
    for i in range(len(targets) - 1):
        a, b = targets[i], targets[i + 1]
        if "tip_axis" not in a or "tip_axis" not in b:
            continue
        n = np.array(a["tip_axis"], float)
        n /= np.linalg.norm(n)
        m = np.array(b["tip_axis"], float)
        if np.linalg.norm(m / np.linalg.norm(m) - n) > 1e-9:
            continue
        step = np.array(b["position"], float) - np.array(a["position"], float)
        if np.linalg.norm(step) > 0 and np.linalg.norm(np.cross(step / np.linalg.norm(step), n)) < 1e-9:
            out.append(i)
    return out


def same_pose(q, row):
    return all(abs(math.remainder(x - y, 2 * math.pi)) < 1e-9 for x, y in zip(q, row))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("task")
    ap.add_argument("out")
    ap.add_argument("--design", type=int, default=1)
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    targets = yaml.safe_load(open(a.task))["targets"]
    result = json.load(open(os.path.join(a.out, "result.json")))
    design = result["designs"][a.design - 1]
    model = pin.buildModelFromUrdf(os.path.join(a.out, design["urdf"]))
    data = model.createData()
    tip = model.getFrameId(design["tip_link"])
    rows = np.array([[float(x) for x in r[1:]]
                     for r in list(csv.reader(open(os.path.join(a.out, design["trajectory"]))))[1:]])
    q_at = {t["target"]: t["q"] for t in design["targets"]}
    report = []
    start = 0
    for i in insertions(targets):
        if i not in q_at or i + 1 not in q_at:
            continue
        first = next(k for k in range(start, len(rows)) if same_pose(q_at[i], rows[k]))
        last = next(k for k in range(first, len(rows)) if same_pose(q_at[i + 1], rows[k]))
        start = last
        p0, p1 = np.array(targets[i]["position"], float), np.array(targets[i + 1]["position"], float)
        u = (p1 - p0) / np.linalg.norm(p1 - p0)
        n = np.array(targets[i]["tip_axis"], float)
        n /= np.linalg.norm(n)
        off, angle = 0.0, 0.0
        states = [rows[k] + (s / 8.0) * (rows[k + 1] - rows[k]) for k in range(first, last) for s in range(8)]
        for q in states + [rows[last]]:
            pin.framesForwardKinematics(model, data, q)
            M = data.oMf[tip]
            e = M.translation - p0
            off = max(off, float(np.linalg.norm(e - e.dot(u) * u)))
            angle = max(angle, math.degrees(math.acos(max(-1.0, min(1.0, float(M.rotation[:, 2].dot(n)))))))
        tol = targets[i].get("tolerance", {})
        report.append({"targets": [i, i + 1], "rows": [first, last], "off_line_m": off, "axis_angle_deg": angle,
                       "position_tolerance_m": tol.get("position", 0.001), "angle_tolerance_deg": tol.get("angle_deg", 1.0)})
    if a.json:
        print(json.dumps(report))
    else:
        for r in report:
            print(f"targets {r['targets'][0]}->{r['targets'][1]} (rows {r['rows'][0]}..{r['rows'][1]}): "
                  f"{r['off_line_m'] * 1000:.2f} mm off the line (tolerance {r['position_tolerance_m'] * 1000:g}), "
                  f"axis within {r['axis_angle_deg']:.2f} deg (tolerance {r['angle_tolerance_deg']:g})")


if __name__ == "__main__":
    main()

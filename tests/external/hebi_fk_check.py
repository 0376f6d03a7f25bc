#!/usr/bin/env python3
"""HEBI's own library (hebi-py) as the independent client of design_K.hrdf.

For every design of each result folder that has an HRDF file, hebi-py loads it and
computes the end effector's frame at each target configuration q of result.json. It
must agree with modsynth: the tool position within 0.1 mm of result.json's
tool_position, the tip axis within 0.05 degrees of its tool_axis, and both within the
task's tolerance of the target (position, tip axis or full orientation). The HRDF's
masses (hebi-py's) add up to the parts list's and the task's payload.

usage: hebi_fk_check.py TASK.yaml OUTDIR [TASK.yaml OUTDIR ...]
Prints one line per design; exit 0 when every design agrees, 1 otherwise.
"""
import json
import math
import os
import sys

import contextlib
import io

import numpy as np
import yaml

with contextlib.redirect_stdout(io.StringIO()):  # hebi-py prints notes about optional packages
    import hebi

POSITION_TOL = 1e-4  # m, against modsynth's own tool position
AXIS_TOL_DEG = 0.05  # against modsynth's own tool axis


def rpy_deg_to_matrix(rpy):
    r, p, y = (math.radians(v) for v in rpy)
    rx = np.array([[1, 0, 0], [0, math.cos(r), -math.sin(r)], [0, math.sin(r), math.cos(r)]])
    ry = np.array([[math.cos(p), 0, math.sin(p)], [0, 1, 0], [-math.sin(p), 0, math.cos(p)]])
    rz = np.array([[math.cos(y), -math.sin(y), 0], [math.sin(y), math.cos(y), 0], [0, 0, 1]])
    return rz @ ry @ rx  # fixed axes x, then y, then z


def angle_deg(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    c = float(a @ b) / (np.linalg.norm(a) * np.linalg.norm(b))
    return math.degrees(math.acos(max(-1.0, min(1.0, c))))


def check_folder(task_path, outdir):
    task = yaml.safe_load(open(task_path))
    result = json.load(open(os.path.join(outdir, "result.json")))
    lines, ok = [], True
    designs = [d for d in result.get("designs", []) if d.get("hrdf")]
    if not designs:
        return [f"{outdir}: no design has an HRDF file"], False
    for d in designs:
        model = hebi.robot_model.import_from_hrdf(os.path.join(outdir, d["hrdf"]))
        if model is None:
            lines.append(f"{outdir} design {d['id']}: hebi-py could not load {d['hrdf']}")
            ok = False
            continue
        if model.dof_count != d["dof"]:
            lines.append(f"{outdir} design {d['id']}: hebi-py sees {model.dof_count} joints, result.json {d['dof']}")
            ok = False
            continue
        worst_own, worst_axis, worst_task, problems = 0.0, 0.0, 0.0, []
        mass, expected = float(np.sum(model.masses)), d["parts"]["mass_kg"] + float(task.get("payload", 0.0))
        if abs(mass - expected) > 1e-5 * max(1.0, expected):
            problems.append(f"hebi-py's mass {mass:.6f} kg, the parts and payload {expected:.6f} kg")
        for t in d["targets"]:
            frame = np.asarray(model.get_end_effector(np.asarray(t["q"], float)))
            p, z = frame[:3, 3], frame[:3, 2]
            own = float(np.linalg.norm(p - np.asarray(t["tool_position"], float)))
            axis = angle_deg(z, t["tool_axis"])
            target = task["targets"][t["target"]]
            tol = target.get("tolerance", {}) or {}
            to_target = float(np.linalg.norm(p - np.asarray(target["position"], float)))
            worst_own, worst_axis, worst_task = max(worst_own, own), max(worst_axis, axis), max(worst_task, to_target)
            if own > POSITION_TOL:
                problems.append(f"target {t['target']}: {own * 1e3:.3f} mm from modsynth's tool position")
            if axis > AXIS_TOL_DEG:
                problems.append(f"target {t['target']}: tip axis {axis:.4f} deg from modsynth's")
            if to_target > tol.get("position", 0.001) * 1.0001:
                problems.append(f"target {t['target']}: {to_target * 1e3:.3f} mm from the task's target")
            angle_tol = tol.get("angle_deg", 1.0) * 1.0001
            if "tip_axis" in target and angle_deg(z, target["tip_axis"]) > angle_tol:
                problems.append(f"target {t['target']}: tip axis {angle_deg(z, target['tip_axis']):.3f} deg off the task's")
            if "rpy_deg" in target:
                R = rpy_deg_to_matrix(target["rpy_deg"]).T @ frame[:3, :3]
                off = math.degrees(math.acos(max(-1.0, min(1.0, 0.5 * (np.trace(R) - 1.0)))))
                if off > angle_tol:
                    problems.append(f"target {t['target']}: orientation {off:.3f} deg off the task's")
        status = "ok" if not problems else "FAIL " + "; ".join(problems)
        lines.append(f"{outdir} design {d['id']} ({len(d['targets'])} targets): hebi-py vs modsynth "
                     f"{worst_own * 1e3:.4f} mm, {worst_axis:.5f} deg; vs task {worst_task * 1e3:.4f} mm: {status}")
        ok = ok and not problems
    return lines, ok


def main(argv):
    if len(argv) < 3 or len(argv) % 2 == 0:
        print(__doc__.strip().splitlines()[-3], file=sys.stderr)
        return 2
    all_ok = True
    for i in range(1, len(argv), 2):
        lines, ok = check_folder(argv[i], argv[i + 1])
        print("\n".join(lines))
        all_ok = all_ok and ok
    return 0 if all_ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))

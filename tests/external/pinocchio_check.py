#!/usr/bin/env python3
"""pinocchio as the independent reader of design_K.urdf (what RViz and ROS tools see).

For every design of each result folder: pinocchio builds the model, its visual and its
collision geometry from the URDF; every module of the design (module_K in the visual
names) has visual solids, the visual objects are as many as the URDF's <visual>
elements; pinocchio's forward kinematics at each target's q puts the tip link within
0.1 mm of result.json's tool_position; the velocities of design_K_motion.csv stay within
the URDF's joint velocity limits and the positions within its joint limits; bodies with
mass have positive definite inertias, and the masses add up to the parts list's and the
task's payload (from the task file tasks.txt beside the folders names), which the URDF's
`payload` link carries. Each load result.json lists for an actuator (the module whose
housing is the last solid before a joint) is pinocchio's subtree mass of that joint,
within the limit. pinocchio's inverse dynamics (rnea) at every row of
design_K_motion.csv (positions, velocities, and the row's acceleration, which holds to
the next row, and the one that arrives at it from the row before) stays within the
URDF's effort limits; its worst ratio is within 1e-4 of result.json's
motion.max_torque_ratio or at most 1 % below it (that one also samples between rows);
and the integral of tau^T tau dt over the rows with their own accelerations (trapezoid)
is result.json's motion.effort.

usage: pinocchio_check.py OUTDIR [OUTDIR ...]
Prints one line per design; exit 0 when every design passes, 1 otherwise.
"""
import csv
import json
import os
import re
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin

POSITION_TOL = 1e-4  # m
LIMIT_SLACK = 1e-9


def check(outdir, design, payload):
    problems = []
    urdf = os.path.join(outdir, design["urdf"])
    text = open(urdf).read()
    model = pin.buildModelFromUrdf(urdf)
    visual = pin.buildGeomFromUrdf(model, urdf, pin.GeometryType.VISUAL)
    collision = pin.buildGeomFromUrdf(model, urdf, pin.GeometryType.COLLISION)
    n_visual = len(re.findall(r"<visual[\s>]", text))
    if visual.ngeoms != n_visual:
        problems.append(f"pinocchio has {visual.ngeoms} visual objects, the URDF {n_visual} <visual> elements")
    if collision.ngeoms == 0:
        problems.append("no collision geometry")
    # pinocchio names its objects <link>_<i>; which module each solid belongs to comes from
    # the URDF's visual names, and pinocchio must hold as many solids on each link.
    per_link = {}
    for link in ET.fromstring(text).iter("link"):
        names = [v.get("name", "") for v in link.findall("visual")]
        per_link[link.get("name")] = names
    drawn = {int(m.group(1)) for names in per_link.values() for n in names for m in [re.match(r"module_(\d+)_", n)] if m}
    modules = len(design["modules"])
    if drawn != set(range(1, modules + 1)):
        problems.append(f"visuals for modules {sorted(drawn)}, the design has {modules}")
    for link, names in per_link.items():
        held = sum(1 for g in visual.geometryObjects if g.parentFrame == model.getFrameId(link))
        if held != len(names):
            problems.append(f"link {link}: pinocchio holds {held} visual objects, the URDF {len(names)}")
    for inertia, name in zip(model.inertias[1:], model.names[1:]):
        if inertia.mass > 0 and np.linalg.eigvalsh(inertia.inertia).min() <= 0:
            problems.append(f"body of joint {name}: inertia not positive definite")
    mass = sum(i.mass for i in model.inertias)
    if abs(mass - design["parts"]["mass_kg"] - payload) > 1e-5 * max(1.0, mass):
        problems.append(f"pinocchio's mass {mass:.6f} kg, the parts list's {design['parts']['mass_kg']:.6f} kg "
                        f"and the payload {payload} kg")
    payload_links = [l for l in ET.fromstring(text).iter("link") if l.get("name") == "payload"]
    if (payload > 0) != bool(payload_links):
        problems.append(f"payload {payload} kg, {len(payload_links)} payload links")

    data = model.createData()
    pin.computeSubtreeMasses(model, data)
    parent_link = {j.get("name"): j.find("parent").get("link") for j in ET.fromstring(text).iter("joint")}
    for load in design.get("loads", []):
        for j in design["joint_names"]:
            before = [int(m.group(1)) for n in per_link[parent_link[j]] for m in [re.match(r"module_(\d+)_", n)] if m]
            if before and max(before) == load["module"]:  # the actuator of joint j
                carried = data.mass[model.getJointId(j)]
                if abs(carried - load["carried_kg"]) > 1e-5:
                    problems.append(f"module {load['module']}: pinocchio's load {carried:.6f} kg, "
                                    f"result.json's {load['carried_kg']:.6f} kg")
        if load["carried_kg"] > load["max_kg"]:
            problems.append(f"module {load['module']} carries {load['carried_kg']} kg, over its {load['max_kg']} kg")

    tip = model.getFrameId(design["tip_link"])
    # pinocchio orders q by its joint tree; result.json by joint_names.
    index = [model.joints[model.getJointId(j)].idx_q for j in design["joint_names"]]
    for t in design["targets"]:
        q = np.zeros(model.nq)
        q[index] = t["q"]
        pin.framesForwardKinematics(model, data, q)
        err = np.linalg.norm(data.oMf[tip].translation - np.array(t["tool_position"]))
        if err > POSITION_TOL:
            problems.append(f"target {t['target']}: tip {err * 1000:.3f} mm from tool_position")

    motion = design.get("motion", {}).get("file")
    if not motion:
        problems.append("no motion file")
    else:
        with open(os.path.join(outdir, motion)) as f:
            rows = list(csv.DictReader(f))
        for j in design["joint_names"]:
            jid = model.getJointId(j)
            vmax = model.velocityLimit[model.joints[jid].idx_v]
            lo = model.lowerPositionLimit[model.joints[jid].idx_q]
            hi = model.upperPositionLimit[model.joints[jid].idx_q]
            v = max(abs(float(r[j + "_vel"])) for r in rows)
            if v > vmax + LIMIT_SLACK:
                problems.append(f"{j}: speed {v:.4f} rad/s over the URDF's {vmax:.4f}")
            q = [float(r[j]) for r in rows]
            if min(q) < lo - LIMIT_SLACK or max(q) > hi + LIMIT_SLACK:
                problems.append(f"{j}: angles [{min(q):.4f}, {max(q):.4f}] outside the URDF's [{lo:.4f}, {hi:.4f}]")
        problems += check_dynamics(model, data, design, rows, index)
    return problems


def check_dynamics(model, data, design, rows, index):
    """pinocchio's rnea along the motion rows against the URDF's efforts and result.json."""
    problems = []
    names = design["joint_names"]
    effort = np.array([model.effortLimit[model.joints[model.getJointId(j)].idx_v] for j in names])
    vindex = [model.joints[model.getJointId(j)].idx_v for j in names]
    worst, effort_sum, previous, t_prev, a_prev = 0.0, 0.0, None, None, None
    limited = effort > 0
    for r in rows:
        q, v, a = np.zeros(model.nq), np.zeros(model.nv), np.zeros(model.nv)
        q[index] = [float(r[j]) for j in names]
        v[vindex] = [float(r[j + "_vel"]) for j in names]
        a[vindex] = [float(r[j + "_acc"]) for j in names]
        tau = pin.rnea(model, data, q, v, a)[vindex]
        arriving = pin.rnea(model, data, q, v, a_prev)[vindex] if a_prev is not None else tau
        a_prev = a.copy()
        if limited.any():
            worst = max(worst, float(np.max(np.abs(tau[limited]) / effort[limited])),
                        float(np.max(np.abs(arriving[limited]) / effort[limited])))
        now, t = float(tau @ tau), float(r["t"])
        if previous is not None:
            effort_sum += 0.5 * (previous + now) * (t - t_prev)
        previous, t_prev = now, t
    m = design["motion"]
    if worst > 1.0:
        problems.append(f"rnea: a joint needs {worst:.4f} of its effort limit at a row")
    if worst > m["max_torque_ratio"] + 1e-4 or worst < 0.99 * m["max_torque_ratio"] - 1e-5:
        problems.append(f"rnea's worst torque ratio {worst:.6f} over the rows, result.json's {m['max_torque_ratio']:.6f}")
    if abs(effort_sum - m["effort"]) > 1e-4 * max(1e-6, m["effort"]):
        problems.append(f"rnea's effort {effort_sum:.6g}, result.json's {m['effort']:.6g}")
    return problems


def task_payload(outdir):
    """kg: the payload of the task tasks.txt (beside the folder) names for it, 0 without one."""
    listing = os.path.join(os.path.dirname(os.path.abspath(outdir)), "tasks.txt")
    if os.path.exists(listing):
        for line in open(listing):
            task, folder = line.split()
            if os.path.abspath(folder) == os.path.abspath(outdir):
                m = re.search(r"^payload:\s*([0-9.eE+-]+)", open(task).read(), re.M)
                return float(m.group(1)) if m else 0.0
    return 0.0


def main(dirs):
    failed = checked = 0
    for outdir in dirs:
        result = json.load(open(os.path.join(outdir, "result.json")))
        payload = task_payload(outdir)
        for d in result["designs"]:
            problems = check(outdir, d, payload)
            checked += 1
            name = os.path.join(outdir, d["urdf"])
            if problems:
                failed += 1
                print(f"FAIL {name}: " + "; ".join(problems))
            else:
                print(f"ok   {name} ({len(d['targets'])} targets)")
    print(f"pinocchio_check: {checked} designs, {failed} failed")
    return 1 if failed or checked == 0 else 0


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1:]))

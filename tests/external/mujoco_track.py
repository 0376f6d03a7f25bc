#!/usr/bin/env python3
"""MuJoCo as the independent judge of whether a torque-limited arm really follows the motion.

For every design with masses of each result folder: MuJoCo loads design_K.urdf as it is
(contacts off: the planner and verify judge collisions), with one motor per joint whose
torque is clipped at the URDF's effort. A computed-torque tracker,
    tau = M(q) (qdd_ref + Kp (q_ref - q) + Kd (qd_ref - qd)) + bias(q, qd),
follows design_K_motion.csv (between rows the cubic through both rows' positions and
velocities, as docs/RESULT_FORMAT.md says). It passes when the motors are saturated
less than 1 % of the time and, at every target's row, MuJoCo's tool point (the URDF's
tip link) is within the task's position tolerance of the target.

usage: mujoco_track.py TASK.yaml OUTDIR [TASK.yaml OUTDIR ...]
Prints one line per design; exit 0 when every design passes, 1 otherwise.
"""
import csv
import json
import os
import sys

import mujoco
import numpy as np
import yaml

TIMESTEP = 5e-4  # s
KP, KD = 400.0, 40.0  # 1/s^2, 1/s: critically damped at 20 rad/s
SATURATED_MAX = 0.01  # of the steps


def reference(t_rows, q, qd, t):
    """Position, velocity and acceleration at t: the cubic Hermite between two rows."""
    k = int(np.clip(np.searchsorted(t_rows, t, side="right") - 1, 0, len(t_rows) - 2))
    h = t_rows[k + 1] - t_rows[k]
    x = np.clip((t - t_rows[k]) / h, 0.0, 1.0)
    p0, p1, v0, v1 = q[k], q[k + 1], qd[k] * h, qd[k + 1] * h
    D = p1 - p0
    c2, c3 = 3 * D - 2 * v0 - v1, -2 * D + v0 + v1
    return (p0 + x * (v0 + x * (c2 + x * c3)), (v0 + x * (2 * c2 + 3 * c3 * x)) / h, (2 * c2 + 6 * c3 * x) / h**2)


def track(task, outdir, design):
    urdf = os.path.join(outdir, design["urdf"])
    model = mujoco.MjModel.from_xml_path(urdf)
    model.opt.timestep = TIMESTEP
    model.opt.integrator = mujoco.mjtIntegrator.mjINT_RK4
    model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT
    model.opt.gravity[:] = task.get("gravity", [0.0, 0.0, -9.81])
    data = mujoco.MjData(model)
    names = design["joint_names"]
    qadr = [model.jnt_qposadr[model.joint(j).id] for j in names]
    vadr = [model.jnt_dofadr[model.joint(j).id] for j in names]
    # The URDF's effort limits, as MuJoCo read them (actuatorfrcrange), else from the file.
    import xml.etree.ElementTree as ET
    limits = {j.get("name"): float(j.find("limit").get("effort", 0)) for j in ET.parse(urdf).iter("joint")
              if j.find("limit") is not None}
    effort = np.array([limits.get(j, 0.0) for j in names])
    with open(os.path.join(outdir, design["motion"]["file"])) as f:
        rows = list(csv.DictReader(f))
    t_rows = np.array([float(r["t"]) for r in rows])
    Q = np.array([[float(r[j]) for j in names] for r in rows])
    QD = np.array([[float(r[j + "_vel"]) for j in names] for r in rows])
    data.qpos[qadr] = Q[0]
    data.qvel[vadr] = QD[0]
    mujoco.mj_forward(model, data)
    tip = model.body(design["tip_link"]).id if design["tip_link"] in [model.body(i).name for i in range(model.nbody)] else None
    # The tip link may be fused into its moving parent: its origin from the URDF chain.
    tip_site = None
    if tip is None:
        tip_site = tip_offset(urdf, design["tip_link"], model)
    # Each target's row: the rest row whose angles are the target's q.
    target_rows = []
    for t in design["targets"]:
        k = int(np.argmin(np.linalg.norm(Q - np.asarray(t["q"]), axis=1)))
        target_rows.append((t["target"], t_rows[k]))
    steps = int(np.ceil(t_rows[-1] / TIMESTEP)) + 1
    saturated, worst, errors = 0, 0.0, {}
    M = np.zeros((model.nv, model.nv))
    pending = sorted(target_rows, key=lambda x: x[1])
    for i in range(steps):
        t = i * TIMESTEP
        while pending and pending[0][1] <= t + 1e-12:
            target, _ = pending.pop(0)
            p = tool_point(model, data, tip, tip_site)
            errors[target] = float(np.linalg.norm(p - np.asarray(task["targets"][target]["position"], float)))
        qr, vr, ar = reference(t_rows, Q, QD, min(t, t_rows[-1]))
        e, ed = qr - data.qpos[qadr], vr - data.qvel[vadr]
        mujoco.mj_fullM(model, data, M)
        cmd = M[np.ix_(vadr, vadr)] @ (ar + KP * e + KD * ed) + data.qfrc_bias[vadr]
        limited = effort > 0
        if limited.any():
            ratio = np.abs(cmd[limited]) / effort[limited]
            worst = max(worst, float(ratio.max()))
            if (ratio > 1.0).any():
                saturated += 1
            cmd[limited] = np.clip(cmd[limited], -effort[limited], effort[limited])
        data.qfrc_applied[:] = 0
        data.qfrc_applied[vadr] = cmd
        mujoco.mj_step(model, data)
    for target, _ in pending:  # rows at the very end
        errors[target] = float(np.linalg.norm(tool_point(model, data, tip, tip_site)
                                              - np.asarray(task["targets"][target]["position"], float)))
    return saturated / steps, worst, errors


def tip_offset(urdf, tip_link, model):
    """(body id, offset) of a fused tip link: its fixed joints' translation from its moving ancestor."""
    import xml.etree.ElementTree as ET
    joints = {j.find("child").get("link"): j for j in ET.parse(urdf).iter("joint")}
    names = [model.body(i).name for i in range(model.nbody)]
    T = np.eye(4)
    link = tip_link
    while link not in names:
        j = joints[link]
        origin = j.find("origin")
        xyz = np.array([float(v) for v in (origin.get("xyz", "0 0 0") if origin is not None else "0 0 0").split()])
        rpy = [float(v) for v in (origin.get("rpy", "0 0 0") if origin is not None else "0 0 0").split()]
        step = np.eye(4)
        step[:3, :3] = rpy_matrix(rpy)
        step[:3, 3] = xyz
        T = step @ T
        link = j.find("parent").get("link")
    return model.body(link).id, T


def rpy_matrix(rpy):
    r, p, y = rpy
    rx = np.array([[1, 0, 0], [0, np.cos(r), -np.sin(r)], [0, np.sin(r), np.cos(r)]])
    ry = np.array([[np.cos(p), 0, np.sin(p)], [0, 1, 0], [-np.sin(p), 0, np.cos(p)]])
    rz = np.array([[np.cos(y), -np.sin(y), 0], [np.sin(y), np.cos(y), 0], [0, 0, 1]])
    return rz @ ry @ rx


def tool_point(model, data, tip, tip_site):
    if tip is not None:
        return data.xpos[tip].copy()
    body, T = tip_site
    return data.xpos[body] + data.xmat[body].reshape(3, 3) @ T[:3, 3]


def main(argv):
    if len(argv) < 3 or len(argv) % 2 == 0:
        print(__doc__.strip().splitlines()[-3], file=sys.stderr)
        return 2
    failed = checked = 0
    for i in range(1, len(argv), 2):
        task = yaml.safe_load(open(argv[i]))
        outdir = argv[i + 1]
        result = json.load(open(os.path.join(outdir, "result.json")))
        for d in result["designs"]:
            name = os.path.join(outdir, d["urdf"])
            if "<inertial>" not in open(os.path.join(outdir, d["urdf"])).read():
                print(f"skip {name}: no masses (nothing for a motor to move)")
                continue
            checked += 1
            saturated, worst, errors = track(task, outdir, d)
            problems = []
            if saturated >= SATURATED_MAX:
                problems.append(f"motors saturated {100 * saturated:.2f} % of the time")
            for target, err in sorted(errors.items()):
                tol = (task["targets"][target].get("tolerance") or {}).get("position", 0.001)
                if err > tol:
                    problems.append(f"target {target}: the tool {err * 1e3:.3f} mm away, tolerance {tol * 1e3:.3f} mm")
            worst_err = max(errors.values()) if errors else 0.0
            summary = (f"saturated {100 * saturated:.3f} % of the time, peak command {worst:.3f} of the effort, "
                       f"worst target {worst_err * 1e3:.4f} mm")
            if problems:
                failed += 1
                print(f"FAIL {name}: " + "; ".join(problems) + f" ({summary})")
            else:
                print(f"ok   {name}: {summary}")
    print(f"mujoco_track: {checked} designs, {failed} failed")
    return 1 if failed or checked == 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

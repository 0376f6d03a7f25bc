#!/usr/bin/env python3
"""The motions' dynamics (bench/DYNAMICS.md), judged by pinocchio and toppra.

For the shipped examples with masses and a sweep of generated HEBI and dh tasks, solved
with `modsynth synth` and re-checked with `modsynth verify`, on design 1's motion:
- the worst |inverse-dynamics torque| / continuous torque (pinocchio's rnea on the rows
  of design_1_motion.csv, with each row's acceleration and the one arriving from the row
  before), and the same for the minimum-jerk timing modsynth used
  before (every straight piece as short as the speed and acceleration limits allow,
  re-timed here from the motion's rest rows, rows 0.02 s apart);
- the duration against toppra's time-optimal duration on the same path (each straight
  piece from rest to rest) and the URDF's speed, the catalog's acceleration and the
  continuous torque limits;
- the effort (integral of tau^T tau dt) from static torques and from dynamic ones;
- what the timing costs: result.json's motion.timing_time_s against its time_s.
The generated 4-joint HEBI tasks also run with a 1 kg payload.

usage: dynamics_bench.py [--build build] [--work bench/work/dynamics] [--tasks N] [--markdown]
Run it with the Python of build/venv-pin (scripts/setup --tests installs pinocchio and
toppra there).
"""
import argparse
import csv
import glob
import json
import os
import subprocess
import sys

import numpy as np
import pinocchio as pin
import toppra as ta
import toppra.algorithm as algo
import toppra.constraint as constraint
import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchlib  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SHIPPED = ["hebi-wearable", "hebi-square-4", "hebi-ranked-designs", "hebi-weak-base", "hebi-load-limits",
           "whitman-fig9-eliminate", "romiti-peg-in-hole", "hebi-alphabet-grid", "campos-dh-3pt", "dh-joint-limits"]
PEAK_RATE, PEAK_CURVATURE, MARGIN = 1.875, 10.0 / np.sqrt(3.0), 0.999
DEFAULT_SPEED, DEFAULT_ACCELERATION = 1.0, 2.0


def catalog_limits(task):
    """The acceleration limit of each actuator module, by name, from the task's catalog."""
    name = task.get("catalog", "dh")
    path = name if os.path.isfile(str(name)) else os.path.join(ROOT, "data", "catalogs", f"{name}.yaml")
    cat = yaml.safe_load(open(path))
    return {m["name"]: m.get("max_acceleration", DEFAULT_ACCELERATION) for m in cat["modules"]
            if m.get("type") in ("actuator", "dh-module")}


class Arm:
    """pinocchio's model of design_1.urdf and its limits in result.json's joint order."""

    def __init__(self, outdir, design, accel_of):
        self.model = pin.buildModelFromUrdf(os.path.join(outdir, design["urdf"]))
        self.data = self.model.createData()
        names = design["joint_names"]
        self.qi = [self.model.joints[self.model.getJointId(j)].idx_q for j in names]
        self.vi = [self.model.joints[self.model.getJointId(j)].idx_v for j in names]
        self.speed = np.array([self.model.velocityLimit[v] for v in self.vi])
        self.effort = np.array([self.model.effortLimit[v] for v in self.vi])
        actuators = [m for m in design["modules"] if m in accel_of]
        self.accel = np.array([accel_of[m] for m in actuators])
        self.has_mass = sum(i.mass for i in self.model.inertias) > 0

    def tau(self, q, v, a):
        Q, V, A = np.zeros(self.model.nq), np.zeros(self.model.nv), np.zeros(self.model.nv)
        Q[self.qi], V[self.vi], A[self.vi] = q, v, a
        return pin.rnea(self.model, self.data, Q, V, A)[self.vi]

    def worst_ratio(self, rows):
        """At every row with its own acceleration and with the one arriving from the row before."""
        if not self.has_mass or not (self.effort > 0).any():
            return 0.0
        lim = self.effort > 0
        worst = 0.0
        for k, (_, q, v, a) in enumerate(rows):
            for acc in (a, rows[k - 1][3]) if k > 0 else (a,):
                worst = max(worst, float(np.max(np.abs(self.tau(q, v, acc)[lim]) / self.effort[lim])))
        return worst

    def effort_integral(self, rows, static):
        total, prev, t_prev = 0.0, None, None
        for t, q, v, a in rows:
            tau = self.tau(q, 0 * v, 0 * a) if static else self.tau(q, v, a)
            now = float(tau @ tau)
            if prev is not None:
                total += 0.5 * (prev + now) * (t - t_prev)
            prev, t_prev = now, t
        return total


def read_rows(path, names):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return [(float(r["t"]), np.array([float(r[j]) for j in names]), np.array([float(r[j + "_vel"]) for j in names]),
             np.array([float(r[j + "_acc"]) for j in names])) for r in rows]


def vertices(rows):
    """The path's vertices: the rows at rest (modsynth stops at every vertex)."""
    out = [rows[0][1]]
    for _, q, v, _ in rows[1:]:
        if np.all(v == 0) and np.linalg.norm(q - out[-1]) > 0:
            out.append(q)
    return out


def minimum_jerk(verts, speed, accel, dt=0.02):
    """The earlier timing law: each piece's minimum-jerk profile, as short as the limits allow."""
    def s(x): return x**3 * (10 - 15 * x + 6 * x * x)
    def ds(x): return 30 * x * x * (1 - 2 * x + x * x)
    def dds(x): return x * (60 - 180 * x + 120 * x * x)
    rows, t0 = [(0.0, verts[0], 0 * verts[0], 0 * verts[0])], 0.0
    for a, b in zip(verts, verts[1:]):
        L = np.abs(b - a)
        T = max(np.max(PEAK_RATE * L / (MARGIN * speed)), np.max(np.sqrt(PEAK_CURVATURE * L / (MARGIN * accel))))
        n = max(1, int(np.ceil(T / dt)))
        for i in range(1, n + 1):
            x = i / n
            rows.append((t0 + x * T, a + s(x) * (b - a), ds(x) / T * (b - a), dds(x) / T**2 * (b - a)))
        t0 += T
    return rows


def toppra_duration(arm, verts):
    """toppra's time-optimal duration through the pieces, each from rest to rest."""
    total = 0.0
    for a, b in zip(verts, verts[1:]):
        path = ta.SplineInterpolator([0.0, 1.0], np.vstack([a, b]))
        cons = [constraint.JointVelocityConstraint(np.vstack([-arm.speed, arm.speed]).T),
                constraint.JointAccelerationConstraint(np.vstack([-arm.accel, arm.accel]).T)]
        if arm.has_mass and (arm.effort > 0).any():
            lim = np.where(arm.effort > 0, arm.effort, 1e9)
            cons.append(constraint.JointTorqueConstraint(lambda q, v, w: arm.tau(q, v, w), np.vstack([-lim, lim]).T,
                                                         np.zeros(len(lim))))
        grid = np.linspace(0.0, 1.0, max(50, int(np.ceil(np.max(np.abs(b - a)) / 0.01))) + 1)
        traj = algo.TOPPRA(cons, path, gridpoints=grid, parametrizer="ParametrizeConstAccel").compute_trajectory(0, 0)
        if traj is None:
            return None
        total += traj.duration
    return total


def solve(bin_, task, out):
    result, verified = benchlib.synth_and_verify(bin_, task, out)
    return result, verified


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--work", default=os.path.join(HERE, "work", "dynamics"))
    ap.add_argument("--tasks", type=int, default=10, help="generated tasks per kind")
    args = ap.parse_args()
    bin_ = benchlib.modsynth_binary(args.build)
    os.makedirs(args.work, exist_ok=True)
    tasks = [os.path.join(ROOT, "data", "tasks", f"{n}.yaml") for n in SHIPPED]
    for kind, flags in [("hebi3", ["--catalog", "hebi-x", "--dof", "3", "--points", "3"]),
                        ("hebi4", ["--catalog", "hebi-x", "--dof", "4", "--points", "3"]),
                        ("dh3", ["--catalog", "dh", "--dof", "3", "--points", "3"])]:
        gen = os.path.join(args.work, "gen-" + kind)
        subprocess.run([bin_, "gen-tasks", *flags, "--count", str(args.tasks), "--seed", "1", "-o", gen],
                       check=True, stdout=subprocess.DEVNULL)
        tasks += sorted(glob.glob(os.path.join(gen, "*.yaml")))
    # The 4-joint HEBI tasks again with a 1 kg payload: where inertia binds more often.
    heavy = os.path.join(args.work, "gen-hebi4-payload")
    os.makedirs(heavy, exist_ok=True)
    for path in sorted(glob.glob(os.path.join(args.work, "gen-hebi4", "*.yaml"))):
        text = open(path).read().replace("name: gen-", "name: heavy-", 1)
        text = "\n".join(l for l in text.splitlines() if not l.startswith("payload:")) + "\npayload: 1.0\n"
        heavy_path = os.path.join(heavy, "heavy-" + os.path.basename(path)[len("gen-"):])
        open(heavy_path, "w").write(text)
        tasks.append(heavy_path)
    print(f"machine: {benchlib.cpu_model()}, {os.cpu_count()} cores")
    print("| task | status | verify | joints | worst torque ratio: min-jerk, ours | duration (s): min-jerk, ours, "
          "toppra | ours / toppra | min-jerk / toppra | effort static, dynamic | timing / synth time |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    ratios, old_ratios, worst_ours, costs, toppra_failed = [], [], 0.0, [], []
    for task_path in tasks:
        name = os.path.splitext(os.path.basename(task_path))[0]
        out = os.path.join(args.work, name)
        result, verified = solve(bin_, task_path, out)
        if result is None or not result["designs"]:
            print(f"| {name} | {result['status'] if result else 'none'} | - | - | - | - | - | - | - | - |")
            continue
        task = yaml.safe_load(open(task_path))
        d = result["designs"][0]
        arm = Arm(out, d, catalog_limits(task))
        rows = read_rows(os.path.join(out, d["motion"]["file"]), d["joint_names"])
        verts = vertices(rows)
        old = minimum_jerk(verts, arm.speed, arm.accel)
        ours_r, old_r = arm.worst_ratio(rows), arm.worst_ratio(old)
        if result["status"] == "solved":  # a partial design's motion is reported unverified
            worst_ours = max(worst_ours, ours_r)
        best = toppra_duration(arm, verts) if len(verts) > 1 else 0.0
        dur, old_dur = d["motion"]["duration_s"], old[-1][0]
        if best is None:  # toppra found no parameterization
            toppra_failed.append(name)
        r_ours = dur / best if best else float("nan")
        r_old = old_dur / best if best else float("nan")
        if best and result["status"] == "solved":
            ratios.append(r_ours)
            old_ratios.append(r_old)
        cost = d["motion"].get("timing_time_s", 0.0) / max(result["time_s"], 1e-9)
        costs.append(cost)
        e_static = arm.effort_integral(rows, True) if arm.has_mass else 0.0
        print(f"| {name} | {result['status']} | {verified} | {d['dof']} | {old_r:.3f}, {ours_r:.3f} | "
              f"{old_dur:.3f}, {dur:.3f}, {best if best is not None else float('nan'):.3f} | {r_ours:.3f} | {r_old:.3f} | "
              f"{e_static:.3g}, {d['motion']['effort']:.3g} | {100 * cost:.1f} % |")
    print()
    print(f"worst torque ratio of the solved tasks' motions (pinocchio, at the rows): {worst_ours:.4f}")
    if ratios:
        print(f"duration / toppra's: ours median {np.median(ratios):.3f}, max {max(ratios):.3f}; "
              f"min-jerk median {np.median(old_ratios):.3f}, range {min(old_ratios):.3f}-{max(old_ratios):.3f}")
    if toppra_failed:
        print(f"toppra found no parameterization for: {', '.join(toppra_failed)}")
    print(f"timing / synth time: median {100 * np.median(costs):.1f} %, max {100 * max(costs):.1f} %")


if __name__ == "__main__":
    main()

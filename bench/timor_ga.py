#!/usr/bin/env python3
"""Timor's own search on a CoBRA task: its genetic algorithm over a module set
(timor.configuration_search.GA), inverse kinematics per goal (Timor's robot.ik), a
joint-space quintic through the goals' configurations sampled at the task's time step,
and Timor's own verdict (Solution.valid) on it. Stops at the first valid design and
prints one JSON line: seconds to it, its joints, modules and cost, or why none.
Runs with Timor's venv (scripts/setup --tests makes build/venv-timor):
  build/venv-timor/bin/python bench/timor_ga.py TASK.json --module-set IMPROV [--seed 1] [--timeout 300]"""
import argparse
import contextlib
import io
import json
import logging
import sys
import time

import numpy as np


class Found(Exception):
    pass


def quintic(q0, q1, robot, dt):
    """Rest to rest from q0 to q1 within the robot's speed and acceleration limits (x 1.5)."""
    d = np.abs(q1 - q0)
    v = np.asarray(robot.joint_velocity_limits, float)
    a = np.asarray(robot.joint_acceleration_limits, float)
    T = max(1e-9, float(np.max(1.875 * d / v)), float(np.max(np.sqrt(5.7735 * d / np.where(np.isfinite(a), a, 1e9)))))
    T = np.ceil(1.5 * T / dt) * dt
    s = np.arange(0, int(round(T / dt)) + 1) * dt / T
    b = 10 * s**3 - 15 * s**4 + 6 * s**5
    db = (30 * s**2 - 60 * s**3 + 30 * s**4) / T
    ddb = (60 * s - 180 * s**2 + 120 * s**3) / T**2
    D = (q1 - q0)[None, :]
    return q0[None, :] + b[:, None] * D, db[:, None] * D, ddb[:, None] * D


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("task")
    ap.add_argument("--module-set", default="IMPROV")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--timeout", type=float, default=300.0)
    a = ap.parse_args()
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
        import timor  # noqa: F401  (its logging set up quietly)
        from timor import ModulesDB
        from timor.configuration_search.GA import GA
        from timor.task import Constraints, CostFunctions, Goals
        from timor.task.Solution import SolutionHeader, SolutionTrajectory
        from timor.task.Task import Task
        from timor.utilities.trajectory import Trajectory
    logging.getLogger().setLevel(logging.ERROR)
    task = Task.from_json_file(a.task)
    dt = task.header.timeStepSize
    bp = [c for c in task.constraints if isinstance(c, Constraints.BasePlacement)]
    base = np.asarray(bp[0].base_pose.nominal.in_world_coordinates().homogeneous) if bp else np.eye(4)
    goals = [g for g in task.goals if isinstance(g, Goals.At)]
    if len(goals) != len(task.goals):
        print(json.dumps({"task": task.id, "error": "only at and reach goals"}))
        return 2
    rng = np.random.default_rng(a.seed)
    np.random.seed(a.seed)
    db = ModulesDB.from_name(a.module_set)
    t0 = time.time()
    best = {}

    stats = {"evaluated": 0, "all_ik": 0}

    def fitness(assembly, ga, idx):
        stats["evaluated"] += 1
        robot = assembly.to_pin_robot()
        robot.set_base_placement(base)
        qs, reached = [], 0
        for g in goals:
            q, ok = robot.ik(g.goal_pose, q_init=qs[-1] if qs else None)
            if not ok:
                break
            qs.append(np.asarray(q, float))
            reached += 1
        if reached < len(goals):
            return reached - 0.01 * robot.dof
        parts = [quintic(qs[i], qs[i + 1], robot, dt) for i in range(len(qs) - 1)]
        q = np.vstack([parts[0][0]] + [p[0][1:] for p in parts]) if parts else np.asarray([qs[0]])
        dq = np.vstack([parts[0][1]] + [p[1][1:] for p in parts]) if parts else np.zeros((1, robot.dof))
        ddq = np.vstack([parts[0][2]] + [p[2][1:] for p in parts]) if parts else np.zeros((1, robot.dof))
        t = np.arange(len(q)) * dt
        g2t, k = {goals[0].id: 0.0}, 0
        for i, p in enumerate(parts):
            k += len(p[0]) - 1
            g2t[goals[i + 1].id] = float(t[k])
        traj = Trajectory(t=t, q=q, dq=dq, ddq=ddq, goal2time=g2t)
        sol = SolutionTrajectory(traj, SolutionHeader(taskID=task.id), task, assembly,
                                 CostFunctions.CostFunctionBase.from_descriptor("cyc"), base)
        stats["all_ik"] += 1
        if not sol.valid:
            for c in task.constraints:
                if not c.fulfilled(sol):
                    stats[type(c).__name__] = stats.get(type(c).__name__, 0) + 1
        if sol.valid:
            best.update({"seconds": round(time.time() - t0, 2), "joints": int(robot.dof),
                         "modules": list(assembly.original_module_ids), "cost": float(sol.cost)})
            raise Found()
        return len(goals) + 0.5 - 0.01 * robot.dof

    ga = GA(db, rng=rng)
    try:
        with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
            ga.optimize(fitness, progress_bar=False, timeout=a.timeout, sane_keyboard_interrupt=False)
    except Found:
        pass
    out = {"task": task.id, "module_set": a.module_set, "seed": a.seed, "designs": stats}
    out.update(best or {"seconds": round(time.time() - t0, 2), "error": "no valid design within the timeout"})
    print(json.dumps(out))
    return 0 if best else 1


if __name__ == "__main__":
    sys.exit(main())

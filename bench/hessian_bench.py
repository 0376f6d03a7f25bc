#!/usr/bin/env python3
"""Ipopt's Newton steps on modsynth's Lagrangian Hessian beside its limited-memory
quasi-Newton Hessian (MODSYNTH_QUASI_NEWTON=1), task by task, the two runs of a task
back to back (order alternating) so a busy machine slows both alike.

Tasks: the Table I and II protocols of bench/paper_tables.py (gen-tasks, same seeds) and
the shipped data/tasks. Reported per set: solved-and-verified counts, median and max
time, and the Ipopt status of every design.

    python3 bench/hessian_bench.py [--build build] [--tasks 3]
"""
import argparse, glob, json, os, statistics, subprocess, sys

from benchlib import cpu_model, modsynth_binary, synth_and_verify


def run(bin_, task, out, quasi):
    env = dict(os.environ, MODSYNTH_QUASI_NEWTON="1" if quasi else "0")
    r, verify_exit = synth_and_verify(bin_, task, out, ["--threads", "2", "--time-limit", "1200"], env)
    ok = r["status"] == "solved" and verify_exit == 0
    statuses = [d.get("nlp", {}).get("status", "-") for d in r.get("designs", [])]
    return {"ok": ok, "time": r["time_s"], "statuses": statuses}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default="build")
    ap.add_argument("--work", default="bench/work/hessian")
    ap.add_argument("--tasks", type=int, default=3, help="tasks per protocol cell")
    a = ap.parse_args()
    bin_ = modsynth_binary(a.build)
    os.makedirs(a.work, exist_ok=True)
    sets = {}
    for pts in (3, 6, 9):
        for dof in (2, 3, 4):
            d = os.path.join(a.work, "t1-%d-%d" % (pts, dof))
            subprocess.run([bin_, "gen-tasks", "-o", d, "--count", str(a.tasks), "--dof", str(dof), "--points", str(pts),
                            "--seed", str(100 * pts + 10 * dof)], check=True, stdout=subprocess.DEVNULL)
            sets.setdefault("Table I", []).extend(sorted(glob.glob(os.path.join(d, "*.yaml"))))
    for r in (0.2, 0.4, 0.6, 0.8, 1.0):
        d = os.path.join(a.work, "t2-%g" % r)
        subprocess.run([bin_, "gen-tasks", "-o", d, "--count", str(a.tasks), "--dof", "3", "--points", "5",
                        "--spheres", "1", "--radius", str(r), "--seed", str(int(1000 * r))],
                       check=True, stdout=subprocess.DEVNULL)
        sets.setdefault("Table II", []).extend(sorted(glob.glob(os.path.join(d, "*.yaml"))))
    here = os.path.dirname(os.path.abspath(__file__))
    sets["data/tasks"] = sorted(glob.glob(os.path.join(here, "..", "data", "tasks", "*.yaml")))
    print("# `python3 bench/hessian_bench.py --tasks %d`, %s\n" % (a.tasks, cpu_model()))
    print("| tasks | Hessian | solved + verified | median s | max s | designs' Ipopt status |")
    print("| --- | --- | ---: | ---: | ---: | --- |")
    for name, tasks in sets.items():
        res = {False: [], True: []}
        for i, t in enumerate(tasks):
            base = os.path.join(a.work, "out", os.path.basename(t)[:-5])
            for quasi in ((False, True) if i % 2 == 0 else (True, False)):
                res[quasi].append(run(bin_, t, base + (".quasi" if quasi else ".newton"), quasi))
        for quasi in (False, True):
            rs = res[quasi]
            times = [r["time"] for r in rs]
            counts = {}
            for r in rs:
                for s in r["statuses"]:
                    counts[s] = counts.get(s, 0) + 1
            print("| %s (%d) | %s | %d/%d | %.2f | %.2f | %s |" % (
                name, len(rs), "quasi-Newton" if quasi else "Newton", sum(r["ok"] for r in rs), len(rs),
                statistics.median(times), max(times), ", ".join("%s %d" % kv for kv in sorted(counts.items()))))
        sys.stdout.flush()


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Makes the Campos et al. Fig. 5-7 situations (partially infeasible tasks) from generated
arms, and keeps the first seeds whose outcome with modsynth matches the paper:

  Fig. 5  6 points, 1 obstacle: max-subtask reaches 5 with 3 modules;
  Fig. 6  the same task: multi-design covers it with 2 designs;
  Fig. 7  8 points, 3 obstacles: max-subtask reaches 5 with 3 modules;
  Fig. 7b the 3 points it leaves, with the 3 obstacles: solved with 4 modules.

Tip axes make a design's targets over-determined (5 equations per target against 3
joint angles), so the targets of one random arm pin its design down and a target of
another arm conflicts with them: reachable alone, not together. The outcome is found by
search, as Campos et al.'s was ("not able to find a solution in the allotted time").

    python3 bench/campos_partial_scenarios.py [--build build] [--out data/tasks]
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

from benchlib import modsynth_binary


def gen(bin_, work, dof, points, seed, spheres=0, radius=0.15):
    out = os.path.join(work, "gen_%d_%d_%d_%d" % (dof, points, seed, spheres))
    cmd = [bin_, "gen-tasks", "--dof", str(dof), "--points", str(points), "--tip-axes", "--max-link", "0.6",
           "--count", "1", "--seed", str(seed), "-o", out]
    if spheres:
        cmd += ["--spheres", str(spheres), "--radius", str(radius)]
    path = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout.strip()
    text = open(path).read()
    targets = re.findall(r"  - position: \[[^\]]*\]\n    tip_axis: \[[^\]]*\]\n", text)
    obstacles = re.findall(r"  - \{type: sphere[^\n]*\}\n", text)
    return targets, obstacles


def task(name, comment, dof, targets, obstacles, mode):
    return ("# %s\nformat: 1\nname: %s\ncatalog: dh\nrobot:\n  dof: {min: %d, max: %d}\n"
            "link_length: {min: 0.0, max: 0.6}\ntargets:\n%sobstacles:\n%sclearance: 0.02\n"
            "solver: {seeds: 8, time_limit: 60, rng_seed: 1}\non_infeasible: %s\n"
            % (comment, name, dof[0], dof[1], "".join(targets), "".join(obstacles), mode))


def synth(bin_, work, name, text):
    path = os.path.join(work, name + ".yaml")
    open(path, "w").write(text)
    out = os.path.join(work, "out_" + name)
    subprocess.run([bin_, "synth", path, "-o", out, "--quiet"], capture_output=True)
    r = json.load(open(os.path.join(out, "result.json")))
    return [(d["dof"], sorted(t["target"] for t in d["targets"])) for d in r["designs"]], r


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default="build")
    ap.add_argument("--out", default="data/tasks")
    ap.add_argument("--tries", type=int, default=40)
    a = ap.parse_args()
    bin_ = modsynth_binary(a.build)
    work = tempfile.mkdtemp(prefix="campos_scenarios_")
    found = {}
    for s in range(1, a.tries + 1):
        if "fig5" in found:
            break
        A, spheres = gen(bin_, work, 3, 5, 100 + s, spheres=1)
        B, _ = gen(bin_, work, 3, 1, 200 + s)
        targets = A[:3] + B + A[3:]  # the other arm's target is number 3
        comment = ("Campos et al. Fig. 5/6 situation (found among generated seeds %d, %d): 5 targets with tip axes"
                   " of one 3-DoF arm, 1 (number 3) of another, 1 obstacle" % (100 + s, 200 + s))
        sub, _ = synth(bin_, work, "campos-fig5-subtask", task("campos-fig5-subtask", comment, (3, 3), targets, spheres,
                                                               "max-subtask"))
        cov, _ = synth(bin_, work, "campos-fig6-cover", task("campos-fig6-cover", comment, (3, 3), targets, spheres,
                                                             "multi-design"))
        print("fig5/6 seed %d: max-subtask %s, multi-design %s" % (s, sub, cov), flush=True)
        if sub == [(3, [0, 1, 2, 4, 5])] and len(cov) == 2 and sorted(t for _, ts in cov for t in ts) == list(range(6)):
            found["fig5"] = task("campos-fig5-subtask", comment, (3, 3), targets, spheres, "max-subtask")
            found["fig6"] = task("campos-fig6-cover", comment, (3, 3), targets, spheres, "multi-design")
    for s in range(1, a.tries + 1):
        if "fig7" in found:
            break
        A, spheres = gen(bin_, work, 3, 5, 300 + s, spheres=3)
        B, _ = gen(bin_, work, 4, 3, 400 + s)
        targets = [A[0], B[0], A[1], A[2], B[1], A[3], B[2], A[4]]
        comment = ("Campos et al. Fig. 7 situation (found among generated seeds %d, %d): 5 targets with tip axes of a"
                   " 3-DoF arm, 3 (numbers 1, 4, 6) of a 4-DoF arm, 3 obstacles" % (300 + s, 400 + s))
        sub, _ = synth(bin_, work, "campos-fig7-subtask", task("campos-fig7-subtask", comment, (3, 3), targets,
                                                               spheres, "max-subtask"))
        rest = [B[0], B[1], B[2]]
        comment_b = comment.replace("Fig. 7 situation", "Fig. 7b situation") + "; here only the 3 of the 4-DoF arm"
        solved, r = synth(bin_, work, "campos-fig7b-infeasible-set",
                          task("campos-fig7b-infeasible-set", comment_b, (3, 4), rest, spheres, "report"))
        print("fig7 seed %d: max-subtask %s; the other 3: %s (%s)" % (s, sub, solved, r["status"]), flush=True)
        if sub == [(3, [0, 2, 3, 5, 7])] and r["status"] == "solved" and solved[0][0] == 4:
            found["fig7"] = task("campos-fig7-subtask", comment, (3, 3), targets, spheres, "max-subtask")
            found["fig7b"] = task("campos-fig7b-infeasible-set", comment_b, (3, 4), rest, spheres, "report")
    names = {"fig5": "campos-fig5-subtask", "fig6": "campos-fig6-cover", "fig7": "campos-fig7-subtask",
             "fig7b": "campos-fig7b-infeasible-set"}
    for k, text in found.items():
        open(os.path.join(a.out, names[k] + ".yaml"), "w").write(text)
        print("wrote", os.path.join(a.out, names[k] + ".yaml"))
    return 0 if len(found) == 4 else 1


if __name__ == "__main__":
    sys.exit(main())

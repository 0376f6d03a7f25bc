#!/usr/bin/env python3
"""The small tasks' side of bench/PARALLEL.md: Campos et al.'s protocols as
bench/paper_tables.py makes them (Table I: 3, 6, 9 points x 2, 3, 4 joints; Table II:
3 joints, 5 points, one sphere of radius 0.2 ... 1.0; several spheres: 3 joints, 5
points and 2 spheres, 3 points and 5; `--tasks` each) and the rover-class task, each run by
`modsynth synth` with every file written, timed from process start to exit, with
--threads 1 and --threads 2.
  python3 bench/small_tasks.py [--build build] [--tasks 5]   (prints a markdown table)"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchlib import cpu_model, modsynth_binary  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def gen(bin_, outdir, **kw):
    args = [bin_, "gen-tasks", "-o", outdir] + [x for k, v in kw.items() for x in ("--" + k.replace("_", "-"), str(v))]
    return subprocess.run(args, capture_output=True, text=True, check=True).stdout.split()


def wall(bin_, task, out, threads):
    t0 = time.monotonic()
    rc = subprocess.run([bin_, "synth", task, "-o", out, "--threads", str(threads), "--quiet"],
                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode
    return time.monotonic() - t0, rc


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--tasks", type=int, default=5)
    a = ap.parse_args()
    bin_ = modsynth_binary(a.build)
    work = tempfile.mkdtemp(prefix="modsynth_small_")
    tasks = []
    for pts in (3, 6, 9):
        for dof in (2, 3, 4):
            tasks += gen(bin_, os.path.join(work, f"t1-{pts}-{dof}"), count=a.tasks, dof=dof, points=pts,
                         seed=100 * pts + 10 * dof)
    for r in (0.2, 0.4, 0.6, 0.8, 1.0):
        tasks += gen(bin_, os.path.join(work, f"t2-{r}"), count=a.tasks, dof=3, points=5, spheres=1, radius=r,
                     seed=int(1000 * r))
    for pts, n, r in ((5, 2, 0.2), (3, 5, 0.15)):
        tasks += gen(bin_, os.path.join(work, f"sph-{pts}-{n}"), count=a.tasks, dof=3, points=pts, spheres=n,
                     radius=r, seed=7 + n)
    rover = os.path.join(ROOT, "bench", "tasks", "rover-arm.yaml")
    print(f"`python3 bench/small_tasks.py --tasks {a.tasks}` on {cpu_model()}, {os.cpu_count()} cores, Linux: "
          f"{len(tasks)} protocol tasks and the rover, every file written, process start to exit.\n")
    print("| threads | protocol tasks: median s | slowest s | over 0.5 s | unsolved | rover s |")
    print("| ---: | ---: | ---: | ---: | ---: | ---: |")
    for threads in (1, 2):
        runs = [wall(bin_, t, t[:-5] + f".t{threads}", threads) for t in tasks]
        times = [w for w, _ in runs]
        rover_s, _ = wall(bin_, rover, os.path.join(work, f"rover.t{threads}"), threads)
        print(f"| {threads} | {statistics.median(times):.3f} | {max(times):.3f} | {sum(w > 0.5 for w in times)} | "
              f"{sum(rc != 0 for _, rc in runs)} | {rover_s:.2f} |")


if __name__ == "__main__":
    main()

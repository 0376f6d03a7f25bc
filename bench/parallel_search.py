#!/usr/bin/env python3
"""bench/PARALLEL.md: Romiti et al.'s peg-in-hole ranked exhaustively (solver.rank:
effort: every 4-joint candidate searched) with --threads 1, with --threads 2 (rounds in
worker processes), and as 2 shards on Slurm (scripts/slurm/submit-shards on the
single-node cluster of tests/slurm/, one CPU per shard, then the merge), one after
another on this machine. For each: wall time (process start to exit; for Slurm from
submission to the merge's end), the NLP work (Ipopt solve times summed over every
process), the search's starts, whether the answer equals the one-thread run's
(tests/regression/same_result.py), and `modsynth verify`. The 16- and 64-core figures
are projected from the one-thread run (see the page).
  python3 bench/parallel_search.py [--build build] [--out bench/PARALLEL.md] [--no-slurm]"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchlib import cpu_model, modsynth_binary  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TASK = os.path.join(ROOT, "data", "tasks", "romiti-peg-in-hole.yaml")
FLAGS = ["--time-limit", "7200", "--plan-time", "7200", "--quiet"]


def timed(cmd, env=None):
    t0 = time.monotonic()
    rc = subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode
    return rc, time.monotonic() - t0


def same(a, b):
    return subprocess.run([sys.executable, os.path.join(ROOT, "tests", "regression", "same_result.py"), a, b],
                          stdout=subprocess.DEVNULL).returncode == 0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--out", default=os.path.join(ROOT, "bench", "PARALLEL.md"))
    ap.add_argument("--no-slurm", action="store_true")
    a = ap.parse_args()
    bin_ = modsynth_binary(a.build)
    work = tempfile.mkdtemp(prefix="modsynth_parallel_")
    text = open(TASK).read().replace("solver: {seeds: 8, rng_seed: 1}", "solver: {seeds: 8, rng_seed: 1, rank: effort}")
    assert "rank: effort" in text, "the task's solver line changed: update this script"
    task = os.path.join(work, "peg-exhaustive.yaml")
    open(task, "w").write(text)

    runs = []
    for threads in (1, 2):
        out = os.path.join(work, f"threads{threads}")
        _, wall = timed([bin_, "synth", task, "-o", out, "--threads", str(threads), *FLAGS])
        runs.append((f"`--threads {threads}`", out, wall))
    if not a.no_slurm:
        cluster = os.path.join(work, "cluster")
        conf = subprocess.run([os.path.join(ROOT, "tests", "slurm", "slurm_cluster.sh"), "start", cluster],
                              capture_output=True, text=True, check=True).stdout.strip()
        env = dict(os.environ, **dict([conf.split("=", 1)]))
        try:
            out = os.path.join(work, "slurm")
            _, wall = timed([os.path.join(ROOT, "scripts", "slurm", "submit-shards"), task, out, "--shards", "2",
                             "--time-limit", "7200", "--wait", "--modsynth", bin_], env=env)
            runs.append(("2 shards on Slurm, then merge", out, wall))
        finally:
            subprocess.run([os.path.join(ROOT, "tests", "slurm", "slurm_cluster.sh"), "stop", cluster])

    base = json.load(open(os.path.join(runs[0][1], "result.json")))
    lines = ["# One search on every core, and over shards", "",
             f"`python3 bench/parallel_search.py` on {cpu_model()}, {os.cpu_count()} cores, Linux; the runs one "
             "after another on this machine. Task: `data/tasks/romiti-peg-in-hole.yaml` with `solver.rank: effort` "
             "(every candidate of the fewest joints searched, 432 of 3 joints and 864 of 4), "
             "`--time-limit 7200 --plan-time 7200`. Wall: process start to exit (Slurm: submission to the merge "
             "job's end). NLP work: Ipopt's solve times summed over every process.", "",
             "| run | wall s | speed-up | NLP work s | starts | same answer | verified |",
             "| --- | ---: | ---: | ---: | ---: | --- | --- |"]
    for name, out, wall in runs:
        path = os.path.join(out, "result.json")
        if not os.path.exists(path):
            lines.append(f"| {name} | {wall:.1f} | | | | no result | |")
            continue
        r = json.load(open(path))
        verified = subprocess.run([bin_, "verify", task, out], stdout=subprocess.DEVNULL,
                                  stderr=subprocess.DEVNULL).returncode == 0
        lines.append(f"| {name} | {wall:.1f} | {runs[0][2] / wall:.2f}x | {r['nlp_time_s']:.1f} | "
                     f"{r['seeds']['started']} | {'yes' if same(runs[0][1], out) else 'NO'} | "
                     f"{'yes' if verified else 'no'} |")
    if not a.no_slurm and len(runs) == 3:
        parts = [json.load(open(os.path.join(runs[2][1] + ".parts", f"part-{i}", "shard.json"))) for i in (0, 1)]
        merged = json.load(open(os.path.join(runs[2][1], "result.json")))
        lines += ["", f"The shards ran {parts[0]['time_s']:.1f} s and {parts[1]['time_s']:.1f} s "
                  f"({parts[0]['rounds']} and {parts[1]['rounds']} rounds); the merge, which replays the race from "
                  f"their rounds and plans and writes the designs, {merged['time_s']:.1f} s."]
    # Projection: the one-thread run's search work (seeding and NLP, which workers share)
    # divided among p workers, plus what stays in the parent (the rest of the wall time).
    work_s = base["seeding_time_s"] + base["nlp_time_s"]
    serial_s = max(0.0, runs[0][2] - work_s)
    proj = {p: serial_s + work_s / p for p in (16, 64)}
    lines += ["", "Projected on one node (from the `--threads 1` run: its seeding and NLP work, "
              f"{work_s:.0f} s, is what the workers share; the other {serial_s:.0f} s, the race's bookkeeping, "
              "planning and writing, stays in the parent): wall = "
              f"{serial_s:.0f} s + {work_s:.0f} s / p: 16 cores {proj[16]:.0f} s, 64 cores {proj[64]:.0f} s. "
              "This is an upper bound on the speed-up: a round waits for the slowest start of its own "
              "candidate (the longest NLP was "
              f"{base['nlp_longest_time_s']:.1f} s), and the race's rounds are taken in turn."]
    open(a.out, "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()

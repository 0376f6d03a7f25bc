#!/usr/bin/env python3
"""The genetic search over sub-assemblies (solver.search, docs/TASK_FORMAT.md "Large
alphabets"), two ways:

1. data/tasks/peg-in-hole-big-alphabet.yaml (HEBI's whole X-series alphabet in any
   order, three brackets, 18 base placements: 62,208 candidates with 3 joints, too many
   to race) at rng seeds 1..N: status, `modsynth verify`, joints, the actuators and
   brackets found, candidates built, starts, time, peak memory.
2. A level both can take: the same task with three actuator types (X5-4, X8-3, X8-9) in
   any order, the three brackets, 6 base placements and 3 joints (about 2,100
   candidates), by `search: race` and `search: genetic`, rng seeds 1..3.
3. The generated alphabet tasks of bench/alphabet_bench.py (small enough to race), each
   searched by the race (the default) and with `solver.search: genetic`: solved and
   verified, joints against the generating arm's, time.

Writes bench/GENETIC.md (machine, date, command, both tables).

    python3 bench/genetic_bench.py [--build build] [--seeds 6] [--tasks 5] [--threads 2]
"""
import argparse
import json
import os
import platform
import re
import statistics
import subprocess
import tempfile

from benchlib import cpu_model, modsynth_binary

BIG = "data/tasks/peg-in-hole-big-alphabet.yaml"
SETS = [(3, 4, False, False), (4, 4, True, False), (5, 4, True, False), (3, 4, False, True)]
FLAGS = ["--time-limit", "1200", "--plan-time", "1200"]


def run(bin_, task, out, threads):
    """synth (its peak memory from /usr/bin/time) then verify: (result, verify status, MB)."""
    timed = ["/usr/bin/time", "-f", "%M"] if os.path.exists("/usr/bin/time") else []
    p = subprocess.run(timed + [bin_, "synth", task, "-o", out, "--quiet", "--threads", str(threads), *FLAGS],
                       stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    mb = int(p.stderr.split()[-1]) / 1024 if timed and p.stderr.split() and p.stderr.split()[-1].isdigit() else float("nan")
    path = os.path.join(out, "result.json")
    if not os.path.exists(path):
        return None, None, mb
    v = subprocess.run([bin_, "verify", task, out], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return json.load(open(path)), v.returncode, mb


def with_line(text, old, new):
    assert old in text, f"'{old}' not in the task: update this script"
    return text.replace(old, new)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default="build")
    ap.add_argument("--seeds", type=int, default=6)
    ap.add_argument("--tasks", type=int, default=5, help="generated tasks per set")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--out", default="bench/GENETIC.md")
    a = ap.parse_args()
    bin_ = modsynth_binary(a.build)
    work = tempfile.mkdtemp(prefix="genetic_bench_")

    big_rows = []
    text = open(BIG).read()
    for seed in range(1, a.seeds + 1):
        task = os.path.join(work, f"big-s{seed}.yaml")
        open(task, "w").write(with_line(text, "rng_seed: 1}", f"rng_seed: {seed}}}"))
        r, verify, mb = run(bin_, task, os.path.join(work, f"big-s{seed}"), a.threads)
        if r is None or not r["designs"]:
            big_rows.append(f"| {seed} | no result | | | | | | | {mb:.0f} |")
            continue
        d = r["designs"][0]
        levels = ", ".join(f"{l['dof']}: {l['outcome']}" for l in r["searches"][0]["levels"])
        parts = " ".join(m for m in d["modules"] if m not in ("link", "end-effector"))
        big_rows.append(f"| {seed} | {r['status']} | {'yes' if verify == 0 else 'no'} | {d['dof']} | {parts} | "
                        f"{levels} | {r['candidates_tried']} | {r['seeds']['started']} | {r['time_s']:.2f} | {mb:.0f} |")
        print(big_rows[-1], flush=True)

    mid_rows = []
    mid = with_line(text, "  alphabet: [X5-1, X5-4, X5-9, X8-3, X8-9, X8-16, link, X5LightLeft, X5LightRight, "
                    "X5HeavyLeftInside,\n             end-effector]",
                    "  alphabet: [X5-4, X8-3, X8-9, link, X5LightLeft, X5LightRight, X5HeavyLeftInside, end-effector]")
    mid = with_line(mid, "y: [-0.2, 0.0, 0.2]", "y: [0.0]")
    mid = with_line(mid, "  dof: {min: 3, max: 5}", "  dof: {min: 3, max: 3}")
    for seed in range(1, 4):
        for how in ("race", "genetic"):
            task = os.path.join(work, f"mid-{how}-s{seed}.yaml")
            open(task, "w").write(with_line(mid, "rng_seed: 1}", f"rng_seed: {seed}, search: {how}}}"))
            r, verify, mb = run(bin_, task, os.path.join(work, f"mid-{how}-s{seed}"), a.threads)
            d = r["designs"][0] if r and r["designs"] else None
            parts = " ".join(m for m in d["modules"] if m not in ("link", "end-effector")) if d else "-"
            mid_rows.append(f"| {seed} | {how} | {r['status'] if r else 'no result'} | "
                            f"{'yes' if verify == 0 else 'no'} | {d['dof'] if d else 0} | {parts} | "
                            f"{r['candidates_tried'] if r else 0} | {r['seeds']['started'] if r else 0} | "
                            f"{r['time_s'] if r else float('nan'):.2f} | {mb:.0f} |")
            print(mid_rows[-1], flush=True)

    small_rows, tally = [], {"race": [0, 0, []], "genetic": [0, 0, []]}
    for dof, points, axes, brackets in SETS:
        cmd = [bin_, "gen-tasks", "--catalog", "hebi-x", "--alphabet", "--dof", str(dof), "--points", str(points),
               "--count", str(a.tasks), "--seed", "1", "-o", os.path.join(work, "tasks")]
        cmd += ["--tip-axes"] if axes else []
        cmd += ["--brackets"] if brackets else []
        for path in subprocess.run(cmd, check=True, capture_output=True, text=True).stdout.split():
            name = os.path.basename(path)[:-5]
            cells = []
            for how in ("race", "genetic"):
                task = path if how == "race" else os.path.join(work, name + "-genetic.yaml")
                if how == "genetic":
                    src = open(path).read()
                    line = re.search(r"^solver: \{(.*)\}$", src, re.M)
                    open(task, "w").write(src.replace(line.group(0), "solver: {" + line.group(1) + ", search: genetic}"))
                r, verify, _ = run(bin_, task, os.path.join(work, f"{name}-{how}"), a.threads)
                solved = r is not None and r["status"] == "solved" and verify == 0
                joints = r["designs"][0]["dof"] if r and r["designs"] else 0
                t = tally[how]
                t[0] += solved
                t[1] += solved and joints <= dof
                t[2].append(r["time_s"] if r else float("nan"))
                cells.append(f"{'ok' if solved else r['status'] if r else 'none'} | {joints} | "
                             f"{r['candidates_tried'] if r else 0} | {t[2][-1]:.2f}")
            small_rows.append(f"| {name} | {dof} | " + " | ".join(cells) + " |")
            print(small_rows[-1], flush=True)

    n = len(small_rows)
    with open(a.out, "w") as f:
        f.write("# The genetic search over sub-assemblies\n\n")
        f.write(f"Generated by `python3 bench/genetic_bench.py --seeds {a.seeds} --tasks {a.tasks} --threads "
                f"{a.threads}` on {platform.node()} ({cpu_model()}, {os.cpu_count()} cores). "
                "Times are result.json's `time_s` (the whole run, planning "
                "included); memory is the synth process's peak resident set (`/usr/bin/time -f %M`).\n\n")
        f.write(f"## `{BIG}` by rng seed\n\nHEBI's six X-series actuators in any order, the link or one of "
                "three brackets between two of them, 18 base placements: 62,208 candidates with 3 joints and "
                "1.5 million with 4, each level searched by genes (population 16, 96 generations). Before the "
                "genetic search the run ended in `std::bad_alloc` at 4 GB (`ulimit -v 4000000`) while listing "
                "the candidates.\n\n")
        f.write("| rng seed | status | verified | joints | actuators and brackets | levels | candidates built | "
                "starts | time s | peak MB |\n| ---: | --- | --- | ---: | --- | --- | ---: | ---: | ---: | ---: |\n")
        f.write("\n".join(big_rows) + "\n\n")
        f.write("## A level both can take\n\nThe same task with three actuator types (X5-4, X8-3, X8-9) in any "
                "order, the link or three brackets between them, 6 base placements (x in {-0.2, 0, 0.2}, y = 0, "
                "both yaws) and 3 joints: a little over 2,000 candidates, so `auto` would take the genetic search; "
                "here each run names its `search`. Candidates: result.json's `candidates_tried` (the race's "
                "count those its screens gave up unsearched, docs/TASK_FORMAT.md \"Kinematic twins\").\n\n")
        f.write("| rng seed | search | status | verified | joints | actuators and brackets | candidates | "
                "starts | time s | peak MB |\n| ---: | --- | --- | --- | ---: | --- | ---: | ---: | ---: | ---: |\n")
        f.write("\n".join(mid_rows) + "\n\n")
        f.write("## Generated alphabet tasks: the race against the genetic search\n\n"
                "The tasks of bench/alphabet_bench.py (`gen-tasks --catalog hebi-x --alphabet`, seeds 1..N; X8-9, "
                "X5-9, X5-4 and links, with `--brackets` HEBI's light brackets), searched from 1 joint up; each "
                "level has at most a few hundred candidates, so the default races them. \"genetic\" is the same "
                "file with `search: genetic`. ok = solved and verified.\n\n")
        for how in ("race", "genetic"):
            ok, fewest, times = tally[how]
            f.write(f"- {how}: {ok}/{n} solved and verified, {fewest}/{n} with no more joints than the generating "
                    f"arm; time_s median {statistics.median(times):.2f}, max {max(times):.2f}\n")
        f.write("\n| task | generating joints | race | joints | candidates | s | genetic | joints | candidates | s |\n"
                "| --- | ---: | --- | ---: | ---: | ---: | --- | ---: | ---: | ---: |\n")
        f.write("\n".join(small_rows) + "\n")
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()

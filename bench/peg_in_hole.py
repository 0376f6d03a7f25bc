#!/usr/bin/env python3
"""Romiti et al.'s peg-in-hole scenario (data/tasks/romiti-peg-in-hole.yaml) run two
ways on the same task file: as shipped (the first design of the fewest joints), and
exhaustively (solver.rank: effort: every candidate with that many joints searched, the
design of least effort kept). For each: time, joints, modules, base placement, the
effort of the written motion, whether `modsynth verify` accepts the files. Writes
bench/PEG_IN_HOLE.md (machine, date, command, the two rows, the effort ratio).

    python3 bench/peg_in_hole.py [--build build] [--threads 2]
"""
import argparse
import datetime
import os
import platform
import tempfile

from benchlib import cpu_model, modsynth_binary, synth_and_verify

TASK = "data/tasks/romiti-peg-in-hole.yaml"


def row(name, r, verify):
    if r is None or not r["designs"]:
        return f"| {name} | no result | | | | | | |", None
    d = r["designs"][0]
    effort = d["motion"]["effort"]
    modules = " ".join(m for m in d["modules"] if m not in ("link", "end-effector"))
    return (f"| {name} | {r['status']} | {'yes' if verify == 0 else 'no'} | {d['dof']} | {modules} | "
            f"{d.get('base_placement', '')} | {effort:.4f} | {r['time_s']:.1f} |"), effort


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default="build")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--out", default="bench/PEG_IN_HOLE.md")
    a = ap.parse_args()
    bin_ = modsynth_binary(a.build)
    work = tempfile.mkdtemp(prefix="peg_bench_")
    exhaustive = os.path.join(work, "exhaustive.yaml")
    text = open(TASK).read().replace("solver: {seeds: 8, rng_seed: 1}",
                                     "solver: {seeds: 8, rng_seed: 1, rank: effort}")
    assert "rank: effort" in text, "the task's solver line changed: update this script"
    open(exhaustive, "w").write(text)
    flags = ["--threads", str(a.threads), "--time-limit", "7200", "--plan-time", "7200"]
    rows, efforts = [], []
    for name, task in (("as shipped (first design)", TASK), ("exhaustive (rank: effort)", exhaustive)):
        r, verify = synth_and_verify(bin_, task, os.path.join(work, name.split()[0]), flags)
        line, effort = row(name, r, verify)
        rows.append(line)
        efforts.append(effort)
        print(line, flush=True)
    lines = ["# Romiti et al.'s peg-in-hole scenario", "",
             f"`python3 bench/peg_in_hole.py --threads {a.threads}` on {cpu_model()}, {os.cpu_count()} cores, "
             f"{platform.system()}, {datetime.date.today().isoformat()}. Task: `{TASK}` (eight targets with the "
             "tool axis along +x, three actuator types, links and a light bracket in stock, 18 base placements); "
             "the exhaustive run is the same file with `rank: effort`.", "",
             "| run | status | verified | joints | actuators | base | effort (N^2 m^2 s) | time s |",
             "| --- | --- | --- | ---: | --- | --- | ---: | ---: |"] + rows
    if all(e is not None for e in efforts) and efforts[1] > 0:
        lines += ["", f"The first design's effort is {efforts[0] / efforts[1]:.3f} times the least found."]
    open(a.out, "w").write("\n".join(lines) + "\n")
    print("wrote", a.out)


if __name__ == "__main__":
    main()

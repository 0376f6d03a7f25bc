#!/usr/bin/env python3
"""Romiti et al.'s peg-in-hole scenario (data/tasks/romiti-peg-in-hole.yaml) run two
ways on the same task file: as shipped (the first design of the fewest joints), and
exhaustively (solver.rank: effort: every candidate with that many joints searched, the
design of least effort kept). For each: time, joints, modules, base placement, the
effort of the written motion, how straight its insertions are (bench/insertion_line.py,
when the pinocchio venv of `scripts/setup --tests` is there), whether `modsynth verify`
accepts the files. Writes
bench/PEG_IN_HOLE.md (machine, date, command, the two rows, the effort ratio).

    python3 bench/peg_in_hole.py [--build build] [--threads 2]
"""
import argparse
import json
import os
import platform
import subprocess
import tempfile

from benchlib import cpu_model, modsynth_binary, synth_and_verify

TASK = "data/tasks/romiti-peg-in-hole.yaml"


def insertion(build, task, out):
    """The worst insertion of the written files (bench/insertion_line.py, with the
    pinocchio venv of `scripts/setup --tests`): 'mm off the line / degrees', or '-'."""
    python = os.path.join(build, "venv-pin", "bin", "python")
    if not os.path.exists(python):
        return "-"
    p = subprocess.run([python, os.path.join(os.path.dirname(__file__), "insertion_line.py"), task, out, "--json"],
                       capture_output=True, text=True)
    if p.returncode != 0:
        return "-"
    report = json.loads(p.stdout)
    if not report:
        return "-"
    return (f"{max(r['off_line_m'] for r in report) * 1000:.2f} mm / "
            f"{max(r['axis_angle_deg'] for r in report):.2f} deg")


def row(name, r, verify, straight):
    if r is None or not r["designs"]:
        return f"| {name} | no result | | | | | | | |", None
    d = r["designs"][0]
    effort = d["motion"]["effort"]
    modules = " ".join(m for m in d["modules"] if m not in ("link", "end-effector"))
    return (f"| {name} | {r['status']} | {'yes' if verify == 0 else 'no'} | {d['dof']} | {modules} | "
            f"{d.get('base_placement', '')} | {effort:.4f} | {straight} | {r['time_s']:.1f} |"), effort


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
        out = os.path.join(work, name.split()[0])
        r, verify = synth_and_verify(bin_, task, out, flags)
        line, effort = row(name, r, verify, insertion(a.build, task, out) if r else "-")
        rows.append(line)
        efforts.append(effort)
        print(line, flush=True)
    lines = ["# Romiti et al.'s peg-in-hole scenario", "",
             f"`python3 bench/peg_in_hole.py --threads {a.threads}` on {cpu_model()}, {os.cpu_count()} cores, "
             f"{platform.system()}. Task: `{TASK}` (eight targets with the "
             "tool axis along +x, three actuator types, links and a light bracket in stock, 18 base placements); "
             "the exhaustive run is the same file with `rank: effort`. Insertion: the largest distance of "
             "the tool from the line through a pre-insertion pose and its hole, and of its axis from +x, "
             "along the written motion between the two (`bench/insertion_line.py`, pinocchio on the URDF "
             "and the trajectory CSV; the targets' tolerances are 1 mm and 1 degree; the motion between "
             "them is not constrained to the line).", "",
             "| run | status | verified | joints | actuators | base | effort (N^2 m^2 s) | insertion, worst | time s |",
             "| --- | --- | --- | ---: | --- | --- | ---: | --- | ---: |"] + rows
    if all(e is not None for e in efforts) and efforts[1] > 0:
        lines += ["", f"The first design's effort is {efforts[0] / efforts[1]:.3f} times the least found."]
    open(a.out, "w").write("\n".join(lines) + "\n")
    print("wrote", a.out)


if __name__ == "__main__":
    main()

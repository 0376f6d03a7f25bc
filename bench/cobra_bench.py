#!/usr/bin/env python3
"""bench/COBRA.md: the shipped CoBRA sample tasks (data/cobra) solved by `modsynth synth`
with the hebi-x catalog and with Timor's module sets (data/catalogs/timor), timed from
process start to exit (every file written), each solution judged by Timor
(tests/external/timor/cobra_check.py), beside Timor's own search on the same task and
module set (bench/timor_ga.py), one run after the other.
  python3 bench/cobra_bench.py [--build build] [--timor-timeout 300]
Needs `scripts/setup --tests` (Timor in build/venv-timor). Prints a markdown table."""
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
TASKS = ["PTP_1", "PTP_3"]


SETS = ["IMPROV", "geometric_primitive_modules"]


def modsynth_row(bin_, py, task, catalog, out):
    module_set = catalog in SETS
    if module_set:
        catalog = os.path.join(ROOT, "data", "catalogs", "timor", catalog, "modules.json")
    t0 = time.monotonic()
    rc = subprocess.run([bin_, "synth", task, "-o", out, "--catalog", catalog, "--quiet"],
                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode
    seconds = time.monotonic() - t0
    result = json.load(open(os.path.join(out, "result.json")))
    d = result["designs"][0] if result["designs"] else None
    verdict = {}
    if d and d.get("cobra_solution"):
        robot = ["--module-db", os.path.basename(os.path.dirname(catalog))] if module_set else \
            ["--urdf", os.path.join(out, d["urdf"])]
        check = subprocess.run([py, os.path.join(ROOT, "tests/external/timor/cobra_check.py"), task,
                                os.path.join(out, d["cobra_solution"])] + robot + ["--quiet"],
                               capture_output=True, text=True)
        verdict = json.loads(check.stdout) if check.stdout.strip() else {"valid": None}
    return {"status": result["status"], "exit": rc, "seconds": seconds, "joints": d["dof"] if d else None,
            "valid": verdict.get("valid"), "cost": verdict.get("cost")}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--timor-timeout", type=float, default=300.0)
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    bin_ = modsynth_binary(a.build)
    py = os.path.join(a.build, "venv-timor", "bin", "python")
    if not os.path.exists(py):
        sys.exit("Timor is not installed: run scripts/setup --tests")
    work = tempfile.mkdtemp(prefix="cobra_bench_")
    print(f"Machine: {os.cpu_count()} cores, {cpu_model()}. Command: `python3 bench/cobra_bench.py "
          f"--timor-timeout {a.timor_timeout:g}`.\n")
    print("| task | search | modules | first valid design (s) | joints | valid by Timor | cost (cyc, s) |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for name in TASKS:
        task = os.path.join(ROOT, "data", "cobra", "simple", name + ".json")
        for catalog in ["hebi-x"] + SETS:  # dh's massless modules make no robot Timor loads
            r = modsynth_row(bin_, py, task, catalog, os.path.join(work, f"{name}-{catalog}"))
            solved = r["status"] == "solved"
            print(f"| {name} | modsynth | {catalog} | {r['seconds']:.2f}{'' if solved else ' (' + r['status'] + ')'} | "
                  f"{r['joints']} | {'yes' if r['valid'] else 'no' if r['valid'] is False else '-'} | "
                  f"{'-' if r['cost'] is None else format(r['cost'], '.2f')} |", flush=True)
        for module_set in SETS:
            ga = subprocess.run([py, os.path.join(ROOT, "bench", "timor_ga.py"), task, "--module-set", module_set,
                                 "--seed", str(a.seed), "--timeout", str(a.timor_timeout)],
                                capture_output=True, text=True)
            g = json.loads(ga.stdout.strip().splitlines()[-1]) if ga.stdout.strip() else {"error": ga.stderr[-200:]}
            if "joints" in g:
                print(f"| {name} | Timor's GA (seed {a.seed}) | {module_set} | {g['seconds']:.1f} | {g['joints']} | yes | "
                      f"{g['cost']:.2f} |", flush=True)
            else:
                print(f"| {name} | Timor's GA (seed {a.seed}) | {module_set} | none in "
                      f"{g.get('seconds', a.timor_timeout):.0f} ({g['designs']['evaluated']} designs, "
                      f"{g['designs']['all_ik']} with every goal's IK) | - | - | - |", flush=True)
    subprocess.run(["rm", "-rf", work])


if __name__ == "__main__":
    main()

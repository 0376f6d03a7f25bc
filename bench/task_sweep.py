#!/usr/bin/env python3
"""Two builds side by side on the same tasks: the 80 protocol tasks that
bench/paper_tables.py generated under bench/work (t1-*, t2-*, sph-*) and the shipped
data/tasks. Each run of `sweep` records, per task, the status, whether `modsynth verify`
accepts the written files, the joints of every design, the NLP status and time_s;
`compare` prints the counts of two or more sweeps and every task whose status, joints
or verification differ. Tasks run two at a time with one thread each.

    python3 bench/paper_tables.py                      # once: writes bench/work
    python3 bench/task_sweep.py sweep --bin build/apps/modsynth/modsynth --name head
    python3 bench/task_sweep.py sweep --bin /tmp/other/modsynth --name other
    python3 bench/task_sweep.py compare head other
"""
import argparse, glob, json, os, re, statistics, sys
from concurrent.futures import ThreadPoolExecutor

from benchlib import synth_and_verify

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def tasks():
    work = os.path.join(HERE, "work")
    found = sorted(glob.glob(os.path.join(work, "t[12]-*", "*.yaml")) + glob.glob(os.path.join(work, "sph-*", "*.yaml")))
    return found + sorted(glob.glob(os.path.join(ROOT, "data", "tasks", "*.yaml")))


def run_one(bin_, out_root, task):
    out = os.path.join(out_root, os.path.basename(os.path.dirname(task)) + "_" + os.path.basename(task)[:-5])
    r, verified = synth_and_verify(bin_, task, out, ["--threads", "1", "--time-limit", "1200", "--plan-time", "1200"])
    if r is None:
        return task, {"status": "no result.json"}
    generating = re.search(r"gen-(\d)dof", task)
    designs = r.get("designs", [])
    return task, {"status": r["status"], "verify_exit": verified, "time_s": r["time_s"],
                  "dof": [d.get("dof") for d in designs], "nlp": [d.get("nlp", {}).get("status") for d in designs],
                  "generating_dof": int(generating.group(1)) if generating else None}


def sweep(a):
    todo = tasks()
    if not any("/work/" in t for t in todo):
        sys.exit("no protocol tasks under bench/work: run python3 bench/paper_tables.py first")
    out_root = os.path.join(HERE, "work", "sweep", a.name)
    os.makedirs(out_root, exist_ok=True)
    with ThreadPoolExecutor(2) as ex:
        res = dict(ex.map(lambda t: run_one(a.bin, out_root, t), todo))
    path = os.path.join(HERE, "work", "sweep", a.name + ".json")
    json.dump(res, open(path, "w"), indent=1)
    print("wrote", path)


def compare(a):
    sweeps = [json.load(open(os.path.join(HERE, "work", "sweep", n + ".json"))) for n in a.names]
    for name, r in zip(a.names, sweeps):
        ok = [t for t, v in r.items() if v["status"] == "solved" and v.get("verify_exit") == 0]
        fewest = [t for t in ok if "/t1-" not in t or r[t]["dof"][0] <= r[t]["generating_dof"]]
        unconverged = sum(1 for v in r.values() for s in v.get("nlp", []) if s != "solved")
        times = [v["time_s"] for v in r.values() if "time_s" in v]
        print("%s: %d tasks, %d solved and verified, %d of them with the fewest joints (Table I), "
              "%d NLPs not 'solved'; time_s median %.3f, max %.2f, sum %.1f" %
              (name, len(r), len(ok), len(fewest), unconverged, statistics.median(times), max(times), sum(times)))
    key = lambda v: (v.get("status"), v.get("dof"), v.get("verify_exit"))
    for t in sweeps[0]:
        rows = [s.get(t, {}) for s in sweeps]
        if any(key(v) != key(rows[0]) for v in rows):
            print(os.path.basename(t), " | ".join("%s verify %s joints %s %.2f s" % (v.get("status"), v.get("verify_exit"),
                                                                                 v.get("dof"), v.get("time_s", -1))
                                                  for v in rows))


def main():
    ap = argparse.ArgumentParser()
    sub = ap.add_subparsers(dest="command", required=True)
    s = sub.add_parser("sweep")
    s.add_argument("--bin", required=True)
    s.add_argument("--name", required=True)
    c = sub.add_parser("compare")
    c.add_argument("names", nargs="+")
    a = ap.parse_args()
    sweep(a) if a.command == "sweep" else compare(a)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Runs the Campos et al. protocols (Table I, Table II, multi-sphere tasks) and the HEBI
tasks through the modsynth CLI and prints a markdown table per protocol.

usage: bench/paper_tables.py [--build build] [--out bench/work] [--quick] [--threads 2]
Only the standard library is needed. Each task is generated from a fixed seed by
`modsynth gen-tasks`, solved by `modsynth synth`, and re-checked by `modsynth verify`.
"""
import argparse, json, os, statistics, subprocess, sys, time

def run(cmd):
    t = time.time()
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    return p.returncode, time.time() - t, p.stdout, p.stderr

def solve(bin_, task, out, threads):
    rc, wall, _, err = run([bin_, "synth", task, "-o", out, "--quiet", "--threads", str(threads)])
    res = json.load(open(os.path.join(out, "result.json"))) if os.path.exists(os.path.join(out, "result.json")) else {}
    vrc = run([bin_, "verify", task, out])[0] if res else 1
    dof = res["designs"][0]["dof"] if res.get("designs") else None
    return {"task": os.path.basename(task), "status": res.get("status", "error"), "rc": rc, "verified": vrc == 0,
            "dof": dof, "time": res.get("time_s", wall), "wall": wall, "starts": res.get("seeds", {}).get("started")}

def gen(bin_, outdir, **kw):
    args = [bin_, "gen-tasks", "-o", outdir]
    for k, v in kw.items():
        args += ["--" + k.replace("_", "-"), str(v)]
    rc, _, out, err = run(args)
    if rc != 0:
        sys.exit("gen-tasks failed: " + err)
    return out.split()

def summary(rows, want_dof=None):
    ok = [r for r in rows if r["status"] == "solved" and r["verified"] and (want_dof is None or r["dof"] <= want_dof)]
    times = [r["time"] for r in rows]
    med = statistics.median(times)
    return "%d/%d" % (len(ok), len(rows)), med, max(times), [r["dof"] for r in rows]

def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default="build")
    ap.add_argument("--out", default="bench/work")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--quick", action="store_true", help="one task per cell (the ctest smoke run)")
    ap.add_argument("--only", default="", help="table1,table2,spheres,hebi (default: all)")
    a = ap.parse_args()
    bin_ = os.path.join(a.build, "apps", "modsynth", "modsynth")
    count = 1 if a.quick else 5
    only = set(a.only.split(",")) if a.only else {"table1", "table2", "spheres", "hebi"}
    os.makedirs(a.out, exist_ok=True)
    print("machine: %s, %d cores; command: %s" % (os.uname().nodename, os.cpu_count(), " ".join(sys.argv)))
    if "table1" in only:
        print("\n### Table I: random dh arms, no obstacles (%d tasks per cell)\n" % count)
        print("| points | DoF | solved+verified, DoF <= generating | median s | max s | DoF found |")
        print("| ---: | ---: | ---: | ---: | ---: | --- |")
        for pts in (3, 6, 9):
            for dof in (2, 3, 4):
                d = os.path.join(a.out, "t1-%d-%d" % (pts, dof))
                tasks = gen(bin_, d, dof=dof, points=pts, count=count, seed=100 * pts + 10 * dof)
                rows = [solve(bin_, t, t[:-5] + ".out", a.threads) for t in tasks]
                s, med, mx, dofs = summary(rows, dof)
                print("| %d | %d | %s | %.2f | %.2f | %s |" % (pts, dof, s, med, mx, dofs), flush=True)
    if "table2" in only:
        print("\n### Table II: 3 DoF, 5 points, one sphere near the generating arm\n")
        print("| radius m | solved+verified | median s | max s |")
        print("| ---: | ---: | ---: | ---: |")
        for r in (0.2, 0.4, 0.6, 0.8, 1.0):
            d = os.path.join(a.out, "t2-%g" % r)
            tasks = gen(bin_, d, dof=3, points=5, spheres=1, radius=r, count=count, seed=int(1000 * r))
            rows = [solve(bin_, t, t[:-5] + ".out", a.threads) for t in tasks]
            s, med, mx, _ = summary(rows)
            print("| %.1f | %s | %.2f | %.2f |" % (r, s, med, mx), flush=True)
    if "spheres" in only:
        print("\n### Several spheres (Campos et al. Fig. 4)\n")
        print("| task | solved+verified | median s | max s |")
        print("| --- | ---: | ---: | ---: |")
        for pts, n, r in ((5, 2, 0.2), (3, 5, 0.15)):
            d = os.path.join(a.out, "sph-%d-%d" % (pts, n))
            tasks = gen(bin_, d, dof=3, points=pts, spheres=n, radius=r, count=count, seed=7 + n)
            rows = [solve(bin_, t, t[:-5] + ".out", a.threads) for t in tasks]
            s, med, mx, _ = summary(rows)
            print("| 3 DoF, %d points, %d spheres r=%.2f | %s | %.2f | %.2f |" % (pts, n, r, s, med, mx), flush=True)
    if "hebi" in only:
        print("\n### HEBI tasks (data/tasks)\n")
        print("| task | status | verified | DoF | s |")
        print("| --- | --- | --- | ---: | ---: |")
        for t in ("hebi-wearable", "hebi-square-4"):
            r = solve(bin_, os.path.join("data", "tasks", t + ".yaml"), os.path.join(a.out, t), a.threads)
            print("| %s | %s | %s | %s | %.2f |" % (t, r["status"], r["verified"], r["dof"], r["time"]), flush=True)

if __name__ == "__main__":
    main()

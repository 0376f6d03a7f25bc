#!/usr/bin/env python3
"""Reproduces the comparisons of Campos et al. (Tables I and II, the multi-sphere tasks)
and the HEBI tasks of Whitman & Choset, with modsynth's main method (nlp) and the GA
baseline (ga) side by side on the same tasks, plus scaling with targets and joints.
Writes bench/RESULTS.md and bench/scaling_*.svg.

usage: python3 bench/paper_tables.py [--build build] [--work bench/work] [--results bench/RESULTS.md]
                                     [--ga-tasks 5] [--ga-time 20] [--threads 2] [--smoke]
Only the standard library is needed. Every task is made by `modsynth gen-tasks` from a
fixed seed, solved by `modsynth synth --method nlp|ga`, and re-checked by `modsynth verify`
(targets and the whole trajectory, from the written URDF).
"""
import argparse, json, os, platform, statistics, subprocess, sys, time

from benchlib import modsynth_binary, synth_and_verify

# The papers' figures (Campos et al. Tables I-II; Whitman & Choset Sec. IV-B).
PAPER_T1 = {  # (points, dof): (Sketch success %, Sketch s, GA success %, GA s)
    (3, 2): (100, 0.8, 60, 42.8), (3, 3): (100, 1.3, 100, 46.6), (3, 4): (100, 2.9, 100, 74.5),
    (6, 2): (100, 3.7, 80, 105.6), (6, 3): (100, 5.3, 100, 152.0), (6, 4): (100, 11.5, 100, 145.9),
    (9, 2): (100, 9.9, 60, 125.1), (9, 3): (100, 6.1, 100, 311.9), (9, 4): (100, 32.7, 100, 211.5)}
PAPER_T2 = {0.2: (3.1, 2.3), 0.4: (2.8, 48.47 * 60), 0.6: (9.4, None), 0.8: (13.6, None), 1.0: (10.6, None)}
PAPER_WEARABLE_FMINCON_S = 1.8 * 60


def run(cmd):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    return p.returncode, p.stdout, p.stderr


def solve(bin_, task, out, method, threads, time_limit=None):
    args = ["--threads", str(threads), "--method", method]
    if time_limit:
        args += ["--time-limit", str(time_limit)]
    res, verify_exit = synth_and_verify(bin_, task, out, args)
    res = res or {}
    verified = verify_exit == 0
    d = res["designs"][0] if res.get("designs") else {}
    return {"status": res.get("status", "error"), "verified": verified, "dof": d.get("dof"),
            "time": res.get("time_s", float("nan")),
            "plan": [s["planning_time_s"] for s in d.get("segments", [])]}


def gen(bin_, outdir, **kw):
    args = [bin_, "gen-tasks", "-o", outdir]
    for k, v in kw.items():
        args += ["--" + k.replace("_", "-"), str(v)]
    rc, out, err = run(args)
    if rc != 0:
        sys.exit("gen-tasks failed: " + err)
    return out.split()


def ok(r, max_dof=None):
    return r["status"] == "solved" and r["verified"] and (max_dof is None or (r["dof"] or 99) <= max_dof)


def stats(rows, max_dof=None):
    if not rows:
        return "-", "-", "-"
    t = sorted(r["time"] for r in rows)
    good = sum(ok(r, max_dof) for r in rows)
    return "%d/%d" % (good, len(rows)), "%.2f" % statistics.median(t), "%.2f-%.2f" % (t[0], t[-1])


def ratio(ours, paper):
    try:
        return "%.3g" % (float(ours) / paper) if paper else "-"
    except ValueError:
        return "-"


def svg_plot(path, title, xlabel, series, xs):
    """A small line plot: series = {name: [(x, median_s, success_fraction)]}, log time axis."""
    import math
    W, H, L, B = 520, 320, 60, 40
    ts = [p[1] for s in series.values() for p in s if p[1] > 0]
    lo, hi = math.log10(min(ts) / 1.5), math.log10(max(ts) * 1.5)
    X = lambda x: L + (x - min(xs)) / (max(xs) - min(xs)) * (W - L - 20)
    Y = lambda t: H - B - (math.log10(t) - lo) / (hi - lo) * (H - B - 30)
    out = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" font-size="11">' % (W, H),
           '<rect width="100%" height="100%" fill="white"/>',
           '<text x="%d" y="16" font-size="13">%s</text>' % (L, title),
           '<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="black"/>' % (L, H - B, W - 20, H - B),
           '<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="black"/>' % (L, 30, L, H - B),
           '<text x="%d" y="%d">%s</text>' % ((W + L) // 2 - 40, H - 8, xlabel),
           '<text x="16" y="%d" text-anchor="middle" transform="rotate(-90 16 %d)">median time (s, log scale)</text>'
           % (H // 2, H // 2)]
    for e in range(int(math.floor(lo)), int(math.ceil(hi)) + 1):
        for m in (1, 2, 5):
            v = m * 10 ** e
            if lo <= math.log10(v) <= hi:
                out.append('<text x="%d" y="%.1f" text-anchor="end">%g</text>' % (L - 4, Y(v) + 4, v))
                out.append('<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" stroke="#eee"/>' % (L, Y(v), W - 20, Y(v)))
    for x in xs:
        out.append('<text x="%.1f" y="%d" text-anchor="middle">%g</text>' % (X(x), H - B + 14, x))
    colors = ["#d62728", "#1f77b4", "#2ca02c"]
    for ci, (name, pts) in enumerate(series.items()):
        pts = [p for p in pts if p[1] > 0]
        d = " ".join(("M" if i == 0 else "L") + "%.1f,%.1f" % (X(x), Y(t)) for i, (x, t, _) in enumerate(pts))
        out.append('<path d="%s" stroke="%s" fill="none" stroke-width="2"/>' % (d, colors[ci % 3]))
        for x, t, s in pts:
            out.append('<circle cx="%.1f" cy="%.1f" r="4" fill="%s"/>' % (X(x), Y(t), colors[ci % 3]))
            out.append('<text x="%.1f" y="%.1f" font-size="9">%d%%</text>' % (X(x) + 5, Y(t) - 5, round(100 * s)))
        out.append('<text x="%d" y="%d" fill="%s">%s (labels: %% solved and verified)</text>'
                   % (L + 10, H - B - 10 - 14 * ci, colors[ci % 3], name))
    out.append("</svg>")
    open(path, "w").write("\n".join(out) + "\n")


def replot(results):
    """The scaling plots from the scaling tables of an existing RESULTS.md."""
    text = open(results).read()
    here = os.path.dirname(os.path.abspath(results))
    for header, name, title, xlabel in (("| targets (3 DoF)", "scaling_targets.svg",
                                         "time against the number of targets (3-DoF dh tasks)", "targets"),
                                        ("| joints (6 points)", "scaling_joints.svg",
                                         "time against the number of joints (6-point dh tasks)", "joints")):
        block = text[text.index(header):].split("\n\n")[0].splitlines()[2:]
        pts = []
        for row in block:
            cells = [c.strip() for c in row.strip("|").split("|")]
            good, total = cells[1].split("/")
            pts.append((int(cells[0]), float(cells[2]), int(good) / int(total)))
        svg_plot(os.path.join(here, name), title, xlabel, {"nlp": pts}, [p[0] for p in pts])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default="build")
    ap.add_argument("--work", default="bench/work")
    ap.add_argument("--results", default="bench/RESULTS.md")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--tasks", type=int, default=5, help="tasks per cell for nlp")
    ap.add_argument("--ga-tasks", type=int, default=5, help="tasks per cell for the GA (of the same tasks)")
    ap.add_argument("--ga-time", type=float, default=20.0, help="GA time limit per task (s)")
    ap.add_argument("--smoke", action="store_true", help="two tasks, both methods: checks the script works")
    ap.add_argument("--replot", action="store_true", help="redraw the scaling plots from RESULTS.md's tables")
    a = ap.parse_args()
    if a.replot:
        replot(a.results)
        return
    bin_ = modsynth_binary(a.build)
    os.makedirs(a.work, exist_ok=True)
    t_start = time.time()
    lines = []
    P = lines.append
    plan_times = []

    def cell(dirname, ntasks, **gen_kw):
        tasks = gen(bin_, os.path.join(a.work, dirname), count=ntasks, **gen_kw)
        nlp = [solve(bin_, t, t[:-5] + ".nlp", "nlp", a.threads) for t in tasks]
        ga = [solve(bin_, t, t[:-5] + ".ga", "ga", a.threads, a.ga_time) for t in tasks[:a.ga_tasks]]
        for r in nlp:
            plan_times.extend(r["plan"])
        return nlp, ga

    if a.smoke:
        nlp, ga = cell("smoke", 1, dof=2, points=3, seed=1)
        if not (ok(nlp[0]) and ga and ga[0]["status"] in ("solved", "partial", "timeout", "exhausted", "infeasible")):
            sys.exit("smoke run failed: %s %s" % (nlp, ga))
        print("smoke: nlp %s in %.2f s, ga %s in %.2f s" % (nlp[0]["status"], nlp[0]["time"], ga[0]["status"], ga[0]["time"]))
        return

    P("# Results: modsynth beside the GA baseline and the papers' figures\n")
    P("Generated by `python3 bench/paper_tables.py --tasks %d --ga-tasks %d --ga-time %g --threads %d` on %s "
      "(%s, %d cores). Every number below is what that run measured; the papers' rows are "
      "their published figures on their machines (a 3.6 GHz desktop for Campos et al., a 4-core i5 "
      "for Whitman & Choset), so ratios are indicative. `nlp` is modsynth's method, `ga` the baseline "
      "of Campos et al. Sec. IV-A (`modsynth synth --method ga`, time limit %g s per task; theirs had "
      "10 min for Table I and 60 min for Table II). \"ok\" = solved, and verified by `modsynth verify` "
      "(targets and the whole trajectory, from the URDF); Table I also requires no more joints than "
      "the generating arm. Times are result.json's `time_s`: the whole run, every DoF level tried, "
      "trajectory planning included.\n" % (a.tasks, a.ga_tasks, a.ga_time, a.threads, platform.node(),
                                            platform.processor() or platform.machine(), os.cpu_count(),
                                            a.ga_time))
    P("## Table I: random dh arms, no obstacles\n")
    P("| points | DoF | nlp ok | nlp median s | nlp range s | ga ok | ga median s | Sketch (paper) | GA (paper) | nlp / Sketch | nlp / GA (paper) |")
    P("| ---: | ---: | ---: | ---: | --- | ---: | ---: | --- | --- | ---: | ---: |")
    for pts in (3, 6, 9):
        for dof in (2, 3, 4):
            nlp, ga = cell("t1-%d-%d" % (pts, dof), a.tasks, dof=dof, points=pts, seed=100 * pts + 10 * dof)
            s, med, rng = stats(nlp, dof)
            gs, gmed, _ = stats(ga, dof)
            ss, st, gp, gt = PAPER_T1[(pts, dof)]
            P("| %d | %d | %s | %s | %s | %s | %s | %d %%, %.1f s | %d %%, %.1f s | %s | %s |" %
              (pts, dof, s, med, rng, gs, gmed, ss, st, gp, gt, ratio(med, st), ratio(med, gt)))
            print(lines[-1], flush=True)
    P("\n## Table II: 3 DoF, 5 points, one sphere near the generating arm\n")
    P("| radius m | nlp ok | nlp median s | nlp range s | ga ok | ga median s | Sketch (paper) | GA (paper) | nlp / Sketch |")
    P("| ---: | ---: | ---: | --- | ---: | ---: | --- | --- | ---: |")
    for r in (0.2, 0.4, 0.6, 0.8, 1.0):
        nlp, ga = cell("t2-%g" % r, a.tasks, dof=3, points=5, spheres=1, radius=r, seed=int(1000 * r))
        s, med, rng = stats(nlp)
        gs, gmed, _ = stats(ga)
        sk, gp = PAPER_T2[r]
        P("| %.1f | %s | %s | %s | %s | %s | %.1f s | %s | %s |" % (r, s, med, rng, gs, gmed, sk,
                                                                  "%.1f s" % gp if gp else "failed", ratio(med, sk)))
        print(lines[-1], flush=True)
    P("\n## Several spheres (Campos et al. Fig. 4)\n")
    P("| task | nlp ok | nlp median s | nlp range s | ga ok | ga median s |")
    P("| --- | ---: | ---: | --- | ---: | ---: |")
    for pts, n, r in ((5, 2, 0.2), (3, 5, 0.15)):
        nlp, ga = cell("sph-%d-%d" % (pts, n), a.tasks, dof=3, points=pts, spheres=n, radius=r, seed=7 + n)
        s, med, rng = stats(nlp)
        gs, gmed, _ = stats(ga)
        P("| 3 DoF, %d points, %d spheres r = %.2f | %s | %s | %s | %s | %s |" % (pts, n, r, s, med, rng, gs, gmed))
        print(lines[-1], flush=True)
    P("\n## HEBI tasks (data/tasks)\n")
    P("| task | nlp | nlp s | ga | ga s | paper |")
    P("| --- | --- | ---: | --- | ---: | --- |")
    for t, paper in (("hebi-wearable", "fmincon, 8 seeds: 1.8 min (%.3g x nlp)"), ("hebi-square-4", "-")):
        task = os.path.join("data", "tasks", t + ".yaml")
        rn = solve(bin_, task, os.path.join(a.work, t + ".nlp"), "nlp", a.threads)
        rg = solve(bin_, task, os.path.join(a.work, t + ".ga"), "ga", a.threads, a.ga_time)
        plan_times.extend(rn["plan"])
        pp = paper % (PAPER_WEARABLE_FMINCON_S / rn["time"]) if "%" in paper else paper
        P("| %s | %s%s | %.2f | %s%s | %.2f | %s |" % (t, rn["status"], "" if rn["verified"] else " (not verified)",
                                                       rn["time"], rg["status"], "" if rg["verified"] else " (not verified)",
                                                       rg["time"], pp))
        print(lines[-1], flush=True)

    P("\n## Trajectory planning per segment (nlp runs above)\n")
    if plan_times:
        pt = sorted(plan_times)
        q = lambda f: pt[min(len(pt) - 1, int(f * len(pt)))]
        P("%d segments: median %.4f s, 10th-90th percentile %.4f-%.4f s, max %.3f s. A segment is first tried "
          "as the NLP's own waypoints, then as a straight move to the target (or a 2 pi wrap of it), then "
          "planned with RRTConnect; every motion is checked by conservative advancement and the final "
          "path again with FCL. RRTConnect itself is limited to `iterations_per_segment` (2000) iterations; the straight-move "
          "attempts, shortcutting and the final FCL pass come on top of it, and near obstacles the "
          "conservative steps are short, which is where the slowest segments spend their time.\n"
          % (len(pt), statistics.median(pt), q(0.1), q(0.9), pt[-1]))

    P("## Scaling\n")
    P("Three tasks per point, nlp only, time limit 120 s. The targets series solves each task as gen-tasks "
      "writes it (bounded synthesis from 2 joints); the joints series rewrites `dof` to the generating arm's "
      "joint count, so the time is that of n joints alone. Labels on the plots give the share solved and "
      "verified.\n")
    series_t, series_j = {"nlp": []}, {"nlp": []}
    xs_t, xs_j = [3, 5, 10, 20, 35, 50], [2, 3, 4, 5, 6, 7]
    P("| targets (3 DoF) | ok | median s | range s |")
    P("| ---: | ---: | ---: | --- |")
    for n in xs_t:
        tasks = gen(bin_, os.path.join(a.work, "sc-t-%d" % n), count=3, dof=3, points=n, seed=5000 + n)
        rows = [solve(bin_, t, t[:-5] + ".nlp", "nlp", a.threads, 120) for t in tasks]
        s, med, rng = stats(rows)
        series_t["nlp"].append((n, float(med), sum(ok(r) for r in rows) / len(rows)))
        P("| %d | %s | %s | %s |" % (n, s, med, rng))
        print(lines[-1], flush=True)
    P("\n| joints (6 points) | ok | median s | range s |")
    P("| ---: | ---: | ---: | --- |")
    for n in xs_j:
        tasks = gen(bin_, os.path.join(a.work, "sc-j-%d" % n), count=3, dof=n, points=6, seed=6000 + n)
        for t in tasks:  # solve with the generating DoF only
            text = open(t).read().replace("dof: {min: 2, max: %d}" % max(4, n), "dof: {min: %d, max: %d}" % (n, n))
            open(t, "w").write(text)
        rows = [solve(bin_, t, t[:-5] + ".nlp", "nlp", a.threads, 120) for t in tasks]
        s, med, rng = stats(rows)
        series_j["nlp"].append((n, float(med), sum(ok(r) for r in rows) / len(rows)))
        P("| %d | %s | %s | %s |" % (n, s, med, rng))
        print(lines[-1], flush=True)
    here = os.path.dirname(os.path.abspath(a.results))
    svg_plot(os.path.join(here, "scaling_targets.svg"), "time against the number of targets (3-DoF dh tasks)",
             "targets", series_t, xs_t)
    svg_plot(os.path.join(here, "scaling_joints.svg"), "time against the number of joints (6-point dh tasks)",
             "joints", series_j, xs_j)
    P("\n![time against targets](scaling_targets.svg)\n\n![time against joints](scaling_joints.svg)\n")
    P("Whole run: %.0f s." % (time.time() - t_start))
    open(a.results, "w").write("\n".join(lines) + "\n")
    print("wrote", a.results)


if __name__ == "__main__":
    main()

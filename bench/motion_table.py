#!/usr/bin/env python3
"""The motion and path figures of result folders, as a Markdown table (bench/MOTION.md).

usage: motion_table.py OUTDIR [OUTDIR ...]   (folders without a result.json are skipped)
"""
import json
import os
import sys

print("| task | status | joints | motion (s) | max speed / limit | max accel / limit | max torque / limit | tool path (m) | tour (m) | ratio | rows |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
for outdir in sys.argv[1:]:
    if not os.path.isfile(os.path.join(outdir, "result.json")):
        continue  # e.g. the folder of generated task files beside the results
    r = json.load(open(os.path.join(outdir, "result.json")))
    for d in r["designs"]:
        m = d["motion"]
        print(f"| {r['task']} | {r['status']} | {d['dof']} | {m['duration_s']:.2f} | {m['max_speed_ratio']:.3f} | "
              f"{m['max_acceleration_ratio']:.3f} | {m.get('max_torque_ratio', 0.0):.3f} | {d['tool_path_length']:.3f} | {d['target_tour_length']:.3f} | "
              f"{d['path_length_ratio'] if d['path_length_ratio'] is not None else float('nan'):.2f} | "
              f"{d['trajectory_rows']} |")

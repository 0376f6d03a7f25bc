#!/usr/bin/env python3
"""pinocchio's rnea against modsynth's inverse dynamics on random arms (dynamics_samples).

For every arm of OUTDIR/samples.json: pinocchio builds the model from its URDF and its
rnea at each sample (q, dq, ddq) must give the torques modsynth computed from the chain,
within 1e-4 of max(1, |tau|) N m (the URDF keeps 6 significant digits).

usage: rnea_check.py OUTDIR
"""
import json
import os
import sys

import numpy as np
import pinocchio as pin


def main(outdir):
    arms = json.load(open(os.path.join(outdir, "samples.json")))
    failed, worst = 0, 0.0
    for arm in arms:
        model = pin.buildModelFromUrdf(os.path.join(outdir, arm["urdf"]))
        data = model.createData()
        qi = [model.joints[model.getJointId(j)].idx_q for j in arm["joint_names"]]
        vi = [model.joints[model.getJointId(j)].idx_v for j in arm["joint_names"]]
        for s in arm["samples"]:
            q, v, a = np.zeros(model.nq), np.zeros(model.nv), np.zeros(model.nv)
            q[qi], v[vi], a[vi] = s["q"], s["dq"], s["ddq"]
            tau = pin.rnea(model, data, q, v, a)[vi]
            err = np.abs(tau - np.array(s["tau"])) / np.maximum(1.0, np.abs(tau))
            worst = max(worst, float(err.max()))
            if err.max() > 1e-4:
                failed += 1
                print(f"FAIL {arm['urdf']}: pinocchio {np.round(tau, 6)}, modsynth {np.round(s['tau'], 6)}")
    n = sum(len(a["samples"]) for a in arms)
    print(f"rnea_check: {len(arms)} arms, {n} samples, {failed} failed, worst relative difference {worst:.2e}")
    return 1 if failed or n == 0 else 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1]))

#!/usr/bin/env python3
"""Whether two result folders hold the same result: result.json alike apart from wall
times and the thread count, a CoBRA solution apart from the run's date, time and
processor, every other file (but the manifest) byte for byte.
  same_result.py A B   (exit 0 same; 1 with the first differences on stdout)"""
import json
import os
import re
import sys

REPORTED = re.compile(r"(^|_)time(_|$)|_s$|^threads$|^time_limited$")
RUN_FIELDS = {"date", "computationTime", "processorName"}  # of design_K.cobra.json


def strip(o):
    if isinstance(o, dict):
        return {k: strip(v) for k, v in o.items() if not REPORTED.search(k)}
    if isinstance(o, list):
        return [strip(v) for v in o]
    return o


def differences(x, y, path=""):
    if type(x) is not type(y) or (not isinstance(x, (dict, list)) and x != y):
        yield f"{path or '/'}: {str(x)[:120]} | {str(y)[:120]}"
    elif isinstance(x, dict):
        for k in sorted(set(x) | set(y)):
            if x.get(k) != y.get(k):
                yield from differences(x.get(k), y.get(k), f"{path}/{k}")
    elif isinstance(x, list):
        if len(x) != len(y):
            yield f"{path}: {len(x)} items | {len(y)} items"
        for i, (p, q) in enumerate(zip(x, y)):
            yield from differences(p, q, f"{path}[{i}]")


def main(a, b):
    found = []
    names = set(os.listdir(a)) | set(os.listdir(b))
    for name in sorted(names - {".modsynth-files"}):
        pa, pb = os.path.join(a, name), os.path.join(b, name)
        if not (os.path.isfile(pa) and os.path.isfile(pb)):
            found.append(f"{name}: only in one folder")
        elif name == "result.json":
            with open(pa) as fa, open(pb) as fb:
                found += [f"result.json{d}" for d in differences(strip(json.load(fa)), strip(json.load(fb)))]
        elif name.endswith(".cobra.json"):
            with open(pa) as fa, open(pb) as fb:
                x, y = ({k: v for k, v in json.load(f).items() if k not in RUN_FIELDS} for f in (fa, fb))
            found += [f"{name}{d}" for d in differences(x, y)]
        elif open(pa, "rb").read() != open(pb, "rb").read():
            found.append(f"{name}: the bytes differ")
    for line in found[:10]:
        print(line)
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))

"""Shared by the bench scripts: where the binary is, what CPU ran them, and one synth
run re-checked by `modsynth verify`."""
import json
import os
import platform
import subprocess


def modsynth_binary(build):
    return os.path.join(build, "apps", "modsynth", "modsynth")


def cpu_model():
    """/proc/cpuinfo's model name, else what platform knows."""
    try:
        return next(l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name"))
    except (OSError, StopIteration):
        return platform.processor() or platform.machine()


def synth_and_verify(bin_, task, out, args=(), env=None):
    """`modsynth synth TASK -o OUT --quiet ARGS`, then `modsynth verify TASK OUT`: the
    result.json it wrote (None when it wrote none) and verify's exit status (None then)."""
    subprocess.run([bin_, "synth", task, "-o", out, "--quiet", *args], env=env,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    path = os.path.join(out, "result.json")
    if not os.path.exists(path):
        return None, None
    result = json.load(open(path))
    verify = subprocess.run([bin_, "verify", task, out], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return result, verify.returncode

"""Shared by the bench scripts: where the binary is, and what CPU ran them."""
import os
import platform


def modsynth_binary(build):
    return os.path.join(build, "apps", "modsynth", "modsynth")


def cpu_model():
    """/proc/cpuinfo's model name, else what platform knows."""
    try:
        return next(l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name"))
    except (OSError, StopIteration):
        return platform.processor() or platform.machine()

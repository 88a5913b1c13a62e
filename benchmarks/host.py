"""The machine a benchmark ran on, for its header: CPU model, cores, load average and versions. Standard
library only, so that the benchmarks with their own environment (LAMMPS) use it too."""

from __future__ import annotations

import os
import platform


def machine(versions: dict[str, str]) -> str:
    """``"<CPU model>, <n> cores, load <1, 5, 15 min>, Python <v>, <name> <v>, ..."``."""
    cpu = platform.processor() or "unknown cpu"
    try:
        with open("/proc/cpuinfo") as fh:
            cpu = next(line.split(":", 1)[1].strip() for line in fh if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    try:
        load = " ".join(f"{x:.2f}" for x in os.getloadavg())
    except OSError:
        load = "?"
    extra = "".join(f", {name} {v}" for name, v in versions.items())
    return f"{cpu}, {os.cpu_count()} cores, load {load}, Python {platform.python_version()}{extra}"

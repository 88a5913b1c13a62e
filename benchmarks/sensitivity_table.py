"""The sensitivity study's table (results/sensitivity/sensitivity.nc, or a file of the same form) as the
Markdown rows of docs/paper.md: per variant, P_1/2 with its credible and profile intervals, its shift from
the config's own, the logistic width, whether it moves the threshold, the scan's pulses and CPU time.

    python benchmarks/sensitivity_table.py [results/sensitivity/sensitivity.nc]
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT / "src")]    # this tree's grains first

from grains import io


def rows(study) -> list[str]:
    out = ["| choice | value | P_1/2 | credible interval | profile interval | shift | w | moves it | pulses "
           "(resolved to the asked width) | CPU s |", "|---|---|---|---|---|---|---|---|---|---|"]
    for v in study.variant.values:
        r = study.sel(variant=v)
        choice = str(r.choice.values) or "this config"
        moved = "yes" if bool(r.moved) else "no"
        out.append(f"| {choice} | {r.value.values} | {float(r.P_half):.2f} | [{float(r.posterior_low):.2f}, "
                   f"{float(r.posterior_high):.2f}] | [{float(r.P_half_low):.2f}, {float(r.P_half_high):.2f}] | "
                   f"{float(r.P_half_shift):+.2f} | {float(r.w):.2f} | {moved} | {int(r.pulses)} "
                   f"({'yes' if bool(r.resolved) else 'no'}) | {float(r.cpu_s):.0f} |")
    return out


if __name__ == "__main__":
    path = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "results" / "sensitivity" / "sensitivity.nc"
    print("\n".join(rows(io.read(path))))

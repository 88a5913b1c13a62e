"""What each rule of a finished run cost, from the run's own records: Snakemake's per-job benchmarks
(``results/benchmarks/<rule>/*.tsv``: wall seconds, CPU seconds, peak RSS) and the ``cost`` attribute
of the DEM outputs (grain-steps, CPU seconds: the grain-steps per CPU second the jobs logged). Prints
one row per rule (jobs, wall and CPU seconds summed, the longest job, peak RSS, grain-steps/s), the
totals, and the machine; where the run holds the sensitivity study's jobs, the CPU time of each variant
(its packings, its scan's chains, designs and threshold, its series) and of each choice. Asserts nothing.

    python benchmarks/run_costs.py [--results results]
"""

from __future__ import annotations

import argparse
import csv
import json
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT / "src"), str(Path(__file__).resolve().parent)]    # this tree's grains first

from dem_throughput import commit, machine

from grains import io

# the DEM outputs whose ``cost`` attribute records what their job integrated
DEM_OUTPUTS = {"make_packing": "packing/*.nc", "run_single_pulse": "pulses/single/*/*.nc",
               "run_pulse_series": "pulses/series/*/*_summary.nc", "run_amplitude_sweep": "pulses/sweep/*_summary.nc",
               "run_scan_chain": "scan/*/P*/*.nc"}


def benchmarks(results: Path) -> dict[str, list[dict]]:
    out = {}
    for tsv in sorted((results / "benchmarks").glob("*/*.tsv")):
        with open(tsv) as fh:
            rows = list(csv.DictReader(fh, delimiter="\t"))
        out.setdefault(tsv.parent.name, []).extend(rows)
    return out


# a sensitivity job's benchmark file: <variant>[_round<r>[_P<amplitude>]][_seed<k>].tsv
VARIANT_JOB = re.compile(r"(?P<variant>.+?)(?:_round\d+(?:_P[\d.]+)?)?(?:_seed\d+)?")
STUDY_PARTS = {"sensitivity_packing": "packings", "sensitivity_chain": "scan", "sensitivity_design": "scan",
               "sensitivity_threshold": "scan", "sensitivity_series": "series"}


def study_costs(results: Path) -> dict[str, dict[str, float]]:
    """{variant: {"packings", "scan", "series": CPU s}} of the sensitivity study's jobs in ``results``."""
    out = {}
    for rule, part in STUDY_PARTS.items():
        for tsv in sorted((results / "benchmarks" / rule).glob("*.tsv")):
            variant = VARIANT_JOB.fullmatch(tsv.stem)["variant"]
            with open(tsv) as fh:
                cpu = sum(float(r["cpu_time"]) for r in csv.DictReader(fh, delimiter="\t"))
            row = out.setdefault(variant, dict.fromkeys(("packings", "scan", "series"), 0.0))
            row[part] += cpu
    return out


def print_study_costs(costs: dict[str, dict[str, float]]) -> None:
    print("\n| variant | packings CPU s | scan CPU s | series CPU s | all CPU s | core-h |")
    print("|---|---|---|---|---|---|")
    choices = {}
    for variant, row in sorted(costs.items()):
        total, choice = sum(row.values()), variant.split("-")[0]
        choices[choice] = choices.get(choice, 0.0) + total
        print(f"| {variant} | {row['packings']:.0f} | {row['scan']:.0f} | {row['series']:.0f} | {total:.0f} | "
              f"{total / 3600:.2f} |")
    print(f"| all | | | | {sum(choices.values()):.0f} | {sum(choices.values()) / 3600:.2f} |")
    print("\n| choice | CPU s | core-h |\n|---|---|---|")
    for choice, total in choices.items():
        print(f"| {choice} | {total:.0f} | {total / 3600:.2f} |")


def grain_steps_per_s(results: Path, rule: str) -> str:
    if rule not in DEM_OUTPUTS:
        return ""
    steps = cpu = 0.0
    for path in results.glob(DEM_OUTPUTS[rule]):
        cost = io.read(path).attrs.get("cost")
        if cost:
            c = json.loads(cost)
            steps, cpu = steps + c["grain_steps"], cpu + c["cpu_s"]
    return f"{steps / cpu:.3g}" if cpu else ""


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--results", type=Path, default=ROOT / "results")
    args = ap.parse_args()
    print(f"commit {commit()}, {machine()}\n")
    print("| rule | jobs | wall s (sum) | longest job s | CPU s (sum) | peak RSS MB | grain-steps / CPU s |")
    print("|---|---|---|---|---|---|---|")
    wall = cpu = 0.0
    for rule, rows in sorted(benchmarks(args.results).items(), key=lambda kv: -sum(float(r["s"]) for r in kv[1])):
        s = [float(r["s"]) for r in rows]
        c = [float(r["cpu_time"]) for r in rows]
        rss = max(float(r["max_rss"]) for r in rows)
        wall, cpu = wall + sum(s), cpu + sum(c)
        print(f"| {rule} | {len(rows)} | {sum(s):.0f} | {max(s):.0f} | {sum(c):.0f} | {rss:.0f} | "
              f"{grain_steps_per_s(args.results, rule)} |")
    print(f"| all | | {wall:.0f} | | {cpu:.0f} | | |")
    costs = study_costs(args.results)
    if costs:
        print_study_costs(costs)


if __name__ == "__main__":
    main()

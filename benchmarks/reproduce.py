"""Reproduce a committed record without needing its bits: rerun its config (or read a run already made)
and hold each of its summary numbers (every series' unjamming count, the threshold, <C>, sd(dPi), P+ and
P-) against the record's, with grains.reproduction's intervals and verdicts. Prints one line per number
and the tally; exits 1 where a number differs or is missing.

    python benchmarks/reproduce.py --config config/config.yaml --run /tmp/rerun    # reruns it (make run's cost)
    python benchmarks/reproduce.py --config config/config.yaml --results results   # after make run

--run runs Snakemake on this checkout's workflow with the working directory given (its results/ land
there, the committed record is left alone); the record is the config's publish.folder.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT / "src")]    # this tree's grains first

from grains import config as grains_config
from grains import io, reproduction


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--config", type=Path, action="append", required=True,
                    help="the record's config; repeated, layered as Snakemake's --configfile")
    where = ap.add_mutually_exclusive_group(required=True)
    where.add_argument("--run", type=Path, help="rerun the config with this working directory first")
    where.add_argument("--results", type=Path, help="a run's results folder, made already")
    ap.add_argument("--cores", type=int, default=2)
    args = ap.parse_args()
    config = grains_config.load(*args.config)
    if "publish" not in config:
        ap.error(f"{args.config[-1]}: no publish section, so no record to compare with")
    record = ROOT / config["publish"]["folder"]
    if not (record / "provenance.nc").is_file():
        ap.error(f"publish.folder = {config['publish']['folder']}: {record} holds no committed record "
                 f"(no provenance.nc) to compare with")
    results = args.results
    if results is not None and not results.is_dir():
        ap.error(f"--results {results}: no such folder")
    if args.run is not None:
        args.run.mkdir(parents=True, exist_ok=True)
        subprocess.run([str(Path(sys.executable).with_name("snakemake")), "--cores", str(args.cores),
                        "--snakefile", str(ROOT / "Snakefile"), "--directory", str(args.run),
                        "--configfile", *map(str, (c.resolve() for c in args.config))], check=True)
        results = args.run / "results"
    for name, folder in (("record", record), ("rerun", results)):
        provenance = folder / "provenance.nc" if (folder / "provenance.nc").is_file() else None
        machine = io.read(provenance).attrs if provenance else io.machine()
        print(f"{name}: {folder} ({machine.get('cpu_model', 'machine not recorded')}, "
              f"numpy SIMD {machine.get('cpu_simd', 'not recorded')})")
    rows = reproduction.compare(record, results)
    print(reproduction.table(rows))
    sys.exit(1 if any(r[3] in ("differs", "missing") for r in rows) else 0)


if __name__ == "__main__":
    main()

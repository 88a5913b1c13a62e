"""Command-line twin of the workflow stages: ``python -m grains STAGE ...``.

Each stage reads a config file (validated like the workflow's) and writes one netCDF file, e.g.

    python -m grains packing --config config/config.yaml --seed 1 --threads 2 results/packing/seed1.nc
"""

from __future__ import annotations

import argparse
import logging
import sys

from grains import config as config_mod
from grains import io, stages


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="grains", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="stage", required=True)
    p = sub.add_parser("packing", help="rain and settle one packing")
    p.add_argument("output")
    p.add_argument("--config", required=True)
    p.add_argument("--seed", type=int, required=True)
    p.add_argument("--threads", type=int, default=1)
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, stream=sys.stderr, format="%(asctime)s %(message)s")
    cfg = config_mod.load(args.config)
    if args.stage == "packing":
        ds = stages.packing(cfg["dem"], cfg["packing"], seed=args.seed, threads=args.threads)
        io.write(ds, args.output)
    return 0

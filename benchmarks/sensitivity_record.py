"""The committed record of the sensitivity study (benchmarks/records/sensitivity/), rebuilt from its
per-variant thresholds: the table of every variant of benchmarks/sensitivity_measured.yaml (the
workflow's `sensitivity` stage, the same code and parameters as its rule), its figure, and Fig. 7's
statistics at each moving variant's own threshold, gathered from the statistics files the study's runs
wrote (each run's `results/sensitivity/statistics.nc`, copied beside the thresholds).

The study was measured in parts, one `snakemake --cores 2 sensitivity` per part; each part's
`results/sensitivity/<variant>/threshold.nc` is copied to `<variant>-threshold.nc` here, and the main
scan's `results/scan/threshold.nc` to `base-threshold.nc`. A part's main scan must be the record's (the
same P_1/2 and intervals: same config, same numbers), or the parts are not one study.

    python benchmarks/sensitivity_record.py [--statistics statistics-part2.nc ...]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT / "src")]    # this tree's grains first

import numpy as np
import xarray as xr

from grains import config as grains_config
from grains import io, stages, variants

RECORD = ROOT / "benchmarks" / "records" / "sensitivity"
CONFIGS = (ROOT / "config" / "config.yaml", ROOT / "benchmarks" / "sensitivity_measured.yaml")


def thresholds(config: dict) -> list[Path]:
    """The record's threshold files in the study's order: the main scan's, then each variant's."""
    files = [RECORD / f"{name}-threshold.nc" for name in (variants.BASE, *variants.variants(config))]
    missing = [f.name for f in files if not f.is_file()]
    if missing:
        raise SystemExit(f"{RECORD}: no {', '.join(missing)}; copy each part's threshold.nc here first")
    return files


def gathered_statistics(parts: list[Path]) -> xr.Dataset:
    """The statistics files of the study's parts as one, the config's own row once: every part's own row
    must be the same series' (equal statistics), or the parts did not share the main workflow."""
    data = [io.read(p) for p in parts]
    first = data[0].sel(variant=[variants.BASE])
    for path, ds in zip(parts[1:], data[1:]):
        other = ds.sel(variant=[variants.BASE])
        for name in ("C_mean", "C_sd", "dPi_sd", "P_DEM"):
            if not np.allclose(first[name].values, other[name].values, rtol=1e-12, atol=0):
                raise SystemExit(f"{path}: its config's own {name} differs from {parts[0]}'s; not one study")
    rows = [data[0]] + [ds.drop_sel(variant=variants.BASE) for ds in data[1:]]
    names = [str(v) for ds in rows for v in ds.variant.values]
    twice = sorted({v for v in names if names.count(v) > 1})
    if twice:
        raise SystemExit(f"{', '.join(twice)}: in more than one part's statistics; give each part once")
    out = xr.concat(rows, "variant", data_vars="minimal", coords="minimal", combine_attrs="override")
    out.attrs["parts"] = ", ".join(p.name for p in parts)
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--statistics", nargs="*", type=Path, default=[],
                        help="further parts' statistics files, gathered into statistics.nc after its own rows")
    args = parser.parse_args()
    config = grains_config.load(*CONFIGS)
    table = RECORD / "sensitivity.nc"
    stage, files = stages.stage("sensitivity"), thresholds(config)
    stages.run(stage.name, {"thresholds": [str(f) for f in files]}, [str(table)], stage.params(config), {})
    with tempfile.TemporaryDirectory() as tmp:
        stages.plot("fig_sensitivity", [str(table)], Path(tmp) / "fig.pdf", RECORD / "fig_sensitivity.png")
    if args.statistics:
        gathered = gathered_statistics([RECORD / "statistics.nc", *args.statistics])
        io.write(gathered, RECORD / "statistics.nc")
    print(f"{table}: {table.stat().st_size} bytes, {len(files)} rows")


if __name__ == "__main__":
    main()

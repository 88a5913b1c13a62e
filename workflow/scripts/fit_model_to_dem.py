import json
from pathlib import Path

from grains import io
from grains.model import dem_fit

with io.logging_to(snakemake.log[0]):
    summaries = {Path(p).parent.name: io.read(p) for p in snakemake.input.summaries}
    ds = dem_fit.fit_stage(summaries, [io.read(p) for p in snakemake.input.sweeps], json.loads(snakemake.params.fit))
    io.write(ds, snakemake.output[0], attrs={"code": snakemake.params.code})

import json

from grains import io
from grains.analysis import series

with io.logging_to(snakemake.log[0]):
    maps = {regime: io.read(snakemake.input[regime]) for regime in series.REGIMES}
    cfg, regimes = json.loads(snakemake.params.statistics), json.loads(snakemake.params.regimes)
    io.write(series.map_statistics_stage(maps, cfg, regimes), snakemake.output[0], attrs={"code": snakemake.params.code})

import json

from grains import io
from grains.analysis import series

with io.logging_to(snakemake.log[0]):
    dem, maps_cfg = json.loads(snakemake.params.dem), json.loads(snakemake.params.maps)
    ds = series.stress_maps_stage(io.read(snakemake.input.rest), io.read(snakemake.input.summary), dem, maps_cfg)
    io.write(ds, snakemake.output[0], attrs={"code": snakemake.params.code})

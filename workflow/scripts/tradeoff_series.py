import json

from grains import io
from grains.tradeoff import study

with io.logging_to(snakemake.log[0]):
    ds = study.series_stage(io.read(snakemake.input.packing), json.loads(snakemake.params.setting),
                            float(snakemake.params.P_DEM), int(snakemake.params.n_pulses),
                            json.loads(snakemake.params.maps), json.loads(snakemake.params.label),
                            threads=snakemake.threads)
    io.write(ds, snakemake.output[0], attrs={"code": snakemake.params.code})

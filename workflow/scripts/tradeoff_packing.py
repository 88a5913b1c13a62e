import json

from grains import io
from grains.tradeoff import study

with io.logging_to(snakemake.log[0]):
    ds = study.packing_stage(json.loads(snakemake.params.setting), int(snakemake.params.seed),
                             json.loads(snakemake.params.label), threads=snakemake.threads)
    io.write(ds, snakemake.output[0], attrs={"code": snakemake.params.code})

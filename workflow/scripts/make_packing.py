import json

from grains import io, stages

with io.logging_to(snakemake.log[0]):
    ds = stages.packing(json.loads(snakemake.params.dem), json.loads(snakemake.params.packing),
                        seed=int(snakemake.wildcards.seed), threads=snakemake.threads)
    io.write(ds, snakemake.output[0])

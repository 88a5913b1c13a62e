import json

from grains import io, stages

with io.logging_to(snakemake.log[0]):
    io.write(stages.force_field(json.loads(snakemake.params.dem)), snakemake.output[0],
             attrs={"code": snakemake.params.code})

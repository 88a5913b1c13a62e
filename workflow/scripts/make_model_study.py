import json

from grains import io, stages

with io.logging_to(snakemake.log[0]):
    out = stages.model_study(json.loads(snakemake.params.model))
    for ds, path in zip(out, (snakemake.output.parameters, snakemake.output.distributions)):
        io.write(ds, path, attrs={"code": snakemake.params.code})

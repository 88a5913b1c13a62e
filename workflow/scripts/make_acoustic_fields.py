import json

from grains import io, stages

with io.logging_to(snakemake.log[0]):
    out = stages.acoustic_fields(json.loads(snakemake.params.acoustics))
    for ds, path in zip(out, (snakemake.output.profiles, snakemake.output.forces)):
        io.write(ds, path, attrs={"code": snakemake.params.code})

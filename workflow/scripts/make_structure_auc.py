import json

from grains import io
from grains.analysis import series

with io.logging_to(snakemake.log[0]):
    ds = series.structure_stage(io.read(snakemake.input.rest), io.read(snakemake.input.summary),
                                json.loads(snakemake.params.statistics))
    io.write(ds, snakemake.output[0], attrs={"code": snakemake.params.code})

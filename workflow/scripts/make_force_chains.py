import json

from grains import io
from grains.analysis import series

with io.logging_to(snakemake.log[0]):
    ds = series.force_chains_stage(io.read(snakemake.input[0]), json.loads(snakemake.params.dem),
                                   json.loads(snakemake.params.chains))
    io.write(ds, snakemake.output[0], attrs={"code": snakemake.params.code})

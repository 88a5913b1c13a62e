from grains import io
from grains.analysis import maps

with io.logging_to(snakemake.log[0]):
    ds = maps.mean_map(io.read(snakemake.input[0]))
    io.write(ds, snakemake.output[0], attrs={**io.provenance(title="Mean pressure map"), "code": snakemake.params.code})

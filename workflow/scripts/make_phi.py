from pathlib import Path

from grains import io
from grains.analysis import fluidized

with io.logging_to(snakemake.log[0]):
    summaries = {Path(p).parent.name: io.read(p) for p in snakemake.input}
    ds = fluidized.fraction_against_amplitude(summaries)
    io.write(ds, snakemake.output[0], attrs=io.provenance({"inputs": list(snakemake.input)}, title="phi(P_DEM)"))

from grains import io
from grains.figures import fig2_packing, style

with io.logging_to(snakemake.log[0]), style.context():
    fig = fig2_packing.build(io.read(snakemake.input.packing), io.read(snakemake.input.field))
    style.save(fig, snakemake.output.pdf, snakemake.output.png)

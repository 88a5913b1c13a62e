from grains import io
from grains.figures import fig_tradeoff, style

with io.logging_to(snakemake.log[0]), style.context():
    fig = fig_tradeoff.build(io.read(snakemake.input.table), io.read(snakemake.input.statistics))
    style.save(fig, snakemake.output.pdf, snakemake.output.png)

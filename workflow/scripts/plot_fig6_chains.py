from grains import io
from grains.figures import fig6_chains, style

with io.logging_to(snakemake.log[0]), style.context():
    fig = fig6_chains.build(io.read(snakemake.input.chains), io.read(snakemake.input.mean))
    style.save(fig, snakemake.output.pdf, snakemake.output.png)

from grains import io
from grains.figures import fig4_intermittency, style

with io.logging_to(snakemake.log[0]), style.context():
    inp = snakemake.input
    fig = fig4_intermittency.build(io.read(inp.summary), io.read(inp.phi), io.read(inp.model))
    style.save(fig, snakemake.output.pdf, snakemake.output.png)

from grains import io
from grains.figures import fig5_hysteresis, style

with io.logging_to(snakemake.log[0]), style.context():
    fig = fig5_hysteresis.build(io.read(snakemake.input[0]))
    style.save(fig, snakemake.output.pdf, snakemake.output.png)

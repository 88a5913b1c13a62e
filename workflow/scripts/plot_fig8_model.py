from grains import io
from grains.figures import fig8_model, style

with io.logging_to(snakemake.log[0]), style.context():
    fig = fig8_model.build(io.read(snakemake.input.sequence), io.read(snakemake.input.cycle))
    style.save(fig, snakemake.output.pdf, snakemake.output.png)

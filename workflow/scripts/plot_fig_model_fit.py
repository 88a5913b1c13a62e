from grains import io
from grains.figures import fig_model_fit, style

with io.logging_to(snakemake.log[0]), style.context():
    fig = fig_model_fit.build(io.read(snakemake.input[0]))
    style.save(fig, snakemake.output.pdf, snakemake.output.png)

from grains import io
from grains.figures import fig_model_study, style

with io.logging_to(snakemake.log[0]), style.context():
    fig = fig_model_study.build(io.read(snakemake.input.parameters), io.read(snakemake.input.distributions))
    style.save(fig, snakemake.output.pdf, snakemake.output.png)

from grains import io
from grains.figures import fig1_profiles, style

with io.logging_to(snakemake.log[0]), style.context():
    fig = fig1_profiles.build(io.read(snakemake.input[0]))
    style.save(fig, snakemake.output.pdf, snakemake.output.png)

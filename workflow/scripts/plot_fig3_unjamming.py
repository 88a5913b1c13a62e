from grains import io
from grains.figures import fig3_unjamming, style

with io.logging_to(snakemake.log[0]), style.context():
    fig = fig3_unjamming.build([io.read(path) for path in snakemake.input])
    style.save(fig, snakemake.output.pdf, snakemake.output.png)

from grains import io
from grains.analysis import series
from grains.figures import fig7_stats, style

with io.logging_to(snakemake.log[0]), style.context():
    stats = io.read(snakemake.input[0])
    fig = fig7_stats.build(*(series.regime_statistics(stats, regime) for regime in series.REGIMES))
    style.save(fig, snakemake.output.pdf, snakemake.output.png)

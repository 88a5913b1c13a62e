import json

from grains import io
from grains.tradeoff import table

with io.logging_to(snakemake.log[0]):
    errors, statistics = table.collect_stage(json.loads(snakemake.params.config), snakemake.input.packings,
                                             snakemake.input.series, snakemake.input.main)
    io.write(errors, snakemake.output.table, attrs={"code": snakemake.params.code})
    io.write(statistics, snakemake.output.statistics, attrs={"code": snakemake.params.code})

from grains import io, stages

with io.logging_to(snakemake.log[0]):
    io.write(stages.hysteresis(snakemake.input), snakemake.output[0])

from grains import export, io

with io.logging_to(snakemake.log[0]):
    pulse = int(snakemake.wildcards.pulse) if "pulse" in snakemake.wildcards.keys() else None
    export.export(io.read(snakemake.input[0]), snakemake.output[0], pulse=pulse)

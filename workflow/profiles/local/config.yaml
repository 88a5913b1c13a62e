# Local runs: `snakemake --workflow-profile workflow/profiles/local` (what `snakemake --cores 2` does, made
# explicit). Every rule's threads and resources (runtime [min], mem_mb) come from the rule itself, derived
# from the configured scene and the measured engine cost (src/grains/resources.py).
cores: all                # every core of this machine; a DEM job takes execution.dem_threads of them
rerun-incomplete: true    # a job killed half-way is rerun; series and sweep resume from their checkpoint
keep-going: true          # a failed job does not stop the independent pulse chains
printshellcmds: false     # rules run scripts, not shell commands: nothing to print

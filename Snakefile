# The data-flow map of the Grains-unchained workflow: config, validation, one rule file per
# stage, and the default target. Numerics live in the installed package `grains` (src/).
from snakemake.utils import min_version

min_version("9.0")


configfile: "config/config.yaml"


include: "workflow/rules/common.smk"
include: "workflow/rules/packing.smk"


rule all:
    default_target: True
    input:
        all_targets(),

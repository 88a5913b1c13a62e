# The data-flow map of the Grains-unchained workflow: config, validation, one rule file per
# stage, and the default target. Numerics live in the installed package `grains` (src/).
from snakemake.utils import min_version

from grains import config as grains_config

min_version("9.0")


# A shipped config is complete on its own (config/README.md): without --configfile the workflow runs
# config/config.yaml; with --configfile A [B ...] those files only, each layered over the one before
# by grains.config.layer, then --config on top. Snakemake's own merge of the same files (which would
# put them over config/config.yaml and keep what an empty mapping should clear) is discarded.
# Validated here, every error at once, before any job starts.
if not workflow.overwrite_configfiles:

    configfile: "config/config.yaml"  # so that the report lists it, as it lists a --configfile


_layered = grains_config.load(
    *(workflow.overwrite_configfiles or ["config/config.yaml"]), overrides=workflow.config_settings.config
)
config.clear()
config.update(_layered)


report: "workflow/report/workflow.rst"


wildcard_constraints:
    seed=r"\d+",
    case=r"[A-Za-z0-9_-]+",


include: "workflow/rules/common.smk"
include: "workflow/rules/packing.smk"
include: "workflow/rules/pulses.smk"
include: "workflow/rules/scan.smk"
include: "workflow/rules/stress.smk"
include: "workflow/rules/statistics.smk"
include: "workflow/rules/model.smk"
include: "workflow/rules/fit.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/view.smk"
include: "workflow/rules/tradeoff.smk"
include: "workflow/rules/sensitivity.smk"
include: "workflow/rules/movie.smk"


if "publish" in config:

    include: "workflow/rules/publish.smk"


onstart:
    warmup_kernels()


rule all:
    """Every figure of the paper's DEM section, the model and the acoustics, from the default config."""
    default_target: True
    input:
        all_targets(),

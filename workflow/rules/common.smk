# Helpers shared by the rule files: validation, canonical params, code hashes, targets.
import json

from grains import config as grains_config
from grains._source import source_hash

grains_config.validate(config)


wildcard_constraints:
    seed=r"\d+",


def section_json(*keys):
    """One config section as canonical JSON (sorted keys): the params Snakemake compares."""
    node = config
    for key in keys:
        node = node[key]
    return json.dumps(node, sort_keys=True, separators=(",", ":"))


def code(*subpackages):
    """Hash of the package source a rule executes: editing it reruns the rule."""
    return source_hash(subpackages)


def packing_files():
    return expand("results/packing/seed{seed}.nc", seed=config["packing"]["seeds"])


def all_targets():
    return packing_files()

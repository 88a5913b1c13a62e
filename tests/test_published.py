"""The committed results (results/paper-scene/, written by `make run`; results/paper-matched/, by the run of
config/paper-matched.yaml): each made by the present code and its present config, every file as its
record says. A failure lists what is stale; rerunning that config then rewrites the folder, to be
committed with the change."""

import pytest

from grains import config as grains_config
from grains import publish, stages
from tests.workflow.tiny import ROOT

# every shipped config that publishes a record
PUBLISHING = [p.name for p in sorted((ROOT / "config").glob("*.yaml")) if "publish" in grains_config.load(p)]


def test_the_default_run_publishes():
    assert "config.yaml" in PUBLISHING


@pytest.mark.parametrize("name", PUBLISHING)
def test_the_committed_result_is_the_present_codes(name):
    config = grains_config.load(ROOT / "config" / name)
    found = publish.stale(ROOT / config["publish"]["folder"], stages.run_codes(config), config)
    assert not found, (f"{config['publish']['folder']} is stale (rerun snakemake --cores 2 --configfile "
                       f"config/{name} and commit it):\n" + "\n".join(found))


@pytest.mark.parametrize("name", PUBLISHING)
def test_the_committed_result_is_small(name):
    folder = ROOT / grains_config.load(ROOT / "config" / name)["publish"]["folder"]
    size = sum(f.stat().st_size for f in folder.rglob("*") if f.is_file())
    assert size < 20e6, f"{folder}: {size / 1e6:.1f} MB, over the 20 MB the repository keeps"

"""The committed result of the default run (results/paper-scene/, written by `make run`): made by the
present code and the present config/config.yaml, every file as its record says. A failure lists what
is stale; `make run` then rewrites the folder, to be committed with the change."""

from grains import config as grains_config
from grains import publish, stages
from tests.workflow.tiny import ROOT


def test_the_committed_result_is_the_present_codes():
    config = grains_config.load(ROOT / "config" / "config.yaml")
    found = publish.stale(ROOT / config["publish"]["folder"], stages.run_codes(config), config)
    assert not found, "results/paper-scene is stale (rerun make run and commit it):\n" + "\n".join(found)


def test_the_committed_result_is_small():
    folder = ROOT / "results" / "paper-scene"
    size = sum(f.stat().st_size for f in folder.rglob("*") if f.is_file())
    assert size < 20e6, f"{folder}: {size / 1e6:.1f} MB, over the 20 MB the repository keeps"

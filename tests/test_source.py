"""Code hashes from imports (grains._source, grains.stages): a rule's hash covers its stage's adapter
in the stage table, the table's run(), and the import closure of what the adapter imports, read from
the source, so an edit to any module a stage runs reruns it, and an edit to another module or to
another stage's entry does not. The drift of the hand-kept lists
(stress maps without dem/walls.py, no list naming units.py) cannot recur."""

import shutil

import pytest

from grains import _source, stages


def closure(stage):
    target = stages.stage(stage).run.split(":")[1]
    return set().union(*(_source.import_closure(m) for m in _source.function_imports("grains.stages", target)))


def test_the_stress_maps_closure_holds_what_they_import_indirectly():
    maps = closure("stress-maps")
    assert {"grains.analysis.stress", "grains.dem.walls", "grains.units", "grains.io"} <= maps
    assert not any(m.startswith(("grains.pulses", "grains.figures", "grains.model")) for m in maps)


def test_an_adapter_s_closure_leaves_the_other_adapters_imports_out():
    assert "grains.pulses.single" in closure("single-pulse")
    assert not any(m.startswith("grains.pulses") for m in closure("model"))


@pytest.fixture
def package_copy(tmp_path, monkeypatch):
    copy = tmp_path / "grains"
    shutil.copytree(_source.PACKAGE_DIR, copy, ignore=shutil.ignore_patterns("__pycache__"))
    monkeypatch.setattr(_source, "PACKAGE_DIR", copy)
    return copy


def _append(path, text="\n# an edit\n"):
    with open(path, "a") as fh:
        fh.write(text)


def test_editing_an_imported_module_changes_the_hash_and_an_unrelated_one_does_not(package_copy):
    before = {s: stages.stage(s).code() for s in ("single-pulse", "stress-maps", "model")}
    fig8 = stages.figure("fig8_model").code()
    _append(package_copy / "dem" / "walls.py")       # imported by the engine and by the stress analysis
    after = {s: stages.stage(s).code() for s in before}
    assert after["single-pulse"] != before["single-pulse"]
    assert after["stress-maps"] != before["stress-maps"]
    assert after["model"] == before["model"]
    assert stages.figure("fig8_model").code() == fig8
    _append(package_copy / "figures" / "fig8_model.py")
    assert stages.figure("fig8_model").code() != fig8
    assert stages.stage("single-pulse").code() == after["single-pulse"]


def test_a_new_lazy_import_joins_the_closure(package_copy):
    """An import added inside a function counts as much as one at the top."""
    assert "grains.figures.style" not in closure("phi")
    _append(package_copy / "analysis" / "fluidized.py", "\n\ndef _later():\n    from grains.figures import style\n")
    assert "grains.figures.style" in closure("phi")


def test_another_stage_s_entry_or_adapter_leaves_a_stage_s_hash_alone(package_copy):
    """Adding a stage to the table (an entry and an adapter) reruns no other stage; editing a stage's
    own adapter or run() reruns it; a comment in the adapter does not."""
    table = package_copy / "stages.py"
    before = {s: stages.stage(s).code() for s in ("single-pulse", "phi")}
    fig = stages.figure("fig4_intermittency").code()
    text = table.read_text()
    text = text.replace("def _phi(inp, p, o):", "def _new_stage(inp, p, o):\n    return None\n\n\ndef _phi(inp, p, o):")
    text = text.replace('STAGES = {s.name: s for s in (', 'STAGES = {s.name: s for s in (\n    Stage("new", "a new stage", (), ("x",), "grains.stages:_new_stage"),')
    table.write_text(text)
    assert {s: stages.stage(s).code() for s in before} == before
    assert stages.figure("fig4_intermittency").code() == fig
    table.write_text(text.replace("def _phi(inp, p, o):\n", "def _phi(inp, p, o):\n    # a comment\n"))
    assert stages.stage("phi").code() == before["phi"]
    table.write_text(text.replace("def _phi(inp, p, o):\n", "def _phi(inp, p, o):\n    assert inp\n"))
    assert stages.stage("phi").code() != before["phi"]
    assert stages.stage("single-pulse").code() == before["single-pulse"]
    table.write_text(text.replace("    inputs.check_writable(outputs)\n    out = _function",
                                  "    inputs.check_writable(outputs)\n    LOG.debug(name)\n    out = _function"))
    assert stages.stage("single-pulse").code() != before["single-pulse"]

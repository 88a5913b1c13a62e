"""Every shipped config runs with exactly the command that the README, docs/*.md, config/README.md, the
config headers, the profile headers and `make run` give for it, alone: each such command line, dry-run
(-n) as written in a private copy of the repository, plans that config's own jobs (counts per rule, and
the cases, packings and sweeps it names) and nothing of another config. The override example of
config/README.md, layered over the paper as documented, replaces what it says and merges the rest."""

import os
import re
import subprocess
from pathlib import Path

import pytest

from grains import config as grains_config
from grains.errors import ConfigError
from tests.workflow.test_workflow import FIGURES
from tests.workflow.tiny import ROOT, SHIPPED, SNAKEMAKE, copy_repo, planned

# Where the repository tells users how to run a config.
SOURCES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md")), ROOT / "config" / "README.md",
           *sorted((ROOT / "config").glob("*.yaml")), ROOT / "tests" / "tiny" / "config" / "config.yaml",
           *sorted((ROOT / "workflow" / "profiles").glob("*/config.yaml")), ROOT / "Makefile"]
# A snakemake command line: words up to a backtick, quote, parenthesis, semicolon, comment or line end
# (a backslash-newline continues it).
COMMAND = re.compile(r"(?<![\w/.-])(?:\.venv/bin/)?snakemake(?![\w/-])((?:[ \t]+[^\s`'\"();#]+)*)")
# The options a plain run of a config may carry; any other word (a target, -n, -R, --report) makes
# the line a recipe of another kind.
VALUED = {"--cores": 1, "-c": 1, "--directory": 1, "-d": 1, "--workflow-profile": 1}
LISTS = ("--configfile", "--configfiles", "--default-resources")

# What each shipped config plans (jobs per rule), beside what its own file names.
EXPECTED = {
    "config/config.yaml": {"make_packing": 2, "run_single_pulse": 3, "run_pulse_series": 5,
                           "run_amplitude_sweep": 1, "make_stress_maps": 1, "make_hysteresis": 1,
                           "scan_design": 1},
    "config/small.yaml": {"make_packing": 3, "run_single_pulse": 3, "run_pulse_series": 8,
                          "run_amplitude_sweep": 3, "make_stress_maps": 1, "make_hysteresis": 1},
    "config/paper.yaml": {"make_packing": 2, "run_single_pulse": 3, "run_pulse_series": 5,
                          "run_amplitude_sweep": 1, "make_stress_maps": 1, "make_hysteresis": 1,
                          "scan_design": 1},
    "tests/tiny/config/config.yaml": {"make_packing": 1, "run_single_pulse": 2, "run_pulse_series": 2,
                                      "run_amplitude_sweep": 1, "make_stress_maps": 1, "make_hysteresis": 1,
                                      "scan_design": 1},
}
PLANNED = {
    "series": re.compile(r"results/pulses/series/([\w-]+)/seed\d+_summary\.nc"),
    "single": re.compile(r"results/pulses/single/([\w-]+)/seed\d+\.nc"),
    "packing": re.compile(r"results/packing/seed(\d+)\.nc"),
    "sweep": re.compile(r"results/pulses/sweep/seed(\d+)_summary\.nc"),
}


def parse(words: list[str]) -> dict | None:
    """The options of a plain run ({option: [values]}), or None when a word is anything else."""
    options, i = {}, 0
    while i < len(words):
        word = words[i]
        if word in VALUED and i + 1 < len(words):
            options[word] = words[i + 1: i + 2]
            i += 2
        elif word in LISTS:
            j = i + 1
            while j < len(words) and not words[j].startswith("-"):
                j += 1
            options[word] = words[i + 1: j]
            i = j
        else:
            return None
    return options


def config_of(options: dict) -> list[str]:
    """The config files a plain run reads, relative to the repository root."""
    files = options.get("--configfile", []) + options.get("--configfiles", [])
    if files:
        return files
    folder = (options.get("--directory") or options.get("-d") or ["."])[0]
    return [os.path.normpath(os.path.join(folder, "config", "config.yaml"))]


def documented_runs() -> dict[tuple[str, ...], list[str]]:
    """Every plain run the repository shows (its words after `snakemake`) -> where it is shown."""
    runs: dict[tuple[str, ...], list[str]] = {}
    for source in SOURCES:
        text = re.sub(r"\\\n\s*", " ", source.read_text())
        for match in COMMAND.finditer(text):
            words = [w.rstrip(".,:") for w in match.group(1).split()]
            if parse(words) is not None:
                runs.setdefault(tuple(words), []).append(str(source.relative_to(ROOT)))
    return runs


RUNS = documented_runs()
SHIPPED_RUNS = {words: where for words, where in RUNS.items()
                if all(f in SHIPPED for f in config_of(parse(list(words))))}


def dry_run(repo: Path, words, check=True) -> str:
    """`snakemake WORDS -n` in repo, as a user types it there (the copy's package on PYTHONPATH)."""
    env = {**os.environ, "PYTHONPATH": str(repo / "src")}
    out = subprocess.run([SNAKEMAKE, *words, "-n"], cwd=repo, capture_output=True, text=True, env=env,
                         timeout=600)
    text = out.stdout + out.stderr
    if check and out.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(words)} -n failed ({out.returncode}):\n{text[-4000:]}")
    return text


def names(text: str) -> dict[str, set[str]]:
    """The series and single-pulse cases, packing seeds and sweep seeds a dry run plans."""
    return {what: set(pattern.findall(text)) for what, pattern in PLANNED.items()}


def own_names(path: str) -> dict[str, set[str]]:
    """What the config file at path (relative to the repository) names, defaults filled."""
    cfg = grains_config.load(ROOT / path)
    return {"series": set(cfg["series"]["cases"]), "single": set(cfg["single"]["cases"]),
            "packing": {str(s) for s in cfg["packing"]["seeds"]}, "sweep": {str(s) for s in cfg["sweep"]["seeds"]}}


@pytest.fixture(scope="module")
def repo(tmp_path_factory):
    """A private copy of the repository with every shipped config at its own path."""
    return copy_repo(tmp_path_factory.mktemp("configs"), shipped=True)


def test_every_shipped_config_has_a_documented_command():
    """The extraction finds the commands the headers and the README give, one for each shipped config,
    and the commands of the config and profile headers are among them."""
    covered = {f for words in SHIPPED_RUNS for f in config_of(parse(list(words)))}
    assert covered == set(SHIPPED) == set(EXPECTED)
    shown = {src for where in SHIPPED_RUNS.values() for src in where}
    for header in [*SHIPPED, "workflow/profiles/slurm/config.yaml", "workflow/profiles/local/config.yaml",
                   "README.md", "config/README.md", "docs/cluster.md", "Makefile"]:
        assert header in shown, f"{header}: no command that runs a shipped config found"
    assert ("--cores", "16", "--configfile", "config/paper.yaml") in SHIPPED_RUNS


@pytest.mark.slow
@pytest.mark.parametrize("words", sorted(SHIPPED_RUNS), ids=lambda w: " ".join(w) or "(no option)")
def test_documented_command_plans_its_config_alone(repo, words):
    (path,) = config_of(parse(list(words)))
    text = dry_run(repo, words)
    jobs = planned(text)
    where = ", ".join(SHIPPED_RUNS[words])
    for rule, count in EXPECTED[path].items():
        assert jobs.get(rule) == count, f"snakemake {' '.join(words)} ({where}): {rule} {jobs.get(rule)} != {count}"
    assert names(text) == own_names(path), f"snakemake {' '.join(words)} ({where}) plans another config's jobs"
    assert {f"plot_{name}" for name in FIGURES if name != "fig_scan" or "run_scan_chain" in jobs} <= set(jobs)


@pytest.mark.slow
def test_the_sensitivity_target_dry_runs_on_the_default_config_printing_every_job(repo):
    """`snakemake -n --cores 2 sensitivity` as the README gives it: every job printed with its resources,
    the statistics' request among them before the checkpoint that names the variants has run (it crashed
    there with Snakemake's AttributeError: 'int' object has no attribute 'constrain')."""
    text = dry_run(repo, ["--cores", "2", "sensitivity"])
    jobs = planned(text)
    assert {"sensitivity_design", "sensitivity_table", "sensitivity_statistics", "plot_fig_sensitivity"} <= set(jobs)
    assert "rule sensitivity_statistics:" in text and "Traceback" not in text


def _override_example() -> tuple[str, list[str]]:
    """The override file of config/README.md and the command it is run with there."""
    text = (ROOT / "config" / "README.md").read_text()
    override = re.search(r"```yaml\n(.*?)```", text, re.S).group(1)
    command = next(line for line in re.search(r"```bash\n(.*?)```", text, re.S).group(1).splitlines()
                   if "my.yaml" in line)
    return override, command.split()[1:]


def test_override_example_replaces_and_merges_as_documented(tmp_path):
    """config/paper.yaml + the example: the cases it names replace the paper's, the lists it gives
    replace, every other key (series.intermittent, two of stress.regimes, sweep.seeds, the scene)
    is the paper's."""
    override, _ = _override_example()
    (tmp_path / "my.yaml").write_text(override)
    paper = grains_config.load(ROOT / "config" / "paper.yaml")
    cfg = grains_config.load(ROOT / "config" / "paper.yaml", tmp_path / "my.yaml")
    assert cfg["series"]["cases"] == {"P125": 12.5, "P1275": 12.75, "P150": 15.0}
    assert cfg["series"]["n_pulses"] == 20 and cfg["series"]["intermittent"] == paper["series"]["intermittent"]
    assert cfg["stress"]["regimes"] == {**paper["stress"]["regimes"], "jammed": "P125"}
    assert cfg["packing"]["seeds"] == [1, 2, 3] and cfg["packing"]["rain"] == paper["packing"]["rain"]
    assert cfg["sweep"] == paper["sweep"] and cfg["single"] == paper["single"] and cfg["dem"] == paper["dem"]


@pytest.mark.slow
def test_override_example_dry_run(repo):
    """The documented command with the documented override plans the override's cases and packings
    and the paper's single pulses and sweep."""
    override, words = _override_example()
    (repo / "my.yaml").write_text(override)
    text = dry_run(repo, words)
    jobs = planned(text)
    assert names(text) == {"series": {"P125", "P1275", "P150"}, "single": {"P60", "P1275", "P150"},
                           "packing": {"1", "2", "3"}, "sweep": {"2"}}
    assert (jobs["run_pulse_series"], jobs["make_packing"], jobs["run_amplitude_sweep"], jobs["make_stress_maps"]) \
        == (3, 3, 1, 1)


@pytest.mark.slow
def test_an_empty_mapping_over_the_paper_stops_the_run_naming_the_key(repo):
    """`series: {cases: {}}` empties the cases (it does not keep the paper's): the run stops before
    any job, every error on its own line, the config not dumped."""
    (repo / "empty.yaml").write_text("series: {cases: {}}\npulses: {T_onn: 1.0}\n")
    text = dry_run(repo, ["--cores", "2", "--configfile", "config/paper.yaml", "empty.yaml"], check=False)
    assert "2 errors in the config from config/paper.yaml + empty.yaml" in text
    assert "series.cases = {} should be non-empty" in text
    assert "pulses.T_onn = 1.0: unknown key; allowed in pulses: seed, T_on," in text
    assert "Job stats" not in text and "'hold'" not in text


def test_a_partial_file_alone_is_refused_with_a_pointer_to_layering(tmp_path):
    path = tmp_path / "my.yaml"
    path.write_text("series: {n_pulses: 5}\n")
    with pytest.raises(ConfigError) as info:
        grains_config.load(path)
    text = str(info.value)
    assert "dem: missing, a required key" in text and "--configfile config/config.yaml my.yaml" in text

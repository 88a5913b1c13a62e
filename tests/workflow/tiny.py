"""Helpers that run the workflow on a private copy of the repository (Snakefile, workflow/, the package
source and one config, or every shipped config, in a temporary folder, imported through PYTHONPATH): the
copy keeps concurrent edits of the checkout out."""

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SNAKEMAKE = str(Path(sys.executable).with_name("snakemake"))
NOTHING = "Nothing to be done (all requested files are present and up to date)."


SHIPPED = ("config/config.yaml", "config/small.yaml", "config/paper.yaml", "tests/tiny/config/config.yaml")


def copy_repo(dest: Path, config: Path | None = None, shipped: bool = False) -> Path:
    """Snakefile, workflow/ (rules, scripts, profiles) and the package source into dest, with config as
    config/config.yaml; shipped: also every shipped config (SHIPPED) at its own path, config (if given)
    then replacing config/config.yaml."""
    shutil.copy(ROOT / "Snakefile", dest / "Snakefile")
    shutil.copytree(ROOT / "workflow", dest / "workflow", ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copytree(ROOT / "src" / "grains", dest / "src" / "grains",
                    ignore=shutil.ignore_patterns("__pycache__"))
    (dest / "config").mkdir()
    for rel in SHIPPED if shipped else ():
        (dest / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(ROOT / rel, dest / rel)
    if config is not None:
        shutil.copy(config, dest / "config" / "config.yaml")
    return dest


def snakemake(repo: Path, *args, check=True, timeout=600, env=None) -> str:
    """Run Snakemake on the copy at repo (2 local cores) with args; env: extra environment variables."""
    env = {**os.environ, "PYTHONPATH": str(repo / "src"), **(env or {})}
    out = subprocess.run([SNAKEMAKE, "--cores", "2", "--directory", str(repo), "--snakefile",
                          str(repo / "Snakefile"), *args], capture_output=True, text=True, env=env,
                         timeout=timeout)
    text = out.stdout + out.stderr
    if check and out.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed ({out.returncode}):\n{text[-4000:]}")
    return text


def planned(text: str) -> dict[str, int]:
    """The 'Job stats' table of a (dry) run: rule -> job count."""
    if NOTHING in text:
        return {}
    block = text.split("Job stats:")[1].split("total")[0]
    return {m.group(1): int(m.group(2)) for m in re.finditer(r"^(\w+)\s+(\d+)\s*$", block, re.M)}

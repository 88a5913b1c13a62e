"""A run's result, kept in the repository (``publish.folder``; ``publish.title`` names its config): the
figures as PNG and the small datasets they are drawn from, copied into one tracked folder with a
provenance record, ``provenance.nc``, that says what made them: the code hash of every stage and figure
of the run, the layered config, the git description, the package versions and the machine, and the
sha256 of every copied file.

:func:`stale` compares such a folder with the present code and config: a reader (or the test of the
folder) learns whether the committed pictures are those the present code would draw. :func:`made_by`
names the commit a record was published from, and :func:`codes_at` what that commit's code and config
would record, so that a record kept while its remake is pending is checked against its own commit.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
import shutil
import subprocess
import sys
import tarfile
import tempfile
from pathlib import Path

import numpy as np
import xarray as xr

from grains import io
from grains.errors import FileError
from grains.io import plain

LOG = logging.getLogger("grains")
PROVENANCE = "provenance.nc"


def sha256(path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def publish(sources: list, targets: list, codes: dict, config: dict, folder) -> xr.Dataset:
    """Copy each file of ``sources`` to the path of ``targets`` at the same place (atomically: temporary
    name, then rename) and return the provenance record of the copies, to be written to
    ``folder/provenance.nc``. ``codes``: {"stage:<name>" or "figure:<name>": code hash} of the run."""
    folder = Path(folder)
    # what made the copies: the folder's own files are left out of the checkout's state, since Snakemake
    # deletes them before this job and the copies change them (else every publication reads as dirty)
    title = config.get("publish", {}).get("title", f"The committed result {folder.as_posix()}")
    attrs = io.provenance({"config": config}, title=title, extra={"codes": codes})
    attrs["source"] = f"{attrs['source'].rsplit(', git ', 1)[0]}, git {checkout_state(folder)})"
    if attrs["source"].endswith("-dirty)"):
        LOG.warning("publishing from a checkout with uncommitted changes (%s): the record names no commit; "
                    "commit, then publish again before committing %s", attrs["source"], folder)
    names = []
    for src, dst in zip(sources, targets, strict=True):
        dst = Path(dst)
        dst.parent.mkdir(parents=True, exist_ok=True)
        tmp = dst.with_name(f".{dst.name}.tmp")
        shutil.copyfile(src, tmp)
        tmp.replace(dst)
        names.append(dst.relative_to(folder).as_posix())
    ds = xr.Dataset(
        {
            "sha256": ("file", np.array([sha256(folder / n) for n in names]), plain("sha256 of the file")),
            "source": ("file", np.array([str(s) for s in sources]), plain("the run's file it is a copy of")),
        },
        coords={"file": ("file", np.array(names), plain("path in this folder"))},
    )
    ds.attrs.update(attrs)
    return ds


def checkout_state(folder) -> str:
    """``git describe --always`` of the checkout holding the package, with ``-dirty`` where a tracked file
    outside ``folder`` has uncommitted changes, or "unknown" outside a git checkout."""
    def git(*args, cwd=Path(__file__).parent):
        return subprocess.run(["git", *args], cwd=cwd, capture_output=True, text=True, timeout=10,
                              check=True).stdout.strip()

    try:
        top = Path(git("rev-parse", "--show-toplevel"))
        inside = Path(os.path.abspath(folder)).relative_to(top).as_posix()
        changed = git("status", "--porcelain", "--untracked-files=no", "--", ".", f":(exclude){inside}", cwd=top)
        return git("describe", "--always") + ("-dirty" if changed else "")
    except (OSError, ValueError, subprocess.SubprocessError):
        return "unknown"


def stale(folder, codes: dict, config: dict) -> list[str]:
    """What in a committed folder the present code and config would not make again, one line each: a
    stage or figure whose code hash differs (or that the record does not know), a config that differs,
    a file whose bytes differ from the record's sha256 or that is missing. Empty when the folder is the
    present code's result."""
    folder = Path(folder)
    record = folder / PROVENANCE
    if not record.is_file():
        raise FileError(f"{record}: no such file; the folder holds no committed result (make run writes it)")
    ds = io.read(record)
    made = json.loads(ds.attrs["codes"])
    out = [f"{name}: made by code {made.get(name, 'absent')}, the present code is {code}"
           for name, code in sorted(codes.items()) if made.get(name) != code]
    out += [f"{name}: in the record, not a stage or figure of the present run" for name in sorted(set(made) - set(codes))]
    if json.loads(ds.attrs["params"])["config"] != json.loads(io.canonical_json(config)):
        out.append("the config: the record's differs from the present config/config.yaml")
    for name, digest in zip(ds.file.values, ds.sha256.values):
        path = folder / str(name)
        if not path.is_file():
            out.append(f"{name}: in the record, missing from the folder")
        elif sha256(path) != digest:
            out.append(f"{name}: its bytes differ from the record's sha256")
    return out


def made_by(folder) -> str:
    """The commit a record was published from, as its provenance's ``source`` names it (``git <commit>``);
    FileError where the record names none or was published from a dirty checkout."""
    record = Path(folder) / PROVENANCE
    source = io.read(record).attrs["source"]
    commit = source.rsplit(", git ", 1)[-1].rstrip(")")
    if source.count(", git ") != 1 or commit in ("unknown", "") or commit.endswith("-dirty"):
        raise FileError(f"{record}: source = {source!r} names no clean commit; publish it again from a clean "
                        f"checkout")
    return commit


def codes_at(commit: str, config_files: list[str], repo) -> tuple[dict, dict]:
    """(codes, config): the stage and figure code hashes and the layered config that the package and the
    config files (paths in the repository) of ``commit`` of the git repository ``repo`` give, computed by
    that commit's own package in a subprocess."""
    with tempfile.TemporaryDirectory() as tmp:
        archive = Path(tmp) / "tree.tar"
        subprocess.run(["git", "archive", "--format=tar", "-o", str(archive), commit, "src/grains", "config"],
                       cwd=repo, check=True, capture_output=True, timeout=60)
        with tarfile.open(archive) as tar:
            tar.extractall(tmp, filter="data")
        code = ("import json, sys; from grains import config, stages; c = config.load(*sys.argv[1:]); "
                "print(json.dumps({'codes': stages.run_codes(c), 'config': c}))")
        out = subprocess.run([sys.executable, "-c", code, *config_files], cwd=tmp, check=True, text=True,
                             capture_output=True, timeout=300, env={**os.environ, "PYTHONPATH": str(Path(tmp) / "src")})
    made = json.loads(out.stdout.strip().splitlines()[-1])
    return made["codes"], made["config"]

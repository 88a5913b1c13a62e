"""Resumable series: after every pulse, that pulse's record in a file of its own, then the full restart
state with the number of pulses done, each written atomically; a rerun resumes from them. A pulse costs
one record and one state of I/O however long the series (rewriting every record after every pulse
was 18 % of a 200-pulse series' CPU on the paper's scene, and 15 GB written).

The engine continues a reloaded state bit-identically, and every pulse, resumed or not, starts from a
Simulation rebuilt from the saved state, so a killed and resumed series ends bit-identical to one that
never stopped. The folder is keyed by a hash of the job's parameters and code
(:func:`checkpoint_dir`), so a changed job never resumes from another's checkpoint.

A resumed job keeps its history: every attempt logs into the folder too (:func:`attempt_log`), and a
resumed one first replays the earlier attempts' lines into its own log, each marked with its attempt;
the restart state carries the cost of every pulse completed so far, by every attempt, and how many
each attempt completed, so the finished series' cost is the whole series' (the part of a pulse that a
kill interrupted is lost with its process and counted nowhere).
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import logging
import os
import shutil
from pathlib import Path

import numpy as np
import xarray as xr

from grains import io
from grains.analysis import rest_records
from grains.dem.state import GrainState
from grains.errors import ConfigError

LOG = logging.getLogger("grains")
CHECKPOINT = "checkpoint.nc"      # the restart state, with the number of pulses done
DONE = "pulses_done"
COST = "cost"                     # restart attrs: the cost of the pulses done (canonical JSON), all attempts
ATTEMPTS = "attempts"             # restart attrs: pulses completed by each attempt so far (JSON list)
ATTEMPTS_LOG = "attempts.log"     # every attempt's log lines, appended
ATTEMPT_MARK = "attempt {k} of this job started"


def checkpoint_dir(root, rule: str, name: str, params: dict) -> Path:
    """Where a resumable run keeps its checkpoint: root/rule/name/<hash of its params and code>."""
    key = hashlib.sha256(io.canonical_json(params).encode()).hexdigest()[:16]
    return Path(root) / rule / name / key


def resume(folder, P_DEM: np.ndarray, start: GrainState) -> tuple[GrainState, list[dict], dict, list[int]]:
    """(state, records, cost, attempts) to go on from: the checkpoint in ``folder`` if there is one (its
    amplitudes must be the first of P_DEM), else ``start``, no records, no cost and no attempt. ``cost``:
    the summed cost of the pulses done (the keys :func:`save` was given); ``attempts``: how many pulses
    each earlier attempt completed. A record written after the last state (a kill between the two writes)
    is left out: its pulse runs again."""
    ck = _file(folder)
    if ck is None or not ck.exists():
        return start, [], {}, []
    saved = io.read(ck)
    done = int(saved.attrs[DONE])
    saved_records = [io.read(_record_file(folder, k)) for k in range(done)]
    amplitudes = np.concatenate([r["P_DEM"].values for r in saved_records]) if done else np.empty(0)
    if not np.array_equal(amplitudes, P_DEM[:done]):
        raise ConfigError(f"checkpoint {ck} was made with other amplitudes; remove it to start afresh")
    state = GrainState.from_dataset(saved)
    records = [r for one in saved_records for r in rest_records.records_from(one)]
    LOG.info("resuming from %s after pulse %d of %d (t = %.2f)", ck, done, P_DEM.size, state.t)
    return state, records, json.loads(saved.attrs[COST]), json.loads(saved.attrs[ATTEMPTS])


def save(folder, state: GrainState, record: xr.Dataset, done: int, cost: dict, attempts: list[int]) -> None:
    """Pulse number ``done``'s record (a one-pulse records dataset), then the restart state after it, each
    atomically (io.write), in ``folder``; the restart state carries ``cost`` (of pulses 1..done, every
    attempt) and ``attempts`` (pulses completed by each attempt that completed any, this one last)."""
    ck = _file(folder)
    if ck is not None:
        ck.parent.mkdir(parents=True, exist_ok=True)
        io.write(record, _record_file(folder, done - 1))
        restart = state.to_dataset()
        restart.attrs[DONE] = done
        restart.attrs[COST] = io.canonical_json(cost)
        restart.attrs[ATTEMPTS] = json.dumps(attempts)
        io.write(restart, ck)


@contextlib.contextmanager
def attempt_log(folder):
    """For the duration of one attempt at a resumable job: the package's log also goes to ``folder``'s
    attempts log (appended), after the earlier attempts' lines, if any, have been replayed into the job's
    own log, each line marked ``attempt k |``. Nothing without a folder."""
    if folder is None:
        yield
        return
    path = Path(folder) / ATTEMPTS_LOG
    path.parent.mkdir(parents=True, exist_ok=True)
    earlier = path.read_text().splitlines() if path.exists() else []
    k = 0
    for line in earlier:
        k += ATTEMPT_MARK.format(k=k + 1) in line
        LOG.info("attempt %d | %s", k, line)
    handler = logging.FileHandler(path, mode="a")
    handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(message)s"))
    LOG.addHandler(handler)
    try:
        LOG.info(ATTEMPT_MARK.format(k=k + 1) + " (pid %d)%s", os.getpid(),
                 f"; attempts 1-{k} replayed above" if k else "")
        yield
    except BaseException as err:
        LOG.info("attempt %d stopped: %s: %s", k + 1, type(err).__name__, err)
        raise
    finally:
        LOG.removeHandler(handler)
        handler.close()


def remove(folder) -> None:
    """The checkpoint folder, once the series is complete."""
    if folder is not None:
        with contextlib.suppress(FileNotFoundError):
            shutil.rmtree(Path(folder))


def _file(folder) -> Path | None:
    return Path(folder) / CHECKPOINT if folder is not None else None


def _record_file(folder, k: int) -> Path:
    """The record of pulse k (0-based)."""
    return Path(folder) / f"pulse_{k + 1:05d}.nc"

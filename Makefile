# Two entry points: `make run` (the default config end to end) and `make test`; `make test-slurm` runs
# the tiny config through a single-node SLURM it starts (root, Debian; 8-11 min on 2 shared cores).
# All build .venv from environment.txt on first use; only python3 (>= 3.11) is needed.
PY := .venv/bin/python
VENV_STAMP := .venv/.installed

.PHONY: run test test-slurm env clean-venv

run: $(VENV_STAMP)
	.venv/bin/snakemake --cores 2

test: $(VENV_STAMP)
	$(PY) -m pytest -q

test-slurm: $(VENV_STAMP)
	$(PY) -m pytest -q -m slurm tests/cluster

env: $(VENV_STAMP)

$(VENV_STAMP): environment.txt pyproject.toml
	python3 -m venv .venv
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -r environment.txt
	$(PY) -m pip install --quiet --no-deps -e .
	touch $@

clean-venv:
	rm -rf .venv

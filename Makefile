# Two entry points: `make run` (the default config end to end) and `make test`.
# Both build .venv from environment.txt on first use; only python3 (>= 3.11) is needed.
PY := .venv/bin/python
VENV_STAMP := .venv/.installed

.PHONY: run test env clean-venv

run: $(VENV_STAMP)
	.venv/bin/snakemake --cores 2

test: $(VENV_STAMP)
	$(PY) -m pytest -q

env: $(VENV_STAMP)

$(VENV_STAMP): environment.txt pyproject.toml
	python3 -m venv .venv
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -r environment.txt
	$(PY) -m pip install --quiet --no-deps -e .
	touch $@

clean-venv:
	rm -rf .venv

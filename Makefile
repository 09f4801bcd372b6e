# Every target sets itself up: `make demo` and `make test` work on a fresh clone.
SHELL := /bin/bash
VENV := .venv
PY := $(VENV)/bin/python
# The shared data folder sits beside the checkout in development and CI; users set MOTIONSYNTH_DATA themselves.
export MOTIONSYNTH_DATA ?= $(if $(wildcard ../shared/data),$(abspath ../shared/data),)

.PHONY: setup test test-fast fuzz demo bench clean blender-addon

setup: $(VENV)/.installed

$(VENV)/.installed: pyproject.toml uv.lock
	@command -v uv >/dev/null 2>&1 || python3 -m pip install --quiet "uv==0.13.14"
	uv sync --frozen --all-extras  # every optional extra (render, web, train) and the test tools: the tests need them all
	@touch $@

test: setup
	$(PY) -m pytest -q

test-fast: setup
	$(PY) -m pytest -q -m "not slow"

# The fuzz suite's long profile (over 20,000 generated malformed and valid inputs; `make test` runs its ci profile).
fuzz: setup
	HYPOTHESIS_PROFILE=long $(PY) -m pytest -q tests/fuzz

demo: setup
	$(PY) -m motionsynth demo --out demo

bench: setup
	$(PY) benchmarks/run_all.py

# The Blender add-on as a zip for Blender's Install add-on (docs/blender.md).
blender-addon:
	python3 scripts/build_blender_addon.py --out dist

clean:
	rm -rf $(VENV) demo .pytest_cache

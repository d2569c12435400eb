# One-command set-up: every target creates .venv when it is missing and installs into it.
PYTHON ?= python3.11
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
OUT    ?= demo-output

.PHONY: setup test demo bench lint clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV) || python3 -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

# torch is pinned first so pip never resolves a (multi-GB) CUDA build of a newer release.
$(STAMP): $(BIN)/python pyproject.toml
	$(BIN)/pip install --quiet torch==2.13.0
	$(BIN)/pip install --quiet -e '.[dev]'
	touch $(STAMP)

setup: $(STAMP)

test: $(STAMP)
	$(BIN)/python -m pytest -q

# The main job on the bundled default anatomy: expert cohort, fast SAC training, evaluation, report
# (about 33 min on 2 cores; 22 min once the expert cohort is cached).
demo: $(STAMP)
	@out=$(OUT); if [ -e $$out ]; then out=$(OUT)-$$(date +%Y%m%d-%H%M%S); fi; \
	$(BIN)/hysteroguide reproduce --preset quick --out $$out && echo "Report: $$out/report.html"

bench: $(STAMP)
	$(BIN)/python benchmarks/physics.py --json benchmarks/physics-results.json
	$(BIN)/python benchmarks/env.py --json benchmarks/env-results.json
	$(BIN)/python benchmarks/sac_update.py --json benchmarks/sac-update-results.json

lint: $(STAMP)
	$(BIN)/ruff check src tests benchmarks

clean:
	rm -rf $(VENV) $(OUT) $(OUT)-* .pytest_cache

# One-command set-up: every target creates .venv when it is missing and installs into it.
PYTHON ?= python3.11
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
OUT    ?= demo-output

.PHONY: setup test demo bench lint clean browser web trainer

$(BIN)/python:
	$(PYTHON) -m venv $(VENV) || python3 -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

# torch is pinned first so pip never resolves a (multi-GB) CUDA build of a newer release; everything else at the
# versions of constraints.txt, so that a fresh set-up computes the same numbers as the one the README measured.
$(STAMP): $(BIN)/python pyproject.toml constraints.txt
	$(BIN)/pip install --quiet torch==2.13.0
	$(BIN)/pip install --quiet -c constraints.txt -e '.[dev]'
	touch $(STAMP)

setup: $(STAMP)

# Two worker processes (pytest-xdist): the tests are single-threaded (torch and numba at one thread each), so two
# cores run the suite in ~10 min instead of ~15. TEST_WORKERS=0 runs it in this process. The web trainer's tests
# (its real-time trial threads) run after, in one process of their own: inside an xdist worker that had run other
# modules (Ray's among them) the high-force browser test twice took its worker down, and CI once lost a worker,
# with no trace, in the last test of test_trainer_app.py (stop 30, 2026-12-24); alone they never failed here.
TEST_WORKERS ?= 2
TRAINER_TESTS = tests/test_trainer_app.py tests/test_trainer_browser.py
test: $(STAMP) browser
	$(BIN)/python -m pytest -q -n $(TEST_WORKERS) $(addprefix --ignore=,$(TRAINER_TESTS))
	$(BIN)/python -m pytest -q $(TRAINER_TESTS)

# The browser tests drive Debian's chromium through Playwright (never 'playwright install', which downloads
# browsers). Installed here when missing and apt is usable (root); otherwise those tests skip and say why.
browser:
	@command -v chromium >/dev/null 2>&1 || { [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1 && \
	  (apt-get install -y -q chromium >/dev/null 2>&1 || (apt-get update -q >/dev/null 2>&1 && \
	   apt-get install -y -q chromium >/dev/null 2>&1)) || echo "chromium not installed: the browser tests will skip"; }

# The web trainer on the bundled default anatomy (the agent and the expert cohort come from the cache, made once).
trainer: $(STAMP)
	$(BIN)/hysteroguide trainer

# Rebuild the page's bundle (committed as package data) from the lock file; needs node and npm.
web:
	cd src/hysteroguide/app/web && npm ci --no-audit --no-fund && npm run build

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

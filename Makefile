# motionstack — two commands on a fresh clone: `make demo` and `make test`.
# Each creates .venv and installs what it needs: the demo the package and its report, the
# tests the test tools, the peers they compare with and the documentation tools on top.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
DEMO_STAMP := $(VENV)/.installed-demo
TEST_STAMP := $(VENV)/.installed-test
# pytest workers: one per core (pytest-xdist); `make test JOBS=1` runs in one process.
JOBS ?= auto
# The tests run in a random order (pytest-randomly); `make test SEED=N` replays one.
ifndef SEED
SEED := $(shell od -An -N4 -tu4 /dev/urandom | tr -d ' ')
endif

.PHONY: install kernels demo test test-all docs bench lint clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

$(DEMO_STAMP): pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e '.[report]'
	@touch $@

$(TEST_STAMP): pyproject.toml $(DEMO_STAMP)
	$(BIN)/python -m pip install --quiet -e '.[test]'
	@touch $@

# numba's compiled kernels, cached on disk: rebuilt only when a hash of the kernel sources
# (not a file's date) changes, so every clone and every upgrade compiles them once, here.
kernels: $(DEMO_STAMP)
	@$(BIN)/python tools/kernels.py

install: kernels

# The main job: the lecture's `pack` program on a PUMA 560 for three cycles from its home
# pose, both input branches taken (good, bad, good part), with samples, events, a figure and
# the HTML report in demo-output/.
demo: kernels
	@mkdir -p demo-output
	$(BIN)/motionstack run examples/programs/pack.pdl --robot puma560 \
	  --positions examples/programs/pack_positions.yaml --io examples/programs/pack_io.yaml \
	  --cycles 3 --out demo-output/pack_samples.csv --events demo-output/pack_events.jsonl \
	  --plot demo-output/pack.png --report demo-output/pack_report.html
	@echo "report: demo-output/pack_report.html (self-contained; open it in a browser)"
	$(BIN)/python examples/kinematic_scaling.py --out demo-output

# The default set (slow tests excluded, a representative case of each kept), in parallel
# and in random order.
test: $(TEST_STAMP) kernels
	@echo "test order: --randomly-seed=$(SEED) (replay with make test SEED=$(SEED))"
	$(BIN)/python -m pytest -q -n $(JOBS) -p randomly --randomly-seed=$(SEED)

test-all: $(TEST_STAMP) kernels
	$(BIN)/python -m pytest -q -n $(JOBS) -p randomly --randomly-seed=$(SEED) -m ''

docs: $(TEST_STAMP)
	NO_MKDOCS_2_WARNING=1 $(BIN)/mkdocs build --strict --quiet

bench: $(TEST_STAMP) kernels
	@for f in bench/*.py; do echo "== $$f"; $(BIN)/python $$f || exit 1; done

lint: $(TEST_STAMP)
	$(BIN)/ruff check src tests bench examples tools

clean:
	rm -rf $(VENV) demo-output site .pytest_cache .hypothesis
	find src \( -name '*.nbi' -o -name '*.nbc' \) -delete

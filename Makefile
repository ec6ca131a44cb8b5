# motionstack — two commands on a fresh clone: `make demo` and `make test`.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: install demo test test-all bench lint clean

$(STAMP): pyproject.toml
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test]'
	@touch $(STAMP)

install: $(STAMP)

# numba's on-disk cache (cache=True) keys each compiled function on its own source file
# only: after an edit or a pull, a kernel in an unchanged file would keep the old code of
# the kernels it calls. Any change under src/ therefore clears the cache (recompiled once).
NUMBA_STAMP := $(VENV)/.numba-cache-clean
$(NUMBA_STAMP): $(shell find src -name '*.py') | $(STAMP)
	@find src \( -name '*.nbi' -o -name '*.nbc' \) -delete
	@touch $@

# The main job: the lecture's `pack` program on a PUMA 560 for three cycles from its home
# pose, both input branches taken (good, bad, good part), with samples, events, a figure and
# the HTML report in demo-output/.
demo: $(STAMP) $(NUMBA_STAMP)
	@mkdir -p demo-output
	$(BIN)/motionstack run examples/programs/pack.pdl --robot puma560 \
	  --positions examples/programs/pack_positions.yaml --io examples/programs/pack_io.yaml \
	  --cycles 3 --out demo-output/pack_samples.csv --events demo-output/pack_events.jsonl \
	  --plot demo-output/pack.png --report demo-output/pack_report.html
	@echo "report: demo-output/pack_report.html (self-contained; open it in a browser)"
	$(BIN)/python examples/kinematic_scaling.py --out demo-output

test: $(STAMP) $(NUMBA_STAMP)
	$(BIN)/python -m pytest -q

test-all: $(STAMP) $(NUMBA_STAMP)
	$(BIN)/python -m pytest -m ''

bench: $(STAMP) $(NUMBA_STAMP)
	@for f in bench/*.py; do echo "== $$f"; $(BIN)/python $$f || exit 1; done

lint: $(STAMP)
	$(BIN)/ruff check src tests bench examples

clean:
	rm -rf $(VENV) demo-output .pytest_cache .hypothesis

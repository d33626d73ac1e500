# make demo: set up everything, then reproduce the paper into results/.
# make test: set up everything, then run every test (GoogleTest, ruff, pytest).
VENV ?= .venv
BIN := $(CURDIR)/$(VENV)/bin
STAMP := $(VENV)/.hapf-installed
SOURCES := $(shell find cpp bindings python -type f -not -path '*/__pycache__/*') \
           CMakeLists.txt pyproject.toml scripts/bootstrap.sh

export MPLBACKEND := Agg
export CMAKE_BUILD_PARALLEL_LEVEL ?= 2

.PHONY: demo test test-cpp test-python lint setup bench bench-cpp clean

demo: $(STAMP)
	$(BIN)/hapf reproduce --out results

test: test-cpp lint test-python

setup: $(STAMP)

$(STAMP): $(SOURCES)
	VENV=$(VENV) bash scripts/bootstrap.sh
	touch $@

test-cpp: $(STAMP)
	PATH="$(BIN):$$PATH" cmake --workflow --preset dev

lint: $(STAMP)
	$(BIN)/ruff check python tests/python scripts

test-python: $(STAMP)
	$(BIN)/python -m pytest

# Side by side with the peers (installed for the benchmark only, from the bench extra).
bench: $(STAMP)
	$(BIN)/python -m pip install -q --no-build-isolation '.[bench]'
	$(BIN)/python benchmarks/bench_peers.py

# The C++ core alone on Google Benchmark.
bench-cpp: $(STAMP)
	PATH="$(BIN):$$PATH" cmake --workflow --preset dev
	build/dev/benchmarks/cpp/hapf_bench

clean:
	rm -rf build results $(VENV)

# make demo: set up everything, then reproduce the paper into results/.
# make test: set up everything, then run every test: GoogleTest (plain and under
# ASan/UBSan), the libFuzzer targets, ruff, pytest (with the Hypothesis fuzzing), the
# documentation build and the wheel check.
SHELL := /bin/bash
VENV ?= .venv
BIN := $(CURDIR)/$(VENV)/bin
STAMP := $(VENV)/.hapf-installed
SOURCES := $(shell find cpp bindings python -type f -not -path '*/__pycache__/*') \
           CMakeLists.txt pyproject.toml scripts/bootstrap.sh

export MPLBACKEND := Agg
export CMAKE_BUILD_PARALLEL_LEVEL ?= 2

.PHONY: demo test test-cpp test-sanitizers test-fuzz test-python lint setup bench bench-cpp docs test-wheel clean

demo: $(STAMP)
	$(BIN)/hapf reproduce --out results

test: test-cpp test-sanitizers test-fuzz lint test-python docs test-wheel

setup: $(STAMP)

$(STAMP): $(SOURCES)
	VENV=$(VENV) bash scripts/bootstrap.sh
	touch $@

test-cpp: $(STAMP)
	PATH="$(BIN):$$PATH" cmake --workflow --preset dev

# The GoogleTest suite again under AddressSanitizer and UndefinedBehaviorSanitizer:
# any report fails the run.
test-sanitizers: $(STAMP)
	PATH="$(BIN):$$PATH" cmake --workflow --preset asan

# The libFuzzer targets, FUZZ_SECONDS each (any crash or oracle mismatch fails).
FUZZ_SECONDS ?= 15
test-fuzz: $(STAMP)
	PATH="$(BIN):$$PATH" cmake --preset fuzz >/dev/null
	PATH="$(BIN):$$PATH" cmake --build --preset fuzz
	mkdir -p build/fuzz/corpus/edt build/fuzz/corpus/astar build/fuzz/corpus/dynamic build/fuzz/corpus/replanner
	build/fuzz/tests/fuzz/fuzz_distance_transform -max_total_time=$(FUZZ_SECONDS) -seed=1 -max_len=80 build/fuzz/corpus/edt 2>&1 | grep -E "^(Done|INFO: -max_total)|ERROR|SUMMARY" ; test $${PIPESTATUS[0]} -eq 0
	build/fuzz/tests/fuzz/fuzz_astar -max_total_time=$(FUZZ_SECONDS) -seed=1 -max_len=300 build/fuzz/corpus/astar 2>&1 | grep -E "^(Done|INFO: -max_total)|ERROR|SUMMARY" ; test $${PIPESTATUS[0]} -eq 0
	build/fuzz/tests/fuzz/fuzz_dynamic_map -max_total_time=$(FUZZ_SECONDS) -seed=1 -max_len=120 build/fuzz/corpus/dynamic 2>&1 | grep -E "^(Done|INFO: -max_total)|ERROR|SUMMARY" ; test $${PIPESTATUS[0]} -eq 0
	build/fuzz/tests/fuzz/fuzz_replanner -max_total_time=$(FUZZ_SECONDS) -seed=1 -max_len=120 build/fuzz/corpus/replanner 2>&1 | grep -E "^(Done|INFO: -max_total)|ERROR|SUMMARY" ; test $${PIPESTATUS[0]} -eq 0

lint: $(STAMP)
	$(BIN)/ruff check python tests/python scripts benchmarks docs

test-python: $(STAMP)
	$(BIN)/python -m pytest

# The documentation site (Sphinx, MyST pages, the gallery run at build time, the reference
# from the docstrings) into build/docs/html; any warning fails it.
docs: $(STAMP)
	$(BIN)/python -m sphinx -W --keep-going -q -b html docs build/docs/html

# The sdist and the wheel (python -m build), the wheel installed into a fresh venv outside
# the repository: hapf --version, reproduce, simulate and serve must work there.
test-wheel: $(STAMP)
	VENV=$(VENV) bash scripts/wheel_check.sh

# Side by side with the peers (installed for the benchmark only, from the bench extra).
bench: $(STAMP)
	$(BIN)/python -m pip install -q --no-build-isolation '.[bench,web]'
	$(BIN)/python benchmarks/bench_peers.py
	$(BIN)/python benchmarks/bench_dynamic.py
	$(BIN)/python benchmarks/bench_sim.py
	$(BIN)/python benchmarks/bench_robot.py
	$(BIN)/python benchmarks/bench_local.py
	$(BIN)/python benchmarks/bench_barn.py
	$(BIN)/python benchmarks/bench_crowds.py
	$(BIN)/python benchmarks/bench_host.py
	$(BIN)/python benchmarks/bench_threads.py
	$(BIN)/python benchmarks/bench_passes.py
	$(BIN)/python benchmarks/bench_web.py

# The C++ core alone on Google Benchmark.
bench-cpp: $(STAMP)
	PATH="$(BIN):$$PATH" cmake --workflow --preset dev
	build/dev/benchmarks/cpp/hapf_bench

clean:
	rm -rf build results $(VENV)

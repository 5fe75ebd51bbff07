# Two commands on a fresh machine: `make demo` and `make test`.
PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV := .venv
BIN := $(VENV)/bin
OUT ?= out

.PHONY: demo test test-slow lint docs bench bench-dymos clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

$(VENV)/.installed: $(BIN)/python pyproject.toml
	$(BIN)/python -m pip install --quiet -e .
	touch $@

$(VENV)/.installed-test: $(BIN)/python pyproject.toml
	$(BIN)/python -m pip install --quiet -e ".[test]"
	touch $@ $(VENV)/.installed

# the main job: seed 000's glider study (mass against crossrange) at a reduced budget, on two local
# Dask workers; resumable (a second run reads the record back); report, front and record under out/
demo: $(VENV)/.installed
	$(BIN)/reentry optimize examples/studies/glider_pareto.toml -o $(OUT)/glider_pareto --resume \
		--workers 2 --population 20 --generations 6 --compare examples/studies/glider_000_table3.csv

# the layer and config contracts of DESIGN.md, the style checks, then the suite without the long
# studies marked slow (they run with `make test-slow`: collocation at full size, memory measurements);
# BLAS at one thread: the panel method's GMRES products spin a second OpenBLAS thread that the suite's
# own work needs (measured on an aero/surrogate-heavy subset: 54.0 against 69.0 CPU-s)
test: $(VENV)/.installed-test
	$(BIN)/lint-imports
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	OPENBLAS_NUM_THREADS=1 $(BIN)/python -m pytest -q -m "not slow"

test-slow: $(VENV)/.installed-test
	$(BIN)/python -m pytest -q -m slow

lint: $(VENV)/.installed-test
	$(BIN)/lint-imports
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

# the reference pages generated from the case-file schemas, the parser and the docstrings, then the site
# (build/site/), warnings as errors
docs: $(VENV)/.installed-test
	$(BIN)/python docs/gen_reference.py
	$(BIN)/mkdocs build --strict -f docs/mkdocs.yml

# every benchmark at its default size, except the fuzz campaign at 2,000 inputs (its 10^5 run takes the
# better part of an hour: .venv/bin/python benchmarks/bench_fuzz.py). The compile benchmark first: it
# compiles the trajectory paths on a cold cache of its own and hands that cache to the others (one numba
# cache for the whole run, BENCH_CACHE, kept between runs), which would otherwise compile them again. With
# the test extras: bench_collocation reuses the Betts problem of tests/validation (which imports pytest)
BENCH_CACHE := .bench-cache/numba
bench: $(VENV)/.installed-test
	$(BIN)/python benchmarks/bench_compile.py --all-only --keep $(BENCH_CACHE) || exit 1
	for f in benchmarks/bench_*.py; do \
		case $$f in *bench_compile.py) continue;; *bench_fuzz.py) args="--check 2000 --commands 40";; \
			*) args="";; esac; \
		NUMBA_CACHE_DIR=$(CURDIR)/$(BENCH_CACHE) $(BIN)/python $$f $$args || exit 1; \
	done

# issue 19: the collocation benchmark beside dymos, which is not a dependency of the project: its own venv,
# with cyipopt built against Debian's Ipopt and the reference BLAS/LAPACK its pkg-config entry links
DYMOS_VENV := .venv-dymos

$(DYMOS_VENV)/.installed: pyproject.toml
	dpkg -s coinor-libipopt-dev liblapack-dev libblas-dev pkg-config >/dev/null 2>&1 || \
		(apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y \
			coinor-libipopt-dev liblapack-dev libblas-dev pkg-config)
	test -x $(DYMOS_VENV)/bin/python || $(PYTHON) -m venv $(DYMOS_VENV)
	$(DYMOS_VENV)/bin/python -m pip install --quiet --upgrade pip
	$(DYMOS_VENV)/bin/python -m pip install --quiet -e . pytest dymos==1.15.1 openmdao==3.45.1 cyipopt==1.7.0
	touch $@

bench-dymos: $(DYMOS_VENV)/.installed
	$(DYMOS_VENV)/bin/python benchmarks/bench_collocation_dymos.py

clean:
	rm -rf $(VENV) $(DYMOS_VENV) $(OUT) build dist src/*.egg-info .pytest_cache .bench-cache

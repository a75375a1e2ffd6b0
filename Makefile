# spikevla: `make setup` (venv + install), `make demo` (main job, embedded default), `make test` (what CI runs).
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
# CPU wheel pinned so a CPU-only machine never pulls a multi-GB CUDA build; a GPU box may set
# TORCH_SPEC (e.g. TORCH_SPEC="torch==2.13.0") and PIP_TORCH_FLAGS (e.g. an --index-url of its choice).
TORCH_SPEC ?= torch==2.13.0
PIP_TORCH_FLAGS ?=
MENAGERIE_ROOT ?= $(abspath ../shared/menagerie)
MUJOCO_GL ?= osmesa
export MENAGERIE_ROOT MUJOCO_GL

HABITAT_VENV ?= .venv-habitat

.PHONY: setup system-deps demo test test-slow test-all test-habitat lint format clean

setup: system-deps
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet $(PIP_TORCH_FLAGS) "$(TORCH_SPEC)"
	$(BIN)/pip install --quiet -e ".[dev,launchers]"
	$(BIN)/spikevla --help > /dev/null

system-deps:
	bash scripts/install_system_deps.sh

# The main job on the embedded default: Spike-V conversion, VLN eval of the oracle on the embedded houses,
# and velocity tracking of the shipped Spike-A checkpoint (all logged to ./mlruns.db).
demo:
	$(BIN)/spikevla convert
	$(BIN)/spikevla eval embedded agent=oracle
	$(BIN)/spikevla eval go2 checkpoint=data/checkpoints/spike_a_go2_flat.pt

test:
	$(BIN)/pytest -m "not slow" -q

test-slow:
	$(BIN)/pytest -m slow -q

test-all:
	$(BIN)/pytest -q

# habitat-lab pins numpy==1.26.4 and gym<0.23.1, so backend=habitat lives in its own environment: the whole
# package with its dependencies and the `habitat` extra, editable (one command; a conda env with habitat-sim
# takes the same `pip install -e ".[habitat]"`). Without habitat-sim, habitat-lab's VLN task runs on the
# embedded simulator through the import shim (docs/vln.md). The smoke run is the real CLI.
test-habitat:
	$(PYTHON) -m venv $(HABITAT_VENV)
	$(HABITAT_VENV)/bin/pip install --quiet --upgrade pip
	$(HABITAT_VENV)/bin/pip install --quiet $(PIP_TORCH_FLAGS) "$(TORCH_SPEC)"
	$(HABITAT_VENV)/bin/pip install --quiet -e ".[habitat,dev]"
	$(HABITAT_VENV)/bin/spikevla eval embedded backend=habitat backend.simulator=EmbeddedSim-v0 agent=oracle \
		eval.episodes=2 eval.progress=false tracking.uri=sqlite:///$(HABITAT_VENV)/mlruns.db \
		hydra.run.dir=$(HABITAT_VENV)/smoke eval.resume=false
	$(HABITAT_VENV)/bin/python -m pytest -q -p no:cacheprovider tests/vln/test_habitat.py

lint:
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

format:
	$(BIN)/ruff check --fix .
	$(BIN)/ruff format .

clean:
	rm -rf outputs multirun mlruns.db mlartifacts .pytest_cache

# spikevla: `make setup` (venv + install), `make demo` (main job, embedded default), `make test` (what CI runs).
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
# CPU wheel pinned so a CPU-only machine never pulls a multi-GB CUDA build; a GPU box may set
# TORCH_SPEC (e.g. TORCH_SPEC="torch==2.13.0") and PIP_TORCH_FLAGS (e.g. an --index-url of its choice).
TORCH_SPEC ?= torch==2.13.0
PIP_TORCH_FLAGS ?=
# The Go2 model: MENAGERIE_ROOT when you set it; else a local offline mujoco_menagerie copy at MENAGERIE_LOCAL
# when that folder exists (CI keeps one there); else unset, and mujoco_menagerie downloads the model on first use.
MENAGERIE_LOCAL ?= ../shared/menagerie
ifneq ($(wildcard $(MENAGERIE_LOCAL)/unitree_go2),)
MENAGERIE_ROOT ?= $(abspath $(MENAGERIE_LOCAL))
endif
ifdef MENAGERIE_ROOT
export MENAGERIE_ROOT
endif
MUJOCO_GL ?= osmesa
export MUJOCO_GL MENAGERIE_LOCAL

HABITAT_VENV ?= .venv-habitat

.PHONY: setup system-deps demo mlflow-server test test-slow test-all test-habitat lint format clean

setup: system-deps
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet $(PIP_TORCH_FLAGS) "$(TORCH_SPEC)"
	$(BIN)/pip install --quiet -e ".[dev,launchers]"
	$(BIN)/spikevla --help > /dev/null

system-deps:
	bash scripts/install_system_deps.sh

# The main job on the embedded default (<= 10 min on 2 CPU cores): Spike-V conversion of the tiny tower -> Spike-L
# (`convert target=vla`: Spike-V + Spike-L of the shipped VLA, cached for the evals) -> VLN eval of the oracle and the
# baselines on the embedded houses (discrete; legged with the shipped Spike-A walking) -> the shipped ANN VLA, its
# shuffled-instruction twin and the SpikeVLA on the same first DEMO_VLA_EPISODES episodes, then the VLA and SpikeVLA
# legged -> Go2 tracking of the shipped ANN and Spike-A -> `spikevla report` of exactly these runs (tag
# demo:<DEMO_ID>), printed and left in DEMO_OUT.
DEMO_ID := $(shell date +%Y%m%d-%H%M%S)
DEMO_OUT ?= outputs/demo/report
# legged VLN episodes (the Go2 walks each action at 50 Hz in MuJoCo)
DEMO_LEGGED_EPISODES ?= 12
# Go2 tracking episodes per checkpoint (16 = the full `eval go2`; each is 20 s of 50 Hz control + a standing reference)
DEMO_GO2_EPISODES ?= 8
# agent=vla episodes (the first N of val_unseen) and their step cap (VLN-CE's is 500; the report marks capped rows)
DEMO_VLA_EPISODES ?= 8
DEMO_VLA_MAX_STEPS ?= 100
# legged agent=vla / spikevla episodes and their decision cap (each decision walks up to 1.5 s of 50 Hz control)
DEMO_VLA_LEGGED_EPISODES ?= 2
DEMO_VLA_LEGGED_MAX_STEPS ?= 40
DEMO_TAG = ++tracking.tags.demo=$(DEMO_ID)
DEMO_VLA = $(BIN)/spikevla eval embedded eval.episodes=$(DEMO_VLA_EPISODES) \
	benchmark.task.max_steps=$(DEMO_VLA_MAX_STEPS) eval.progress=false eval.video_episodes=0 $(DEMO_TAG)
demo:
	$(BIN)/spikevla convert $(DEMO_TAG)
	# Spike-L: Spike-V + Spike-L of the shipped VLA (T=16), compared with the ANN on held-out train prompts; saved
	# as artifact spike_vla and into agent.cache_dir, where every agent=spikevla eval below loads it
	$(BIN)/spikevla convert target=vla progress=false $(DEMO_TAG)
	# blind baselines read no image: backend.render=false skips the RGB render of every step (same metrics)
	$(BIN)/spikevla eval embedded experiment=paper_tables12_embedded backend.render=false eval.video_episodes=0 \
		eval.progress=false $(DEMO_TAG)
	$(BIN)/spikevla eval embedded experiment=paper_table3_legged hydra.sweeper.params.agent=oracle eval.episodes=$(DEMO_LEGGED_EPISODES) eval.progress=false $(DEMO_TAG)
	$(DEMO_VLA) agent=vla
	$(DEMO_VLA) agent=vla agent.instructions=shuffled
	# SpikeVLA (Spike-V on the tower + Spike-L on the LLM, T=16: the conversion above) on the same episodes
	$(DEMO_VLA) agent=spikevla
	# the VLA and SpikeVLA walked by the Go2 (tab:table3's VLA rows), one multirun
	$(BIN)/spikevla eval embedded experiment=paper_table3_legged agent=vla,spikevla \
		eval.episodes=$(DEMO_VLA_LEGGED_EPISODES) benchmark.task.max_steps=$(DEMO_VLA_LEGGED_MAX_STEPS) \
		eval.video_episodes=0 eval.progress=false $(DEMO_TAG)
	$(BIN)/spikevla eval go2 experiment=paper_table4 eval.episodes=$(DEMO_GO2_EPISODES) eval.video=false $(DEMO_TAG)
	$(BIN)/spikevla report report.tag=demo:$(DEMO_ID) report.out=$(DEMO_OUT)

# A shared MLflow tracking server (sqlite backend + served artifact root) on loopback by default; point stages at it
# with `tracking.uri=http://$(MLFLOW_HOST):$(MLFLOW_PORT)` (or MLFLOW_TRACKING_URI). Parallel sweep jobs log through
# it instead of writing one sqlite file concurrently. MLFLOW_HOST=0.0.0.0 exposes it to the network: only on a
# trusted cluster network (the server has no authentication).
MLFLOW_HOST ?= 127.0.0.1
MLFLOW_PORT ?= 5000
MLFLOW_STORE ?= mlflow-server
MLFLOW_WORKERS ?= 2
mlflow-server:
	mkdir -p $(MLFLOW_STORE)/artifacts
	$(BIN)/mlflow server --host $(MLFLOW_HOST) --port $(MLFLOW_PORT) --workers $(MLFLOW_WORKERS) \
		--backend-store-uri sqlite:///$(abspath $(MLFLOW_STORE))/mlflow.db \
		--artifacts-destination $(abspath $(MLFLOW_STORE))/artifacts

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
	$(BIN)/lint-imports  # import-linter contracts in pyproject.toml: layers point down, no cycles

format:
	$(BIN)/ruff check --fix .
	$(BIN)/ruff format .

clean:
	rm -rf outputs multirun mlruns.db mlartifacts .pytest_cache  # not mlflow-server/: a shared store

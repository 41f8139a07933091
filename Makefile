# Two commands for a newcomer: `make demo` and `make test`.
# Both create .venv (python3 -m venv) if it is missing and install what they need.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
CONFIG ?= robot_description/config/paper.yaml

.PHONY: demo test lint bench venv dev clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

# Stamp files so that re-running is fast; they are rebuilt when pyproject.toml changes.
$(VENV)/.installed: pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e .
	touch $@

$(VENV)/.dev-installed: pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e '.[dev]'
	touch $(VENV)/.installed $@

venv: $(VENV)/.installed

dev: $(VENV)/.dev-installed

demo: $(VENV)/.installed
	mkdir -p out/paper
	$(BIN)/pipeweld urdf --config $(CONFIG) -o out/paper/robot.urdf --workcell out/paper/workcell.urdf

lint: dev
	$(BIN)/ruff check .

test: dev
	$(BIN)/ruff check .
	$(BIN)/python -m pytest

bench: dev
	$(BIN)/python benchmarks/run_all.py

clean:
	rm -rf out .pytest_cache .ruff_cache

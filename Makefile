PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: venv demo test lint format bench docs clean

venv: $(STAMP)

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PY) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	$(BIN)/python -m pip install -q -e '.[test]'
	touch $(STAMP)

demo: venv
	mkdir -p out
	$(BIN)/swarmorder run scenarios/paper-30.yaml --out out/paper-30.json --gif out/paper-30.gif

test: venv
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	$(BIN)/pytest -n auto

lint: venv
	$(BIN)/ruff check .

format: venv
	$(BIN)/ruff format .
	$(BIN)/ruff check --fix .

bench: venv
	$(BIN)/swarmorder bench

# rewrite every printed figure in README.md and docs/RESULTS.md from its command (long:
# the 20-seed sweeps take a while); `$(BIN)/python docs/generate.py WORDS` does a part
docs: venv
	$(BIN)/python docs/generate.py

clean:
	rm -rf $(VENV) out .pytest_cache

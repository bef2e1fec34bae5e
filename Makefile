# The two commands that do everything on a fresh machine (see README):
#   make smoke   set up, then run the reduced study (every rule once, a few minutes)
#   make test    set up, then run the whole test suite
PYTHON ?= python3
STAMP := .setup-done

.PHONY: setup smoke study test bench clean

$(STAMP): pyproject.toml constraints.txt
	$(PYTHON) -m pip install --quiet -c constraints.txt -e ".[test,workflow]"
	touch $(STAMP)

setup: $(STAMP)

smoke: setup
	$(PYTHON) -m snakemake --profile profiles/default --configfile config/smoke.yaml

study: setup
	$(PYTHON) -m snakemake --profile profiles/default

test: setup
	$(PYTHON) -m pytest -n 2 --dist loadfile --no-loadscope-reorder

bench: setup
	$(PYTHON) benchmarks/bench_step.py

clean:
	rm -rf results .snakemake $(STAMP)

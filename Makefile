# The README's quick start: `make run` and `make test`.
BUILD ?= build
JOBS  ?= 2
# The one definition of where the build puts the `salsa` executable
# (harness/CMakeLists.txt: add_executable(salsa) in the harness folder).
SALSA ?= $(BUILD)/harness/salsa
SCENARIO ?= scenes/three_rooms/loop.yaml
OUT ?= runs/loop

.PHONY: run test build deps configure bench clean apartments

run: build
	$(SALSA) run $(SCENARIO) --out $(OUT)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

build: configure
	cmake --build $(BUILD) -j $(JOBS)
	@test -x $(SALSA) || { echo "make: the build wrote no $(SALSA)" >&2; exit 1; }

configure: deps
	@test -f $(BUILD)/CMakeCache.txt || cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

deps:
	@scripts/install_deps.sh

# Generated apartments of a named set (docs/GENERATE.md): SET=train (seeds 0-999,
# for tuning) or SET=test (seeds 1000-1049, for reported figures); SEEDS=a-b for part of it.
SET ?= test
apartments: build
	@scripts/generate_set.sh $(SET) runs/apartments/$(SET) $(SEEDS)

bench: build
	@for b in $(BUILD)/tests/bench/*_bench; do echo "== $$b"; $$b; done

clean:
	rm -rf $(BUILD)

# The README's quick start: `make run` and `make test`.
BUILD ?= build
JOBS  ?= 2
# The one definition of where the build puts the `salsa` executable
# (harness/CMakeLists.txt: add_executable(salsa) in the harness folder).
SALSA ?= $(BUILD)/harness/salsa
SCENARIO ?= scenes/three_rooms/loop.yaml
OUT ?= runs/loop

.PHONY: run test build deps configure bench clean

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

bench: build
	@for b in $(BUILD)/tests/bench/*_bench; do echo "== $$b"; $$b; done

clean:
	rm -rf $(BUILD)

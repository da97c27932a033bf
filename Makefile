# The README's quick start: `make run` and `make test`.
BUILD ?= build
JOBS  ?= 2
# The one definition of where the build puts the `salsa` executable
# (harness/CMakeLists.txt: add_executable(salsa) in the harness folder).
SALSA ?= $(BUILD)/harness/salsa
SCENARIO ?= scenes/three_rooms/loop.yaml
OUT ?= runs/loop

.PHONY: run test build deps configure bench clean apartments sanitize sanitize-configure sanitize-build tsan fuzz format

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

# ASan + UBSan (SALSA_SANITIZE) with clang in its own folder, shared with
# `make fuzz` (one build: every test, `salsa` and the fuzz targets): every unit
# test, each test binary run whole in gtest shards (SALSA_WHOLE_BINARY_TESTS),
# and the quick scenario. A sanitizer report fails the target (tests/sanitize/).
SANITIZE_BUILD ?= build-asan
SANITIZE_ENV = ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1 \
  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitize/lsan.supp:print_suppressions=0 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:suppressions=$(CURDIR)/tests/sanitize/ubsan.supp
sanitize-configure: deps
	@test -f $(SANITIZE_BUILD)/CMakeCache.txt || cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=Release \
	  -DCMAKE_CXX_COMPILER=clang++ -DSALSA_SANITIZE=ON -DSALSA_FUZZ=ON -DSALSA_WHOLE_BINARY_TESTS=ON \
	  -DSALSA_BUILD_BENCH=OFF

sanitize-build: sanitize-configure
	cmake --build $(SANITIZE_BUILD) -j $(JOBS)

sanitize: sanitize-build
	cd $(SANITIZE_BUILD) && $(SANITIZE_ENV) ctest -L unit --output-on-failure -j $(JOBS)
	$(SANITIZE_ENV) CI=1 $(SANITIZE_BUILD)/harness/salsa run scenes/three_rooms/quick.yaml --out $(SANITIZE_BUILD)/quick

# ThreadSanitizer (clang) in its own folder: `salsa` alone, then a short quick
# run on its default two threads (the simulation, two measuring threads and the
# processing: harness/tick_processor.h). Any report in salsa's own code fails it
# (exit 66); tests/sanitize/tsan.supp lists the third-party ones.
TSAN_BUILD ?= build-tsan
tsan: deps
	@test -f $(TSAN_BUILD)/CMakeCache.txt || cmake -S . -B $(TSAN_BUILD) -DCMAKE_BUILD_TYPE=Release \
	  -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS="-fsanitize=thread -g1" \
	  -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread -DSALSA_BUILD_TESTS=OFF -DSALSA_BUILD_BENCH=OFF
	cmake --build $(TSAN_BUILD) -j $(JOBS) --target salsa
	TSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitize/tsan.supp:halt_on_error=1:exitcode=66:report_signal_unsafe=0 \
	  CI=1 $(TSAN_BUILD)/harness/salsa run scenes/three_rooms/quick.yaml --out $(TSAN_BUILD)/quick \
	  --set camera.width_px=320 --set camera.height_px=240 --set 'path=[[2.5, 1.6], [3.6, 1.6]]' \
	  --set 'thresholds={}'

# The libFuzzer targets (tests/fuzz/), built in the sanitizer folder (clang,
# ASan + UBSan, libFuzzer's coverage where the fuzz inputs go: CMakeLists.txt);
# `make fuzz` alone builds
# only the targets and the libraries they link. Each runs FUZZ_SECONDS on a copy
# of its committed seed corpus (new inputs stay in the build folder). A crash
# fails the target and leaves the input in $(SANITIZE_BUILD)/fuzz/.
FUZZ_SECONDS ?= 60
FUZZ_TARGETS = fuzz_scenario fuzz_sweep_spec fuzz_report fuzz_detector fuzz_frontend_cache fuzz_dataset
fuzz: sanitize-configure
	cmake --build $(SANITIZE_BUILD) -j $(JOBS) --target $(FUZZ_TARGETS)
	@scripts/run_fuzzers.sh $(SANITIZE_BUILD) $(FUZZ_SECONDS)

bench: build
	@for b in $(BUILD)/tests/bench/*_bench; do echo "== $$b"; $$b; done

clean:
	rm -rf $(BUILD) $(SANITIZE_BUILD) $(TSAN_BUILD)

# Formats every tracked C++ file in place with .clang-format (the format test checks it).
format: deps
	git ls-files -z -- '*.cc' '*.h' | xargs -0 clang-format -i

# lockstep — top-level entry points. See README.md.
#   make demo   install dependencies, build the lockstep command only, run the thesis examples
#   make test   install dependencies, build (warnings are errors), run every test,
#               then the core and maps tests again under AddressSanitizer + UBSan, then
#               build the fuzz targets with clang and run each for 5 s; ends with one line
#               of totals over every stage (scripts/test)
#   make bench  build and run the Google Benchmark figures
#   make fuzz   build the libFuzzer targets with clang and run each for FUZZ_SECONDS, then the
#               planner campaign (random scenarios against the planners) for FUZZ_SECONDS

JOBS ?= $(shell nproc 2>/dev/null || echo 2)
BUILD ?= build
ASAN_BUILD ?= build-asan
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
CMAKE_GEN := $(shell command -v ninja >/dev/null 2>&1 && echo "-G Ninja")

.PHONY: deps configure build demo test test-asan bench fuzz format clean

deps:
	@bash scripts/install-deps

configure: deps
	@cmake -S . -B $(BUILD) $(CMAKE_GEN) -DCMAKE_BUILD_TYPE=Release -DLOCKSTEP_WERROR=ON >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# Only the lockstep command: the demo runs nothing else (no tests, no benchmarks).
demo: configure
	@cmake --build $(BUILD) -j $(JOBS) --target lockstep
	@bash scripts/demo $(BUILD)/apps/lockstep

# Ends with one line of totals over every stage: tests: N passed, F failed, S skipped
# (scripts/test; JUnit XML in $(BUILD)/junit.xml and $(ASAN_BUILD)/junit.xml, the fuzzers'
# output in $(FUZZ_BUILD)/fuzz.log).
test: build
	@bash scripts/test $(BUILD) $(ASAN_BUILD) $(FUZZ_BUILD) $(JOBS) 5

test-asan: deps
	@cmake -S . -B $(ASAN_BUILD) $(CMAKE_GEN) -DCMAKE_BUILD_TYPE=Debug -DLOCKSTEP_WERROR=ON \
	  -DLOCKSTEP_SANITIZE=ON -DLOCKSTEP_BUILD_BENCH=OFF >/dev/null
	@cmake --build $(ASAN_BUILD) -j $(JOBS) --target core_tests maps_tests
	@cd $(ASAN_BUILD) && ctest --output-on-failure --no-tests=error -j $(JOBS) -L 'core|maps' \
	  $(if $(ASAN_JUNIT),--output-junit $(ASAN_JUNIT))

bench: build
	@$(BUILD)/bench/lockstep_bench --benchmark_counters_tabular=true

fuzz: deps
	@CC=clang CXX=clang++ cmake -S . -B $(FUZZ_BUILD) $(CMAKE_GEN) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DLOCKSTEP_FUZZ=ON -DLOCKSTEP_BUILD_TESTS=OFF -DLOCKSTEP_BUILD_BENCH=OFF >/dev/null
	@cmake --build $(FUZZ_BUILD) -j $(JOBS) --target ltl_parser_fuzz scenario_loader_fuzz map_server_fuzz \
	  planner_fuzz wire_decoder_fuzz planner_campaign
	@bash scripts/fuzz $(FUZZ_BUILD) $(FUZZ_SECONDS)

format:
	@clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	@rm -rf $(BUILD) $(ASAN_BUILD) $(FUZZ_BUILD)

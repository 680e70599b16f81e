# Thin front door: every target installs what is missing, then defers to CMake presets.
PRESET  ?= release
BUILD   := build/$(PRESET)
JOBS    ?= $(shell nproc)
PROJECT ?= resources/projects/cascades.strata.json

.PHONY: run test bench build deps configure clean fuzz fuzz-ci fuzz-build ci-strict package install test-deb

deps:
	@tools/install-deps.sh

configure: deps
	@cmake --preset $(PRESET) >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

run: build
	$(BUILD)/app/strata $(PROJECT)

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# Large allocations stay in the heap between iterations (no fresh pages per run), as for the reference
# Flying Edges numbers; Strata's mesher reuses its own buffers either way. Medians of 7.
BENCH_ENV := GLIBC_TUNABLES=glibc.malloc.mmap_threshold=4294967296:glibc.malloc.trim_threshold=17179869184

bench: build
	@$(BENCH_ENV) $(BUILD)/tests/bench/strata_bench --benchmark_repetitions=7 --benchmark_report_aggregates_only=true $(BENCH_ARGS)
	@$(BENCH_ENV) $(BUILD)/tests/bench/strata_gpu_bench --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true \
		--benchmark_report_aggregates_only=true $(GPU_BENCH_ARGS)
	@$(BENCH_ENV) $(BUILD)/tests/bench/strata_export_bench --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true \
		--benchmark_report_aggregates_only=true $(EXPORT_BENCH_ARGS)

# libFuzzer targets of core (tests/fuzz) in their own clang build: the fuzz preset builds core, the bundled
# projects and the fuzzers only (Qt Core, no GL). Seeds: tests/fuzz/corpus (regression cases included) and
# the bundled projects; a failing input is saved as build/fuzz/crash-*; run it again with
# build/fuzz/tests/fuzz/strata_project_fuzz FILE.
FUZZ_BUILD   := build/fuzz
FUZZ_SECONDS ?= 600
FUZZ_RUNS    ?= 120000
FUZZ_BIN     := $(FUZZ_BUILD)/tests/fuzz/strata_project_fuzz
FUZZ_ARGS     = -dict=tests/fuzz/project.dict -timeout=10 -artifact_prefix=$(FUZZ_BUILD)/
FUZZ_SEEDS   := tests/fuzz/corpus resources/projects

fuzz-build: deps
	@cmake --preset fuzz >/dev/null
	@cmake --build $(FUZZ_BUILD) -j $(JOBS) --target strata_project_fuzz

# By hand: FUZZ_SECONDS of fuzzing (10 minutes unless told); what it learns stays in build/fuzz/corpus.
fuzz: fuzz-build
	@mkdir -p $(FUZZ_BUILD)/corpus
	$(FUZZ_BIN) $(FUZZ_ARGS) -max_total_time=$(FUZZ_SECONDS) -print_final_stats=1 $(FUZZ_BUILD)/corpus $(FUZZ_SEEDS)

# CI: every seed, then FUZZ_RUNS inputs from a fixed random seed and a fresh corpus (about a minute here).
fuzz-ci: fuzz-build
	@rm -rf $(FUZZ_BUILD)/corpus-ci && mkdir -p $(FUZZ_BUILD)/corpus-ci
	$(FUZZ_BIN) $(FUZZ_ARGS) -seed=1 -runs=$(FUZZ_RUNS) -print_final_stats=1 $(FUZZ_BUILD)/corpus-ci $(FUZZ_SEEDS)

# The maintainer's gate, in .ci/run after `make test`: one build of everything (tests, tools and the
# benchmarks) with every warning of our code an error and the address and undefined-behaviour
# sanitizers on (undefined behaviour aborts), in build/asan; then the core and CLI tests (ctest labels core
# and cli) run under them. One build serves both gates: a Debug -Werror build beside it would cost CI a
# third full build (`cmake --preset dev` is the developers' warnings-as-errors build).
ci-strict: deps
	@cmake --preset asan -DSTRATA_WERROR=ON -DSTRATA_BUILD_BENCH=ON >/dev/null
	@cmake --build build/asan -j $(JOBS)
	@cd build/asan && ctest --output-on-failure -j $(JOBS) -L '^(core|cli)$$'

# The studio as a Debian package (CPack, packaging/CMakeLists.txt): build/release/strata_VERSION_amd64.deb.
package: build
	@cd $(BUILD) && cpack -G DEB

# Installs into PREFIX (default /usr/local): the binary, desktop entry, icons, MIME type, man page, docs.
PREFIX ?= /usr/local
install: build
	@cmake --install $(BUILD) --prefix $(PREFIX)

# By hand (downloads Debian 12 into a chroot, ~10 minutes): the package installs on a clean system and its
# binary renders and meshes there (tools/test-deb.sh).
test-deb: package
	@tools/test-deb.sh $(BUILD)/strata_*_amd64.deb

clean:
	rm -rf build

# Thin front door: every target installs what is missing, then defers to CMake presets.
PRESET  ?= release
BUILD   := build/$(PRESET)
JOBS    ?= $(shell nproc)
PROJECT ?= resources/projects/cascades.strata.json

.PHONY: run test bench build deps configure clean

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

clean:
	rm -rf build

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

bench: build
	@$(BUILD)/tests/bench/strata_bench --benchmark_repetitions=7 --benchmark_report_aggregates_only=true

clean:
	rm -rf build

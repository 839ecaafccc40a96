# Developer entry points; ./quickstart.sh installs the packages first.
BUILD ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)

.PHONY: build run test bench clean

build:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD) -j $(JOBS)

# The main job: the built-in paper scenario, with its trace in build/.
run: build
	$(BUILD)/mmsim-headless run --trace $(BUILD)/paper_3r_trace.csv
	@echo "trace: $(BUILD)/paper_3r_trace.csv"

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	$(BUILD)/bench/step_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

clean:
	rm -rf $(BUILD)

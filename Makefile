# Developer entry points; ./quickstart.sh installs the packages first.
BUILD ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)

.PHONY: build run test bench clean

build:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD) -j $(JOBS)

# The main job: the window on the built-in paper scenario. Without a display
# (mmsim exits 3), the same scenario rendered headless, with where it went.
run: build
	@$(BUILD)/mmsim; status=$$?; \
	if [ $$status -eq 3 ]; then \
	  echo "mmsim: falling back to a headless render of the default scenario"; \
	  $(BUILD)/mmsim-headless run --trace $(BUILD)/paper_3r_trace.csv && \
	  $(BUILD)/mmsim-headless render --frames $(BUILD)/frames --plot $(BUILD)/paper_3r_plot.png && \
	  echo "frames: $(BUILD)/frames/frame_*.png (index in $(BUILD)/frames/frames.json)" && \
	  echo "plot:   $(BUILD)/paper_3r_plot.png   trace: $(BUILD)/paper_3r_trace.csv"; \
	else exit $$status; fi

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	$(BUILD)/bench/step_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
	$(BUILD)/bench/render_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
	$(BUILD)/bench/coop_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
	$(BUILD)/bench/sweep_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

clean:
	rm -rf $(BUILD)

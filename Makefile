# Developer entry points; ./quickstart.sh installs the packages first.
BUILD ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)

.PHONY: build python run test test-app-slow mutate bench clean format format-check san-configure san-build test-asan test-asan-core fuzz-build fuzz fuzz-ci

build:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD) -j $(JOBS)

# The Python module alone (python/, docs/python.md): build/python/mmsim.
python:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DMMSIM_PYTHON=ON
	cmake --build $(BUILD) -j $(JOBS) --target python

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

# The window's end-to-end tests once more at about 2 frames per second: the
# window waits MMSIM_TEST_FRAME_DELAY_MS after each frame (src/app/window.cpp).
# Every test input is acknowledged (tests/app/xvfb_lib.sh, act), so they pass
# as at full speed; bursts of inputs in one frame must all be taken.
test-app-slow: build
	cd $(BUILD) && MMSIM_TEST_FRAME_DELAY_MS=500 ctest --output-on-failure -j $(JOBS) -R '^app\.'

# Semantic mutants of the core (tests/mutants/mutants.txt): reports which
# ones the core tests kill, in a copy of the tree (build-mutate/).
mutate:
	scripts/mutate.sh build-mutate

bench: build
	$(BUILD)/bench/step_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
	$(BUILD)/bench/world_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
	$(BUILD)/bench/render_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
	$(BUILD)/bench/coop_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
	$(BUILD)/bench/sweep_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

# The whole suite once more under AddressSanitizer and UndefinedBehaviorSanitizer,
# in its own build directory. Any report fails the test that triggered it; the
# only suppressions are leaks inside third-party libraries (tests/sanitizers/).
# Mesa renders with softpipe here, not llvmpipe: LLVM's JIT inside llvmpipe
# frees with free() what its operator new allocated, an alloc-dealloc
# mismatch in libLLVM that ASan reports and no suppression file can silence.
# One build serves the sanitizer suite and the libFuzzer targets: clang,
# whose sanitizer builds compile 1.3x to 1.8x faster than gcc's here, and -O1
# (docs/testing.md, "How long CI takes").
SAN_BUILD ?= build-san
SAN_FLAGS = -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g1
SAN_ENV = GALLIUM_DRIVER=softpipe \
  ASAN_OPTIONS=detect_leaks=1:check_initialization_order=1:strict_init_order=1 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitizers/lsan.supp:print_suppressions=0
# No Python module here (MMSIM_PYTHON=OFF): an ASan-instrumented extension
# cannot be loaded into Debian's uninstrumented python3 without preloading
# the ASan runtime, and LSan would then report the interpreter's own
# allocations that live until exit. The module's tests run in the main build.
san-configure:
	cmake -S . -B $(SAN_BUILD) -DCMAKE_BUILD_TYPE=Release -DMMSIM_BUILD_BENCH=OFF -DMMSIM_BUILD_FUZZ=ON -DMMSIM_PYTHON=OFF \
	  -DCMAKE_CXX_COMPILER=clang++ "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG" \
	  "-DCMAKE_CXX_FLAGS=$(SAN_FLAGS)" "-DCMAKE_EXE_LINKER_FLAGS=$(SAN_FLAGS)"
san-build: san-configure
	$(SAN_ENV) cmake --build $(SAN_BUILD) -j $(JOBS)
# The cluster tests (tests/cluster/) are left out: they run the sweep and
# sweep-merge code that sweep_command_test already runs here (shards, merge,
# a killed sweep resumed), and add only Slurm's and GNU parallel's own
# programs, which are not built with the sanitizers. So are the docs tests
# (tests/docs/): their commands are the headless paths the headless tests run
# here, and their renders under softpipe would cost minutes for no new code.
test-asan: san-build
	cd $(SAN_BUILD) && $(SAN_ENV) ctest --output-on-failure -j $(JOBS) -E '^(app|cluster|docs)\.'
	# The window tests with every ASan and UBSan check but leaks: SDL dlopens
	# and, at exit, dlcloses libraries (D-Bus and the GL driver) whose
	# allocations it never frees, and LSan cannot name an unloaded library.
	cd $(SAN_BUILD) && $(SAN_ENV) ASAN_OPTIONS=detect_leaks=0:check_initialization_order=1:strict_init_order=1 ctest --output-on-failure -j $(JOBS) -R '^app\.'

# The core's tests only (ctest label "core": the model, the controller, the
# sim, the scenario loader and the studies) under the sanitizers: what CI
# runs on a machine too slow for the whole of test-asan in its budget.
test-asan-core: san-configure
	$(SAN_ENV) cmake --build $(SAN_BUILD) -j $(JOBS) --target core-tests
	cd $(SAN_BUILD) && $(SAN_ENV) ctest --output-on-failure -j $(JOBS) -L core

# The libFuzzer targets for the scenario loader and --set, in the same
# build. `make fuzz-ci` is CI's bounded run; `make fuzz FUZZ_SECONDS=600`
# runs each target longer (docs/testing.md).
FUZZ_SECONDS ?= 300
fuzz-build: san-configure
	$(SAN_ENV) cmake --build $(SAN_BUILD) -j $(JOBS) --target fuzz_scenario_loader fuzz_set_overrides
fuzz: fuzz-build
	fuzz/run.sh $(SAN_BUILD)/fuzz $(FUZZ_SECONDS)
fuzz-ci: fuzz-build
	fuzz/run.sh $(SAN_BUILD)/fuzz 60

clean:
	rm -rf $(BUILD) $(SAN_BUILD) build-mutate

# The C++ style of .clang-format on every tracked C++ source (clang-format,
# Debian's clang-format package); format-check changes nothing and fails on
# the first file that differs (CI runs it: .ci/run).
CXX_SOURCES = $$(git ls-files '*.cpp' '*.hpp' '*.h')
format:
	clang-format --style=file -i $(CXX_SOURCES)

format-check:
	clang-format --style=file --dry-run --Werror $(CXX_SOURCES)

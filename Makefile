# The two commands of the README:
#   make run    installs missing packages, builds the programs it runs, and does the main job
#   make test   installs missing packages, checks formatting, builds with warnings as errors,
#               runs the whole suite, then the sanitizer build and its runs (SANITIZE=0 skips
#               them)
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all deps configure build run test sanitize-test format-check bench format clean

all: build

deps:
	@tools/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -G Ninja -DFXGRAPH_WERROR=ON $(CMAKE_FLAGS) > $(BUILD).configure.log 2>&1 \
	  || (cat $(BUILD).configure.log; exit 1)

build: configure
	@cmake --build $(BUILD) -j$(JOBS)

# Only what run-main.sh runs is built here: the fxgraph CLI, and the viewer only where a display
# can show it; `make test` builds the rest (docs/benchmarks.md, "First build").
run: configure
	@cmake --build $(BUILD) -j$(JOBS) --target fxgraph $(if $(DISPLAY),fxgraph-viewer,)
	@tools/run-main.sh $(BUILD)

# The suite first, so its failures show before the sanitizer build's half hour on a clean clone
# (docs/reliability.md, "Sanitizers", has the times).
SANITIZE ?= 1
test: format-check build
	@ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS)
	@if [ "$(SANITIZE)" != 0 ]; then $(MAKE) --no-print-directory sanitize-test; fi

# A second build, in $(SAN_BUILD), with clang++, AddressSanitizer (leaks checked) and
# UndefinedBehaviorSanitizer: the suites without GL, the GL smoke and effect tests on llvmpipe,
# then each libFuzzer harness for 30 s on its committed corpus (docs/reliability.md).
SAN_BUILD ?= build-san
sanitize-test:
	@tools/install-deps.sh sanitize
	@tools/sanitize-test.sh $(SAN_BUILD) $(JOBS)

bench: build
	@$(BUILD)/tools/graph_compile_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

# Every tracked C++ source must be exactly as clang-format (Debian's, which deps installs) writes
# it with the repository's .clang-format. Fails listing the files that are not; `make format`
# fixes them. git is asked with safe.directory so that root can check a clone it does not own.
GIT_FILES = git -c safe.directory='*' ls-files '*.cpp' '*.h'

format-check: deps
	@files=$$($(GIT_FILES)) && [ -n "$$files" ] \
	  || { echo "format-check: no tracked sources (is this a git checkout?)" >&2; exit 1; }; \
	out=$$(printf '%s\n' "$$files" | xargs -d '\n' clang-format --dry-run -Werror 2>&1) && exit 0; \
	bad=$$(printf '%s\n' "$$out" | sed -n 's/^\([^ :]*\):[0-9]*:[0-9]*: error:.*/\1/p' | sort -u); \
	echo "format-check: not formatted as .clang-format says (make format fixes them):" >&2; \
	if [ -n "$$bad" ]; then printf '  %s\n' $$bad >&2; else printf '%s\n' "$$out" >&2; fi; \
	exit 1

format:
	@$(GIT_FILES) | xargs -d '\n' clang-format -i

clean:
	@rm -rf $(BUILD) $(BUILD).configure.log

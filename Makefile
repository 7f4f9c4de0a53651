# rotordyn: the two set-up commands are `make demo` and `make test` (README.md).
JOBS        ?= 2
FUZZ_SECONDS ?= 30
BUILD       := build
CMAKE       := cmake
GEN         := -G "Unix Makefiles"

.PHONY: all deps build demo test test-ci test-asan fuzz bench format clean

all: build

deps:
	@bash scripts/install-deps.sh

# Release build used by `make demo` and by users.
build: deps
	@$(CMAKE) -S . -B $(BUILD)/release $(GEN) -DCMAKE_BUILD_TYPE=Release -DROTORDYN_TESTS=OFF >/dev/null
	@$(CMAKE) --build $(BUILD)/release -j$(JOBS) --target rotordyn

demo: build
	./$(BUILD)/release/rotordyn demo -o rotordyn-out

# Every test: warnings-as-errors build + ctest, the same tests under ASan+UBSan, then the
# committed fuzz targets for FUZZ_SECONDS each.
test: deps test-ci test-asan fuzz

test-ci:
	@$(CMAKE) -S . -B $(BUILD)/ci $(GEN) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DROTORDYN_WERROR=ON >/dev/null
	@$(CMAKE) --build $(BUILD)/ci -j$(JOBS)
	cd $(BUILD)/ci && ctest --output-on-failure -j$(JOBS) --timeout 600

test-asan:
	@$(CMAKE) -S . -B $(BUILD)/asan $(GEN) -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
	  -DROTORDYN_SANITIZE=ON -DROTORDYN_WERROR=ON >/dev/null
	@$(CMAKE) --build $(BUILD)/asan -j$(JOBS)
	cd $(BUILD)/asan && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/scripts/lsan.supp \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ctest --output-on-failure -j$(JOBS) --timeout 1200

fuzz:
	@CXX=clang++ $(CMAKE) -S . -B $(BUILD)/fuzz $(GEN) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DROTORDYN_FUZZ=ON -DROTORDYN_TESTS=OFF >/dev/null
	@$(CMAKE) --build $(BUILD)/fuzz -j$(JOBS) --target $$(cd fuzz && ls *.cpp | sed 's/\.cpp$$//' | tr '\n' ' ')
	@bash scripts/run-fuzzers.sh $(BUILD)/fuzz $(FUZZ_SECONDS)

bench: deps
	@$(CMAKE) -S . -B $(BUILD)/bench $(GEN) -DCMAKE_BUILD_TYPE=Release -DROTORDYN_BENCH=ON -DROTORDYN_TESTS=OFF >/dev/null
	@$(CMAKE) --build $(BUILD)/bench -j$(JOBS)
	@for b in $(BUILD)/bench/bench_*; do echo "== $$b"; $$b --benchmark_repetitions=5 \
	  --benchmark_report_aggregates_only=true || exit 1; done

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf $(BUILD) rotordyn-out

# escort: the two quick-start commands.
#   make demo   installs what is missing, builds, and runs a default mission on this machine
#   make test   installs what is missing, builds, and runs every test (ctest)
BUILD ?= build
JOBS  ?= $(shell nproc)
CTEST_ARGS ?=

.PHONY: all deps configure build test demo bench clean format

all: build

deps:
	@scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release > $(BUILD).configure.log 2>&1 || (cat $(BUILD).configure.log; exit 1)

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS) $(CTEST_ARGS)

demo: build
	@scripts/demo.sh $(BUILD)

bench: build
	@for b in $(BUILD)/bin/escort-bench-*; do echo "== $$b"; $$b || exit 1; done

format:
	@clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf $(BUILD) $(BUILD).configure.log

# The container image and docker/compose.yaml for real (a Docker engine, root or docker group;
# several minutes): tests/containers/test_containers.sh. A skip (no engine can run) is not a failure.
.PHONY: test-containers
test-containers:
	@tests/containers/test_containers.sh || { rc=$$?; [ $$rc -eq 77 ] || exit $$rc; }

# Sanitizers (issue 14). test-asan: the whole suite built with gcc's AddressSanitizer and
# UndefinedBehaviorSanitizer in $(ASAN_BUILD) (slow: hours of CPU at -j1; timeouts of the process
# tests scale by ESCORT_TIME_SCALE). fuzz: every libFuzzer target of tests/fuzz for FUZZ_TIME
# seconds (clang, its own tree $(BUILD)/fuzz; `make test` runs them for 10 s each).
# new_delete_type_mismatch=0: libfastrtps 2.9 itself frees an object its StatisticsWriterImpl
# allocated with a sized delete of another size, whenever a DataWriter is deleted (not escort's).
ASAN_BUILD ?= $(BUILD)-asan
FUZZ_TIME ?= 60
.PHONY: test-asan fuzz

test-asan: deps
	@cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=Asan -DCMAKE_CXX_FLAGS_ASAN="-O1 -g1" -DESCORT_SANITIZE=address,undefined \
	  > $(ASAN_BUILD).configure.log 2>&1 || (cat $(ASAN_BUILD).configure.log; exit 1)
	@cmake --build $(ASAN_BUILD) -j $(JOBS)
	@cd $(ASAN_BUILD) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:new_delete_type_mismatch=0 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/asan/lsan.supp:print_suppressions=0 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ESCORT_TIME_SCALE=$${ESCORT_TIME_SCALE:-4} \
	  ctest --output-on-failure -j $(JOBS) $(CTEST_ARGS)

fuzz: deps
	@FUZZ_TIME=$(FUZZ_TIME) ESCORT_FUZZ_BUILD=$(BUILD)/fuzz tests/fuzz/run.sh

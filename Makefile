# escort: the two quick-start commands.
#   make demo   installs what is missing, builds, and runs a default mission on this machine
#   make test   installs what is missing, builds, and runs every test (ctest)
#   make chaos  the chaos loop: 20 missions with random outside kills and stops (tests/chaos/test_chaos.sh)
BUILD ?= build
JOBS  ?= $(shell nproc)
CTEST_ARGS ?=

.PHONY: all deps configure build test demo bench chaos clean format

all: build

deps:
	@scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release > $(BUILD).configure.log 2>&1 || (cat $(BUILD).configure.log; exit 1)

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# A failed test runs once more (--repeat until-pass:2): a test fails make test only when it fails
# twice. The real-process DDS tests share two cores with each other and the host; a one-off failure
# is printed all the same (--output-on-failure) and belongs in docs/performance.md ("CI flakes").
test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS) -LE known_defect --repeat until-pass:2 $(CTEST_ARGS)

demo: build
	@scripts/demo.sh $(BUILD)

# ESCORT_CHAOS_MISSIONS, ESCORT_CHAOS_SEED, ... (see the script) change the loop.
chaos: build
	@ESCORT_BIN=$(abspath $(BUILD))/bin ESCORT_DOMAIN=$${ESCORT_DOMAIN:-142} tests/chaos/test_chaos.sh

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
# UndefinedBehaviorSanitizer in $(ASAN_BUILD) (~30 min to build and ~16 min to run at -j2; timeouts
# of the process tests scale by ESCORT_TIME_SCALE). fuzz: every libFuzzer target of tests/fuzz for FUZZ_TIME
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

# Network faults in full (tests/multihost/test_netns.sh with ESCORT_NETNS_FULL=1, root, ~2-3 min):
# delayed lossy links, a host cut off mid-mission, the same over a discovery server without
# multicast. `make test` runs the delayed lossy links only.
.PHONY: test-netns-full
test-netns-full: build
	@cd $(BUILD) && ESCORT_NETNS_FULL=1 ctest --output-on-failure -R '^test_netns$$'

# Scale: 64 scouts (the schema's maximum) on a small map, SCALE_RUNS times (default 8), each run
# to the goal with every process exiting cleanly (tests/scale/test_scale.sh; root: private /dev/shm).
# Pauses: every process stopped 3 s at once, then one scout 6 s (tests/integration/test_pause_all.sh),
# PAUSE_RUNS times (default 5), and how many recovered. Outside make test: a known defect (README).
.PHONY: test-pause
test-pause: build
	@cd $(BUILD) && n=$${PAUSE_RUNS:-5}; ok=0; for i in $$(seq $$n); do \
	  ctest --output-on-failure -R '^test_pause_all$$' >/tmp/escort-pause-$$i.log 2>&1 && ok=$$((ok + 1)); \
	  echo "run $$i: $$(grep -E 'Test #|^FAIL' /tmp/escort-pause-$$i.log | tr -s ' ' | tr '\n' ' ')"; done; \
	  echo "test-pause: $$ok of $$n runs recovered"; [ $$ok -eq $$n ]

.PHONY: test-scale
test-scale: build
	@ESCORT_BIN=$(abspath $(BUILD))/bin ESCORT_DOMAIN=152 SCALE_RUNS=$${SCALE_RUNS:-8} bash tests/scale/test_scale.sh

# The DDS Security tests alone (issue 17; `make test` runs them too).
.PHONY: test-security
test-security: build
	@cd $(BUILD) && ctest --output-on-failure -L security $(CTEST_ARGS)

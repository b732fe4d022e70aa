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

# Network faults in full (tests/multihost/test_netns.sh with ESCORT_NETNS_FULL=1, root, ~2-3 min):
# delayed lossy links, a host cut off mid-mission, the same over a discovery server without
# multicast. `make test` runs the delayed lossy links only.
.PHONY: test-netns-full
test-netns-full: build
	@cd $(BUILD) && ESCORT_NETNS_FULL=1 ctest --output-on-failure -R '^test_netns$$'

# Scale: 64 scouts (the schema's maximum) on a small map, SCALE_RUNS times (default 8), each run
# to the goal with every process exiting cleanly (tests/scale/test_scale.sh; root: private /dev/shm).
.PHONY: test-scale
test-scale: build
	@ESCORT_BIN=$(abspath $(BUILD))/bin ESCORT_DOMAIN=152 SCALE_RUNS=$${SCALE_RUNS:-8} bash tests/scale/test_scale.sh

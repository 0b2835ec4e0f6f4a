# The two set-up commands: `make demo` and `make test`. Both install what is missing first.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=RelWithDebInfo

.PHONY: drivers-live transport-live fuzz vcan-vm reproduce npm-test-deps fault-matrix estop-campaign soak-live all deps build test demo bench soak-base-stall soak-arm-stall campaigns perception-campaign clean

all: build

deps:
	@bash scripts/install-deps.sh

$(BUILD)/Makefile: CMakeLists.txt
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS)

build: deps $(BUILD)/Makefile
	cmake --build $(BUILD) -j$(JOBS)

# Unit and integration tests (ctest). Integration tests pick their own DDS domain ids.
# Live tests may repeat a run once when a measured host stall spoiled it; every such retry is listed.
# Test-only npm packages (the MCAP reference reader and the ROS 2 CDR decoder) into the build tree.
NPM_TEST_PACKAGES = @mcap/core@2.2.2 @foxglove/rosmsg@5.0.5 @foxglove/rosmsg2-serialization@3.1.0
npm-test-deps:
	@if [ ! -d $(BUILD)/npm/node_modules/@mcap/core ]; then mkdir -p $(BUILD)/npm && \
	  npm install --prefix $(BUILD)/npm --no-audit --no-fund $(NPM_TEST_PACKAGES); fi

test: build npm-test-deps
	rm -f $(BUILD)/test-retries.log
	touch $(BUILD)/test-started.stamp
	cd $(BUILD) && ctest --output-on-failure -j2 --timeout 300; rc=$$?; \
	  if [ -s test-retries.log ]; then echo "Retries after a measured host stall: $$(wc -l < test-retries.log)"; cat test-retries.log; \
	  else echo "Retries after a measured host stall: 0"; fi; \
	  bash $(CURDIR)/scripts/check-shm.sh test-started.stamp || rc=1; exit $$rc

# The most complete end-to-end job that exists today (see docs/scenarios.md).
demo: build
	bash scripts/demo.sh $(BUILD)

bench: build
	$(BUILD)/bin/bench_kinematics --benchmark_min_time=0.2
	$(BUILD)/bin/bench_arm_control --benchmark_min_time=0.2
	$(BUILD)/bin/bench_sim --benchmark_min_time=0.2
	$(BUILD)/bin/bench_base_control --benchmark_min_time=0.2
	$(BUILD)/bin/bench_dds
	$(BUILD)/bin/bench_perception --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

# Soaks outside `make test`: phri-base-control or phri-arm-control stalled 0.5 s mid-run, 20 live runs (16 s each).
soak-base-stall: build
	bash scripts/soak-stall.sh base 20 $(BUILD)

soak-arm-stall: build
	bash scripts/soak-stall.sh arm 20 $(BUILD)

# The kill/stall matrix (tests/integration/test_fault_matrix.cpp): 4 components x {SIGKILL, SIGSTOP
# 0.5 s} x {under the launcher, alone}, 3 live runs of 16 s each (about 17 min); one line per cell.
fault-matrix: build
	$(BUILD)/bin/integration_tests --gtest_filter='All/FaultMatrix.*' 2>&1 | tee $(BUILD)/fault-matrix.log | \
	  grep -E '^(CELL|\[  FAILED|\[  PASSED)'; grep -q '^\[  PASSED  \] 16 tests' $(BUILD)/fault-matrix.log

# The latched emergency stop, 50 trials at random moments of a live walk (docs/supervisor.md).
estop-campaign: build
	$(BUILD)/bin/integration_tests --gtest_filter='EstopCampaign.*' 2>&1 | tee $(BUILD)/estop-campaign.log | \
	  grep -E '^(ESTOP|estop seed|\[  FAILED|\[  PASSED)'; grep -q '^\[  PASSED  \] 1 test' $(BUILD)/estop-campaign.log

# The live runs through the drivers and emulators, 5 runs each (docs/drivers.md); DriversLiveAlone
# (one driver at a time) only here.
drivers-live: build
	$(BUILD)/bin/integration_tests --gtest_filter='DriversLive.*:DriversLiveAlone.*' --gtest_repeat=5 2>&1 | tee $(BUILD)/drivers-live.log | \
	  grep -E '^(through|RETRY|\[  FAILED|\[       OK)'; ! grep -q '^\[  FAILED' $(BUILD)/drivers-live.log

# The joint transportation live with the handle seen by phri-perception, 5 runs (docs/supervisor.md).
transport-live: build
	$(BUILD)/bin/integration_tests --gtest_filter='LiveTransportImages.*' --gtest_repeat=5 2>&1 | tee $(BUILD)/transport-live.log | \
	  grep -E '^(live Fig|RETRY|\[  FAILED|\[       OK)'; ! grep -q '^\[  FAILED' $(BUILD)/transport-live.log

# Live soaks of the demo (docs/live-timing.md): 20 runs of 60 s with each step trigger.
soak-live: build
	OUT=$(BUILD)/runs/soak_timer bash scripts/soak-live.sh config/scenarios/demo.yaml 20 60
	OUT=$(BUILD)/runs/soak_event bash scripts/soak-live.sh config/scenarios/demo.yaml 20 60 -- --arm-trigger joint_state

# The randomized campaigns of docs/scenarios.md: 1000 arm seeds (also in make test) and 500 mobile seeds.
campaigns: build
	$(BUILD)/bin/phri campaign arm --seeds 1000 --out $(BUILD)/runs/campaign_arm
	$(BUILD)/bin/phri campaign mobile --seeds 500 --out $(BUILD)/runs/campaign_mobile
	$(MAKE) perception-campaign

# The perception campaign (docs/perception.md): 200 rendered sequences (12000 stereo pairs, about
# 2.5 min on one core); `make test` runs a 10-sequence smoke of it.
perception-campaign: build
	mkdir -p $(BUILD)/runs
	$(BUILD)/bin/phri perception evaluate --sequences 200 --seed 1000 --out $(BUILD)/runs/perception_campaign.md

# docs/reproduction.md: every figure row of config/reproduction.yaml run offline under each
# constant set (docs/reproduction.md says how); the test reproduction_current checks it is current.
reproduce: build
	python3 scripts/reproduce.py $(BUILD)/bin/phri docs/reproduction.md --work $(BUILD)/runs/reproduce --plots

# Every driver decoder under libFuzzer for 10 million executions (docs/drivers.md); `make test`
# runs 200 000 each. A crash leaves its input in $(BUILD)/fuzz: make it a regression input.
fuzz: deps
	bash scripts/fuzz.sh $(BUILD)/fuzz-long 10000000

# The LWA driver on vcan0 in a VM (qemu, Debian's kernel); also in `make test` (label vm).
vcan-vm: deps
	bash tests/vm/run_vcan_test.sh $(BUILD) .

clean:
	rm -rf $(BUILD)

# The two entry points of the README. Both install missing Debian packages
# (as root, via apt-get), configure a Release build in build/ and build it.
# `make sanitize` builds the `sanitizers` preset (clang, ASan + UBSan, build-asan/) and runs
# its tests and the fuzz targets; `make format-check` lists what clang-format would change;
# `make format` formats the lines changed against HEAD. `make run` builds the command line
# only; `make test` builds everything.
BUILD ?= build
JOBS  ?= $(shell nproc)
SCENE ?= assets/scenes/sphere-over-ground/scene.json
OUT   ?= results/sphere-over-ground

.PHONY: deps configure build run test bench clean sanitize format format-check

deps:
	@scripts/install-deps.sh

# ccache, when installed, keeps rebuilds of unchanged sources short.
LAUNCHER := $(if $(shell command -v ccache),-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# A unity build (8 sources per compiler call) halves a fresh build: the heavy headers
# (nlohmann/json, CLI11, OpenVDB, Catch2) are parsed and instantiated once per batch.
# UNITY=OFF compiles one source per call, which keeps edit-rebuild cycles short.
UNITY ?= ON

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DCMAKE_UNITY_BUILD=$(UNITY) $(LAUNCHER) > /dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

run: configure
	@cmake --build $(BUILD) -j $(JOBS) --target plenoscene_cli
	$(BUILD)/apps/plenoscene/plenoscene simulate $(SCENE) -o $(OUT)
	@echo "Results are in $(OUT)/ (facets.ply, lightfield.vdb, report.json, previews/*.png)"

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	$(BUILD)/apps/bench/bench_direct_sky

sanitize:
	@scripts/install-deps.sh sanitizers
	@cmake --preset sanitizers > /dev/null
	@cmake --build --preset sanitizers -j $(JOBS) --target plenoscene_tests plenoscene_cli \
	  scene_file_fuzz table_readers_fuzz obj_fuzz store_fuzz
	ctest --preset sanitizers -j $(JOBS)

format-check:
	@scripts/install-deps.sh format
	@scripts/format.sh check

format:
	@scripts/install-deps.sh format
	@scripts/format.sh changed

clean:
	rm -rf $(BUILD)

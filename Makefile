# SepNav: every install and build step. `make test` and `make run` work from a fresh clone on Debian 12.
SHELL := /bin/bash
.DEFAULT_GOAL := all
.SUFFIXES:

ROOT    := $(abspath .)
BUILD   := $(ROOT)/build
VENV    := $(ROOT)/.venv
PY      := $(VENV)/bin/python
JOBS    ?= $(shell nproc 2>/dev/null || echo 2)
PREFIX  ?= /usr/local
TARGET  ?= host

# Debian packages: toolchains (host, Cortex-M, armhf, big-endian MIPS, clang 14 with the libFuzzer and sanitizer
# runtimes of libclang-rt-14-dev for the fuzz targets), qemu (user mode for the cross tests, qemu-system-arm for the
# processor-in-the-loop boards), libraries, tools; a JDK (the Java LCM types and lcm-spy of tools/spy: default-jdk is
# the full one, lcm-spy's window needs AWT) and xvfb (the test of lcm-spy's window without a display).
APT_PACKAGES := build-essential cmake ninja-build pkg-config git ca-certificates xz-utils \
  libeigen3-dev libceres-dev libcmocka-dev libglib2.0-dev libglib2.0-0 \
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev zlib1g-dev \
  gcc-arm-none-eabi libnewlib-arm-none-eabi binutils-arm-none-eabi \
  gcc-arm-linux-gnueabihf libc6-dev-armhf-cross gcc-mips-linux-gnu libc6-dev-mips-cross qemu-user qemu-system-arm \
  valgrind gcovr python3 python3-venv python3-dev iproute2 util-linux dpkg-dev procps \
  openmpi-bin libopenmpi-dev clang libclang-rt-14-dev default-jdk xvfb xauth
# (xauth: xvfb-run needs it; it is only a Recommends of xvfb, which --no-install-recommends leaves out.)

# Debian's own python (the venv must not depend on a pyenv or a user's interpreter).
SYS_PYTHON := $(firstword $(wildcard /usr/bin/python3) python3)
# The generated Python LCM types (package sepnav) are build output: on PYTHONPATH. The tools themselves
# (tools/sepnav_tools) are installed into the venv in editable mode by `make setup` (pyproject.toml).
PYPATH     = $(BUILD)/lcmtypes/lcmtypes
export PATH := $(VENV)/bin:$(PATH)

# Every CMake tree is a configure preset of CMakePresets.json (flags, build type, toolchain, options live there);
# the Makefile only picks the preset and the folder. A preset's folder is build/<preset> (build/ for host,
# build/cross/<target> for a cross target); -B and the few folder-valued PRESET_ARGS_<preset> keep
# `make BUILD=/elsewhere` working. A tree is configured again when CMakePresets.json changes (CMake itself re-runs
# when a CMakeLists.txt changes). $(call configure,PRESET,DIR): output in DIR/configure.log, shown on failure.
configure = mkdir -p $(2) && cmake --preset $(1) -B $(2) $(PRESET_ARGS_$(1)) >$(2)/configure.log 2>&1 || \
  { cat $(2)/configure.log; exit 1; }
CROSS_LINUX := armhf-linux mips-linux
$(foreach t,$(CROSS_LINUX),$(eval PRESET_ARGS_$(t) := -DCMOCKA_ROOT=$(BUILD)/cross/$(t)/cmocka))
PRESET_ARGS_sanitize-c := -DSEPNAV_SIM_BIN_DIR=$(BUILD)/bin
$(BUILD)/build.ninja: CMakePresets.json | setup
	@$(call configure,host,$(BUILD))
$(BUILD)/cross/%/build.ninja: CMakePresets.json | setup
	@$(call configure,$*,$(BUILD)/cross/$*)
$(BUILD)/%/build.ninja: CMakePresets.json | setup
	@$(call configure,$*,$(BUILD)/$*)

.PHONY: setup setup-apt setup-venv all test test-c test-py lint run run-sil cross test-cross sanitize sanitize-c \
        coverage bench install clean distclean help fuzz fuzz-build reproduce reproduce-quick pil spy

help:
	@echo "make setup | all | test | lint | run | reproduce [QUICK=1] | reproduce-quick | pil [PIL_BOARD=mps2-an386] | spy [SPY_ARGS=...] | cross | cross-TARGET | test-cross | sanitize | sanitize-c | coverage | fuzz [FUZZ_SECONDS=N] | bench | install PREFIX=... | clean"

# --------------------------------------------------------------------------------------------- setup
setup: setup-apt setup-venv

# apt only for what is missing; as root directly, otherwise through sudo. Enables deb-src (for the cross cmocka).
setup-apt:
	@missing=""; for p in $(APT_PACKAGES); do \
	  dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q '^install ok installed' || missing="$$missing $$p"; \
	done; \
	src=/etc/apt/sources.list.d/sepnav-deb-src.sources; \
	if [ -n "$$missing" ] || [ ! -f $$src ]; then \
	  SUDO=""; [ "$$(id -u)" = 0 ] || SUDO=sudo; \
	  if [ ! -f $$src ] && [ -f /etc/apt/sources.list.d/debian.sources ]; then \
	    sed 's/^Types: deb$$/Types: deb-src/' /etc/apt/sources.list.d/debian.sources | $$SUDO tee $$src >/dev/null; \
	  fi; \
	  echo "setup: installing$$missing"; \
	  $$SUDO apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq --no-install-recommends $$missing >/dev/null || exit 1; \
	fi

# The venv is rebuilt only when tools/requirements.txt changes; the tools package (pyproject.toml) is installed
# into it in editable mode (the venv's own setuptools, no download), reinstalled when pyproject.toml changes.
setup-venv: $(VENV)/.stamp-tools
$(VENV)/.stamp: tools/requirements.txt
	@echo "setup: creating $(VENV) from tools/requirements.txt"
	rm -rf $(VENV)
	$(SYS_PYTHON) -m venv $(VENV)
	$(VENV)/bin/pip install -q --disable-pip-version-check -r tools/requirements.txt
	touch $@
$(VENV)/.stamp-tools: $(VENV)/.stamp pyproject.toml
	$(VENV)/bin/pip install -q --disable-pip-version-check --no-build-isolation --no-deps -e $(ROOT)
	touch $@

# --------------------------------------------------------------------------------------------- host build
# Preset host: -O3 -g, no fast-math (results bit-identical to -O2, checked on campaign rows; the SIL campaign
# about 4 % faster: docs/performance.md). Cross builds keep their own -Os.
all: setup $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS)

# Everything CI runs (.ci/run is `make test`): the host tests, the C programs and their tests under the
# sanitizers (sanitize-c), lint and pytest, then every fuzz target for TEST_FUZZ_SECONDS.
test: all fuzz-build
	@set -o pipefail; rc=0; \
	(cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 900) || rc=1; \
	$(MAKE) --no-print-directory sanitize-c || rc=1; \
	$(MAKE) --no-print-directory lint || rc=1; \
	$(MAKE) --no-print-directory test-py || rc=1; \
	$(MAKE) --no-print-directory fuzz FUZZ_SECONDS=$(TEST_FUZZ_SECONDS) || rc=1; \
	exit $$rc

test-py: setup
	PYTHONPATH=$(PYPATH) SEPNAV_BUILD=$(BUILD) $(PY) -m pytest -q tests/tools

# ruff (pyproject.toml [tool.ruff]) over every Python file of the project.
lint: setup
	$(VENV)/bin/ruff check --no-cache $(ROOT)

run: all
	PYTHONPATH=$(PYPATH) SEPNAV_BUILD=$(BUILD) $(ROOT)/tools/run_main.sh $(BUILD)

# The paper's reproduction (docs/reproduction.md, docs/figures/): the full study (about 6 minutes on 2 cores from
# an empty cache, docs/performance.md; runs are cached in build/reproduce/runs, keyed by their inputs and the sepnav binary's bytes, so a
# rerun with the same build is incremental and a rebuilt sepnav computes everything again). QUICK=1 (or
# reproduce-quick): a smaller study, written to build/reproduce/report-quick/ so the committed report is not replaced.
reproduce: all
	PYTHONPATH=$(PYPATH) $(PY) -m sepnav_tools.reproduce --build $(BUILD) --jobs $(JOBS) $(if $(QUICK),--quick)

reproduce-quick:
	$(MAKE) --no-print-directory reproduce QUICK=1

# Watch a run live in lcm-spy (docs/sil.md, "Watching a run live"): a SIL trial paced to the wall clock, by default.
SPY_ARGS ?= -- -- --trials 1 --realtime
spy: all
	$(ROOT)/tools/spy --build $(BUILD) $(SPY_ARGS)

run-sil: all
	PYTHONPATH=$(PYPATH) SEPNAV_BUILD=$(BUILD) $(ROOT)/tools/run_sil_trial.sh $(BUILD)

# Processor-in-the-loop (docs/pil.md): one full-orbit SIL trial through the board image on qemu-system-arm
# (PIL_BOARD mps2-an500: Cortex-M7, or mps2-an386: Cortex-M4F; the images are built by `all`), compared with the host
# fsw_target run of the same seed; prints one JSON line. Logs in build/pil/run-$(PIL_BOARD).
PIL_BOARD ?= mps2-an500
PIL_ARGS  ?= --trials 1 --seed 11
pil: all
	$(ROOT)/tools/pil_run --build $(BUILD) --board $(PIL_BOARD) -- $(PIL_ARGS)

# --------------------------------------------------------------------------------------------- fuzz
# libFuzzer targets (tests/fuzz/targets.txt lists them with their corpus folder and input size) in their own clang
# tree, preset fuzz: the code under test built with -fsanitize=fuzzer-no-link,address,undefined, only the fuzz
# targets and the libraries they use are built. `make fuzz FUZZ_SECONDS=N` runs every target for N s (two at a
# time) from the corpus in the repository; new inputs and crash reproducers go to build/fuzz/out, never into the
# repository. `make test` runs each for TEST_FUZZ_SECONDS.
FUZZ_SECONDS      ?= 300
TEST_FUZZ_SECONDS ?= 30
FUZZ_BUILD        := $(BUILD)/fuzz
fuzz-build: setup $(FUZZ_BUILD)/build.ninja
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target fuzz_all

fuzz: fuzz-build
	$(ROOT)/tests/fuzz/run_fuzz.sh $(FUZZ_BUILD) $(FUZZ_SECONDS)

# --------------------------------------------------------------------------------------------- cross
CMOCKA_VER := 1.1.5
CMOCKA_SRC := $(BUILD)/third_party/cmocka-$(CMOCKA_VER)

# CMocka for the Linux cross targets, from Debian's cmocka source package.
$(CMOCKA_SRC)/CMakeLists.txt: | setup
	mkdir -p $(BUILD)/third_party
	cd $(BUILD)/third_party && apt-get source --download-only cmocka >/dev/null 2>&1 && \
	  tar xf cmocka_$(CMOCKA_VER).orig.tar.xz
	test -f $@

$(BUILD)/cross/%/cmocka/lib/libcmocka.a: $(CMOCKA_SRC)/CMakeLists.txt
	cmake -S $(CMOCKA_SRC) -B $(BUILD)/cross/$*/cmocka-build -G Ninja \
	  -DCMAKE_TOOLCHAIN_FILE=$(ROOT)/cmake/toolchains/$*.cmake -DCMAKE_BUILD_TYPE=Release \
	  -DWITH_STATIC_LIB=ON -DBUILD_SHARED_LIBS=OFF -DUNIT_TESTING=OFF -DWITH_EXAMPLES=OFF \
	  -DPICKY_DEVELOPER=OFF -DCMAKE_INSTALL_PREFIX=$(BUILD)/cross/$*/cmocka -DCMAKE_INSTALL_LIBDIR=lib >/dev/null
	cmake --build $(BUILD)/cross/$*/cmocka-build -j $(JOBS) >/dev/null
	cmake --install $(BUILD)/cross/$*/cmocka-build >/dev/null
	@lib=$$(find $(BUILD)/cross/$*/cmocka/lib -name 'libcmocka*.a' | head -1); \
	  [ "$$lib" = "$@" ] || cp "$$lib" $@

# One configure preset per cross target, named as its toolchain file (cmake/toolchains/NAME.cmake; the hidden presets
# cross-baremetal and cross-linux carry the rest): `make cross-NAME` configures and builds build/cross/NAME.
# Linux targets (preset cross-linux) get the cross CMocka first; bare-metal ones build the module at -Os and their
# firmware images. cross-board-m7 is the Cortex-M7 board image with its receiver's capacities (FSW_MAX_OBS = 24,
# docs/hil.md, Budgets): preset board-m7, target fsw_target_m7 only.
cross-%: setup
	@$(if $(filter $*,$(CROSS_LINUX)),$(MAKE) --no-print-directory $(BUILD)/cross/$*/cmocka/lib/libcmocka.a &&) true
	@$(MAKE) --no-print-directory $(BUILD)/cross/$*/build.ninja
	cmake --build $(BUILD)/cross/$* -j $(JOBS) $(if $(filter board-m7,$*),--target fsw_target_m7)

CROSS_TARGETS := cortex-m4f cortex-m7 armhf-linux
cross: $(addprefix cross-,$(CROSS_TARGETS)) cross-board-m7
	@$(ROOT)/tools/size_table.sh $(BUILD)/cross $(CROSS_TARGETS)

test-cross: cross-armhf-linux cross-mips-linux
	@rc=0; for t in armhf-linux mips-linux; do \
	  echo "== fsw tests under qemu ($$t)"; \
	  (cd $(BUILD)/cross/$$t && ctest --output-on-failure -j $(JOBS)) || rc=1; \
	done; exit $$rc

# --------------------------------------------------------------------------------------------- checks
# Every test under ASan + UBSan + LSan (preset sanitize, build/sanitize; UBSan's vptr check off for C++, see the
# preset). Tests too slow under the sanitizers read SEPNAV_SANITIZE=1 and run a smaller case (the MPI equivalence).
SAN_ENV := ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 SEPNAV_SANITIZE=1
sanitize: setup $(BUILD)/sanitize/build.ninja
	cmake --build $(BUILD)/sanitize -j $(JOBS)
	cd $(BUILD)/sanitize && $(SAN_ENV) ctest --output-on-failure -j $(JOBS) --timeout 1800

# The C programs under the sanitizers, part of `make test` (preset sanitize-c, build/sanitize-c): the flight module,
# fsw_node, hil_stub, fsw_target and the fsw/hil/sil tests, the SIL and HIL loops driven by the host tree's
# simulator (not rebuilt); a leak in fsw_node or hil_stub at exit fails the loop tests. C++ tests of tests/sil are
# listed as disabled there (they need the simulator's libraries): `make sanitize` runs them.
sanitize-c: all
	@$(MAKE) --no-print-directory $(BUILD)/sanitize-c/build.ninja
	cmake --build $(BUILD)/sanitize-c -j $(JOBS)
	cd $(BUILD)/sanitize-c && $(SAN_ENV) ctest --output-on-failure -j $(JOBS) --timeout 1800 -L 'fsw|hil|sil|sanitize'

# Line coverage of the flight module by its own tests (preset coverage: the module and tests/fsw).
coverage: setup $(BUILD)/coverage/build.ninja
	cmake --build $(BUILD)/coverage -j $(JOBS)
	find $(BUILD)/coverage -name '*.gcda' -delete
	cd $(BUILD)/coverage && ctest -L fsw --output-on-failure -j $(JOBS)
	gcovr -r $(ROOT) --filter '$(ROOT)/fsw/src/' $(BUILD)/coverage --print-summary --fail-under-line 90

bench: all cross
	@$(ROOT)/tools/bench/run_all.sh $(BUILD)

# `make install PREFIX=... [TARGET=cortex-m7|cortex-m4f|armhf-linux|mips-linux]`: the flight module only.
install:
	@if [ "$(TARGET)" = host ]; then \
	  $(MAKE) --no-print-directory $(BUILD)/fsw-install/build.ninja && cmake --build $(BUILD)/fsw-install && \
	  cmake --install $(BUILD)/fsw-install --prefix $(PREFIX); \
	else \
	  $(MAKE) --no-print-directory cross-$(TARGET) && cmake --install $(BUILD)/cross/$(TARGET) --prefix $(PREFIX); \
	fi

clean:
	rm -rf $(BUILD)

distclean: clean
	rm -rf $(VENV)

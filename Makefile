# Relative Hell for framebuffers: the one build.
#
#   make            build/relhell and build/rhcalc
#   make run        install what is missing, build, play
#   make test       install what is missing, build and run fixedpoint-tests/
#   make asan       the same tests under AddressSanitizer + UBSan (in build/asan)
#   make bench      benchmarks that print figures and ratios (never pass/fail)
#   make install    PREFIX, DESTDIR
#
# Cross build for a Raspberry Pi: make CROSS=aarch64-linux-gnu- (with a
# PKG_CONFIG that points at the target's libraries).

PREFIX     ?= /usr/local
BINDIR     ?= $(PREFIX)/bin
BUILD      ?= build
CROSS      ?=
ifneq ($(CROSS),)
CXX        := $(CROSS)g++
endif
PKG_CONFIG ?= pkg-config
CXXFLAGS   ?= -O2 -g
LDFLAGS    ?=
SANITIZE   ?=
# Parallel jobs of the builds that make run/test/asan/bench start themselves.
JOBS       ?= $(shell nproc 2>/dev/null || echo 2)

# Libraries of the game, found with pkg-config (see tools/install-deps).
PKGS := libpng

RH_CXXFLAGS = -std=c++20 -Wall -Wextra -Werror -MMD -MP -Isrc $(SANITIZE)
PKG_CFLAGS  = $(shell $(PKG_CONFIG) --cflags $(PKGS))
PKG_LIBS    = $(shell $(PKG_CONFIG) --libs $(PKGS))
GTEST_LIBS  = -lgtest -lpthread

core_src     := $(wildcard src/*.cpp src/*/*.cpp)
platform_src := $(filter-out platform/main.cpp,$(wildcard platform/*.cpp))
test_src     := $(wildcard fixedpoint-tests/*.cpp)
rhcalc_src   := $(wildcard tools/rhcalc/*.cpp)
bench_src    := $(wildcard tools/bench/*.cpp)

obj = $(patsubst %.cpp,$(BUILD)/obj/%.o,$(1))

core_lib     := $(BUILD)/librhcore.a
platform_lib := $(BUILD)/librhplatform.a

.PHONY: all run test tests asan bench install clean deps
.DEFAULT_GOAL := all

all: $(BUILD)/relhell $(BUILD)/rhcalc

deps:
	@tools/install-deps

run: deps
	@$(MAKE) --no-print-directory -j$(JOBS) all
	$(BUILD)/relhell $(ARGS)

# The test binary runs last, in this make, so its summary line
# "tests: N passed, M failed" is the last line printed.
test: deps
	@$(MAKE) --no-print-directory -j$(JOBS) tests
	@$(BUILD)/relhell-tests

tests: $(BUILD)/relhell-tests $(BUILD)/relhell $(BUILD)/rhcalc

asan: deps
	@$(MAKE) --no-print-directory -j$(JOBS) BUILD=build/asan CXXFLAGS="-O1 -g -fno-omit-frame-pointer" \
	    SANITIZE="-fsanitize=address,undefined -fno-sanitize-recover=all" tests
	@UBSAN_OPTIONS=print_stacktrace=1 build/asan/relhell-tests

bench: deps
	@$(MAKE) --no-print-directory -j$(JOBS) $(BUILD)/relhell-bench
	@$(BUILD)/relhell-bench

$(core_lib): $(call obj,$(core_src))
	@mkdir -p $(@D)
	rm -f $@ && $(AR) rcs $@ $^

$(platform_lib): $(call obj,$(platform_src))
	@mkdir -p $(@D)
	rm -f $@ && $(AR) rcs $@ $^

$(BUILD)/relhell: $(call obj,platform/main.cpp) $(platform_lib) $(core_lib)
	$(CXX) $(CXXFLAGS) $(SANITIZE) $(LDFLAGS) -o $@ $^ $(PKG_LIBS)

$(BUILD)/rhcalc: $(call obj,$(rhcalc_src)) $(core_lib)
	$(CXX) $(CXXFLAGS) $(SANITIZE) $(LDFLAGS) -o $@ $^ $(PKG_LIBS)

$(BUILD)/relhell-tests: $(call obj,$(test_src)) $(platform_lib) $(core_lib)
	$(CXX) $(CXXFLAGS) $(SANITIZE) $(LDFLAGS) -o $@ $^ $(PKG_LIBS) $(GTEST_LIBS)
# The command-line tests run these programs, so building the test binary
# alone (make build/relhell-tests) brings them up to date too; order-only,
# because a new program does not make the test binary stale.
$(BUILD)/relhell-tests: | $(BUILD)/relhell $(BUILD)/relhell-restore-console

$(BUILD)/relhell-bench: $(call obj,$(bench_src)) $(platform_lib) $(core_lib)
	$(CXX) $(CXXFLAGS) $(SANITIZE) $(LDFLAGS) -o $@ $^ $(PKG_LIBS)

$(BUILD)/obj/%.o: %.cpp
	@mkdir -p $(@D)
	$(CXX) $(RH_CXXFLAGS) $(PKG_CFLAGS) $(CPPFLAGS) $(CXXFLAGS) -c -o $@ $<

install: all
	install -d $(DESTDIR)$(BINDIR)
	install -m 755 $(BUILD)/relhell $(BUILD)/rhcalc $(DESTDIR)$(BINDIR)/

clean:
	rm -rf $(BUILD)

-include $(shell find $(BUILD)/obj -name '*.d' 2>/dev/null)

# --- every header compiles on its own (includes what it uses) ---
headers := $(wildcard src/*.h src/*/*.h)
$(BUILD)/headers.stamp: $(headers)
	@mkdir -p $(@D)
	@for h in $(headers); do \
	    echo "#include \"$${h#src/}\"" | $(CXX) -std=c++20 -Wall -Wextra -Werror -Isrc $(PKG_CFLAGS) \
	        -x c++ -fsyntax-only - || { echo "header does not compile alone: $$h" >&2; exit 1; }; \
	done
	@touch $@
tests: $(BUILD)/headers.stamp

# --- render ---
# Font files may be gzip-compressed (.psf.gz), read through zlib.
PKGS += zlib
# The pixel loops (fills, blends, format conversion, cell sweeps) are written
# to be vectorised; -O3 turns that on for these files only.
$(BUILD)/obj/src/render/painter.o $(BUILD)/obj/src/render/convert.o $(BUILD)/obj/src/render/raster.o \
    $(BUILD)/obj/src/render/text.o $(BUILD)/obj/src/render/convex.o $(BUILD)/obj/src/render/fill_bits.o: CXXFLAGS += -O3

.PHONY: fbdump2png
fbdump2png: $(BUILD)/fbdump2png
all tests: $(BUILD)/fbdump2png
$(BUILD)/fbdump2png: $(call obj,$(wildcard tools/fbdump2png/*.cpp)) $(platform_lib) $(core_lib)
	$(CXX) $(CXXFLAGS) $(SANITIZE) $(LDFLAGS) -o $@ $^ $(PKG_LIBS)

# --- output ---
# DRM/KMS dumb buffers (platform/drm.cpp) through libdrm.
PKGS += libdrm
# tools/relhell-restore-console: text mode back after a SIGKILL.
all tests: $(BUILD)/relhell-restore-console
$(BUILD)/relhell-restore-console: $(call obj,tools/relhell-restore-console/main.cpp)
	$(CXX) $(CXXFLAGS) $(SANITIZE) $(LDFLAGS) -o $@ $^
install: install-restore-console
.PHONY: install-restore-console output-guest
install-restore-console: $(BUILD)/relhell-restore-console
	install -d $(DESTDIR)$(BINDIR)
	install -m 755 $(BUILD)/relhell-restore-console $(DESTDIR)$(BINDIR)/
# tools/output-guest: the sinks' checks for the QEMU guest (README.md, "For tests and the QEMU guest").
output-guest: $(BUILD)/rh-kdmode $(BUILD)/relhell $(BUILD)/relhell-restore-console
$(BUILD)/rh-kdmode: $(call obj,tools/output-guest/rh-kdmode.cpp)
	$(CXX) $(CXXFLAGS) $(SANITIZE) $(LDFLAGS) -o $@ $^

# --- input ---
# hidapi's hidraw backend by default; HIDAPI=hidapi-libusb reads pads through
# libusb instead (it detaches the kernel driver). libgpiod 2.x is used when
# pkg-config reports it (kernel debounce), else the 1.6 API.
HIDAPI   ?= hidapi-hidraw
PKGS     += $(HIDAPI) libusb-1.0 libgpiod
GPIOD_V2 := $(shell $(PKG_CONFIG) --atleast-version=2 libgpiod 2>/dev/null && echo yes)
ifeq ($(GPIOD_V2),yes)
$(BUILD)/obj/platform/gpiod.o: CPPFLAGS += -DRH_GPIOD_V2
endif
$(BUILD)/obj/fixedpoint-tests/input_platform_test.o: CPPFLAGS += -Iplatform

# Rewrites the seed corpora from fixedpoint-tests/input_vectors.h.
.PHONY: input-seeds
input-seeds: $(BUILD)/input-seeds
	$(BUILD)/input-seeds fixedpoint-tests/corpus
$(BUILD)/input-seeds: $(call obj,tools/input-seeds/main.cpp)
	$(CXX) $(CXXFLAGS) $(SANITIZE) $(LDFLAGS) -o $@ $^
$(BUILD)/obj/tools/input-seeds/main.o: CPPFLAGS += -Ifixedpoint-tests

# --- fuzz ---
# libFuzzer targets, one per parser (clang only; `make test` does not need
# clang: it runs each seed corpus once through the same entry points).
# make fuzz builds them; make fuzz-run runs each for FUZZ_SECONDS seconds,
# keeping new inputs in build/fuzz/work/<name>.
FUZZ_CXX     ?= clang++-14
FUZZ_SECONDS ?= 60
FUZZ_FLAGS    = -std=c++20 -O1 -g -Wall -Wextra -Werror -Isrc -fsanitize=fuzzer,address,undefined \
                -fno-sanitize-recover=all
fuzz_names   := $(patsubst fixedpoint-tests/fuzz/%.cpp,%,$(wildcard fixedpoint-tests/fuzz/*.cpp))
input_src    := $(wildcard src/input/*.cpp)
shell_fuzz_src := src/shell/replay.cpp src/shell/bytes.cpp

.PHONY: fuzz fuzz-run
fuzz:
	@tools/install-deps --fuzz
	@$(MAKE) --no-print-directory $(addprefix $(BUILD)/fuzz/,$(fuzz_names))

$(BUILD)/fuzz/shell_%: fixedpoint-tests/fuzz/shell_%.cpp $(shell_fuzz_src)
	@mkdir -p $(@D)
	$(FUZZ_CXX) $(FUZZ_FLAGS) -o $@ $^

$(BUILD)/fuzz/%: fixedpoint-tests/fuzz/%.cpp $(input_src)
	@mkdir -p $(@D)
	$(FUZZ_CXX) $(FUZZ_FLAGS) -o $@ $^

fuzz-run: fuzz
	@for p in $(fuzz_names); do \
	    mkdir -p $(BUILD)/fuzz/work/$$p; \
	    $(BUILD)/fuzz/$$p -max_total_time=$(FUZZ_SECONDS) -print_final_stats=1 \
	        $(BUILD)/fuzz/work/$$p $(wildcard fixedpoint-tests/corpus/$$p) 2>&1 | \
	        grep -E "stat::number_of_executed_units|ERROR|Done" | sed "s|^|$$p: |" || exit 1; \
	done

# --- tiling ---
# make bench also prints the tiling figures (build/tiling-bench).
.PHONY: bench-tiling
bench: bench-tiling
bench-tiling: $(BUILD)/tiling-bench
	@$(BUILD)/tiling-bench
$(BUILD)/tiling-bench: $(call obj,$(wildcard tools/tiling-bench/*.cpp)) $(core_lib)
	$(CXX) $(CXXFLAGS) $(SANITIZE) $(LDFLAGS) -o $@ $^

# --- guest ---
# Device tests under a real kernel in a QEMU guest (see tools/guest/README.md), with the game
# itself on the guest's framebuffer, DRM card, VT and input devices. `make test` runs them
# first (device-suite: installs the guest packages, builds, boots; under TCG when KVM is not
# usable) and the test runner counts each of their checks as a test Device.<name>
# (fixedpoint-tests/device_suite_test.cpp reads RH_DEVICE_RESULTS). `make device-test` runs
# them alone. The programs use kernel uAPI headers, libdrm's (header only), hidapi, libgpiod
# and libusb.
GUEST_BIN       := $(BUILD)/guest/bin
guest_lib_src   := $(wildcard fixedpoint-tests/guest/lib/*.cpp)
guest_prog_src  := $(wildcard fixedpoint-tests/guest/guest_*.cpp)
guest_programs  := $(patsubst fixedpoint-tests/guest/guest_%.cpp,$(GUEST_BIN)/guest-%,$(guest_prog_src))
guest_lib       := $(BUILD)/guest/libguest.a
GUEST_CPPFLAGS   = -Ifixedpoint-tests/guest $(shell $(PKG_CONFIG) --cflags libdrm hidapi-hidraw libgpiod libusb-1.0 2>/dev/null)

.PHONY: guest-programs device-test device-suite

test: device-suite
test: export RH_DEVICE_RESULTS = $(abspath $(GUEST_CACHE_DIR))/run/results.txt
GUEST_CACHE_DIR ?= $(BUILD)/guest
$(BUILD)/obj/fixedpoint-tests/device_live_trace_test.o: CPPFLAGS += -Iplatform
# A failed check is not the end of make test: the runner counts it (and then fails).
device-suite: deps
	@tools/install-deps --guest
	@$(MAKE) --no-print-directory -j$(JOBS) tests guest-programs
	-@GUEST_CACHE=$(abspath $(GUEST_CACHE_DIR)) tools/guest/run-device-tests

guest-programs: $(guest_programs) $(BUILD)/guest/rh-screencheck $(BUILD)/relhell $(BUILD)/relhell-restore-console

device-test:
	@tools/install-deps --guest
	@$(MAKE) --no-print-directory guest-programs
	@tools/guest/run-device-tests

$(call obj,$(guest_lib_src) $(guest_prog_src) tools/guest/host/screencheck.cpp): CPPFLAGS += $(GUEST_CPPFLAGS)

$(guest_lib): $(call obj,$(guest_lib_src))
	@mkdir -p $(@D)
	rm -f $@ && $(AR) rcs $@ $^

$(GUEST_BIN)/guest-%: $(BUILD)/obj/fixedpoint-tests/guest/guest_%.o $(guest_lib)
	@mkdir -p $(@D)
	$(CXX) $(CXXFLAGS) $(SANITIZE) $(LDFLAGS) -o $@ $^ $(GUEST_LIBS)

# The hidraw test also goes through hidapi's hidraw backend (shared: Debian has no libudev.a).
$(GUEST_BIN)/guest-uhid: GUEST_LIBS = $(shell $(PKG_CONFIG) --libs hidapi-hidraw) -pthread
$(GUEST_BIN)/guest-gpio: GUEST_LIBS = $(shell $(PKG_CONFIG) --libs libgpiod)
$(GUEST_BIN)/guest-usbpad: GUEST_LIBS = $(shell $(PKG_CONFIG) --libs hidapi-hidraw libusb-1.0)
# The game-level tests drive the game itself; the uhid pads' reader is a thread.
$(GUEST_BIN)/guest-gameinput $(GUEST_BIN)/guest-gameconsole $(GUEST_BIN)/guest-gamescreen: GUEST_LIBS = -pthread

$(BUILD)/guest/rh-screencheck: $(call obj,tools/guest/host/screencheck.cpp) $(guest_lib)
	@mkdir -p $(@D)
	$(CXX) $(CXXFLAGS) $(SANITIZE) $(LDFLAGS) -o $@ $^

# --- ds ---
# make bench also prints the dS frame figures (build/ds-bench: heavy wave scene at 1280x720).
.PHONY: bench-ds
bench: bench-ds
bench-ds: $(BUILD)/ds-bench
	@$(BUILD)/ds-bench
$(BUILD)/ds-bench: $(call obj,$(wildcard tools/ds-bench/*.cpp)) $(platform_lib) $(core_lib)
	$(CXX) $(CXXFLAGS) $(SANITIZE) $(LDFLAGS) -o $@ $^ $(PKG_LIBS)
# The bullets' pixel runs (src/ds/spans.cpp) are loops written to be vectorised, as the renderer's;
# -fno-math-errno lets the square roots vectorise (it changes no result, only errno).
$(BUILD)/obj/src/ds/spans.o: CXXFLAGS += -O3 -fno-math-errno

# --- adsview ---
# tools/ads-bench: whole AdS frames after 2 minutes of play, timed and counted by callgrind.
ads_bench_src := $(wildcard tools/ads-bench/*.cpp)
.PHONY: ads-bench
bench: ads-bench
ads-bench: deps
	@$(MAKE) --no-print-directory -j$(JOBS) $(BUILD)/relhell-ads-bench
	@$(BUILD)/relhell-ads-bench
$(BUILD)/relhell-ads-bench: $(call obj,$(ads_bench_src)) $(platform_lib) $(core_lib)
	$(CXX) $(CXXFLAGS) $(SANITIZE) $(LDFLAGS) -o $@ $^ $(PKG_LIBS)

# --- shell ---
# make bench also prints the shell's figures (build/shell-bench): an hour of
# each game, the start-up of build/relhell, the peak memory of a game.
.PHONY: bench-shell
bench: bench-shell
bench-shell: $(BUILD)/shell-bench $(BUILD)/relhell
	@$(BUILD)/shell-bench --relhell $(BUILD)/relhell
$(BUILD)/obj/tools/shell-bench/present.o: CPPFLAGS += -Iplatform
$(BUILD)/shell-bench: $(call obj,$(wildcard tools/shell-bench/*.cpp)) $(platform_lib) $(core_lib)
	$(CXX) $(CXXFLAGS) $(SANITIZE) $(LDFLAGS) -o $@ $^ $(PKG_LIBS)

# --- spacetime ---
# Replays exported as animated GIFs (platform/gif_export.cpp) through giflib, which ships no
# pkg-config file.
PKG_LIBS += -lgif
# tools/spacetime-bench: the spacetime and dual views of both games at 1280x720.
.PHONY: bench-spacetime
bench: bench-spacetime
bench-spacetime: $(BUILD)/spacetime-bench
	@$(BUILD)/spacetime-bench
$(BUILD)/spacetime-bench: $(call obj,$(wildcard tools/spacetime-bench/*.cpp)) $(platform_lib) $(core_lib)
	$(CXX) $(CXXFLAGS) $(SANITIZE) $(LDFLAGS) -o $@ $^ $(PKG_LIBS)

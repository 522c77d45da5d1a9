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
	@$(MAKE) --no-print-directory all
	$(BUILD)/relhell $(ARGS)

# The test binary runs last, in this make, so its summary line
# "tests: N passed, M failed" is the last line printed.
test: deps
	@$(MAKE) --no-print-directory tests
	@$(BUILD)/relhell-tests

tests: $(BUILD)/relhell-tests $(BUILD)/relhell $(BUILD)/rhcalc

asan: deps
	@$(MAKE) --no-print-directory BUILD=build/asan CXXFLAGS="-O1 -g -fno-omit-frame-pointer" \
	    SANITIZE="-fsanitize=address,undefined -fno-sanitize-recover=all" tests
	@UBSAN_OPTIONS=print_stacktrace=1 build/asan/relhell-tests

bench: deps
	@$(MAKE) --no-print-directory $(BUILD)/relhell-bench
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

# --- render ---
# Font files may be gzip-compressed (.psf.gz), read through zlib.
PKGS += zlib

.PHONY: fbdump2png
fbdump2png: $(BUILD)/fbdump2png
tests: $(BUILD)/fbdump2png
fbdump2png_src := $(wildcard tools/fbdump2png/*.cpp)
$(BUILD)/fbdump2png: $(call obj,$(fbdump2png_src)) $(platform_lib) $(core_lib)
	$(CXX) $(CXXFLAGS) $(SANITIZE) $(LDFLAGS) -o $@ $^ $(PKG_LIBS)
# The pixel loops (fills, blends, format conversion, cell sweeps) are written
# to be vectorised; -O3 turns that on for these files only.
$(BUILD)/obj/src/render/painter.o $(BUILD)/obj/src/render/convert.o $(BUILD)/obj/src/render/raster.o: CXXFLAGS += -O3
# Each public header of the renderer compiles on its own.
render_headers := $(wildcard src/render/*.h)
$(BUILD)/render-headers.stamp: $(render_headers)
	@mkdir -p $(@D)
	@for h in $(render_headers); do \
	    echo "#include \"$${h#src/}\"" | $(CXX) -std=c++20 -Wall -Wextra -Werror -Isrc -x c++ -fsyntax-only - || exit 1; \
	done
	@touch $@
tests: $(BUILD)/render-headers.stamp

# --- output ---
# DRM/KMS dumb buffers (platform/drm.cpp) through libdrm.
PKGS += libdrm
# tools/relhell-restore-console: text mode back after a SIGKILL.
all: $(BUILD)/relhell-restore-console
tests: $(BUILD)/relhell-restore-console
$(BUILD)/relhell-restore-console: $(call obj,tools/relhell-restore-console/main.cpp)
	$(CXX) $(CXXFLAGS) $(SANITIZE) $(LDFLAGS) -o $@ $^
install: install-restore-console
.PHONY: install-restore-console
install-restore-console: $(BUILD)/relhell-restore-console
	install -d $(DESTDIR)$(BINDIR)
	install -m 755 $(BUILD)/relhell-restore-console $(DESTDIR)$(BINDIR)/
# tools/output-guest: the sinks' checks for the QEMU guest (README.output.md).
.PHONY: output-guest
output-guest: $(BUILD)/rh-kdmode $(BUILD)/relhell $(BUILD)/relhell-restore-console
$(BUILD)/rh-kdmode: $(call obj,tools/output-guest/rh-kdmode.cpp)
	$(CXX) $(CXXFLAGS) $(SANITIZE) $(LDFLAGS) -o $@ $^
# Each public header of src/host, src/term and src/demo compiles on its own.
output_headers := $(wildcard src/host/*.h src/term/*.h src/demo/*.h)
$(BUILD)/output-headers.stamp: $(output_headers)
	@mkdir -p $(@D)
	@for h in $(output_headers); do \
	    echo "#include \"$${h#src/}\"" | $(CXX) -std=c++20 -Wall -Wextra -Werror -Isrc -x c++ -fsyntax-only - || exit 1; \
	done
	@touch $@
tests: $(BUILD)/output-headers.stamp

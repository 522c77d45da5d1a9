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

# --- tiling ---
# make bench also prints the tiling figures (build/tiling-bench), before the renderer's.
tiling_bench_src := $(wildcard tools/tiling-bench/*.cpp)

.PHONY: bench-tiling
bench: bench-tiling

bench-tiling: $(BUILD)/tiling-bench
	@$(BUILD)/tiling-bench

$(BUILD)/tiling-bench: $(call obj,$(tiling_bench_src)) $(core_lib)
	$(CXX) $(CXXFLAGS) $(SANITIZE) $(LDFLAGS) -o $@ $^

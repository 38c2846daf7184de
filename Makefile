# fxr: one entry point.  `make help` lists the targets.
# Ports, examples and tests add their own rules in */build.mk (included
# below) and append to TEST_TARGETS / DEMO_TARGETS / ALL_TARGETS.

SHELL      := /bin/bash
BUILD      ?= build
PREFIX     ?= /usr/local
DESTDIR    ?=
CC         ?= cc
CXX        ?= c++
AR         ?= ar
JOBS       ?= $(shell nproc 2>/dev/null || echo 2)
# Extra core options for a build, e.g. make CORE_DEFS=-DFXR_SUBPIXEL_BITS=8
CORE_DEFS  ?=

WARN       := -std=c99 -pedantic -Wall -Wextra -Werror
# Header dependencies: every compile of an object writes X.d next to X.o
# (-MMD; -MP adds a phony target per header so a deleted header does not
# stop the build); the .d files are included at the end of this file.
# Rules that compile and link in one command list their headers instead.
# (A build directory from before the .d files: `make clean` once.)
DEPFLAGS   := -MMD -MP
CORE_CFLAGS := $(WARN) -O2 -g -Icore/include $(CORE_DEFS)
SAN        := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
TEST_CFLAGS := -std=c11 -Wall -Wextra -Werror -O1 -g $(SAN) -Icore/include -Ihost_tests -Iports/hosted $(CORE_DEFS)

CORE_SRC   := $(wildcard core/src/*.c)
CORE_HDR   := $(wildcard core/include/fxr/*.h)
CORE_OBJ   := $(CORE_SRC:%.c=$(BUILD)/host/%.o)
CORE_SAN_OBJ := $(CORE_SRC:%.c=$(BUILD)/san/%.o)
LIBFXR     := $(BUILD)/libfxr.a

# Host tests: every host_tests/*.c, plus what ports add to TEST_SRCS.
TEST_SRCS  := $(wildcard host_tests/*.c) ports/fw/crc32.c
TEST_LIBS  := -lm
TEST_TARGETS :=
# What the suites of `make test` build: made in one parallel make before
# the suites run (each build.mk adds its own).
TEST_PREBUILD :=
DEMO_TARGETS :=
ALL_TARGETS  := $(LIBFXR)

.PHONY: all demo test test-suites list-tests deps unit-test firmware-check clean install help
.DEFAULT_GOAL := all

# `make` / `make all` on a machine without the host port's libraries: stop
# at once with one line naming the command, not with a compiler error half
# way (make demo / make test install them through `deps` first).
ifeq ($(filter-out all,$(or $(MAKECMDGOALS),all)),)
BUILD_DEPS_MISSING := $(shell scripts/deps check default)
ifneq ($(BUILD_DEPS_MISSING),)
$(error missing Debian packages for `make`: $(BUILD_DEPS_MISSING); install them, as root, with: scripts/deps default)
endif
endif

-include $(sort $(wildcard ports/*/build.mk)) $(wildcard examples/build.mk examples/*/build.mk) $(wildcard host_tests/*.mk) $(wildcard tools/build.mk tools/bake.mk tools/report.mk)

TEST_OBJ   := $(TEST_SRCS:%.c=$(BUILD)/san/%.o)

all: $(ALL_TARGETS)

help:
	@echo "make            build the core library and the host programs"
	@echo "make demo       install missing Debian packages, render the examples (out/)"
	@echo "make test       install missing Debian packages, run every test"
	@echo "make firmware-check  core compiles freestanding for M0+, M4, RV32; no libc symbols"
	@echo "make install    PREFIX=$(PREFIX) DESTDIR=  headers, libfxr.a, fxr.pc"
	@echo "make test-firmware    every example on M0/M3/M4F/M7/RV32 under QEMU, CRC vs host"
	@echo "make firmware-report  docs/firmware.md (instructions, sizes, stack, RAM)"
	@echo "make bench      docs/performance.md (fxr vs OSMesa llvmpipe/softpipe, same run)"
	@echo "make report     docs/error-vs-runtime.md + plot (option sweep)"
	@echo "make tex-cost   instructions per textured fragment, x86 (callgrind) + M4F/M0+ (QEMU): tools/texcost/results.md"
	@echo "make tex-cost-fw  the M4F/M0+ tables alone (firmware under QEMU)"
	@echo "make sizes      docs/sizes.md (full vs pruned per-scene M4 builds)"
	@echo "make test-gpio-vm     the LCD port against gpio-sim in a QEMU VM"
	@echo "make amalgamate       build/fxr_single.h: the core as one stb-style header"
	@echo "make test-cmake test-amalgamate test-template   drop-in checks (docs/integration.md)"
	@echo "make fuzz-ply fuzz-scene fuzz-raster fuzz-clip2d fuzz-render   libFuzzer, FUZZ_SECONDS each"
	@echo "make test-options [MATRIX=\"a b\"]  the option matrix (host_tests/option_matrix.txt)"
	@echo "make test-frame-crcs  example frame CRCs vs host_tests/frame_crcs.txt; frame-crcs-update rewrites it"
	@echo "make list-tests       the suites of make test"

deps:
	@scripts/deps all

$(BUILD)/host/%.o: %.c $(CORE_HDR)
	@mkdir -p $(@D)
	$(CC) $(CORE_CFLAGS) $(DEPFLAGS) -c $< -o $@

$(BUILD)/san/core/%.o: core/%.c $(CORE_HDR)
	@mkdir -p $(@D)
	$(CC) $(WARN) -O1 -g $(SAN) -Icore/include $(CORE_DEFS) $(DEPFLAGS) -c $< -o $@

$(BUILD)/san/%.o: %.c $(CORE_HDR) $(wildcard host_tests/*.h ports/hosted/*.h)
	@mkdir -p $(@D)
	$(CC) $(TEST_CFLAGS) $(DEPFLAGS) -c $< -o $@

$(LIBFXR): $(CORE_OBJ)
	@mkdir -p $(@D)
	rm -f $@ && $(AR) rcs $@ $^

$(BUILD)/fxr-tests: $(TEST_OBJ) $(CORE_SAN_OBJ)
	$(CC) $(SAN) -o $@ $^ $(TEST_LIBS)

unit-test: $(BUILD)/fxr-tests
	ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 $(BUILD)/fxr-tests

# `make test`: packages, then every suite (all run even after a failure);
# the last line, "P passed, F failed", is the verdict (scripts/run-tests).
# The suites run in a second make, which reads the build files again after
# `deps`: the suite list, the compilers and pkg-config flags are those of
# the installed machine, whatever was there before.  Everything the suites
# build is built first in one parallel make (-k: a build that fails shows
# up as its suite failing).
test: deps
	@$(MAKE) --no-print-directory test-suites

# The suite list, one per line (host_tests/make_checks.sh: it must not
# depend on what is installed).
list-tests:
	@printf '%s\n' unit-test firmware-check $(TEST_TARGETS)

test-suites:
	@$(MAKE) --no-print-directory -k -j$(JOBS) all $(BUILD)/fxr-tests $(TEST_PREBUILD) \
	    || echo "make test: some builds failed (above); their suites fail below"
	@scripts/run-tests "$(MAKE)" $(JOBS) $(TEST_TARGETS)

demo: deps
	@$(MAKE) --no-print-directory -j$(JOBS) all
	@set -e; for t in $(DEMO_TARGETS); do $(MAKE) --no-print-directory $$t; done

firmware-check:
	@scripts/firmware-check

clean:
	rm -rf $(BUILD) out

install: $(LIBFXR)
	install -d $(DESTDIR)$(PREFIX)/include/fxr $(DESTDIR)$(PREFIX)/lib/pkgconfig
	install -m 644 $(CORE_HDR) $(DESTDIR)$(PREFIX)/include/fxr/
	install -m 644 $(LIBFXR) $(DESTDIR)$(PREFIX)/lib/
	sed -e 's|@PREFIX@|$(PREFIX)|' core/fxr.pc.in > $(DESTDIR)$(PREFIX)/lib/pkgconfig/fxr.pc

# The header dependencies written by -MMD (fuzz corpora skipped: many files, no .d).
-include $(shell find $(BUILD) \( -name '*corpus*' -o -name '*seeds*' -o -name '*artifacts*' \) -prune -o -name '*.d' -print 2>/dev/null)

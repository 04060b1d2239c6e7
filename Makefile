# railvib -- vertical vibration of railway vehicles.
#   make            build the program (build/railvib)
#   make run        install missing packages, build, run the default study
#   make test       install missing packages, build, run every test (TAP, prove)
#   make check      test, then the suite under ASan+UBSan and under valgrind
#                   (the tiers CI runs: the "test tiers" section below)
#   make bench      the benchmarks (per-operation costs)
#   make lint       mandoc -Tlint and luacheck: no warning
#   make docs       regenerate the parameter tables of the man page and README
#   make install    PREFIX=/usr/local DESTDIR= (program, C library, Lua module)
#   make uninstall  the same PREFIX and DESTDIR: removes what install put there
#   SAN=1           build with AddressSanitizer and UndefinedBehaviorSanitizer
#   V=1             show the compiler's command lines

PREFIX  ?= /usr/local
DESTDIR ?=
BINDIR   = $(PREFIX)/bin
DATADIR  = $(PREFIX)/share/railvib
MANDIR   = $(PREFIX)/share/man/man1
MAN7DIR  = $(PREFIX)/share/man/man7
MAN3DIR  = $(PREFIX)/share/man/man3
LIBDIR   = $(PREFIX)/lib
INCDIR   = $(PREFIX)/include/railvib
PCDIR    = $(LIBDIR)/pkgconfig
# A stock lua5.4's module folders under PREFIX (LuaRocks passes its own).
LUA_LMOD = $(PREFIX)/share/lua/5.4
LUA_CMOD = $(PREFIX)/lib/lua/5.4

# Debian packages the build, the tests and the plots need.
DEB_PKGS = build-essential pkg-config liblua5.4-dev libreadline-dev \
           libgsl-dev libcmocka-dev gnuplot-nox valgrind tmux mandoc perl \
           lua5.4 luarocks parallel lua-check

CC      ?= cc
# Each room sees only what it uses: the core GSL, the binding adds Lua, the
# program adds readline (and sees the binding only through rvl.h).
pc_cflags = $(shell pkg-config --cflags $(1) 2>/dev/null)
pc_libs   = $(shell pkg-config --libs $(1) 2>/dev/null)
GSL_CFLAGS      := $(call pc_cflags,gsl)
LUA_CFLAGS      := $(call pc_cflags,lua5.4)
READLINE_CFLAGS := $(call pc_cflags,readline)
PKG_LIBS        := $(call pc_libs,lua5.4 gsl readline)
GSL_LIBS        := $(call pc_libs,gsl)
CMOCKA_CFLAGS   := $(call pc_cflags,cmocka)
CMOCKA_LIBS     := $(call pc_libs,cmocka)

OPT     ?= -O2
CFLAGS  ?= $(OPT) -g
WARN     = -std=c11 -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes \
           -Wmissing-prototypes -Werror=implicit-function-declaration
# BUILD and SANBUILD name the output folders (two checkouts' builds, or
# two builds of one tree, can live side by side).
SANBUILD ?= build-san
ifeq ($(SAN),1)
  BUILD ?= $(SANBUILD)
  CFLAGS = -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined \
           -fno-sanitize-recover=undefined
  LDFLAGS += -fsanitize=address,undefined
else
  BUILD ?= build
endif
BASE_CFLAGS = $(WARN) $(CFLAGS) -D_POSIX_C_SOURCE=200809L
# Hidden unless exported (RV_API, rv_error.h; RVL_API, rvl.h): the shared
# library exports railvib(3), the Lua module its luaopen_ functions.
CORE_CFLAGS = $(BASE_CFLAGS) -fvisibility=hidden -pthread -Isrc/core $(GSL_CFLAGS)
# The binding sees the core's public headers only: PUBLIC_H, copied to
# $(BUILD)/include (the rest of src/core is not on its include path).
BIND_CFLAGS = $(BASE_CFLAGS) -fvisibility=hidden -pthread -I$(BUILD)/include $(GSL_CFLAGS) \
              -Isrc/lua -Isrc/lua/include $(LUA_CFLAGS)
# The program's only window on the binding is rvl.h (in src/lua/include).
REPL_CFLAGS = $(BASE_CFLAGS) -Isrc/lua/include $(LUA_CFLAGS) $(READLINE_CFLAGS) \
              -DRV_LUADIR='"$(DATADIR)/lua"'
TEST_CFLAGS = $(CORE_CFLAGS) $(CMOCKA_CFLAGS)
LIBS     = $(PKG_LIBS) -lm -pthread

ifeq ($(V),1)
  Q =
  say = @:
else
  Q = @
  say = @printf '  %-6s %s\n'
endif

CORE_SRC = $(wildcard src/core/*.c)
BIND_SRC = $(wildcard src/lua/*.c)
REPL_SRC = $(wildcard src/repl/*.c)
TEST_SRC = $(wildcard tests/core/*.c)
CORE_OBJ = $(CORE_SRC:%.c=$(BUILD)/%.o)
BIND_OBJ = $(BIND_SRC:%.c=$(BUILD)/%.o)
REPL_OBJ = $(REPL_SRC:%.c=$(BUILD)/%.o)
HOST_OBJ = $(BIND_OBJ) $(REPL_OBJ)
TEST_OBJ = $(TEST_SRC:%.c=$(BUILD)/%.o)
# The shared library and the Lua module: the same sources, position-independent.
CORE_PIC = $(CORE_SRC:%.c=$(BUILD)/pic/%.o)
BIND_PIC = $(BIND_SRC:%.c=$(BUILD)/pic/%.o)

PROGRAM  = $(BUILD)/railvib
CORELIB  = $(BUILD)/librailvib.a
TESTBIN  = $(BUILD)/test_core
BENCHBIN = $(BUILD)/bench
# The version is the header's (RAILVIB_VERSION); the soname carries its major.
VERSION := $(shell sed -n 's/^\#define RAILVIB_VERSION "\(.*\)"/\1/p' src/core/railvib.h)
SOMAJOR  = $(firstword $(subst ., ,$(VERSION)))
SONAME   = librailvib.so.$(SOMAJOR)
SHLIB    = $(BUILD)/librailvib.so.$(VERSION)
LUAMOD   = $(BUILD)/railvib.so
# The C library's installed headers: railvib.h and what it includes (read
# from it; tests/install.t builds a program against the installed copies).
PUBLIC_H := src/core/railvib.h $(addprefix src/core/,$(shell sed -n \
              's/^\#include "\(rv_[a-z_]*\.h\)".*/\1/p' src/core/railvib.h))
PUBLIC_COPY := $(PUBLIC_H:src/core/%=$(BUILD)/include/%)
LUA_FILES    = $(wildcard lua/railvib/*.lua lua/railvib/plot/*.lua lua/railvib/vehicles/*.lua \
                         lua/railvib/vehicles/*.csv)
SCRIPT_FILES = $(wildcard scripts/*.lua)

.PHONY: all lib luamod install-luamod run test check check-san check-valgrind bench \
        san-build ci-san ci-valgrind \
        install uninstall deps clean lint docs

all: $(PROGRAM) lib

# The library forms: railvib(3)'s librailvib.so and .a, the Lua module railvib.so
# (make install writes railvib.pc for its PREFIX).
lib: $(CORELIB) $(SHLIB) $(LUAMOD)

# One compile rule; each room's objects set ROOM_CFLAGS to their own flags.
$(CORE_OBJ) $(BUILD)/tests/bench/bench.o: ROOM_CFLAGS = $(CORE_CFLAGS)
$(BIND_OBJ): ROOM_CFLAGS = $(BIND_CFLAGS)
$(REPL_OBJ): ROOM_CFLAGS = $(REPL_CFLAGS)
$(TEST_OBJ): ROOM_CFLAGS = $(TEST_CFLAGS)
$(CORE_PIC): ROOM_CFLAGS = $(CORE_CFLAGS) -fPIC
$(BIND_PIC): ROOM_CFLAGS = $(BIND_CFLAGS) -fPIC

$(BIND_OBJ) $(BIND_PIC): | $(PUBLIC_COPY)
$(BUILD)/include/%.h: src/core/%.h
	@mkdir -p $(dir $@)
	$(Q)cp $< $@

$(BUILD)/%.o: %.c
	@mkdir -p $(dir $@)
	$(say) CC $<
	$(Q)$(CC) $(ROOM_CFLAGS) $(EXTRA_CFLAGS) -MMD -MP -c $< -o $@

$(CORELIB): $(CORE_OBJ)
	$(say) AR $@
	$(Q)$(AR) rcs $@ $^

$(PROGRAM): $(HOST_OBJ) $(CORELIB)
	$(say) LINK $@
	$(Q)$(CC) $(LDFLAGS) -o $@ $(HOST_OBJ) $(CORELIB) $(LIBS)

$(TESTBIN): $(TEST_OBJ) $(CORELIB)
	$(say) LINK $@
	$(Q)$(CC) $(LDFLAGS) -o $@ $(TEST_OBJ) $(CORELIB) $(CMOCKA_LIBS) $(LIBS)

# The per-frequency solve: complex products and quotients without C's
# inf/NaN recovery, which costs a third of its time (see src/core/rv_frf.c);
# the same for a speed's phases on the grid (unit complex numbers).
$(BUILD)/src/core/rv_frf.o $(BUILD)/pic/src/core/rv_frf.o: EXTRA_CFLAGS = -fcx-limited-range
$(BUILD)/src/core/rv_gridsum.o $(BUILD)/pic/src/core/rv_gridsum.o: EXTRA_CFLAGS = -fcx-limited-range

$(BUILD)/pic/%.o: %.c
	@mkdir -p $(dir $@)
	$(say) CC $<
	$(Q)$(CC) $(ROOM_CFLAGS) $(EXTRA_CFLAGS) -MMD -MP -c $< -o $@

# librailvib.so.X.Y.Z, soname librailvib.so.X, and the two links to it.
$(SHLIB): $(CORE_PIC)
	$(say) LINK $@
	$(Q)$(CC) $(LDFLAGS) -shared -Wl,-soname,$(SONAME) -o $@ $^ $(GSL_LIBS) -lm -pthread
	$(Q)ln -sf $(notdir $@) $(BUILD)/$(SONAME)
	$(Q)ln -sf $(notdir $@) $(BUILD)/librailvib.so

# The Lua module: the binding and the core, Lua's symbols left to the host.
# The core comes in as an archive whose symbols stay local (--exclude-libs):
# the module exports its luaopen_ functions alone, not railvib(3)'s.
$(BUILD)/pic/librailvib.a: $(CORE_PIC)
	$(say) AR $@
	$(Q)$(AR) rcs $@ $^

$(LUAMOD): $(BIND_PIC) $(BUILD)/pic/librailvib.a
	$(say) LINK $@
	$(Q)$(CC) $(LDFLAGS) -shared -Wl,--exclude-libs,ALL -o $@ $^ $(GSL_LIBS) -lm -pthread

# What LuaRocks runs (railvib-*.rockspec): the module alone, into its tree.
luamod: $(LUAMOD)

install-luamod: $(LUAMOD)
	install -d $(DESTDIR)$(LUA_CMOD) $(DESTDIR)$(LUA_LMOD)/railvib/plot $(DESTDIR)$(LUA_LMOD)/railvib/vehicles
	install -m 755 $(LUAMOD) $(DESTDIR)$(LUA_CMOD)/railvib.so
	install -m 644 lua/railvib/*.lua $(DESTDIR)$(LUA_LMOD)/railvib/
	install -m 644 lua/railvib/plot/*.lua $(DESTDIR)$(LUA_LMOD)/railvib/plot/
	install -m 644 lua/railvib/vehicles/*.lua lua/railvib/vehicles/*.csv $(DESTDIR)$(LUA_LMOD)/railvib/vehicles/

$(BENCHBIN): $(BUILD)/tests/bench/bench.o $(CORELIB)
	$(say) LINK $@
	$(Q)$(CC) $(LDFLAGS) -o $@ $^ $(LIBS)

# Install what is missing (apt-get; sudo when not root), or say what to install.
deps:
	@missing=""; for p in $(DEB_PKGS); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'ok installed' || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "railvib: installing:$$missing"; \
	  if [ "$$(id -u)" = 0 ]; then SUDO=; elif command -v sudo >/dev/null; then SUDO=sudo; \
	  else echo "railvib: please install as root: apt-get install$$missing" >&2; exit 1; fi; \
	  $$SUDO apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq --no-install-recommends $$missing || \
	  { echo "railvib: could not install:$$missing" >&2; exit 1; }; \
	fi

run: deps
	@$(MAKE) --no-print-directory all
	./$(PROGRAM) scripts/default.lua

# ---- The test tiers, each list named once here (as SQLite's veryquick, full
# and valgrind lists, Redis's slow tags):
#   make test            every test file, natively (the README's command)
#   make check           test with RAILVIB_FULL, then check-san, check-valgrind
#   make check-san       every file under ASan+UBSan (RAILVIB_QUICK)
#   make check-valgrind  every file but the text-only ones under valgrind
#   make ci-san          check-san without the files tagged slow (CI)
#   make ci-valgrind     VALGRIND_T with VALGRIND_LUA under valgrind (CI)
# .ci/run runs test, ci-san, lint and ci-valgrind.
TEST_T = $(wildcard tests/*.t)
LUA_T  = $(wildcard tests/lua/test_*.lua)
lua_t  = $(patsubst %,tests/lua/test_%.lua,$(1))
# Text-only tests: they read the docs and man pages; never under valgrind.
TEXT_T = tests/docs.t tests/man.t
# Tagged slow: every shipped study, and sweeps sized to hit their budget;
# make check runs them under ASan+UBSan, CI's ci-san does not (make test
# runs every file natively).
SLOW_T   = tests/scripts.t
SLOW_LUA = budget sweep_comfort
# CI's valgrind tier: the core's C tests, the C host of the Lua module, and
# the Lua files that exercise C memory: the parsers (CSV, vehicle files,
# tracks, hostile input), the file writer, the transforms, the sweep, its
# threads, cache and interruption, the simulations and signals, the
# optimiser, the model.  Measured one by one (RAILVIB_VALGRIND=1,
# RAILVIB_QUICK=1, 2 cores at load 6): 265 s together, where all the Lua
# files take 500 s and cli.t alone more than 270 s.
VALGRIND_T   = tests/core.t tests/host.t tests/lua.t
VALGRIND_LUA = $(call lua_t,csv csv_header vehfile tracks fuzz files fft spectrum \
                 welch_spectrum sweep threads cache interrupt simruns grids ranges vehicle \
                 timedomain sigcomfort design bending records track_sources standards \
                 bogies bush equipment recording fefile)
# Every test file runs under a timeout (seconds; a hang fails with its name;
# tests/lua.t gives each Lua file its own limit).
TEST_TIMEOUT   = 900
check-san ci-san check-valgrind ci-valgrind: TEST_TIMEOUT = 3600
PROVE          = prove -f --timer --exec 'timeout -k 30 $(TEST_TIMEOUT)'
SAN_ENV        = RAILVIB_BUILD=$(SANBUILD) ASAN_OPTIONS=detect_leaks=1 \
                 UBSAN_OPTIONS=print_stacktrace=1 RAILVIB_QUICK=1
VALGRIND_ENV   = RAILVIB_BUILD=$(BUILD) RAILVIB_VALGRIND=1 RAILVIB_QUICK=1
lua_files      = RAILVIB_LUA_FILES="$(1)"

test: deps
	@$(MAKE) --no-print-directory $(PROGRAM) $(TESTBIN) lib
	RAILVIB_BUILD=$(BUILD) RAILVIB_FULL=$(FULL) $(PROVE) $(TEST_T)

check:
	@$(MAKE) --no-print-directory test FULL=1
	@$(MAKE) --no-print-directory check-san check-valgrind

san-build:
	@$(MAKE) --no-print-directory SAN=1 BUILD=$(SANBUILD) $(SANBUILD)/railvib $(SANBUILD)/test_core

check-san: san-build
	$(SAN_ENV) $(PROVE) $(TEST_T)

ci-san: san-build
	$(SAN_ENV) $(call lua_files,$(filter-out $(call lua_t,$(SLOW_LUA)),$(LUA_T))) \
	  $(PROVE) $(filter-out $(SLOW_T),$(TEST_T))

check-valgrind: $(PROGRAM) $(TESTBIN) lib
	$(VALGRIND_ENV) $(PROVE) $(filter-out $(TEXT_T),$(TEST_T))

ci-valgrind: $(PROGRAM) $(TESTBIN) lib
	$(VALGRIND_ENV) $(call lua_files,$(VALGRIND_LUA)) $(PROVE) $(VALGRIND_T)

bench: $(BENCHBIN) $(PROGRAM)
	./$(BENCHBIN)
	RAILVIB_LUADIR=$(CURDIR)/lua ./$(PROGRAM) -E tests/bench/design.lua
	RAILVIB_LUADIR=$(CURDIR)/lua ./$(PROGRAM) -E tests/bench/simruns.lua
	RAILVIB_LUADIR=$(CURDIR)/lua ./$(PROGRAM) -E tests/bench/records.lua
	RAILVIB_LUADIR=$(CURDIR)/lua RAILVIB_THREADS=1 ./$(PROGRAM) -E tests/bench/recording.lua
	RAILVIB_LUADIR=$(CURDIR)/lua ./$(PROGRAM) -E tests/bench/lua_overhead.lua ./$(BENCHBIN)
	RAILVIB_LUADIR=$(CURDIR)/lua ./$(PROGRAM) -E tests/bench/sweep_threads.lua

# The Lua library has one copy, the program's; a stock lua5.4 reaches it by a
# relative link in its module folder; railvib.pc is written for this PREFIX.
install: $(PROGRAM) lib
	install -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(DATADIR)/lua/railvib/plot $(DESTDIR)$(DATADIR)/lua/railvib/vehicles \
	  $(DESTDIR)$(DATADIR)/scripts $(DESTDIR)$(MANDIR) $(DESTDIR)$(MAN7DIR) \
	  $(DESTDIR)$(MAN3DIR) $(DESTDIR)$(LIBDIR) $(DESTDIR)$(INCDIR) $(DESTDIR)$(PCDIR) \
	  $(DESTDIR)$(LUA_LMOD) $(DESTDIR)$(LUA_CMOD)
	install -m 755 $(PROGRAM) $(DESTDIR)$(BINDIR)/railvib
	install -m 644 lua/railvib/*.lua $(DESTDIR)$(DATADIR)/lua/railvib/
	install -m 644 lua/railvib/plot/*.lua $(DESTDIR)$(DATADIR)/lua/railvib/plot/
	install -m 644 lua/railvib/vehicles/*.lua lua/railvib/vehicles/*.csv $(DESTDIR)$(DATADIR)/lua/railvib/vehicles/
	install -m 644 scripts/*.lua $(DESTDIR)$(DATADIR)/scripts/
	install -m 644 man/railvib.1 $(DESTDIR)$(MANDIR)/railvib.1
	install -m 644 man/railvib-model.7 $(DESTDIR)$(MAN7DIR)/railvib-model.7
	install -m 644 man/railvib.3 $(DESTDIR)$(MAN3DIR)/railvib.3
	install -m 644 $(CORELIB) $(DESTDIR)$(LIBDIR)/librailvib.a
	install -m 755 $(SHLIB) $(DESTDIR)$(LIBDIR)/
	ln -sfn $(notdir $(SHLIB)) $(DESTDIR)$(LIBDIR)/$(SONAME)
	ln -sfn $(notdir $(SHLIB)) $(DESTDIR)$(LIBDIR)/librailvib.so
	install -m 644 $(PUBLIC_H) $(DESTDIR)$(INCDIR)/
	sed -e 's|@PREFIX@|$(PREFIX)|' -e 's|@LIBDIR@|$(LIBDIR)|' -e 's|@INCDIR@|$(INCDIR)|' \
	  -e 's|@VERSION@|$(VERSION)|' railvib.pc.in >$(DESTDIR)$(PCDIR)/railvib.pc
	install -m 755 $(LUAMOD) $(DESTDIR)$(LUA_CMOD)/railvib.so
	ln -sfn "$$(realpath -m --relative-to=$(DESTDIR)$(LUA_LMOD) $(DESTDIR)$(DATADIR)/lua/railvib)" \
	  $(DESTDIR)$(LUA_LMOD)/railvib

# Exactly what install wrote, then the folders that were railvib's alone
# (shared ones such as bin/ and lib/ stay, even when empty).
uninstall:
	rm -f $(DESTDIR)$(BINDIR)/railvib $(DESTDIR)$(MANDIR)/railvib.1
	rm -f $(DESTDIR)$(MAN7DIR)/railvib-model.7 $(DESTDIR)$(MAN3DIR)/railvib.3
	rm -f $(addprefix $(DESTDIR)$(DATADIR)/,$(LUA_FILES) $(SCRIPT_FILES))
	rm -f $(DESTDIR)$(LIBDIR)/librailvib.a $(DESTDIR)$(LIBDIR)/$(notdir $(SHLIB)) \
	  $(DESTDIR)$(LIBDIR)/$(SONAME) $(DESTDIR)$(LIBDIR)/librailvib.so
	rm -f $(addprefix $(DESTDIR)$(INCDIR)/,$(notdir $(PUBLIC_H))) $(DESTDIR)$(PCDIR)/railvib.pc
	rm -f $(DESTDIR)$(LUA_CMOD)/railvib.so $(DESTDIR)$(LUA_LMOD)/railvib
	-rmdir $(DESTDIR)$(DATADIR)/lua/railvib/plot $(DESTDIR)$(DATADIR)/lua/railvib/vehicles $(DESTDIR)$(DATADIR)/lua/railvib \
	  $(DESTDIR)$(DATADIR)/lua $(DESTDIR)$(DATADIR)/scripts $(DESTDIR)$(DATADIR) \
	  $(DESTDIR)$(INCDIR) 2>/dev/null

# The man pages, and the Lua of lua/, scripts/ and tests/ (.luacheckrc).
lint: deps
	mandoc -Tlint -W warning man/railvib.1 man/railvib-model.7 man/railvib.3
	luacheck -q lua scripts tests

# Regenerate the parameter and track tables of the man page and the README, and
# the sample carbody file (lua/railvib/vehicles/beam_bending.csv), from the
# program (tests/man.t and tests/docs.t check that they agree); a file whose
# markers are missing is refused and left as it was.
docs: $(PROGRAM)
	man/update-carbody $(PROGRAM)
	man/update-params $(PROGRAM)
	man/update-params $(PROGRAM) README.md markdown '<!-- params:begin -->' '<!-- params:end -->'
	man/update-params $(PROGRAM) man/railvib.1 man '.\" BEGIN TRACKS' '.\" END TRACKS' --tracks-doc
	man/update-params $(PROGRAM) README.md markdown '<!-- tracks:begin -->' '<!-- tracks:end -->' --tracks-doc

clean:
	rm -rf build build-san build-luarocks $(BUILD) $(SANBUILD)

-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)

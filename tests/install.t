#!/bin/sh
# tests/install.t -- railvib's library forms, each used from where it was
# installed (railvib(3), README "Lua and C"): make install into a temporary
# PREFIX, then a stock lua5.4 with require "railvib", the studies and help()
# there, a C program built through pkg-config (shared and static), the
# manual page's example, luarocks make into a temporary tree (offline, from
# a copy of the sources), and make install/uninstall under a DESTDIR leaving
# no file behind.  Expected values are the program's own (one model).
#   RAILVIB_BUILD     the build folder (default build)
#   RAILVIB_VALGRIND  the C program and lua5.4 run under valgrind; no luarocks
#   RAILVIB_QUICK     no luarocks build (it compiles the whole binding again)
cd "$(dirname "$0")/.." || exit 1
B=${RAILVIB_BUILD:-build}
prog="$B/railvib"
if [ ! -x "$prog" ]; then
  echo "1..1"
  echo "not ok 1 - $prog is built (run make first)"
  exit 1
fi
if grep -q __asan_init "$prog"; then
  echo "1..0 # SKIP a sanitizer build: its library forms are not built (check-san makes the"
  echo "# program and test_core), and a stock lua5.4 loads an ASan module only with libasan preloaded"
  exit 0
fi
for tool in lua5.4 pkg-config cc; do
  if ! command -v "$tool" >/dev/null; then
    echo "1..0 # SKIP $tool is not installed (make deps installs it)"
    exit 0
  fi
done
run=
if [ -n "$RAILVIB_VALGRIND" ] && [ "$RAILVIB_VALGRIND" != 0 ]; then run="$PWD/tests/valgrind.sh"; fi
. tests/tap.sh install   # $tmp and ok()
same() {  # same FILE1 FILE2: equal, else the difference
  diff "$1" "$2"
}

# What the program says: the expected values of every form.
nmvcode='local rv = require "railvib"; print(rv.vehicle():nmv{speed = 200, at = "middle"})'
modescode='for _, m in ipairs(vehicle():modes()) do print(string.format("%.14g %s", m.f, m.name)) end'
RAILVIB_LUADIR="$PWD/lua" "$prog" -E -e "$nmvcode" >"$tmp/nmv.want"
RAILVIB_LUADIR="$PWD/lua" "$prog" -E -e "$modescode" >"$tmp/modes.want"
band=$(RAILVIB_LUADIR="$PWD/lua" "$prog" -E -e 'local l = require("railvib.core").limits; print(l.fmin, l.fmax)')
cat "$tmp/modes.want" "$tmp/nmv.want" >"$tmp/c.want"
fecode='local rv = require "railvib"; print(rv.vehicle{carbody = rv.vehicle.beam_bending}:nmv{speed = 200})'
RAILVIB_LUADIR="$PWD/lua" "$prog" -E -e "$fecode" >"$tmp/fe.want"

P="$tmp/prefix"
ok "make install PREFIX=$P" make -s --no-print-directory BUILD="$B" PREFIX="$P" install
ok "the C library, its soname and its headers are installed" sh -c "
  readelf -d '$P/lib/librailvib.so.1' | grep -q 'SONAME.*\[librailvib.so.1\]' &&
  [ -f '$P/lib/librailvib.a' ] && [ -f '$P/include/railvib/railvib.h' ] &&
  [ -f '$P/lib/pkgconfig/railvib.pc' ] && [ -f '$P/share/man/man3/railvib.3' ]"

# A stock lua5.4 that sees only the PREFIX (no default paths, not this tree).
stock() (
  cd "$tmp" || exit 1
  LUA_PATH="$P/share/lua/5.4/?.lua;$P/share/lua/5.4/?/init.lua" LUA_CPATH="$P/lib/lua/5.4/?.so" \
    exec "$@"
)
here() (
  cd "$tmp" || exit 1
  RAILVIB_LUADIR="$OLDPWD/lua" "$OLDPWD/$prog" -E "$@"
)
t_nmv() {
  stock $run lua5.4 -e "$nmvcode" >"$tmp/lua.nmv" && same "$tmp/nmv.want" "$tmp/lua.nmv"
}
t_modes() {
  stock $run lua5.4 -e 'require("railvib").globals()' -e "$modescode" >"$tmp/lua.modes" &&
    same "$tmp/modes.want" "$tmp/lua.modes" &&
    stock lua5.4 -e 'require("railvib").globals(); help "nmv"' >"$tmp/lua.help" &&
    here -e 'help "nmv"' >"$tmp/rv.help" && same "$tmp/rv.help" "$tmp/lua.help"
}
t_study() {
  stock lua5.4 "$P/share/railvib/scripts/tracks.lua" --quick --no-term >"$tmp/lua.study" &&
    here "$PWD/scripts/tracks.lua" --quick --no-term >"$tmp/rv.study" &&
    same "$tmp/rv.study" "$tmp/lua.study"
}
# lua.c's handler is set once the chunk runs (until then a background job
# ignores SIGINT): the signal goes after "ready", to lua5.4 itself (not a
# subshell); a stuck run is killed.
t_ctrlc() {
  LUA_PATH="$P/share/lua/5.4/?.lua;$P/share/lua/5.4/?/init.lua" LUA_CPATH="$P/lib/lua/5.4/?.so" \
    lua5.4 -e 'local v = require("railvib").vehicle(); io.stderr:write("ready\n")
    while true do v:nmv{speed = 200} end' 2>"$tmp/lua.int" &
  pid=$!
  i=0
  while ! grep -q ready "$tmp/lua.int" && [ $i -lt 600 ]; do sleep 0.1; i=$((i + 1)); done
  sleep 0.2
  kill -INT "$pid"
  i=0
  while kill -0 "$pid" 2>/dev/null && [ $i -lt 300 ]; do sleep 0.1; i=$((i + 1)); done
  kill -KILL "$pid" 2>/dev/null
  wait "$pid"
  grep -q 'interrupted!' "$tmp/lua.int" || { cat "$tmp/lua.int"; false; }
}
# The build tree, with the variables as README "Lua and C" sets them.
t_tree() (
  export LUA_PATH="$PWD/lua/?.lua;$PWD/lua/?/init.lua;;" LUA_CPATH="$PWD/$B/?.so;;"
  cd "$tmp" && $run lua5.4 -e "$nmvcode" >"$tmp/tree.nmv" && same "$tmp/nmv.want" "$tmp/tree.nmv"
)
ok 'lua5.4 from the build tree (LUA_PATH, LUA_CPATH as the README says)' t_tree
ok 'lua5.4: require "railvib" and nmv, as the program' t_nmv
# luaopen_railvib, a C host's entry: the library from package.path, else an error.
t_entry() {
  stock lua5.4 -e "local rv = package.loadlib('$P/lib/lua/5.4/railvib.so', 'luaopen_railvib')()
    print(rv.vehicle():nmv{speed = 200, at = 'middle'})" >"$tmp/entry.nmv" &&
    same "$tmp/nmv.want" "$tmp/entry.nmv" &&
    ! (cd "$tmp" && LUA_PATH="$tmp/none/?.lua" LUA_CPATH="$P/lib/lua/5.4/?.so" \
       lua5.4 -e 'require "railvib"') 2>"$tmp/entry.err" &&
    grep -q 'railvib: the Lua library railvib/init.lua is not on package.path' "$tmp/entry.err"
}
ok 'luaopen_railvib: the library found on package.path, or an error saying so' t_entry
# A module returns its table and leaves the globals alone (no name added
# to _G, none replaced); globals() then installs the program's four.
nogcode='local before = {}
for k, v in pairs(_G) do before[k] = v end
local rv = require "railvib"
for k, v in pairs(_G) do if before[k] ~= v then print("global written: " .. k) end end
print(type(rv), type(rv.vehicle), rawequal(require "railvib", rv), rawget(_G, "vehicle"))
assert(rawequal(rv.globals(), rv))
print(rawequal(railvib, rv), rawequal(vehicle, rv.vehicle), rawequal(help, rv.help), type(plot))'
t_noglobal() {
  stock lua5.4 -e "$nogcode" >"$tmp/lua.nog" &&
    printf 'table\ttable\ttrue\tnil\ntrue\ttrue\ttrue\tfunction\n' >"$tmp/nog.want" &&
    same "$tmp/nog.want" "$tmp/lua.nog"
}
ok 'lua5.4: require "railvib" writes no global; railvib.globals() the four' t_noglobal
ok 'lua5.4: the globals, the modes and help() as the program' t_modes
t_carbody() {
  [ -f "$P/share/railvib/lua/railvib/vehicles/beam_bending.csv" ] &&
    stock $run lua5.4 -e "$fecode" >"$tmp/lua.fe" && same "$tmp/fe.want" "$tmp/lua.fe"
}
ok 'lua5.4: the installed carbody template (vehicle.beam_bending) as the program' t_carbody
ok 'lua5.4: an installed study prints what the program prints' t_study
# A study that ends itself (study.finish: --help, a usage error) ends a
# stock lua5.4 with its status and no message, as it ends the program.
t_finish() {
  stock lua5.4 "$P/share/railvib/scripts/vehicles.lua" --help >"$tmp/fin.out" 2>"$tmp/fin.err" &&
    grep -q -- '--help' "$tmp/fin.out" && ! [ -s "$tmp/fin.err" ] &&
    { stock lua5.4 "$P/share/railvib/scripts/vehicles.lua" --bogus >/dev/null 2>"$tmp/fin.err"
      [ $? -eq 2 ]; } && grep -q -- '--bogus' "$tmp/fin.err" &&
    ! grep -q 'ended itself' "$tmp/fin.err" &&
    printf 'require("railvib").globals()\nreturn require("railvib.study").finish(3)\n' >"$tmp/fin.lua" &&
    { stock lua5.4 fin.lua; [ $? -eq 3 ]; } &&
    stock lua5.4 -e 'print(pcall(dofile, "fin.lua")); print("after")' >"$tmp/fin.out" &&
    grep -q '^false' "$tmp/fin.out" && grep -q '^after$' "$tmp/fin.out"
}
ok 'lua5.4: a study ending itself exits with its status (--help 0, a bad option 2); under dofile it ends alone' t_finish
ok "lua5.4: a Ctrl-C between the binding's calls is interrupted!" t_ctrlc

# C, through pkg-config: shared (the soname), static (no librailvib at run time).
pc="env PKG_CONFIG_PATH=$P/lib/pkgconfig pkg-config"
ok 'cc $(pkg-config --cflags --libs railvib): the modes and NMV as the program' sh -c "
  cc -std=c11 -Wall -Wextra -Wpedantic -Werror -o '$tmp/modes_nmv' tests/install/modes_nmv.c \
    \$($pc --cflags --libs railvib) -Wl,-rpath,'$P/lib' &&
  ldd '$tmp/modes_nmv' | grep -q 'librailvib.so.1 => $P/lib/' &&
  $run '$tmp/modes_nmv' 200 $band >'$tmp/c.got' && diff '$tmp/c.want' '$tmp/c.got'"
ok 'the static library: the same numbers, no librailvib at run time' sh -c "
  cc -std=c11 -o '$tmp/modes_nmv_static' tests/install/modes_nmv.c \$($pc --cflags railvib) \
    '$P/lib/librailvib.a' \$($pc --static --libs gsl) &&
  ! ldd '$tmp/modes_nmv_static' | grep -q librailvib &&
  '$tmp/modes_nmv_static' 200 $band >'$tmp/cs.got' && diff '$tmp/c.want' '$tmp/cs.got'"
ok 'a C error is returned with its message, never printed by the library' sh -c "
  ! '$tmp/modes_nmv' 5000 $band >/dev/null 2>'$tmp/c.err' &&
  grep -q '^modes_nmv: nmv: .*speed' '$tmp/c.err' && [ \$(wc -l <'$tmp/c.err') -eq 1 ]"
# railvib(3)'s example, as the page prints it.
perl -ne 'if (/^\.SH EXAMPLES/ .. /^\.SH THE LUA/) { $in = 1, next if /^\.nf/; $in = 0 if /^\.fi/;
  if ($in) { s/^\.B //; s/\\e/\\/g; s/\\-/-/g; print } }' man/railvib.3 >"$tmp/example.c"
ok 'railvib(3) EXAMPLES builds and prints the modes and NMV' sh -c "
  cc -std=c11 -Wall -Wextra -Wpedantic -Werror -o '$tmp/example' '$tmp/example.c' \
    \$($pc --cflags --libs railvib) -Wl,-rpath,'$P/lib' && '$tmp/example' >'$tmp/ex.got' &&
  [ \$(grep -c ' Hz ' '$tmp/ex.got') -eq 7 ] &&
  grep -qx \"NMV \$(lua5.4 -e \"print(string.format('%g', \$(cat '$tmp/nmv.want')))\")\" '$tmp/ex.got'"

# DESTDIR: what install writes, uninstall removes, file for file.
D="$tmp/dest"
ok 'make install DESTDIR=, then make uninstall: no file left' sh -c "
  make -s --no-print-directory BUILD='$B' DESTDIR='$D' PREFIX=/usr/local install &&
  [ \$(find '$D' -type f -o -type l | wc -l) -gt 40 ] &&
  make -s --no-print-directory BUILD='$B' DESTDIR='$D' PREFIX=/usr/local uninstall &&
  [ -z \"\$(find '$D' -type f -o -type l)\" ] && [ ! -e '$D/usr/local/share/railvib' ] &&
  [ ! -e '$D/usr/local/include/railvib' ]"

# LuaRocks: the rockspec's version is the header's; luarocks make, offline.
ok 'the rockspec is named for RAILVIB_VERSION' sh -c "
  v=\$(sed -n 's/^#define RAILVIB_VERSION \"\(.*\)\"/\1/p' src/core/railvib.h) &&
  [ -f railvib-\$v-1.rockspec ] && grep -q \"^version = \\\"\$v-1\\\"\" railvib-\$v-1.rockspec"
if [ -n "$run" ] || { [ -n "$RAILVIB_QUICK" ] && [ "$RAILVIB_QUICK" != 0 ]; }; then
  n=$((n + 1)); echo "ok $n # SKIP luarocks make (RAILVIB_QUICK or RAILVIB_VALGRIND: it compiles the whole binding again)"
elif ! command -v luarocks >/dev/null; then
  n=$((n + 1)); echo "ok $n # SKIP luarocks is not installed (make deps installs it)"
else
  mkdir "$tmp/src"
  cp -r Makefile railvib.pc.in railvib-*.rockspec src lua man "$tmp/src/"
  ok 'luarocks make into a temporary tree, offline; lua5.4 requires it from there' sh -c "
    cd '$tmp/src' && MAKEFLAGS=-j2 luarocks --lua-version 5.4 --tree '$tmp/rocks' make \
      --deps-mode none railvib-*.rockspec &&
    cd '$tmp' && eval \"\$(luarocks --lua-version 5.4 --tree '$tmp/rocks' path)\" &&
    rm -rf '$tmp/src' && lua5.4 -e '$nmvcode' >rocks.nmv && diff nmv.want rocks.nmv"
fi
echo "1..$n"

#!/bin/sh
# tests/lua.t -- the Lua-level tests of the binding.  Each tests/lua/test_*.lua
# runs in its own railvib process (a crash cannot hide the other files) and
# prints TAP lines without numbers; this script adds the plan and turns a
# non-zero exit (a crash, a valgrind error: status 99) into a failing test.
#   RAILVIB_BUILD     the build folder (default build)
#   RAILVIB_VALGRIND  run the program under valgrind
#   RAILVIB_QUICK     smaller grids and fewer fuzz iterations
cd "$(dirname "$0")/.." || exit 1
B=${RAILVIB_BUILD:-build}
prog="$B/railvib"
if [ ! -x "$prog" ]; then
  echo "1..1"
  echo "not ok 1 - $prog is built (run make first)"
  exit 1
fi
run=
if [ -n "$RAILVIB_VALGRIND" ] && [ "$RAILVIB_VALGRIND" != 0 ]; then
  run="valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect"
fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/railvib-lua.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
count=0
for f in tests/lua/test_*.lua; do
  mkdir -p "$tmp/work"
  # -E: no init file; RAILVIB_LUADIR: this tree's lua/ whatever valgrind does to /proc/self/exe
  RAILVIB_LUADIR="$PWD/lua" RAILVIB_TMP="$tmp/work" HOME="$tmp" XDG_CONFIG_HOME="$tmp" \
    $run "$prog" -E "$f" >"$tmp/out" 2>"$tmp/err" </dev/null
  rc=$?
  cat "$tmp/out"
  n=$(grep -c -E '^(not )?ok( |$)' "$tmp/out")
  count=$((count + n))
  if [ "$rc" -ne 0 ] || [ "$n" -eq 0 ]; then
    count=$((count + 1))
    echo "not ok - $f ran to the end (exit status $rc)"
    sed 's/^/# /' "$tmp/err"
  elif [ -s "$tmp/err" ]; then
    sed 's/^/# stderr: /' "$tmp/err"
  fi
  rm -rf "$tmp/work"
done
echo "1..$count"

#!/bin/sh
# The README's parameter table is the program's, generated from the one
# table in src/core/rv_params.c (railvib --params-doc markdown).
B=${RAILVIB_BUILD:-build}
cd "$(dirname "$0")/.." || exit 1
echo "1..2"
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
sed -n '/<!-- params:begin -->/,/<!-- params:end -->/p' README.md | sed '1d;$d' > "$tmp/readme"
if "$B/railvib" --params-doc markdown > "$tmp/prog" 2> "$tmp/err" && [ -s "$tmp/prog" ]; then
  echo "ok 1 - railvib --params-doc markdown"
else
  echo "not ok 1 - railvib --params-doc markdown"; sed 's/^/# /' "$tmp/err"
fi
if diff -u "$tmp/prog" "$tmp/readme" > "$tmp/diff"; then
  echo "ok 2 - README parameter table matches the program's"
else
  echo "not ok 2 - README parameter table differs from the program's (regenerate it)"
  sed 's/^/# /' "$tmp/diff"
fi

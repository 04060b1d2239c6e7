#!/bin/sh
# The numerical core's unit tests (cmocka, TAP output).
B=${RAILVIB_BUILD:-build}
if [ ! -x "$B/test_core" ]; then echo "1..0 # SKIP $B/test_core not built"; exit 1; fi
run=
if [ -n "$RAILVIB_VALGRIND" ]; then
  run="valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect"
fi
CMOCKA_MESSAGE_OUTPUT=TAP exec $run "$B/test_core"

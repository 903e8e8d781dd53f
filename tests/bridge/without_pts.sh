#!/bin/sh
# Where there are no pseudo-terminals (a chroot or a container without devpts on /dev/pts),
# the tests that need one skip, saying why, and the others still pass: bridge_tests in a
# private mount namespace with an empty tmpfs over /dev/pts. Needs unshare -m (root);
# skipped (exit 77) where that is not allowed.
exe="$1"
if ! unshare -m true 2>/dev/null; then
  echo "SKIP: unshare -m is not allowed here (needs root): cannot hide /dev/pts"
  exit 77
fi
out=$(unshare -m sh -c 'mount -t tmpfs none /dev/pts && exec "$0"' "$exe" 2>&1)
rc=$?
fail() {
  printf '%s\n' "$out" | tail -n 40
  echo "FAIL: $*"
  exit 1
}
[ "$rc" -eq 0 ] || fail "bridge_tests without /dev/pts exited $rc"
# One "[  SKIPPED ] Suite.Name (N ms)" per test (the summary's list has no time).
skipped=$(printf '%s\n' "$out" | grep -c '^\[  SKIPPED \] [A-Za-z].* ([0-9]* ms)$')
reasons=$(printf '%s\n' "$out" | grep -c '^needs a pseudo-terminal: openpty: ')
[ "$skipped" -ge 1 ] || fail "no test was skipped"
[ "$reasons" -eq "$skipped" ] || fail "$skipped tests skipped but $reasons gave the reason"
printf '%s\n' "$out" | grep -q '^\[       OK \] PtyUnavailable\.' || fail "PtyUnavailable did not pass"
echo "without /dev/pts: $skipped tests skipped with the reason, e.g.:"
printf '%s\n' "$out" | grep -m1 '^needs a pseudo-terminal: '

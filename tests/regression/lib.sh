# Sourced by the regression scripts: pass/fail counters, a temporary folder removed on
# exit, and the summary line whose status is the script's exit status.
fail=0; passed=0
ok() { passed=$((passed + 1)); }
bad() { echo "FAIL: $*"; fail=$((fail + 1)); }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
# finish NAME: the counts, and success only when nothing failed (call it last).
finish() { echo "$1: $passed passed, $fail failed"; [ "$fail" = 0 ]; }

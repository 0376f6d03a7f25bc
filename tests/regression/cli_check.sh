#!/usr/bin/env bash
# End-to-end checks of `modsynth check` through the CLI: every shipped task passes with
# exit 0; bad input exits 1 with one line on stderr naming file:line:col and the key;
# usage errors exit 1; --help exits 0.
set -u
bin=$1; tasks=$2
. "$(dirname "$0")/lib.sh"

for t in $(find "$tasks" -name "*.yaml" | sort); do
  if out=$("$bin" check "$t" 2>&1); then ok; else bad "check $t exited $?: $out"; fi
done

# check counts the design variables synth solves: 4 links x (extension, twist) + base.x/y/z.
"$bin" check "$tasks/hebi-square-4.yaml" | grep -q "(4 joints, 11 design variables)" && ok \
  || bad "check does not count the base's design variables"
# check says the targets' tolerances and the part of them the search keeps.
"$bin" check "$tasks/romiti-peg-in-hole.yaml" | grep -q "^tolerance   position 0.001 m, angle 1 deg; the search keeps 0.9 of each$" \
  && ok || bad "check does not give the tolerances: $("$bin" check "$tasks/romiti-peg-in-hole.yaml" | grep tolerance)"
printf 'format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0, 0]\n' > "$tmp/short.yaml"
"$bin" check "$tmp/short.yaml" >"$tmp/out" 2>"$tmp/err"; rc=$?
[ "$rc" = 1 ] && ok || bad "bad task exited $rc, expected 1"
[ "$(wc -l < "$tmp/err")" = 1 ] && ok || bad "stderr is not one line: $(cat "$tmp/err")"
grep -q "^$tmp/short.yaml:5:15: targets\[0\].position: expected 3 numbers, got 2$" "$tmp/err" && ok \
  || bad "message: $(cat "$tmp/err")"
[ ! -s "$tmp/out" ] && ok || bad "stdout not empty on bad input"

"$bin" check "$tmp/missing.yaml" >/dev/null 2>"$tmp/err"; rc=$?
[ "$rc" = 1 ] && grep -q "missing.yaml: cannot open task file" "$tmp/err" && ok || bad "missing file: rc $rc"

# --warm-start from a folder with no result: one line naming its result.json, nothing written.
"$bin" synth "$tasks/campos-dh-3pt.yaml" -o "$tmp/warm_out" --quiet --warm-start "$tmp/no_such_run" >/dev/null \
  2>"$tmp/err"; rc=$?
[ "$rc" = 1 ] && [ "$(wc -l < "$tmp/err")" = 1 ] && grep -q "no_such_run/result.json" "$tmp/err" && [ ! -e "$tmp/warm_out" ] \
  && ok || bad "warm start from nothing: rc $rc: $(cat "$tmp/err")"

# --files checked: only what verify reads, and verify still says solved; a bad list is refused.
"$bin" synth "$tasks/hebi-square-4.yaml" -o "$tmp/checked" --files checked --quiet >/dev/null 2>"$tmp/err"; rc=$?
[ "$rc" = 0 ] && [ "$(cd "$tmp/checked" && ls | tr '\n' ' ')" = "design_1.urdf design_1_motion.csv design_1_trajectory.csv result.json " ] \
  && "$bin" verify "$tasks/hebi-square-4.yaml" "$tmp/checked" >/dev/null && ok || bad "--files checked: rc $rc: $(ls "$tmp/checked")"
grep -q '"picture"\|"view"\|"hrdf"\|"parts_list"' "$tmp/checked/result.json" && bad "result.json names files not written" || ok
"$bin" synth "$tasks/hebi-square-4.yaml" -o "$tmp/some" --files svg,hrdf --quiet >/dev/null 2>&1
[ -f "$tmp/some/design_1.svg" ] && [ -f "$tmp/some/design_1.hrdf" ] && [ ! -e "$tmp/some/design_1.html" ] && ok \
  || bad "--files svg,hrdf wrote: $(ls "$tmp/some")"
"$bin" synth "$tasks/hebi-square-4.yaml" -o "$tmp/none" --files html,bad --quiet >/dev/null 2>"$tmp/err"; rc=$?
[ "$rc" = 1 ] && grep -q -- "--files" "$tmp/err" && [ ! -e "$tmp/none" ] && ok || bad "--files html,bad: rc $rc"

"$bin" frobnicate >/dev/null 2>&1; rc=$?
[ "$rc" = 1 ] && ok || bad "unknown subcommand exited $rc, expected 1"
"$bin" --help >/dev/null 2>&1 && ok || bad "--help did not exit 0"
"$bin" check --help | grep -q "TASK" && ok || bad "check --help does not name TASK"

finish cli_check

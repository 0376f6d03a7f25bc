#!/usr/bin/env bash
# gen-tasks --alphabet (and --brackets, --base-grid): the task searches 1..N joints over the alphabet, the arm named
# in its comment is a sequence that mounts (check accepts it as robot.modules) and
# reaches the targets (synth with those modules fixed solves), and the alphabet search
# solves with no more joints than that arm, verified from the files.
set -u
bin=$1
. "$(dirname "$0")/lib.sh"
flags=(--quiet --time-limit 1200 --plan-time 1200 --threads 2)
"$bin" gen-tasks --catalog hebi-x --alphabet --dof 3 --points 4 --count 1 --seed 1 -o "$tmp/gen" >/dev/null
"$bin" gen-tasks --catalog hebi-x --alphabet --tip-axes --dof 4 --points 4 --count 1 --seed 2 -o "$tmp/gen" >/dev/null
"$bin" gen-tasks --catalog hebi-x --alphabet --brackets --base-grid --dof 3 --points 4 --count 1 --seed 1 -o "$tmp/gen" >/dev/null
for t in "$tmp"/gen/*.yaml; do
  name=$(basename "$t" .yaml)
  n=$(sed -n 's/^robot: {dof: {min: 1, max: \([0-9]*\)}, alphabet: .*/\1/p' "$t")
  [ -n "$n" ] && ok || bad "$name: no alphabet search in the task"
  arm=$(sed -n '2s/.*HEBI arm (\([^)]*\)).*/\1/p' "$t" | sed 's/ /, /g')
  sed "s/^robot: .*/robot: {modules: [$arm]}/" "$t" > "$tmp/$name.fixed.yaml"
  "$bin" check "$tmp/$name.fixed.yaml" >/dev/null 2>"$tmp/err" && ok || bad "$name: the generating arm does not mount: $(cat "$tmp/err")"
  "$bin" synth "$tmp/$name.fixed.yaml" -o "$tmp/$name.fixed" "${flags[@]}" >/dev/null 2>&1 && ok \
    || bad "$name: the generating arm's modules do not solve their own task"
  "$bin" synth "$t" -o "$tmp/$name" "${flags[@]}" >/dev/null 2>&1; rc=$?
  [ "$rc" = 0 ] && ok || bad "$name: synth exited $rc"
  "$bin" verify "$t" "$tmp/$name" >/dev/null 2>&1 && ok || bad "$name: verify rejected the result"
  joints=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['designs'][0]['dof'])" "$tmp/$name/result.json")
  [ "$joints" -le "$n" ] && ok || bad "$name: $joints joints, the generating arm has $n"
done
# --base-grid: the arm stands where its comment says. Its modules on a grid of that one
# placement solve the task; the comment's placement is one of the task's eight.
t=$(ls "$tmp"/gen/gen-hebi-alphab-grid-*.yaml)
placement=$(sed -n '2s/.*) at grid x=\([-0-9.]*\) y=\([-0-9.]*\) yaw=\([0-9]*\) .*/\1 \2 \3/p' "$t")
read -r px py pyaw <<<"$placement"
[ -n "$pyaw" ] && grep -q "grid: {x: \[-0.2, 0.2\], y: \[-0.2, 0.2\], yaw_deg: \[0, 90\]}" "$t" && ok \
  || bad "grid task: no placement in its comment, or not the 8-placement grid"
arm=$(sed -n '2s/.*HEBI arm (\([^)]*\)).*/\1/p' "$t" | sed 's/ /, /g')
sed -e "s/^robot: .*/robot: {modules: [$arm]}/" -e "s/^  grid: .*/  grid: {x: [$px], y: [$py], yaw_deg: [$pyaw]}/" "$t" \
  > "$tmp/placed.yaml"
"$bin" synth "$tmp/placed.yaml" -o "$tmp/placed" "${flags[@]}" >/dev/null 2>&1 && ok \
  || bad "grid task: the generating arm at its named placement does not solve its task"
# Brackets named in the alphabet join actuators in place of links: with one link in
# stock (the one before the tool) every design of a --brackets task uses them, and it
# solves and verifies at the default clearance.
"$bin" gen-tasks --catalog hebi-x --alphabet --brackets --dof 3 --points 4 --count 1 --seed 4 -o "$tmp/br" >/dev/null
t=$(ls "$tmp"/br/*.yaml)
sed 's/^\(robot: {dof: {min: 1, max: 3}, alphabet: \[.*\]\)}/\1, stock: {link: 1}}/' "$t" > "$tmp/one-link.yaml"
grep -q "stock: {link: 1}" "$tmp/one-link.yaml" && ok || bad "could not limit the links"
"$bin" synth "$tmp/one-link.yaml" -o "$tmp/one-link" "${flags[@]}" >/dev/null 2>&1; rc=$?
[ "$rc" = 0 ] && ok || bad "one-link bracket task: synth exited $rc"
"$bin" verify "$tmp/one-link.yaml" "$tmp/one-link" >/dev/null 2>&1 && ok || bad "one-link bracket task: verify rejected it"
python3 -c "
import json, sys
m = json.load(open(sys.argv[1]))['designs'][0]['modules']
sys.exit(0 if m.count('link') == 1 and any(x.startswith('X5Light') for x in m) else 1)" "$tmp/one-link/result.json" \
  && ok || bad "one-link bracket task: the design does not join its actuators with brackets"

# The grid and the brackets only make sense for an alphabet search: one line, status 1.
for flag in --base-grid --brackets; do
  "$bin" gen-tasks --catalog hebi-x "$flag" --dof 3 --points 4 --count 1 -o "$tmp/refused" >/dev/null 2>"$tmp/err"; rc=$?
  [ "$rc" = 1 ] && grep -q -- "$flag needs --alphabet" "$tmp/err" && [ "$(wc -l < "$tmp/err")" = 1 ] && ok \
    || bad "gen-tasks $flag without --alphabet: status $rc, $(cat "$tmp/err")"
done

finish alphabet_tasks

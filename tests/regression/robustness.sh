#!/usr/bin/env bash
# The reproducers of the robustness issue, through the CLI: whatever the input or the
# signal, synth ends with exit 0, 1 or 3 (never a crash, a sanitizer report (86) or an
# internal error), within its time limit + 1 s, and leaves a consistent folder.
#   robustness.sh BIN TASKS_DIR [--no-timing]   (--no-timing: a sanitizer build)
set -u
bin=$1; tasks=$2; timing=1
[ "${3:-}" = "--no-timing" ] && timing=0
. "$(dirname "$0")/lib.sh"
cp "$tasks/meshes/cube.stl" "$tmp/cube.stl"
head3='format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 2}}\n'

# run NAME LIMIT ARGS...: synth with --time-limit LIMIT; checks the exit status and that
# it ended within LIMIT + ${slack:-1} s.
run() {
  local name=$1 limit=$2 allow=${slack:-1}; shift 2
  local s e rc
  s=$(date +%s.%N)
  timeout $((limit * 20 + 60)) "$bin" synth "$tmp/$name.yaml" -o "$tmp/out_$name" --quiet --time-limit "$limit" "$@" \
    >/dev/null 2>"$tmp/$name.err"
  rc=$?
  e=$(echo "$(date +%s.%N) - $s" | bc)
  case $rc in 0|1|3) ok ;; *) bad "$name: exit $rc: $(head -c 300 "$tmp/$name.err")" ;; esac
  if [ $timing = 1 ]; then
    if [ "$(echo "$e > $limit + $allow" | bc)" = 1 ]; then bad "$name: took ${e}s at --time-limit $limit"; else ok; fi
  fi
  last_rc=$rc
}

# 1, 2: meshes with extreme geometry (a crash in the distance field; a hang near meshes).
printf "${head3}targets:\n  - position: [9000, 0, 0]\nobstacles:\n  - {type: mesh, file: cube.stl}\n" > "$tmp/far_target.yaml"
run far_target 2
printf "${head3}link_length: {min: 0, max: 100}\ntargets:\n  - position: [0.3, 0, 0]\nobstacles:\n  - {type: mesh, file: cube.stl}\n" > "$tmp/long_links.yaml"
run long_links 2
printf "${head3}targets:\n  - position: [1e308, 0, 0]\nobstacles:\n  - {type: mesh, file: cube.stl}\n" > "$tmp/huge_target.yaml"
run huge_target 2
[ "$last_rc" = 1 ] && grep -q "huge_target.yaml:5:15: targets\[0\].position" "$tmp/huge_target.err" && ok \
  || bad "huge target: exit $last_rc: $(cat "$tmp/huge_target.err")"

# 3: many targets and many seeds stop at the time limit. When a start reaches all 1000
# targets just before it, the files of that design (about 55 MB) are still written and
# checked after the stop: about 3 s here, hence the allowance.
python3 -c "
import math
print('format: 1\ncatalog: dh\nrobot: {dof: {min: 3, max: 3}}\ntargets:')
for i in range(1000): print('  - position: [%.4f, %.4f, 0.3]' % (0.4 * math.cos(i), 0.4 * math.sin(i)))
" > "$tmp/many_targets.yaml"
slack=6 run many_targets 1
printf "${head3}targets:\n  - position: [0.3, 0.1, 0.1]\n  - position: [3, 0, 0]\nsolver: {seeds: 100000}\n" > "$tmp/many_seeds.yaml"
run many_seeds 2

# 5: a huge tip axis is a direction like any other.
printf "${head3}targets:\n  - position: [0.3, 0.1, 0.1]\n    tip_axis: [1e200, 0, 0]\n" > "$tmp/tip.yaml"
run tip 5

# 4: bad meshes are refused by check, at the obstacle's file key.
printf 'root:x:0:0:root:/root:/bin/bash\n' > "$tmp/passwd.stl"
: > "$tmp/empty.stl"
head -c 300 /dev/urandom > "$tmp/random.stl" 2>/dev/null || printf '\x01\x02garbage' > "$tmp/random.stl"
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n' > "$tmp/index.ply"
for m in passwd.stl empty.stl random.stl index.ply; do
  printf "${head3}targets:\n  - position: [0.3, 0, 0]\nobstacles:\n  - {type: mesh, file: $m}\n" > "$tmp/mesh.yaml"
  "$bin" check "$tmp/mesh.yaml" >/dev/null 2>"$tmp/mesh.err"; rc=$?
  [ "$rc" = 1 ] && grep -q "mesh.yaml:7:24: obstacles\[0\].file: .*$m" "$tmp/mesh.err" && [ "$(wc -l < "$tmp/mesh.err")" = 1 ] \
    && ok || bad "bad mesh $m: check exit $rc: $(cat "$tmp/mesh.err")"
done

# 6: signals at any moment leave a consistent folder with result.json, quickly.
# A run that is still going seconds in, on any machine: 6 joints through 30 generated
# targets (7.7 s in a Release build, 2026-12-15; campos-fig9-refine, used before, now
# ends in under a second).
"$bin" gen-tasks --dof 6 --points 30 --count 1 --seed 5 -o "$tmp/long" >/dev/null
long="$tmp/long/gen-6dof-30pt-s5.yaml"
sed -i 's/dof: {min: [0-9]*, max: [0-9]*}/dof: {min: 6, max: 6}/' "$long"
# signal_at NAME SIGNAL DELAY: the long run stopped by SIGNAL after DELAY s.
signal_at() {
  local out="$tmp/sig_$1"
  "$bin" synth "$long" -o "$out" --quiet >/dev/null 2>&1 &
  local pid=$! s e
  sleep "$3"
  s=$(date +%s.%N)
  kill -"$2" $pid 2>/dev/null
  wait $pid; local rc=$?
  e=$(echo "$(date +%s.%N) - $s" | bc)
  case $rc in 0|3) ok ;; *) bad "$1: exit $rc after $2" ;; esac
  python3 -c "import json,sys; json.load(open('$out/result.json'))" 2>/dev/null && ok || bad "$1: no readable result.json"
  ls -a "$tmp" | grep -q "^.sig_$1.tmp-" && bad "$1: a staging folder was left" || ok
  if [ $timing = 1 ]; then [ "$(echo "$e > 1" | bc)" = 1 ] && bad "$1: ${e}s from $2 to exit" || ok; fi
}
signal_at int_seeding INT 0.2
signal_at term_later TERM 2
# A second signal exits at once and leaves the folder as it was.
"$bin" synth "$tasks/campos-dh-3pt.yaml" -o "$tmp/twice" --quiet >/dev/null 2>&1
before=$(md5sum < "$tmp/twice/result.json")
"$bin" synth "$long" -o "$tmp/twice" --quiet >/dev/null 2>&1 &
# Two different signals at once (two of one kind would merge while pending; and after one
# alone the run ends in milliseconds): the second one is the exit.
pid=$!; sleep 1; kill -INT $pid; kill -TERM $pid; wait $pid; rc=$?
case $rc in 130|143) ok ;; *) bad "a second signal: exit $rc, expected 130 or 143" ;; esac  # either order
[ "$(md5sum < "$tmp/twice/result.json")" = "$before" ] && ok || bad "a second signal changed the old folder"

# 7: a killed run leaves the old folder whole; the next run replaces it whole.
"$bin" synth "$long" -o "$tmp/twice" --quiet >/dev/null 2>&1 &
pid=$!; sleep 1; kill -KILL $pid; wait $pid 2>/dev/null
[ "$(md5sum < "$tmp/twice/result.json")" = "$before" ] && ok || bad "kill -9 changed the old folder"
ls "$tmp/twice" | grep -q tmp && bad "kill -9 left a temporary file in OUTDIR" || ok
# A file modsynth did not write (whatever its name) is the user's: refused, and kept.
printf 'x' > "$tmp/twice/design_2.urdf"
"$bin" synth "$tasks/campos-dh-3pt.yaml" -o "$tmp/twice" --quiet >/dev/null 2>&1
[ $? = 1 ] && [ -e "$tmp/twice/design_2.urdf" ] && ok || bad "a user's design_2.urdf was not kept"
rm "$tmp/twice/design_2.urdf"
"$bin" synth "$tasks/campos-dh-3pt.yaml" -o "$tmp/twice" --quiet >/dev/null 2>&1
[ $? = 0 ] && [ "$(md5sum < "$tmp/twice/result.json")" != "$before" ] && ok || bad "the rerun did not replace the folder"
ls -a "$tmp" | grep -q "^.twice.tmp-" && bad "the killed run's staging folder was not cleaned" || ok

# 9: the task name is text in the picture.
printf "format: 1\nname: '</text><script>alert(1)</script><text>a\"<b>&c'\ncatalog: dh\nrobot: {dof: {min: 2, max: 2}}\ntargets:\n  - position: [0.3, 0.1, 0.1]\n" > "$tmp/inject.yaml"
"$bin" synth "$tmp/inject.yaml" -o "$tmp/inject" --quiet >/dev/null 2>&1
python3 -c "
import xml.dom.minidom, sys
d = xml.dom.minidom.parse('$tmp/inject/design_1.svg')
sys.exit(1 if d.getElementsByTagName('script') else 0)" && ok || bad "the SVG is not valid XML or holds a script"

finish robustness

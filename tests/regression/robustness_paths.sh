#!/usr/bin/env bash
# The second robustness round's reproducers, through the CLI: output paths, confined
# names and reads, bounded resources, output-folder safety by content, batch children
# and locks, escaping, flag values. Each case is refused in bounded time with one line
# and exit 1, or runs correctly; nothing a user wrote or a finished run produced is lost.
#   robustness_paths.sh BIN TASKS_DIR [--no-timing]   (--no-timing: a sanitizer build
#   checks statuses and files, not seconds)
set -u
bin=$1; tasks=$2; timing=1
[ "${3:-}" = "--no-timing" ] && timing=0
. "$(dirname "$0")/lib.sh"
small="$tasks/campos-dh-3pt.yaml"
cp "$tasks/meshes/cube.stl" "$tmp/cube.stl"

# refused NAME EXPECTED CMD...: exit 1, one line on stderr holding EXPECTED, within 10 s.
refused() {
  local name=$1 expect=$2; shift 2
  timeout 10 "$@" >/dev/null 2>"$tmp/$name.err"; local rc=$?
  if [ $rc = 1 ] && [ "$(wc -l < "$tmp/$name.err")" = 1 ] && grep -qF -- "$expect" "$tmp/$name.err"; then ok
  else bad "$name: exit $rc: $(head -c 300 "$tmp/$name.err")"; fi
}

# 1. Output paths: out/ writes out; '.' and '..' are refused before the run.
mkdir -p "$tmp/cwd" && cd "$tmp/cwd"
"$bin" synth "$small" -o out/ --quiet >/dev/null 2>"$tmp/slash.err"
[ $? = 0 ] && [ -f out/result.json ] && [ -f out/.modsynth-files ] && ok || bad "-o out/: $(cat "$tmp/slash.err")"
ls -a | grep -q '\.tmp-' && bad "-o out/ left a staging folder" || ok
refused dot "cannot be the output folder" "$bin" synth "$small" -o . --quiet
refused dotdot "cannot be the output folder" "$bin" synth "$small" -o .. --quiet
[ "$(ls -A "$tmp/cwd")" = out ] && ok || bad "a refused -o wrote: $(ls -A "$tmp/cwd")"
cd "$tmp"

# 2. Output folder safety by content: a user's result.json, or any added file, is kept.
mkdir -p "$tmp/mine" && echo mine > "$tmp/mine/result.json"
refused own_result "holds 'result.json'" "$bin" synth "$small" -o "$tmp/mine" --quiet
[ "$(cat "$tmp/mine/result.json")" = mine ] && ok || bad "a user's result.json was replaced"
echo notes > "$tmp/cwd/out/design_7_notes.txt"
refused notes "design_7_notes.txt" "$bin" synth "$small" -o "$tmp/cwd/out" --quiet
[ -f "$tmp/cwd/out/design_7_notes.txt" ] && ok || bad "design_7_notes.txt was deleted"
# Two runs into one new folder: one whole result, no internal error, no staging left.
for trial in 1 2 3 4 5 6; do
  "$bin" synth "$small" -o "$tmp/twice_$trial" --quiet >/dev/null 2>"$tmp/twice_a.err" & a=$!
  "$bin" synth "$small" -o "$tmp/twice_$trial" --quiet >/dev/null 2>"$tmp/twice_b.err"; rb=$?
  wait $a; ra=$?
  { [ $ra = 0 ] && [ $rb = 0 ] && "$bin" verify "$small" "$tmp/twice_$trial" >/dev/null; } && ok \
    || bad "two runs into one folder (trial $trial): exits $ra $rb: $(cat "$tmp/twice_a.err" "$tmp/twice_b.err")"
done
ls -a "$tmp" | grep -q '\.twice_.*\.tmp-' && bad "two runs left a staging folder" || ok

# 3. Batch names are one plain folder name inside OUTROOT, refused at the key.
for n in "../escape" "/tmp/modsynth_abs_$$" "." "./same" ".hidden"; do
  sed "s|^name: .*|name: '$n'|" "$small" > "$tmp/badname.yaml"
  refused "name_$(echo "$n" | tr -c 'a-z' _)" "badname.yaml:5:7: name: the task's name" \
    "$bin" batch "$tmp/badname.yaml" -o "$tmp/broot" --quiet
done
[ ! -e "$tmp/escape" ] && [ ! -e "/tmp/modsynth_abs_$$" ] && ok || bad "a batch name wrote outside OUTROOT"

# 4. verify reads only plain files inside the folder, bounded, quoting nothing.
"$bin" synth "$small" -o "$tmp/good" --quiet >/dev/null
cp -r "$tmp/good" "$tmp/v"
python3 - "$tmp/v/result.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1])); r["designs"][0]["urdf"] = "../../../../etc/passwd"
json.dump(r, open(sys.argv[1], "w"))
PY
refused outside "outside its folder" "$bin" verify "$small" "$tmp/v"
cp "$tmp/good/result.json" "$tmp/v/" && cp /etc/passwd "$tmp/v/design_1_trajectory.csv"
refused passwd_csv "not a finite number" "$bin" verify "$small" "$tmp/v"
grep -q root "$tmp/passwd_csv.err" && bad "verify quoted the file" || ok
cp /etc/passwd "$tmp/v/result.json"
refused passwd_json "not valid JSON" "$bin" verify "$small" "$tmp/v"
grep -q root "$tmp/passwd_json.err" && bad "verify quoted result.json" || ok
rm "$tmp/v/result.json" && mkfifo "$tmp/v/result.json"
refused fifo "not a regular file" "$bin" verify "$small" "$tmp/v"
rm "$tmp/v/result.json" && ln -s /dev/zero "$tmp/v/result.json"
refused devzero "symbolic link" "$bin" verify "$small" "$tmp/v"

# 5. Catalog figures and sizes are bounded when read.
catalog() {  # catalog NAME SED-EXPRESSION: a copy of dh.yaml edited, and a task using it
  sed "$2" "$tasks/../catalogs/dh.yaml" > "$tmp/$1_cat.yaml"
  sed "s|catalog: dh|catalog: $1_cat.yaml|" "$small" > "$tmp/$1.yaml"
}
catalog slowacc 's/max_acceleration: 5.0/max_acceleration: 1e-12/'
refused slowacc "slowacc_cat.yaml:19:23: modules[0].max_acceleration" "$bin" synth "$tmp/slowacc.yaml" -o "$tmp/o" --quiet
catalog slowspeed 's/max_speed: 1.466/max_speed: 1e-9/'
refused slowspeed "modules[0].max_speed" "$bin" synth "$tmp/slowspeed.yaml" -o "$tmp/o" --quiet
catalog hugebox 's/size: \[0.06, 0.06, 0.055\]/size: [1e300, 0.06, 0.055]/'
refused hugebox "modules[0].box.size" "$bin" synth "$tmp/hugebox.yaml" -o "$tmp/o" --quiet
sed 's/hrdf: X8-9,/hrdf: "X8-9\\" evil=\\"1",/' "$tasks/../catalogs/hebi-x.yaml" > "$tmp/inject_cat.yaml"
sed "s|catalog: hebi-x|catalog: inject_cat.yaml|" "$tasks/hebi-square-4.yaml" > "$tmp/inject.yaml"
refused hrdf_inject "expected an HRDF type name" "$bin" check "$tmp/inject.yaml"
python3 -c "
print('format: 1\nname: many\nmodules:')
for i in range(1001): print('  - {name: m%d, type: dh-module, offset: 0.05, twist: {min: 0, max: 3}}' % i)" > "$tmp/many_cat.yaml"
sed "s|catalog: dh|catalog: many_cat.yaml|" "$small" > "$tmp/many.yaml"
refused many_modules "1001 modules; at most 1000" "$bin" check "$tmp/many.yaml"
# A 50 MB task is refused by its size before it is parsed.
{ cat "$small"; head -c 50000000 /dev/zero | tr '\0' ' '; } > "$tmp/huge_task.yaml"
s=$(date +%s.%N)
refused huge_task "larger than the limit of 2 MiB" "$bin" check "$tmp/huge_task.yaml"
if [ $timing = 1 ]; then
  [ "$(echo "$(date +%s.%N) - $s < 2" | bc)" = 1 ] && ok || bad "the 50 MB task took more than 2 s to refuse"
fi
# Invalid UTF-8 in a name is refused by check, at its key.
printf 'format: 1\nname: "bad\xff\xfe"\ncatalog: dh\nrobot:\n  dof: {min: 2, max: 3}\ntargets:\n  - position: [0.3, 0, 0.2]\n' > "$tmp/utf8.yaml"
refused utf8 "utf8.yaml:2:7: name: expected a string of valid UTF-8 text" "$bin" check "$tmp/utf8.yaml"

# 6. A PLY header claiming 2e9 vertices is refused before any reader allocates for it.
printf 'ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n' > "$tmp/bomb.ply"
head -c 20 /dev/zero >> "$tmp/bomb.ply"
printf 'format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 2}}\ntargets:\n  - position: [0.3, 0.1, 0.2]\nobstacles:\n  - {type: mesh, file: bomb.ply}\n' > "$tmp/bomb.yaml"
refused ply_bomb "the header declares 2000000001 elements" "$bin" check "$tmp/bomb.yaml"

# A signal while a large mesh is read (and its distance field built) stops at once:
# exit 130 within 2 s, nothing written (it took the whole read before).
python3 -c "
rows = ['solid s']
for i in range(150000):
    x = i * 1e-5
    rows.append('facet normal 0 0 1\n outer loop\n  vertex %.6f 0 0\n  vertex %.6f 0.01 0\n  vertex %.6f 0 0.01\n endloop\nendfacet' % (x, x, x))
rows.append('endsolid s')
open('$tmp/large.stl', 'w').write('\n'.join(rows))"
printf 'format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 2}}\ntargets:\n  - position: [0.3, 0.1, 0.2]\nobstacles:\n  - {type: mesh, file: large.stl}\n' > "$tmp/large.yaml"
"$bin" synth "$tmp/large.yaml" -o "$tmp/large_out" --quiet >/dev/null 2>"$tmp/large.err" & p=$!
sleep 1; s=$(date +%s.%N); kill -INT $p; wait $p; rc=$?
e=$(echo "$(date +%s.%N) - $s" | bc)
{ [ $timing = 0 ] || [ "$(echo "$e < 2" | bc)" = 1 ]; } && [ $rc = 130 ] && [ ! -e "$tmp/large_out" ] && ok \
  || bad "Ctrl-C while a mesh loads: exit $rc after ${e}s: $(cat "$tmp/large.err")"

# 7. A mesh named <!--<script>.stl: the HTML view's data stays inside its script element.
if [ -n "$(ls "$tmp/good"/*.html 2>/dev/null)" ]; then
  cp "$tasks/meshes/cube.stl" "$tmp/<!--<script>.stl"
  printf 'format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets:\n  - position: [0.3, 0.1, 0.2]\nobstacles:\n  - {type: mesh, file: "<!--<script>.stl", scale: 0.1}\n' > "$tmp/script.yaml"
  "$bin" synth "$tmp/script.yaml" -o "$tmp/script_out" --quiet >/dev/null 2>&1
  html=$(ls "$tmp/script_out"/design_1.html 2>/dev/null)
  if [ -n "$html" ] && ! grep -q '<!--<script>' "$html" && grep -q 'u003c!--' "$html" && ! grep -q "$tmp" "$html"; then ok
  else bad "the view of a mesh named <!--<script>.stl: $(grep -o '.\{20\}script>.stl.\{20\}' "$html" | head -2)"; fi
fi

# 8. Flag values are checked like task values.
refused tl_nan "--time-limit: expected a finite number > 0" "$bin" synth "$small" -o "$tmp/o" --time-limit nan
refused seed_neg "--rng-seed: expected a whole number" "$bin" synth "$small" -o "$tmp/o" --rng-seed -1
refused seed_big "--rng-seed: expected a whole number" "$bin" synth "$small" -o "$tmp/o" --rng-seed 18446744073709551616
refused batch_tl "--time-limit: expected a finite number > 0" "$bin" batch "$small" -o "$tmp/o" --time-limit inf

# 9. kill -9 of batch: its children die with it, and a --resume at once runs each task
# once (a lock), so summary.jsonl has no duplicate.
"$bin" batch "$tasks/romiti-peg-in-hole.yaml" "$tasks/hebi-alphabet-grid.yaml" --jobs 2 -o "$tmp/killed" --quiet \
  >/dev/null 2>&1 & b=$!
sleep 1.5
children=$(pgrep -P $b | tr '\n' ' ')
kill -9 $b; wait $b 2>/dev/null
sleep 0.3
# A killed child may stay a zombie until its new parent reaps it: dead all the same.
alive=0; for c in $children; do st=$(ps -o stat= -p "$c" 2>/dev/null); case "$st" in ""|Z*) ;; *) alive=1 ;; esac; done
[ -n "$children" ] && [ $alive = 0 ] && ok || bad "batch children outlived kill -9 (children: '$children')"
"$bin" batch "$small" -o "$tmp/locked" --quiet >/dev/null 2>&1 & b=$!
# The second batch starts once the first has its task's lock (a busy machine may take a while).
small_name=$(basename "$small" .yaml)
for _ in $(seq 100); do [ -e "$tmp/locked/.$small_name.lock" ] && break; sleep 0.05; done
sleep 0.05
"$bin" batch "$small" -o "$tmp/locked" --resume --quiet >/dev/null 2>"$tmp/locked.err"
wait $b
if [ "$(grep -c . "$tmp/locked/summary.jsonl")" = 1 ]; then ok; else bad "summary.jsonl: $(cat "$tmp/locked/summary.jsonl")"; fi
# The same, timed for certain: a --resume that reads the summary, then waits for the lock
# while another batch finishes the task and adds its line, adds no second line.
if command -v flock >/dev/null; then
  line=$(cat "$tmp/locked/summary.jsonl")
  : > "$tmp/locked/summary.jsonl"
  flock "$tmp/locked/.$small_name.lock" sh -c "sleep 0.6; printf '%s\n' '$line' >> '$tmp/locked/summary.jsonl'" & f=$!
  sleep 0.2
  "$bin" batch "$small" -o "$tmp/locked" --resume --quiet >/dev/null 2>"$tmp/locked.err"
  wait $f
  if [ "$(grep -c . "$tmp/locked/summary.jsonl")" = 1 ]; then ok; else bad "summary.jsonl after a wait for the lock: $(cat "$tmp/locked/summary.jsonl")"; fi
fi

finish robustness_paths

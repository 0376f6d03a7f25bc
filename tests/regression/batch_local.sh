#!/usr/bin/env bash
# modsynth batch without Slurm: every task into OUTROOT/<name>/, one summary line each,
# shards that split the list, --resume that skips complete folders and runs the rest,
# SIGTERM that stops the running tasks (their results marked cancelled, so a resume
# runs them again), a bad task file reported and skipped with exit 1.
set -u
bin=$1
. "$(dirname "$0")/lib.sh"
"$bin" gen-tasks --dof 3 --points 5 --count 6 --seed 90 -o "$tmp/tasks" >/dev/null
(cd "$tmp" && ls tasks/*.yaml) > "$tmp/list.txt"
lines() { [ -f "$1/summary.jsonl" ] && wc -l < "$1/summary.jsonl" || echo 0; }

# Two shards split the list; together they run every task once.
"$bin" batch --list "$tmp/list.txt" -o "$tmp/sh" --shard 0/2 --threads 1 --quiet >/dev/null; rc0=$?
SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=2 "$bin" batch --list "$tmp/list.txt" -o "$tmp/sh" --threads 1 --quiet >/dev/null
[ "$rc0" = 0 ] && [ "$(lines "$tmp/sh")" = 6 ] && ok || bad "two shards: exit $rc0, $(lines "$tmp/sh") lines"
[ "$(ls -d "$tmp"/sh/gen-* | wc -l)" = 6 ] && ok || bad "two shards: not 6 result folders"
# A resume of a finished batch runs nothing and adds no line.
"$bin" batch --list "$tmp/list.txt" -o "$tmp/sh" --resume --threads 1 --quiet > "$tmp/resume.out"; rc=$?
[ "$rc" = 0 ] && [ "$(lines "$tmp/sh")" = 6 ] && ok || bad "resume of a finished batch: exit $rc, $(lines "$tmp/sh") lines"

# SIGTERM in the middle: the running tasks stop with their best result, not finished.
"$bin" batch --list "$tmp/list.txt" -o "$tmp/t" --jobs 2 --threads 1 --quiet >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 200); do [ "$(lines "$tmp/t")" -ge 1 ] && break; sleep 0.05; done
kill -TERM $pid; wait $pid; rc=$?
n=$(lines "$tmp/t")
[ "$rc" = 3 ] && [ "$n" -lt 6 ] && ok || bad "SIGTERM: exit $rc with $n lines (expected 3, fewer than 6)"
ls -a "$tmp/t" | grep -q '\.tmp-' && bad "SIGTERM left a staging folder" || ok
"$bin" batch --list "$tmp/list.txt" -o "$tmp/t" --resume --jobs 2 --threads 1 --quiet >/dev/null; rc=$?
python3 - "$tmp/t/summary.jsonl" <<'PY' && [ "$rc" = 0 ] && ok || bad "resume after SIGTERM: exit $rc or duplicate/missing lines"
import json, sys
names = [json.loads(l)["task"] for l in open(sys.argv[1])]
sys.exit(0 if len(names) == 6 == len(set(names)) else 1)
PY

# A bad task file is reported and skipped; the others run; exit 1.
echo "tasks/no-such-task.yaml" >> "$tmp/list.txt"
"$bin" batch --list "$tmp/list.txt" -o "$tmp/b" --threads 1 --quiet > "$tmp/b.out" 2> "$tmp/b.err"; rc=$?
[ "$rc" = 1 ] && [ "$(lines "$tmp/b")" = 6 ] && grep -q "no-such-task.yaml: cannot open task file" "$tmp/b.err" && ok \
  || bad "bad task file: exit $rc, $(lines "$tmp/b") lines: $(cat "$tmp/b.err")"
grep -q "6 of 7 tasks solved, 1 with bad input" "$tmp/b.out" && ok || bad "final table: $(tail -1 "$tmp/b.out")"
"$bin" batch -o "$tmp/x" --shard 2/2 "$tmp/tasks/$(ls "$tmp/tasks" | head -1)" >/dev/null 2>"$tmp/x.err"; rc=$?
[ "$rc" = 1 ] && grep -q "shard 2/2" "$tmp/x.err" && ok || bad "bad --shard: exit $rc"

# Two task files with one name, in two shards: refused before anything is written.
cp "$tmp/tasks/$(ls "$tmp/tasks" | head -1)" "$tmp/twin_a.yaml"; cp "$tmp/twin_a.yaml" "$tmp/twin_b.yaml"
for shard in 0/2 1/2; do
  "$bin" batch -o "$tmp/twins" --shard "$shard" "$tmp/twin_a.yaml" "$tmp/twin_b.yaml" --quiet >/dev/null 2>"$tmp/tw.err"; rc=$?
  [ "$rc" = 1 ] && [ ! -e "$tmp/twins" ] && grep -q "twin_a.yaml, .*twin_b.yaml" "$tmp/tw.err" && ok \
    || bad "one name in two shards ($shard): exit $rc: $(cat "$tmp/tw.err")"
done

finish batch_local

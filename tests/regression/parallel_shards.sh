#!/usr/bin/env bash
# One search on every core and over shards gives one answer: --threads 1 and 2, and the
# merge of N = 1, 2, 4 shards' parts in any order, write the same result (result.json
# alike apart from times and the thread count, every other file byte for byte); merge
# refuses parts that are not one search's, whole.
#   parallel_shards.sh BIN TASKS_DIR
set -u
bin=$1; tasks=$2
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib.sh"
same() { python3 "$here/same_result.py" "$1" "$2" > "$tmp/diff.txt" && ok || bad "$3: $(head -3 "$tmp/diff.txt")"; }
run() { "$bin" "$@" --quiet > "$tmp/out.txt" 2> "$tmp/err.txt"; }

# A first-design task and the same ranked by effort (every candidate of the fewest
# joints searched: 40 candidates, 11 designs).
sed 's/^solver: {seeds: 8, rng_seed: 1}/solver: {seeds: 8, rng_seed: 1, rank: effort}/' \
  "$tasks/hebi-stock-grid.yaml" > "$tmp/stock-ranked.yaml"
grep -q "rank: effort" "$tmp/stock-ranked.yaml" || bad "hebi-stock-grid's solver line changed: update this script"
for task in "$tasks/hebi-stock-grid.yaml" "$tmp/stock-ranked.yaml"; do
  name=$(basename "$task" .yaml)
  run synth "$task" -o "$tmp/$name-t1" --threads 1; rc=$?
  run synth "$task" -o "$tmp/$name-t2" --threads 2
  [ $? = $rc ] && ok || bad "$name: --threads 2 exits otherwise than --threads 1 ($rc)"
  same "$tmp/$name-t1" "$tmp/$name-t2" "$name: --threads 2"
  for n in 1 2 4; do
    parts=()
    for ((i = 0; i < n; i++)); do
      run synth "$task" --shard "$i/$n" -o "$tmp/$name-p$n-$i" --threads 1 && ok || bad "$name: shard $i/$n: $(cat "$tmp/err.txt")"
      parts=("$tmp/$name-p$n-$i" "${parts[@]}")  # the parts in reverse order
    done
    run merge "${parts[@]}" -o "$tmp/$name-m$n" --threads 2
    [ $? = $rc ] && ok || bad "$name: merge of $n shards exits otherwise ($(cat "$tmp/err.txt"))"
    same "$tmp/$name-t1" "$tmp/$name-m$n" "$name: merge of $n shards"
  done
done

# What merge refuses, in one line with exit 1, writing nothing.
refused() {
  local what=$1 expect=$2; shift 2
  "$bin" "$@" --quiet > /dev/null 2> "$tmp/refused.err"; local rc=$?
  if [ $rc = 1 ] && [ "$(wc -l < "$tmp/refused.err")" = 1 ] && grep -qF -- "$expect" "$tmp/refused.err" &&
     [ ! -e "$tmp/never" ]; then ok
  else bad "$what: exit $rc: $(head -c 300 "$tmp/refused.err")"; fi
}
p="$tmp/hebi-stock-grid-p4"
refused "a shard missing" "shard 3/4 is missing" merge "$p-0" "$p-1" "$p-2" -o "$tmp/never"
refused "a shard twice" "is given twice" merge "$p-0" "$p-1" "$p-2" "$p-2" -o "$tmp/never"
refused "two searches" "another search" merge "$p-0" "$tmp/stock-ranked-p4-1" -o "$tmp/never"
refused "shard counts" "4 shards" merge "$tmp/hebi-stock-grid-p2-0" "$p-1" -o "$tmp/never"
refused "not a part" "shard.json" merge "$tmp/hebi-stock-grid-t1" -o "$tmp/never"
printf 'junk' > "$p-3/rounds.bin"
refused "a broken rounds file" "rounds.bin: not a shard's rounds file" merge "$p-0" "$p-1" "$p-2" "$p-3" -o "$tmp/never"
cp "$tasks/hebi-stock-grid.yaml" "$tmp/moving.yaml"
run synth "$tmp/moving.yaml" --shard 0/1 -o "$tmp/moving-part" --threads 1
echo "# edited" >> "$tmp/moving.yaml"
refused "an edited task" "the task file changed" merge "$tmp/moving-part" -o "$tmp/never"
refused "a bad slice" "expected 0 <= I < N" synth "$tasks/hebi-stock-grid.yaml" --shard 2/2 -o "$tmp/never"
refused "elimination" "not sharded" synth "$tasks/whitman-fig9-eliminate.yaml" --shard 0/2 -o "$tmp/never"

finish parallel_shards

#!/usr/bin/env bash
# CoBRA tasks designed from Timor's module sets (docs/COBRA.md): PTP_1 with
# geometric_primitive_modules and PTP_3 with IMPROV are solved and verified, and their
# solutions name the set's modules and connectors; `check` lists the module it leaves
# out. With Timor's python and checker (the external test), Timor builds each robot
# from its own copy of the set and finds the solution valid.
#   cobra_module_sets.sh BIN COBRA_DIR [TIMOR_PYTHON COBRA_CHECK]
set -u
bin=$1; cobra=$2; py=${3:-}; checker=${4:-}
. "$(dirname "$0")/lib.sh"
if [ -n "$py" ] && [ ! -x "$py" ]; then echo "FAIL: Timor is not installed ($py): run scripts/setup --tests"; exit 1; fi

sets="$(dirname "$0")/../../data/catalogs/timor"
"$bin" check "$cobra/simple/PTP_1.json" --catalog "$sets/geometric_primitive_modules/modules.json" > "$tmp/gp.check" 2>&1 \
  && grep -q "^catalog     geometric_primitive_modules (9 modules)" "$tmp/gp.check" \
  && grep -q "modules\[0\]: module left out: joint of type 'prismatic'" "$tmp/gp.check" && ok \
  || bad "check with a module set: $(cat "$tmp/gp.check")"
for pair in PTP_1:geometric_primitive_modules PTP_3:IMPROV; do
  t=${pair%%:*} set=${pair#*:} out="$tmp/$pair"
  task="$cobra/simple/$t.json" mset="$sets/$set/modules.json"
  "$bin" synth "$task" --catalog "$mset" -o "$out" --quiet --time-limit 1200 --plan-time 1200 > "$tmp/$set.log" 2>&1 && ok \
    || bad "synth $t with $set: $(grep -E 'status|NOT' "$tmp/$set.log")"
  "$bin" verify "$task" "$out" --catalog "$mset" > /dev/null 2>&1 && ok || bad "verify $t with $set"
  if python3 - "$out/design_1.cobra.json" "$mset" "$set" <<'PY'
import json, sys
sol, mset = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
mods = {m["header"]["ID"]: m for m in mset["modules"]}
assert sol["moduleSet"] == sys.argv[3], sol["moduleSet"]
order = sol["moduleOrder"]
connectors = lambda m: [c for b in mods[m]["bodies"] for c in b["connectors"]]
assert sol["baseConnection"] == [[0, next(c["ID"] for c in connectors(order[0]) if c["type"] == "base"), 0]]
assert any(c["type"] == "eef" for c in connectors(order[-1])), order
for a, ca, b, cb in sol["moduleConnection"]:
    assert b == a + 1 and ca in {c["ID"] for c in connectors(order[a])} and cb in {c["ID"] for c in connectors(order[b])}
assert len(sol["trajectory"]["q"][0]) == sum(len(mods[m]["joints"]) for m in order)
PY
  then ok; else bad "$t with $set: the solution does not name the set's modules and connectors"; fi
  if [ -n "$py" ]; then
    "$py" "$checker" "$task" "$out/design_1.cobra.json" --module-db "$set" --quiet > "$tmp/$set.timor" 2>&1; rc=$?
    [ $rc = 0 ] && grep -q '"valid": true' "$tmp/$set.timor" && ok || bad "Timor on $t with $set (exit $rc): $(cat "$tmp/$set.timor")"
  fi
done

finish cobra_module_sets

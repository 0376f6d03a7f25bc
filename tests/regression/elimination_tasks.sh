#!/usr/bin/env bash
# Joint elimination and warm starts through the CLI: the shipped Fig. 9 task goes from
# 4 HEBI joints to 2, every accepted stage verified and the result verified from its
# files; a warm start from a hebi-wearable result solves the task with a target moved.
set -u
bin=$1; tasks=$2
fail=0; passed=0
ok() { passed=$((passed + 1)); }
bad() { echo "FAIL: $*"; fail=$((fail + 1)); }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

"$bin" synth "$tasks/whitman-fig9-eliminate.yaml" -o "$tmp/fig9" --quiet --time-limit 1200 >/dev/null 2>"$tmp/err"; rc=$?
[ "$rc" = 0 ] && ok || bad "fig9: synth exited $rc: $(head -c 300 "$tmp/err")"
python3 - "$tmp/fig9/result.json" <<'PY' && ok || bad "fig9: the elimination stages"
import json, sys
r = json.load(open(sys.argv[1]))
stages = r["elimination"]
accepted = [s for s in stages if s["verified"]]
assert r["designs"][0]["dof"] == 2 and len(accepted) == 2, (r["designs"][0]["dof"], stages)
assert [s["joints_after"] for s in accepted] == [3, 2]
assert all(len(s["merged"]) == 2 for s in stages)
assert r["designs"][0]["modules"] == accepted[-1]["modules_after"]
PY
"$bin" verify "$tasks/whitman-fig9-eliminate.yaml" "$tmp/fig9" >/dev/null 2>&1 && ok || bad "fig9: verify rejected it"

"$bin" synth "$tasks/hebi-wearable.yaml" -o "$tmp/wear" --quiet --time-limit 1200 >/dev/null 2>&1
python3 - "$tasks/hebi-wearable.yaml" "$tmp/moved.yaml" <<'PY'
import re, sys
s = open(sys.argv[1]).read()
s = re.sub(r"position: \[([-0-9.e]+)", lambda m: "position: [%.6f" % (float(m.group(1)) + 0.005), s, count=1)
open(sys.argv[2], "w").write(s)
PY
"$bin" synth "$tmp/moved.yaml" -o "$tmp/warm" --quiet --time-limit 1200 --warm-start "$tmp/wear" >/dev/null 2>"$tmp/err"; rc=$?
[ "$rc" = 0 ] && ok || bad "warm: synth exited $rc: $(head -c 300 "$tmp/err")"
python3 -c "
import json, sys
r = json.load(open('$tmp/warm/result.json'))
assert r['warm_start']['used'] and r['designs'][0]['dof'] == 3, r.get('warm_start')
" && ok || bad "warm: the warm start was not used"
"$bin" verify "$tmp/moved.yaml" "$tmp/warm" >/dev/null 2>&1 && ok || bad "warm: verify rejected it"

echo "elimination_tasks: $passed passed, $fail failed"
[ "$fail" = 0 ]

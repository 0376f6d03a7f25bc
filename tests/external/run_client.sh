#!/usr/bin/env bash
# Runs one independent client on every result of write_results.sh.
#   run_client.sh RESULTS CLIENT ARGS...   CLIENT: check_urdf | pinocchio PY | mujoco PY | hebi PY | html NODE_PATH CHROMIUM
# A client that is not installed fails with the command that installs it.
set -u
results=$1; client=$2; shift 2
here=$(dirname "$0")
missing() { echo "FAIL: $1 is not installed: run scripts/setup --tests"; exit 1; }
[ -s "$results/tasks.txt" ] || { echo "FAIL: no results in $results (the external_results test writes them)"; exit 1; }
mapfile -t pairs < "$results/tasks.txt"
dirs=()
hebi=()  # the HEBI tasks: the ones with an HRDF
for p in "${pairs[@]}"; do
  dirs+=("${p#* }")
  grep -q '^catalog: *hebi-x' "${p%% *}" && hebi+=(${p})
done
case $client in
  check_urdf)
    command -v check_urdf >/dev/null || missing "check_urdf (liburdfdom-tools)"
    fail=0
    for d in "${dirs[@]}"; do
      for u in "$d"/design_*.urdf; do
        if check_urdf "$u" >"$u.check" 2>&1; then echo "ok   $u"; else echo "FAIL: $u: $(tail -3 "$u.check")"; fail=1; fi
      done
    done
    exit $fail ;;
  pinocchio)
    [ -x "$1" ] || missing "pinocchio ($1)"
    exec "$1" "$here/pinocchio_check.py" "${dirs[@]}" ;;
  mujoco)
    [ -x "$1" ] || missing "mujoco ($1)"
    "$1" -c "import mujoco" 2>/dev/null || missing "mujoco (in $1)"
    # shellcheck disable=SC2068
    exec "$1" "$here/mujoco_track.py" ${pairs[@]} ;;
  hebi)
    [ -x "$1" ] || missing "hebi-py ($1)"
    exec "$1" "$here/hebi_fk_check.py" "${hebi[@]}" ;;
  html)
    [ -d "$1/playwright-core" ] || missing "playwright-core ($1)"
    [ -x "$2" ] || missing "chromium ($2)"
    NODE_PATH=$1 exec node "$here/html_view_check.js" "$2" "${dirs[@]}" ;;
  *) echo "run_client.sh: unknown client '$client'"; exit 1 ;;
esac

# Sourced by the Slurm tests (after bin, src and name are set): skipped (77) without
# root, pass/fail counters, a temporary folder, and a single-node cluster in it
# (slurm_cluster.sh) that is stopped and removed on exit; SLURM_CONF is exported.
here=$(cd "$(dirname "$0")" && pwd)
[ "$(id -u)" = 0 ] || { echo "$name: skipped (the Slurm daemons need root)"; exit 77; }
fail=0; passed=0
ok() { passed=$((passed + 1)); }
bad() { echo "FAIL: $*"; fail=$((fail + 1)); }
tmp=$(mktemp -d /tmp/modsynth_slurm.XXXXXX)
trap '"$here/slurm_cluster.sh" stop "$tmp/cluster"; rm -rf "$tmp"' EXIT
conf=$("$here/slurm_cluster.sh" start "$tmp/cluster") || { echo "FAIL: no Slurm"; exit 1; }
export "${conf?}"

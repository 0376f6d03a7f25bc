#!/usr/bin/env bash
# Arms mounted on a surface (a ground plane at their base): the parts no joint moves
# relative to it (the base, and what turns in place on the first joint's axis) may rest
# on it, for a fixed base, a base region on the table, a base grid with yaws, and a dh
# arm whose first offset stands on the ground, and the shipped floor, table, wall and
# ceiling mounts (data/tasks/mount-*.yaml; the wall and the ceiling are half-spaces);
# each is solved and `verify` agrees. An arm mounted below the surface (its base inside
# it) is not, nor one whose wall is moved into its base.
set -u
bin=$1; tasks=$2
. "$(dirname "$0")/lib.sh"
hebi() {  # NAME BASE
  cat > "$tmp/$1.yaml" <<YAML
format: 1
name: $1
catalog: hebi-x
robot: {dof: {min: 2, max: 3}}
link_length: {min: 0.1, max: 0.4}
base: $2
targets:
  - {position: [0.4, 0.1, 0.9]}
  - {position: [0.3, -0.2, 1.0]}
obstacles:
  - {type: ground, z: 0.7}
YAML
}
hebi table-fixed "{position: [0, 0, 0.7]}"
hebi table-region "{region: {min: [-0.1, -0.1, 0.7], max: [0.1, 0.1, 0.7]}}"
hebi table-grid "{position: [0, 0, 0.7], grid: {x: [-0.1, 0.1], y: [0.0], yaw_deg: [0, 90]}}"
dh() {  # NAME GROUND_Z
  cat > "$tmp/$1.yaml" <<YAML
format: 1
name: $1
catalog: dh
robot: {dof: {min: 2, max: 3}}
targets:
  - {position: [0.5, 0.2, 0.3]}
  - {position: [0.3, -0.4, 0.4]}
obstacles:
  - {type: ground, z: $2}
YAML
}
dh dh-on-ground 0.0
dh dh-under-ground 0.1
for t in table-fixed table-region table-grid dh-on-ground; do
  "$bin" synth "$tmp/$t.yaml" -o "$tmp/$t" --quiet --time-limit 600 >/dev/null 2>"$tmp/$t.err"; rc=$?
  "$bin" verify "$tmp/$t.yaml" "$tmp/$t" >/dev/null 2>&1; vrc=$?
  [ "$rc" = 0 ] && [ "$vrc" = 0 ] && ok || bad "$t: synth $rc, verify $vrc: $(cat "$tmp/$t.err")"
done
for t in mount-floor mount-table mount-wall mount-ceiling; do
  cp "$tasks/$t.yaml" "$tmp/$t.yaml"
  "$bin" synth "$tmp/$t.yaml" -o "$tmp/$t" --quiet --time-limit 600 >/dev/null 2>"$tmp/$t.err"; rc=$?
  "$bin" verify "$tmp/$t.yaml" "$tmp/$t" >/dev/null 2>&1; vrc=$?
  [ "$rc" = 0 ] && [ "$vrc" = 0 ] && ok || bad "$t: synth $rc, verify $vrc: $(cat "$tmp/$t.err")"
done
# The wall 5 cm further out: it now holds the base inside it.
sed 's/point: \[-0.2, 0, 0\]/point: [-0.15, 0, 0]/' "$tasks/mount-wall.yaml" > "$tmp/into-wall.yaml"
grep -q 'point: \[-0.15, 0, 0\]' "$tmp/into-wall.yaml" && ok || bad "into-wall: the wall was not moved"
"$bin" synth "$tmp/into-wall.yaml" -o "$tmp/into" --quiet --time-limit 600 >/dev/null 2>&1; rc=$?
[ "$rc" = 3 ] && ok || bad "into-wall: synth $rc, expected 3"
"$bin" synth "$tmp/dh-under-ground.yaml" -o "$tmp/under" --quiet --time-limit 600 >/dev/null 2>&1; rc=$?
"$bin" verify "$tmp/dh-under-ground.yaml" "$tmp/under" >/dev/null 2>&1; vrc=$?
[ "$rc" = 3 ] && [ "$vrc" = 3 ] && ok || bad "dh-under-ground: synth $rc, verify $vrc, expected 3 and 3"
finish mounting

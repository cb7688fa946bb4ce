# hexcp and the topological rules: info states whether each is on by
# default and why, search's switches change the rules reported, and
# check --topology finds the mesh of block_2x2x1 with an odd 2-cycle that a
# search without the Z2-homology rule lets through.
#   bash topology.sh HEXCP SOURCE_DIR
set -euo pipefail
hexcp="$1"
data="$2/examples/data"
fail() { echo "FAIL (topology.sh): $*" >&2; exit 1; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# info: on by default for a ball, off (but sound) for the solid torus
"$hexcp" info "$data/cube.mesh" --json | python3 -c '
import json, sys
d = json.loads(sys.stdin.read())
assert d["bipartite_default"] is True and d["homology_default"] is True, d
assert d["bipartite_sound"] is True and d["homology_sound"] is True, d
assert "Eppstein" in d["bipartite_reason"], d
' || fail "info --json cube"
"$hexcp" info "$data/torus_ring.mesh" --json | python3 -c '
import json, sys
d = json.loads(sys.stdin.read())
assert d["bipartite_default"] is False and d["homology_default"] is False, d
assert d["bipartite_sound"] is True and d["homology_sound"] is True, d
assert "--bipartite" in d["bipartite_reason"] and "--homology" in d["homology_reason"], d
' || fail "info --json torus_ring"
out="$("$hexcp" info "$data/cube.mesh")"
grep -qF "bipartite: on by default" <<<"$out" || fail "info cube: no bipartite line: $out"
grep -qF "z2-homology: on by default" <<<"$out" || fail "info cube: no z2-homology line: $out"

# search: the rules reported follow the boundary and the switches
rules() { "$hexcp" search "$@" --json --quiet 2>/dev/null | tail -1 | python3 -c '
import json, sys
print(" ".join(json.loads(sys.stdin.read())["rules"]))'; }
r="$(rules "$data/cube.mesh" -H 1 -V 0)"
[[ " $r " == *" bipartite "* && " $r " == *" z2-homology "* ]] || fail "cube rules: $r"
r="$(rules "$data/cube.mesh" -H 1 -V 0 --no-bipartite)"
[[ " $r " != *" bipartite "* && " $r " == *" z2-homology "* ]] || fail "cube --no-bipartite rules: $r"
r="$(rules "$data/cube.mesh" -H 1 -V 0 --no-homology)"
[[ " $r " == *" bipartite "* && " $r " != *" z2-homology "* ]] || fail "cube --no-homology rules: $r"
r="$(rules "$data/torus_ring.mesh" -H 1 -V 0)"
[[ " $r " != *" bipartite "* && " $r " != *" z2-homology "* ]] || fail "torus rules: $r"
r="$(rules "$data/torus_ring.mesh" -H 1 -V 0 --bipartite --homology)"
[[ " $r " == *" bipartite "* && " $r " == *" z2-homology "* ]] || fail "torus forced rules: $r"
rc=0
"$hexcp" search "$data/cube.mesh" -H 1 -V 0 --bipartite --no-bipartite >/dev/null 2>&1 || rc=$?
[[ $rc -eq 2 ]] || fail "--bipartite --no-bipartite exited $rc, expected 2"

# block_2x2x1, H <= 8, V <= 4: 5 meshes of the ball, and one more without
# the Z2-homology rule, whose quad complex has an odd 2-cycle
"$hexcp" search "$data/block_2x2x1.mesh" -H 8 -V 4 --quiet -o "$tmp/on" >/dev/null
"$hexcp" search "$data/block_2x2x1.mesh" -H 8 -V 4 --quiet --no-homology -o "$tmp/off" >/dev/null
[[ $(ls "$tmp/on" | wc -l) -eq 5 ]] || fail "block_2x2x1: $(ls "$tmp/on" | wc -l) meshes, expected 5"
[[ $(ls "$tmp/off" | wc -l) -eq 6 ]] || fail "block_2x2x1 --no-homology: $(ls "$tmp/off" | wc -l) meshes, expected 6"
"$hexcp" check "$data/block_2x2x1.mesh" "$tmp"/on/*.mesh --topology >/dev/null ||
  fail "check --topology of the meshes found with every rule on"
"$hexcp" check "$data/block_2x2x1.mesh" "$tmp"/off/*.mesh >/dev/null ||
  fail "check (without --topology) of the meshes found without z2-homology"
rc=0
out="$("$hexcp" check "$data/block_2x2x1.mesh" "$tmp"/off/*.mesh --topology)" || rc=$?
[[ $rc -eq 1 ]] || fail "check --topology without z2-homology exited $rc, expected 1"
[[ $(grep -c "NOT A MESH OF A BALL" <<<"$out") -eq 1 ]] || fail "check --topology: $out"
rc=0
out="$("$hexcp" check "$data/block_2x2x1.mesh" "$tmp"/off/*.mesh --topology --json)" || rc=$?
[[ $rc -eq 1 ]] || fail "check --topology --json without z2-homology exited $rc, expected 1"
python3 -c '
import sys, json
ds = [json.loads(l) for l in sys.stdin if l.strip()]
assert len(ds) == 6, ds
assert all(d["valid"] and d["bipartite"] for d in ds), ds
odd = [d for d in ds if not d["even_2cycles"]]
assert len(odd) == 1 and odd[0]["odd_2cycle_quads"] % 2 == 1 and not odd[0]["topology_ok"], odd
' <<<"$out" || fail "check --topology --json: $out"
echo "topology.sh: ok"

# hexcp info: the figures of the pyramid and the spindle, as text and as JSON.
#   bash info.sh HEXCP SOURCE_DIR
set -euo pipefail
hexcp="$1"
data="$2/examples/data"
fail() { echo "FAIL (info.sh): $*" >&2; exit 1; }

# text: NAME V E F
while read -r name v e f; do
  out="$("$hexcp" info "$data/$name.mesh")" || fail "info $name exited $?"
  grep -qF "vertices $v, edges $e, quads $f" <<<"$out" || fail "info $name: no 'vertices $v, edges $e, quads $f' in: $out"
  grep -qF "genus 0" <<<"$out" || fail "info $name: not genus 0: $out"
  grep -qF "a hexahedral mesh of the ball exists" <<<"$out" || fail "info $name: existence not stated: $out"
done <<'EOF'
pyramid 18 32 16
spindle 10 16 8
EOF

# JSON: one object with the same figures
while read -r name v e f; do
  "$hexcp" info "$data/$name.mesh" --json | python3 -c '
import json, sys
name, v, e, f = sys.argv[1], *map(int, sys.argv[2:])
d = json.loads(sys.stdin.read())
want = {"vertices": v, "edges": e, "quads": f, "components": 1, "genus": [0],
        "component_quads": [f], "quad_parity": ["even"], "bipartite": True,
        "bounds_balls": True, "mesh_exists": True, "obstructions": []}
bad = {k: (d.get(k), w) for k, w in want.items() if d.get(k) != w}
if bad:
    sys.exit("info --json %s: (got, expected): %r" % (name, bad))
' "$name" "$v" "$e" "$f" || fail "info --json $name"
done <<'EOF'
pyramid 18 32 16
spindle 10 16 8
EOF

# the torus: genus 1
"$hexcp" info "$data/torus_ring.mesh" --json | python3 -c '
import json, sys
d = json.loads(sys.stdin.read())
assert (d["vertices"], d["edges"], d["quads"], d["genus"]) == (32, 64, 32, [1]), d
' || fail "info --json torus_ring"

# a missing file: exit 2 and its name on stderr
rc=0
err="$("$hexcp" info "$data/no-such-file.mesh" 2>&1 >/dev/null)" || rc=$?
[[ $rc -eq 2 ]] || fail "info on a missing file exited $rc, expected 2"
grep -qF "no-such-file.mesh" <<<"$err" || fail "info on a missing file: message lacks the file name: $err"

echo "info.sh: ok"

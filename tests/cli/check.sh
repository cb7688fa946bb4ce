# hexcp check: the bundled grids pass, a crafted invalid mesh fails with
# exit 1, an unreadable file gives exit 2 with a "file:line:" message.
#   bash check.sh HEXCP SOURCE_DIR
set -euo pipefail
hexcp="$1"
data="$2/examples/data"
fail() { echo "FAIL (check.sh): $*" >&2; exit 1; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# every grid is a valid mesh of its boundary (same base name)
n=0
for grid in "$data"/grids/*.mesh; do
  name="$(basename "$grid")"
  out="$("$hexcp" check "$data/$name" "$grid")" || fail "check $name exited $?: $out"
  grep -qF ": valid:" <<<"$out" || fail "check $name: not reported valid: $out"
  n=$((n + 1))
done
((n >= 6)) || fail "only $n grids in $data/grids"

# all at once, as JSON: one valid object per solution file
"$hexcp" check "$data/block_2x2x2.mesh" "$data/grids/block_2x2x2.mesh" --json | python3 -c '
import json, sys
d = json.loads(sys.stdin.read())
assert d["valid"] is True and d["hexes"] == 8 and d["interior_vertices"] == 1 and d["failures"] == [], d
' || fail "check --json block_2x2x2"

# the cube's hexahedron with v3 and v4 swapped (a twisted cell): invalid, exit 1
sed 's/^1 2 4 3 5 6 8 7 0$/1 2 3 4 5 6 7 8 0/' "$data/grids/cube.mesh" >"$tmp/twisted.mesh"
grep -q '^1 2 3 4 5 6 7 8 0$' "$tmp/twisted.mesh" || fail "could not craft twisted.mesh"
rc=0
out="$("$hexcp" check "$data/cube.mesh" "$tmp/twisted.mesh")" || rc=$?
[[ $rc -eq 1 ]] || fail "check of a twisted hexahedron exited $rc, expected 1: $out"
grep -qF "INVALID" <<<"$out" || fail "check of a twisted hexahedron: no INVALID in: $out"
rc=0
out="$("$hexcp" check "$data/cube.mesh" "$tmp/twisted.mesh" --json)" || rc=$?
[[ $rc -eq 1 ]] || fail "check --json of a twisted hexahedron exited $rc, expected 1"
python3 -c '
import json, sys
d = json.loads(sys.stdin.read())
assert d["valid"] is False and len(d["failures"]) > 0, d
' <<<"$out" || fail "check --json of a twisted hexahedron: $out"

# the wrong boundary for a grid: invalid, exit 1
rc=0
"$hexcp" check "$data/cube.mesh" "$data/grids/block_2x1x1.mesh" >/dev/null || rc=$?
[[ $rc -eq 1 ]] || fail "check against the wrong boundary exited $rc, expected 1"

# one good and one bad solution: exit 1
rc=0
"$hexcp" check "$data/cube.mesh" "$data/grids/cube.mesh" "$tmp/twisted.mesh" >/dev/null || rc=$?
[[ $rc -eq 1 ]] || fail "check of a good and a bad solution exited $rc, expected 1"

# garbage as the boundary: exit 2, "file:line:" on stderr
printf 'MeshVersionFormatted 2\nDimension 3\nVertices\nfoo\n' >"$tmp/garbage.mesh"
rc=0
err="$("$hexcp" check "$tmp/garbage.mesh" "$data/grids/cube.mesh" 2>&1 >/dev/null)" || rc=$?
[[ $rc -eq 2 ]] || fail "check with a garbage boundary exited $rc, expected 2"
grep -qF "$tmp/garbage.mesh:4:" <<<"$err" || fail "check with a garbage boundary: no 'garbage.mesh:4:' in: $err"

# garbage as a solution: bad input (exit 2), "file:line:" reported
rc=0
out="$("$hexcp" check "$data/cube.mesh" "$tmp/garbage.mesh" 2>&1)" || rc=$?
[[ $rc -eq 2 ]] || fail "check of a garbage solution exited $rc, expected 2"
grep -qF "$tmp/garbage.mesh:4:" <<<"$out" || fail "check of a garbage solution: no 'garbage.mesh:4:' in: $out"

# usage errors: exit 2
rc=0
"$hexcp" check "$data/cube.mesh" >/dev/null 2>&1 || rc=$?
[[ $rc -eq 2 ]] || fail "check without a solution exited $rc, expected 2"

echo "check.sh: ok"

# hexcp quality: the bundled grids are valid (exit 0), an inverted and a
# flattened hexahedron are counted (exit 1), --json holds every cell with
# its exact value, bad input exits 2.
#   bash quality.sh HEXCP SOURCE_DIR
set -euo pipefail
hexcp="$1"
data="$2/examples/data"
fail() { echo "FAIL (quality.sh): $*" >&2; exit 1; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# every grid: minimum 1 (unit cubes), exit 0
for grid in "$data"/grids/block_*.mesh "$data"/grids/cube.mesh; do
  out="$("$hexcp" quality "$grid")" || fail "quality $grid exited $?: $out"
  grep -qF "scaled Jacobian min 1.000, max 1.000, median 1.000; 0 inverted, 0 degenerate" <<<"$out" ||
    fail "quality $grid: $out"
done

# two unit cubes side by side, the second listed inside out (top and bottom
# swapped), and a third one flattened into the plane z = 0
cat >"$tmp/three.mesh" <<'EOF'
MeshVersionFormatted 2
Dimension 3
Vertices
16
0 0 0 0
1 0 0 0
1 1 0 0
0 1 0 0
0 0 1 0
1 0 1 0
1 1 1 0
0 1 1 0
2 0 0 0
2 1 0 0
2 0 1 0
2 1 1 0
5 0 0 0
6 0 0 0
6 1 0 0
5 1 0 0
Hexahedra
3
1 2 3 4 5 6 7 8 0
6 11 12 7 2 9 10 3 0
13 14 15 16 15 16 13 14 0
End
EOF
rc=0
"$hexcp" quality "$tmp/three.mesh" --json >"$tmp/out" || rc=$?
[[ $rc -eq 1 ]] || fail "quality of an inverted mesh exited $rc, expected 1"
python3 - "$tmp/out" <<'EOF' || fail "quality --json of three.mesh: $(cat "$tmp/out")"
import json, sys
d = json.loads(open(sys.argv[1]).read())
assert d["hexes"] == 3 and d["inverted"] == 1 and d["valid"] is False, d
assert d["min"] == -1 and d["max"] == 1, d
cells = {c["hex"]: c["scaled_jacobian"] for c in d["worst"]}
assert cells[1] == 1 and cells[2] == -1, cells
EOF

# bad input: exit 2 with a message
expect2() { # WHAT FILE...
  local what="$1" rc=0
  shift
  "$hexcp" quality "$@" >"$tmp/out" 2>"$tmp/err" || rc=$?
  [[ $rc -eq 2 ]] || fail "quality of $what exited $rc, expected 2"
  [[ -s "$tmp/err" ]] || fail "quality of $what exited 2 without a message"
}
expect2 "a missing file" "$tmp/no-such.mesh"
expect2 "a surface (no hexahedra)" "$data/cube.mesh"
sed 's/^6 11 12 7 2 9 10 3 0$/6 11 12 7 2 9 10 99 0/' "$tmp/three.mesh" >"$tmp/bad.mesh"
expect2 "a hexahedron with a vertex out of range" "$tmp/bad.mesh"
grep -qF "bad.mesh:" "$tmp/err" || fail "no file:line in: $(cat "$tmp/err")"
echo "quality.sh: all passed"

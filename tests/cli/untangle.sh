# hexcp untangle and --untangle: meshes of the bundled blocks found by
# search come out valid with the same hexahedra and the boundary's
# coordinates to the last bit; a mesh with no valid placement, or a time
# limit too short, exits 1 and writes nothing; bad input exits 2. With
# Debian's python3-vtk9 present, VTK's own measure agrees.
#   bash untangle.sh HEXCP SOURCE_DIR
set -euo pipefail
hexcp="$1"
src="$2"
data="$src/examples/data"
fail() { echo "FAIL (untangle.sh): $*" >&2; exit 1; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# same_cells BOUNDARY IN OUT: OUT has IN's hexahedra and BOUNDARY's points
# bit for bit (Python's float() reads the shortest form back exactly).
same_cells() {
  python3 - "$@" <<'EOF'
import sys
def read(path):
    toks = []
    for line in open(path):
        toks += line.split("#", 1)[0].split()
    low = [t.lower() for t in toks]
    def block(key, width):
        if key not in low:
            return []
        i = low.index(key); n = int(toks[i + 1])
        return [tuple(toks[i + 2 + width * k:i + 2 + width * k + width - 1]) for k in range(n)]
    pts = [tuple(float(x) for x in p) for p in block("vertices", 4)]
    return pts, block("hexahedra", 9)
b, _ = read(sys.argv[1]); i, hi = read(sys.argv[2]); o, ho = read(sys.argv[3])
assert hi == ho, "the hexahedra changed"
assert o[:len(b)] == b, "boundary coordinates changed"
assert len(o) == len(i), "the number of vertices changed"
EOF
}

# the cube, up to 8 interior vertices: 2 meshes, both untangled by search
"$hexcp" search "$data/cube.mesh" -H 200 -V 8 -o "$tmp/plain" -q >/dev/null
"$hexcp" search "$data/cube.mesh" -H 200 -V 8 -o "$tmp/cube" --untangle --json -q >"$tmp/out" \
  2>/dev/null || fail "search --untangle of the cube exited $?"
tail -n 1 "$tmp/out" | python3 -c '
import json, sys
q = json.loads(sys.stdin.read())["quality"]
assert q["untangle"] and q["meshes"] == 2 and q["valid"] == 2, q
assert abs(q["lowest_min"] - 3 ** -0.5) < 1e-3, q
' || fail "search --untangle quality: $(tail -n 1 "$tmp/out")"
for f in "$tmp"/cube/solution-*.mesh; do
  "$hexcp" quality "$f" >/dev/null || fail "$f is not valid"
  same_cells "$data/cube.mesh" "$tmp/plain/$(basename "$f")" "$f" || fail "search --untangle: $f"
done

# the cube-in-cube mesh with its interior vertices scattered: untangle
# --start file makes it valid; --time-limit 0 cannot, exits 1, writes nothing
python3 "$src/bench/scatter_interior.py" "$tmp/cube/solution-000002.mesh" "$tmp/scattered.mesh" 8
"$hexcp" untangle "$data/cube.mesh" "$tmp/scattered.mesh" -o "$tmp/fixed.mesh" --start file \
  >"$tmp/out" || fail "untangle of the scattered cube-in-cube exited $?: $(cat "$tmp/out")"
grep -q "^before: .* [1-9] inverted" "$tmp/out" || fail "the scattered start was not tangled: $(cat "$tmp/out")"
grep -q "^after:  .* 0 inverted, 0 degenerate" "$tmp/out" || fail "untangle: $(cat "$tmp/out")"
same_cells "$data/cube.mesh" "$tmp/scattered.mesh" "$tmp/fixed.mesh" || fail "untangle changed the cells"
"$hexcp" quality "$tmp/fixed.mesh" >/dev/null || fail "the untangled mesh is not valid"
rc=0
"$hexcp" untangle "$data/cube.mesh" "$tmp/scattered.mesh" -o "$tmp/none.mesh" --start file \
  --time-limit 0 --json >"$tmp/out" || rc=$?
[[ $rc -eq 1 ]] || fail "untangle --time-limit 0 exited $rc, expected 1"
[[ ! -e "$tmp/none.mesh" ]] || fail "a failed untangle wrote its output"
tail -n 1 "$tmp/out" | python3 -c '
import json, sys
d = json.loads(sys.stdin.read())
assert d["success"] is False and "time limit" in d["reason"] and d["after"]["valid"] is False, d
' || fail "untangle --time-limit 0 --json: $(cat "$tmp/out")"

# the 2x2x1 block: of its 5 meshes with at most 4 interior vertices, 4 have
# two boundary quads of one face in one hexahedron (a flat corner): no
# valid placement; untangle says which corner, exits 1, writes nothing
"$hexcp" search "$data/block_2x2x1.mesh" -H 12 -V 4 -o "$tmp/b221" -q >/dev/null
ok=0 none=0
for f in "$tmp"/b221/solution-*.mesh; do
  rc=0
  "$hexcp" untangle "$data/block_2x2x1.mesh" "$f" -o "$tmp/u.mesh" >"$tmp/out" || rc=$?
  if [[ $rc -eq 0 ]]; then
    ok=$((ok + 1))
    same_cells "$data/block_2x2x1.mesh" "$f" "$tmp/u.mesh" || fail "untangle of $f"
    rm "$tmp/u.mesh"
  else
    [[ $rc -eq 1 ]] || fail "untangle of $f exited $rc"
    grep -q "FAILED: hexahedron [0-9]*'s corner at vertex [0-9]* .* is flat" "$tmp/out" ||
      fail "untangle of $f: $(cat "$tmp/out")"
    [[ ! -e "$tmp/u.mesh" ]] || fail "a failed untangle wrote its output"
    none=$((none + 1))
  fi
done
[[ $ok -eq 1 && $none -eq 4 ]] || fail "block_2x2x1: $ok untangled, $none without placement"
rc=0
"$hexcp" search "$data/block_2x2x1.mesh" -H 12 -V 4 -o "$tmp/b221u" --untangle -q >"$tmp/out" || rc=$?
[[ $rc -eq 1 ]] || fail "search --untangle with meshes that cannot be placed exited $rc, expected 1"
grep -qF "quality: 5 meshes written, 1 valid (untangled" "$tmp/out" || fail "search --untangle: $(cat "$tmp/out")"

# a mirrored mesh (every hexahedron listed inside out) is reordered and valid
awk 'h && NF == 9 { print $5, $6, $7, $8, $1, $2, $3, $4, $9; next } { print } /^Hexahedra/ { h = 1 }' \
  "$data/grids/block_2x1x1.mesh" >"$tmp/mirrored.mesh"
"$hexcp" check "$data/block_2x1x1.mesh" "$tmp/mirrored.mesh" | grep -qF "mirrored" ||
  fail "could not craft a mirrored mesh"
"$hexcp" untangle "$data/block_2x1x1.mesh" "$tmp/mirrored.mesh" -o "$tmp/m.mesh" >"$tmp/out" ||
  fail "untangle of a mirrored mesh exited $?: $(cat "$tmp/out")"
grep -qF "the mesh is mirrored" "$tmp/out" || fail "untangle of a mirrored mesh: $(cat "$tmp/out")"
"$hexcp" quality "$tmp/m.mesh" >/dev/null || fail "the reordered mirrored mesh is not valid"

# bound --untangle: the level's mesh is written untangled, the summary has its quality
"$hexcp" bound "$data/block_2x1x1.mesh" --by hexes --to 2 -o "$tmp/bound" --untangle --json \
  >"$tmp/out" 2>/dev/null || fail "bound --untangle exited $?"
tail -n 1 "$tmp/out" | python3 -c '
import json, sys
d = json.loads(sys.stdin.read())
assert d["minimum"] == 2 and d["quality"]["meshes"] == 1 and d["quality"]["valid"] == 1, d
' || fail "bound --untangle: $(tail -n 1 "$tmp/out")"
"$hexcp" quality "$tmp/bound/level-2.mesh" >/dev/null || fail "bound --untangle wrote an invalid mesh"

# bad input: exit 2
rc=0
"$hexcp" untangle "$data/block_2x1x1.mesh" "$tmp/fixed.mesh" -o "$tmp/x.mesh" 2>"$tmp/err" || rc=$?
[[ $rc -eq 2 ]] || fail "untangle of a mesh of another boundary exited $rc, expected 2"
grep -qF "not a valid mesh of" "$tmp/err" || fail "untangle of a foreign mesh: $(cat "$tmp/err")"
rc=0
"$hexcp" untangle "$data/cube.mesh" "$tmp/fixed.mesh" -o "$tmp/x.mesh" --time-limit -1 2>/dev/null || rc=$?
[[ $rc -eq 2 ]] || fail "untangle --time-limit -1 exited $rc, expected 2"

# VTK's own measure, where Debian's python3-vtk9 is installed (not required)
if /usr/bin/python3 -c "import vtkmodules.vtkFiltersVerdict" 2>/dev/null; then
  /usr/bin/python3 "$src/bench/vtk_quality.py" --compare "$hexcp" "$tmp"/cube/*.mesh "$tmp/fixed.mesh" \
    >"$tmp/out" || fail "VTK: $(cat "$tmp/out")"
  echo "untangle.sh: VTK agrees: $(wc -l <"$tmp/out") meshes"
else
  echo "untangle.sh: python3-vtk9 not installed: VTK's check skipped"
fi
echo "untangle.sh: all passed"

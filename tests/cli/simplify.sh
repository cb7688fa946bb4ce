# hexcp simplify: a pillowed block (12 hexahedra, geometric) simplified to
# its 2 by the whole-mesh cavity and by the random cavities, with
# --geometry keep (every step valid, written at once) and none; the step
# log in text and JSON; hexcp mesh --simplify; bad input exits 2 naming the
# file and writes nothing.
#   bash simplify.sh HEXCP SOURCE_DIR
source "$(dirname "${BASH_SOURCE[0]}")/lib/common.sh" "$@"
export PYTHONPATH="$(dirname "${BASH_SOURCE[0]}")/lib"  # medit_surface.py

# The block's 2-hexahedron mesh, pillowed by hand: each boundary quad gets a
# hexahedron to a copy of the block shrunk towards its centre.
"$hexcp" search "$data/block_2x1x1.mesh" -H 2 -V 0 -o "$tmp/two" -q > /dev/null || fail "search the block"
python3 - "$data/block_2x1x1.mesh" "$tmp/two/solution-000001.mesh" "$tmp/pillowed.mesh" <<'PY'
import sys, medit_surface
pts, quads = medit_surface.read(sys.argv[1])
toks = open(sys.argv[2]).read().split()
i = [t.lower() for t in toks].index("hexahedra")
hexes = [[int(x) - 1 for x in toks[i + 2 + 9 * k:i + 10 + 9 * k]] for k in range(int(toks[i + 1]))]
n = len(pts)
c = [sum(p[a] for p in pts) / n for a in range(3)]
copy = lambda v: n + v
pts2 = pts + [[c[a] + 0.6 * (p[a] - c[a]) for a in range(3)] for p in pts]
layer = [[copy(q[0]), copy(q[1]), copy(q[2]), copy(q[3]), q[0], q[1], q[2], q[3]] for q in quads]
inner = [[copy(v) for v in h] for h in hexes]
medit_surface.write(sys.argv[3], pts2, quads, layer + inner)
PY
"$hexcp" check "$data/block_2x1x1.mesh" "$tmp/pillowed.mesh" > "$tmp/check.txt" 2>&1 || {
  # the layer the other way round (the quads' orientation against the hexahedra's)
  fail "the pillowed block is not valid: $(cat "$tmp/check.txt")"; }
grep -q "valid: 12 hexahedra" "$tmp/check.txt" || fail "the pillowed block: $(cat "$tmp/check.txt")"

# The whole mesh as one cavity: 12 -> 2, a Table 6.1 row, geometry kept.
"$hexcp" simplify "$data/block_2x1x1.mesh" "$tmp/pillowed.mesh" -o "$tmp/whole.mesh" --cavity 1-12 --cavity-time 30 \
  --json > "$tmp/whole.json" 2> "$tmp/whole.err" || fail "simplify --cavity exited $?: $(cat "$tmp/whole.err")"
[ "$(json_get "$tmp/whole.json" hexes)" = 2 ] || fail "the whole-mesh cavity: not 2 hexahedra"
python3 - "$tmp/whole.json" <<'PY' || fail "the whole-mesh step's row"
import json, sys
d = json.loads(open(sys.argv[1]).read().splitlines()[-1])
s = d["steps"]
assert len(s) == 1, s
r = s[0]
assert (r["mesh_hexes"], r["cavity_hexes"], r["cavity_quads"], r["remeshed_hexes"], r["new_hexes"]) == (12, 12, 10, 2, 2), r
assert r["cavity_vertices"] == 24 and r["remeshed_vertices"] == 12, r
assert d["geometry"] == "keep" and d["geometry_valid"] and d["quality"]["min"] > 0, d
assert d["context_failures"] == 0 and (d["ball"] == "yes" or d["ball"].startswith("unknown")), d
PY
"$hexcp" check "$data/block_2x1x1.mesh" "$tmp/whole.mesh" --topology | grep -q "a 3-ball: yes" || fail "the result is no ball"
"$hexcp" quality "$tmp/whole.mesh" | grep -q "0 inverted, 0 degenerate of 2 hexahedra" || fail "the result's geometry"

# Random cavities, text log: the steps' table and the summary.
"$hexcp" simplify "$data/block_2x1x1.mesh" "$tmp/pillowed.mesh" -o "$tmp/random.mesh" --time-limit 30 --stop-at 2 \
  --seed 3 -q > "$tmp/random.txt" || fail "simplify exited $?"
grep -q "cavity (hex vert quads) | remeshed (hex vert)" "$tmp/random.txt" || fail "no step table: $(cat "$tmp/random.txt")"
grep -q "simplified: 12 -> 2 hexahedra" "$tmp/random.txt" || fail "random cavities: $(cat "$tmp/random.txt")"
"$hexcp" check "$data/block_2x1x1.mesh" "$tmp/random.mesh" > /dev/null || fail "the random result fails check"

# Combinatorial only, two workers, and .vtk out.
"$hexcp" simplify "$data/block_2x1x1.mesh" "$tmp/pillowed.mesh" -o "$tmp/none.vtk" --geometry none -t 2 \
  --time-limit 30 --stop-at 2 --json -q > "$tmp/none.json" 2> /dev/null || fail "simplify --geometry none exited $?"
[ "$(json_get "$tmp/none.json" hexes)" = 2 ] || fail "--geometry none -t 2: not 2 hexahedra"
grep -q "CELLS 12 68" "$tmp/none.vtk" || fail "the .vtk output (10 quads and 2 hexahedra)"

# hexcp mesh --simplify calls the same code.
"$hexcp" mesh "$data/block_2x1x1.mesh" --simplify 5 --json -q > "$tmp/mesh.json" 2> /dev/null || fail "mesh --simplify exited $?"
grep -q '"simplified_hexes"' "$tmp/mesh.json" || fail "mesh --simplify: no simplified_hexes"

# Ctrl-C: the run stops with its summary (status 130) and the output holds the best mesh so far.
"$hexcp" construct "$data/cube.mesh" -o "$tmp/cube-c.mesh" --geometry place --ball-max-hexes 0 > /dev/null 2>&1 ||
  fail "construct the cube"
"$hexcp" simplify "$data/cube.mesh" "$tmp/cube-c.mesh" -o "$tmp/cube-s.mesh" --geometry none --ball-max-hexes 0 \
  --time-limit 600 --json > "$tmp/int.json" 2> "$tmp/int.err" &
bg=$!
for _ in $(seq 300); do [ -s "$tmp/cube-s.mesh" ] && break; sleep 0.2; done  # a first step written (else the input is)
kill -INT $bg
status=0; wait $bg || status=$?; bg=""
[ $status = 130 ] || fail "simplify after SIGINT: exit $status, not 130: $(tail -3 "$tmp/int.err")"
[ "$(json_get "$tmp/int.json" interrupted)" = True ] || fail "simplify after SIGINT: not said interrupted"
"$hexcp" check "$data/cube.mesh" "$tmp/cube-s.mesh" > "$tmp/int.check" || fail "the interrupted run's mesh fails check"
grep -q "valid: $(json_get "$tmp/int.json" hexes) hexahedra" "$tmp/int.check" || fail "the output is not the best mesh"

# The smallest meshes kept in examples/data/simplified/ are valid balls of their boundaries.
for n_h in 8:83 10:98; do
  n=${n_h%:*}; h=${n_h#*:}
  "$hexcp" check "$data/simplified/trapezohedron_$n.mesh" "$data/simplified/trapezohedron_${n}_hexcp.mesh" --topology \
    > "$tmp/kept.txt" || fail "examples/data/simplified/trapezohedron_${n}_hexcp.mesh fails check"
  grep -q "valid: $h hexahedra" "$tmp/kept.txt" && grep -q "a 3-ball: \(yes\|cannot tell\)" "$tmp/kept.txt" ||
    fail "examples/data/simplified/trapezohedron_${n}_hexcp.mesh: not $h hexahedra and a ball: $(cat "$tmp/kept.txt")"
done

# Bad input: exit 2, the file named, nothing written.
expect_refusal() {  # WHAT PATTERN ARGS...
  local what=$1 pattern=$2; shift 2
  rm -f "$tmp/bad.mesh"
  local status=0
  "$hexcp" simplify "$@" -o "$tmp/bad.mesh" > "$tmp/bad.out" 2> "$tmp/bad.err" || status=$?
  [ $status = 2 ] || fail "$what: exit $status, not 2"
  grep -q -- "$pattern" "$tmp/bad.err" || fail "$what: '$pattern' not in: $(cat "$tmp/bad.err")"
  [ ! -e "$tmp/bad.mesh" ] || fail "$what: an output was written"
}
expect_refusal "a mesh of another boundary" "pillowed.mesh: not a valid mesh of" "$data/cube.mesh" "$tmp/pillowed.mesh"
head -c 300 "$tmp/pillowed.mesh" > "$tmp/cut.mesh"
expect_refusal "a damaged file" "cut.mesh" "$data/block_2x1x1.mesh" "$tmp/cut.mesh"
python3 - "$tmp/pillowed.mesh" "$tmp/flat.mesh" <<'PY'
import sys
lines = open(sys.argv[1]).read().splitlines()
i = lines.index("Vertices")
n = int(lines[i + 1])
for k in range(i + 2 + 12, i + 2 + n):  # the inner copy's points all at the origin: no geometry
    lines[k] = "0 0 0 0"
open(sys.argv[2], "w").write("\n".join(lines) + "\n")
PY
expect_refusal "keep without coordinates" "flat.mesh:.*--geometry keep needs" "$data/block_2x1x1.mesh" "$tmp/flat.mesh"
"$hexcp" simplify "$data/block_2x1x1.mesh" "$tmp/flat.mesh" -o "$tmp/flat_none.mesh" --geometry none --time-limit 20 \
  --stop-at 2 -q > /dev/null || fail "--geometry none refused a mesh without coordinates"
expect_refusal "a cavity beyond the mesh" "hexahedron 13 is not in" "$data/block_2x1x1.mesh" "$tmp/pillowed.mesh" --cavity 5-13
expect_refusal "a bad size range" "cavity-size" "$data/block_2x1x1.mesh" "$tmp/pillowed.mesh" --cavity-size 9..3
status=0; "$hexcp" simplify "$data/block_2x1x1.mesh" "$tmp/pillowed.mesh" -o "$tmp/bad.txt" 2> /dev/null || status=$?
[ $status = 2 ] || fail "-o .txt: exit $status, not 2"
echo "simplify: ok"

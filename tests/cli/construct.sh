# hexcp buffer-cells, hexcp construct and the fallback of hexcp mesh:
# the cells are written with their roles; construct meshes the bundled
# spheres (each result passes check --topology, a ball on the cube) with
# H = 8n + the cells', writes the boundary's vertices first and nothing on
# refusal; odd surfaces, tori and bad templates exit 2 naming the cause;
# mesh falls back to the construction when its search finds nothing.
#   bash construct.sh HEXCP SOURCE_DIR
source "$(dirname "${BASH_SOURCE[0]}")/lib/common.sh" "$@"
export PYTHONPATH="$(dirname "${BASH_SOURCE[0]}")/lib"  # medit_surface.py

# the cells: 8 types, two families, each a sphere with its counts
"$hexcp" buffer-cells -o "$tmp/cells" > "$tmp/cells.txt"
[ "$(ls "$tmp/cells"/cell-*.mesh | wc -l)" = 8 ] || fail "buffer-cells: not 8 cells"
grep -q "cell-0: erickson, 20 quads, 22 vertices, 1 odd wall" "$tmp/cells.txt" || fail "cell-0's counts"
grep -q "cell-1: erickson, 22 quads, 24 vertices, 3 odd walls" "$tmp/cells.txt" || fail "cell-1's counts"
grep -q "cell-4: eppstein, 16 quads, 18 vertices" "$tmp/cells.txt" || fail "cell-4's counts"
python3 - "$tmp/cells/cells.json" <<'PY'
import json, sys
types = json.load(open(sys.argv[1]))
assert len(types) == 8, len(types)
for t in types:
    assert len(t["vertex_roles"]) == t["vertices"] and len(t["quad_roles"]) == t["quads"], t["name"]
    assert t["quad_roles"].count("top") == 1 and t["quad_roles"].count("bottom") == 6, t["name"]
PY
for k in 0 4; do
  "$hexcp" info "$tmp/cells/cell-$k.mesh" | grep -q "genus 0" || fail "cell-$k is not a sphere"
done

# construct: the bundled spheres, checked again by hexcp check (the topology
# of each, bipartite and even 2-cycles, in tests/test_construct.cpp)
for b in cube spindle pyramid block_2x1x1 block_2x2x2; do
  "$hexcp" construct "$data/$b.mesh" -o "$tmp/$b.mesh" --geometry place --ball-max-hexes 0 --json > "$tmp/$b.json" 2>/dev/null ||
    fail "construct $b exited $?"
  [ "$(json_get "$tmp/$b.json" valid)" = True ] || fail "construct $b: not valid"
  topology=; [ $b = cube ] && topology=--topology  # Regina takes a minute on the pyramid's 1136
  "$hexcp" check "$data/$b.mesh" "$tmp/$b.mesh" $topology > "$tmp/$b.check" || fail "check $b: $(cat "$tmp/$b.check")"
  n=$(json_get "$tmp/$b.json" quads); h=$(json_get "$tmp/$b.json" hexes); t=$(json_get "$tmp/$b.json" tet_hexes)
  [ "$t" = $((8 * n)) ] || fail "$b: $t hexahedra in the cone, not 8n = $((8 * n))"
  grep -q "valid: $h hexahedra" "$tmp/$b.check" || fail "$b: check counts other than $h hexahedra"
done
# the boundary's vertices come first, in its order, with its coordinates
python3 - "$data/pyramid.mesh" "$tmp/pyramid.mesh" <<'PY'
import sys, medit_surface
b, m = medit_surface.read(sys.argv[1])[0], medit_surface.read(sys.argv[2])[0]
assert m[:len(b)] == b, "the boundary's vertices moved"
PY
# the ball test and untangling on the cube (444 hexahedra)
"$hexcp" construct "$data/cube.mesh" -o "$tmp/cube.vtk" --untangle-time 3 > "$tmp/cube.txt" || fail "construct cube .vtk"
grep -q "ball (Regina)\|this build has no Regina" "$tmp/cube.txt" || fail "no ball test: $(cat "$tmp/cube.txt")"
grep -q "^written: $tmp/cube.vtk" "$tmp/cube.txt" || fail "cube.vtk not written"

# refusals: exit 2, the cause named, nothing written
set +e
"$hexcp" construct "$data/torus_ring.mesh" -o "$tmp/torus.mesh" 2> "$tmp/err"; s=$?
set -e
[ $s = 2 ] || fail "torus: exit $s"
grep -q "not a sphere but of genus 1" "$tmp/err" || fail "torus: $(cat "$tmp/err")"
[ ! -e "$tmp/torus.mesh" ] || fail "torus: a file was written"
# an odd sphere: block_2x1x1 (10 quads) grown by P1 at a vertex of degree 4:
# (c a p x), (c x r b) -> (v a p x), (v x r b) and the new quad (c a v b)
python3 - "$data/block_2x1x1.mesh" "$tmp/odd.mesh" <<'PY'
import sys, medit_surface
pts, quads = medit_surface.read(sys.argv[1])
n = len(pts)
deg = [sum(v in q for q in quads) for v in range(n)]
c = next(v for v in range(n) if deg[v] == 4)
q1 = next(j for j, q in enumerate(quads) if c in q)
k = quads[q1].index(c); a, x = quads[q1][(k + 1) % 4], quads[q1][(k + 3) % 4]
q2 = next(j for j, q in enumerate(quads) if c in q and q[(q.index(c) + 1) % 4] == x)
b = quads[q2][(quads[q2].index(c) + 3) % 4]
v = n
pts.append([(pts[c][d] + pts[x][d]) / 2 for d in range(3)])
for j in (q1, q2):
    quads[j] = [v if w == c else w for w in quads[j]]
quads.append([c, a, v, b])
medit_surface.write(sys.argv[2], pts, quads)
PY
set +e
"$hexcp" construct "$tmp/odd.mesh" -o "$tmp/odd-out.mesh" 2> "$tmp/err"; s=$?
set -e
[ $s = 2 ] || fail "odd: exit $s"
grep -q "no mesh exists: an odd number of quads" "$tmp/err" || fail "odd: $(cat "$tmp/err")"
[ ! -e "$tmp/odd-out.mesh" ] || fail "odd: a file was written"
# two quads with one diagonal: the cube with two opposite faces (a b c d)
# each cut into (a b c x), (a x c d) around a new vertex x of degree 2
python3 - "$data/cube.mesh" "$tmp/diag.mesh" <<'PY'
import sys, medit_surface
pts, quads = medit_surface.read(sys.argv[1])
n = len(pts)
used = set()
for j in range(len(quads)):
    a, b, c, d = quads[j]
    if used & {a, b, c, d} or len(used) == 8:
        continue
    used |= {a, b, c, d}
    x = len(pts)
    pts.append([sum(pts[v][k] for v in (a, c)) / 2 for k in range(3)])
    quads[j] = [a, b, c, x]
    quads.append([a, x, c, d])
medit_surface.write(sys.argv[2], pts, quads)
PY
for cmd in construct mesh; do
  out="$tmp/diag-out"; [ $cmd = construct ] && out="$tmp/diag-out.mesh"
  set +e
  "$hexcp" $cmd "$tmp/diag.mesh" -o "$out" 2> "$tmp/err"; s=$?
  set -e
  [ $s = 2 ] || fail "$cmd on a repeated diagonal: exit $s"
  grep -q "no mesh exists: the diagonal (.*) of quad .* is the diagonal of another quad" "$tmp/err" || fail "$cmd: $(cat "$tmp/err")"
  [ ! -e "$out" ] || [ -z "$(ls -A "$out")" ] || fail "$cmd: something was written"
done
set +e
"$hexcp" construct "$data/cube.mesh" -o "$tmp/x.mesh" --templates "$tmp/cells" 2> "$tmp/err"; s=$?
set -e
[ $s = 2 ] || fail "cells as templates: exit $s"
grep -q "cell-0.mesh: not a valid mesh of its boundary" "$tmp/err" || fail "bad template: $(cat "$tmp/err")"
mkdir "$tmp/tpl"
cp "$data/grids/cube.mesh" "$tmp/tpl/"
set +e
"$hexcp" construct "$data/cube.mesh" -o "$tmp/x.mesh" --templates "$tmp/tpl" 2> "$tmp/err"; s=$?
set -e
[ $s = 2 ] || fail "cube as template: exit $s"
grep -q "tpl/cube.mesh: its boundary (6 quads) is no buffer cell's surface" "$tmp/err" || fail "template: $(cat "$tmp/err")"
[ ! -e "$tmp/x.mesh" ] || fail "a file was written on refusal"

# --no-pillow: with today's templates the cells meet badly across walls
# (refused: exit 1, nothing written); a mesh it writes must pass check
set +e
"$hexcp" construct "$data/cube.mesh" -o "$tmp/np.mesh" --no-pillow --geometry place > /dev/null 2> "$tmp/err"; s=$?
set -e
if [ $s = 1 ]; then
  grep -q "without the layer on the cells' quads the cells meet badly" "$tmp/err" || fail "--no-pillow: $(cat "$tmp/err")"
  [ ! -e "$tmp/np.mesh" ] || fail "--no-pillow: a file was written"
else
  [ $s = 0 ] || fail "--no-pillow: exit $s"
  "$hexcp" check "$data/cube.mesh" "$tmp/np.mesh" > /dev/null || fail "--no-pillow wrote an invalid mesh"
fi
set +e
"$hexcp" construct "$data/cube.mesh" -o "$tmp/x.obj" 2> "$tmp/err"; s=$?
set -e
[ $s = 2 ] || fail "-o .obj: exit $s"
grep -q "construct writes .mesh or .vtk" "$tmp/err" || fail "-o .obj: $(cat "$tmp/err")"

# mesh: no mesh by the search (no table, a second) -> the construction
"$hexcp" mesh "$data/pyramid.mesh" --max-flips 1 --construct-after 1 -o "$tmp/fb" --json > "$tmp/fb.json" 2>/dev/null ||
  fail "mesh fallback exited $?"
[ "$(json_get "$tmp/fb.json" constructed)" = True ] || fail "mesh did not construct"
[ "$(json_get "$tmp/fb.json" found)" = True ] || fail "mesh: found false"
"$hexcp" check "$data/pyramid.mesh" "$tmp/fb/mesh.mesh" > /dev/null || fail "the fallback's mesh fails check"
set +e
"$hexcp" mesh "$data/pyramid.mesh" --max-flips 1 --construct-after 1 --no-construct -q > /dev/null 2>&1; s=$?
set -e
[ $s = 1 ] || fail "--no-construct: exit $s"
# a construction not within --max-hexes is not a mesh the user asked for
set +e
"$hexcp" mesh "$data/pyramid.mesh" --max-flips 1 --construct-after 1 -H 100 -o "$tmp/fbh" --json > "$tmp/fbh.json" 2> "$tmp/err"; s=$?
set -e
[ $s = 1 ] || fail "fallback beyond -H: exit $s"
grep -q "not fewer than --max-hexes 100: not written" "$tmp/err" || fail "fallback beyond -H: $(cat "$tmp/err")"
[ "$(json_get "$tmp/fbh.json" found)" = False ] || fail "fallback beyond -H: found"
[ ! -e "$tmp/fbh/mesh.mesh" ] || fail "fallback beyond -H: written"
echo "construct.sh: ok"

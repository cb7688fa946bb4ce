# hexcp convert: .mesh -> .vtk and .mesh -> .mesh round trips, .obj and
# .off in, errors.
#   bash convert.sh HEXCP SOURCE_DIR
set -euo pipefail
hexcp="$1"
data="$2/examples/data"
fail() { echo "FAIL (convert.sh): $*" >&2; exit 1; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

figures() { # FILE -> what `hexcp info` says about it, less the first line (the file name)
  "$hexcp" info "$1" | tail -n +2 | grep . || echo "hexcp info failed on $1"
}

# a boundary: .mesh -> .mesh keeps every figure, and a second trip is byte-identical
"$hexcp" convert "$data/pyramid.mesh" "$tmp/a.mesh" || fail "convert pyramid .mesh -> .mesh exited $?"
[[ -s "$tmp/a.mesh" ]] || fail "convert pyramid .mesh -> .mesh wrote nothing"
"$hexcp" convert "$tmp/a.mesh" "$tmp/b.mesh" || fail "convert .mesh -> .mesh (second trip) exited $?"
cmp -s "$tmp/a.mesh" "$tmp/b.mesh" || fail "a second .mesh -> .mesh trip changed the file"
[[ "$(figures "$tmp/a.mesh")" == "$(figures "$data/pyramid.mesh")" ]] || fail "pyramid .mesh round trip changed its figures"

# a boundary to .vtk: 16 quads (VTK_QUAD = 9)
"$hexcp" convert "$data/pyramid.mesh" "$tmp/p.vtk" || fail "convert pyramid .mesh -> .vtk exited $?"
grep -q '^DATASET UNSTRUCTURED_GRID' "$tmp/p.vtk" || fail "p.vtk is no unstructured grid"
grep -q '^POINTS 18 ' "$tmp/p.vtk" || fail "p.vtk lacks 'POINTS 18'"
[[ "$(sed -n '/^CELL_TYPES/,$p' "$tmp/p.vtk" | grep -c '^9$')" -eq 16 ]] || fail "p.vtk has not 16 quads"

# a hex mesh: .mesh -> .mesh stays a valid mesh; .mesh -> .vtk has 8 hexahedra (VTK_HEXAHEDRON = 12)
"$hexcp" convert "$data/grids/block_2x2x2.mesh" "$tmp/g.mesh" || fail "convert grid .mesh -> .mesh exited $?"
"$hexcp" check "$data/block_2x2x2.mesh" "$tmp/g.mesh" >/dev/null || fail "converted grid no longer passes check"
"$hexcp" convert "$data/grids/block_2x2x2.mesh" "$tmp/g.vtk" || fail "convert grid .mesh -> .vtk exited $?"
grep -q '^POINTS 27 ' "$tmp/g.vtk" || fail "g.vtk lacks 'POINTS 27'"
[[ "$(sed -n '/^CELL_TYPES/,$p' "$tmp/g.vtk" | grep -c '^12$')" -eq 8 ]] || fail "g.vtk has not 8 hexahedra"

# .obj and .off in (written by hexcp, and hand-written), read back with the same figures
for ext in obj off; do
  "$hexcp" convert "$data/spindle.mesh" "$tmp/s.$ext" || fail "convert spindle .mesh -> .$ext exited $?"
  [[ "$(figures "$tmp/s.$ext")" == "$(figures "$data/spindle.mesh")" ]] || fail "spindle through .$ext changed its figures"
  "$hexcp" convert "$tmp/s.$ext" "$tmp/s-from-$ext.mesh" || fail "convert .$ext -> .mesh exited $?"
  [[ "$(figures "$tmp/s-from-$ext.mesh")" == "$(figures "$data/spindle.mesh")" ]] || fail ".$ext -> .mesh changed the figures"
done
cat >"$tmp/cube.obj" <<'EOF'
# the unit cube, outward
v 0 0 0
v 1 0 0
v 0 1 0
v 1 1 0
v 0 0 1
v 1 0 1
v 0 1 1
v 1 1 1
f 1 3 4 2
f 5 6 8 7
f 1 2 6 5
f 2 4 8 6
f 4 3 7 8
f 3 1 5 7
EOF
cat >"$tmp/cube.off" <<'EOF'
OFF
8 6 0
0 0 0
1 0 0
0 1 0
1 1 0
0 0 1
1 0 1
0 1 1
1 1 1
4 0 2 3 1
4 4 5 7 6
4 0 1 5 4
4 1 3 7 5
4 3 2 6 7
4 2 0 4 6
EOF
for f in cube.obj cube.off; do
  [[ "$(figures "$tmp/$f")" == "$(figures "$data/cube.mesh")" ]] || fail "$f: $(figures "$tmp/$f")"
  "$hexcp" convert "$tmp/$f" "$tmp/$f.mesh" || fail "convert $f -> .mesh exited $?"
  "$hexcp" check "$tmp/$f.mesh" "$data/grids/cube.mesh" >/dev/null || fail "the cube grid does not fit $f"
done

# errors: unknown extension, .vtk in, hexahedra to a surface format: exit 2;
# an output folder that does not exist: exit 1
expect() { # RC ARGS...
  local want="$1" rc=0
  shift
  "$hexcp" convert "$@" >/dev/null 2>&1 || rc=$?
  [[ $rc -eq $want ]] || fail "convert $* exited $rc, expected $want"
}
expect 2 "$data/cube.mesh" "$tmp/x.stl"
expect 2 "$tmp/p.vtk" "$tmp/x.mesh"
expect 2 "$data/grids/cube.mesh" "$tmp/x.obj"
expect 2 "$tmp/no-such-file.mesh" "$tmp/x.mesh"
expect 2 "$data/cube.mesh"
expect 1 "$data/cube.mesh" "$tmp/no-such-dir/x.mesh"

echo "convert.sh: ok"

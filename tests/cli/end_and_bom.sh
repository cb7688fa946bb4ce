# Small input gaps: a MEDIT file that ends without End
# (such as a file cut short at a section boundary) is refused with exit 2 and
# a message naming it, while the whole file is read; a UTF-8 byte-order mark
# at the start of a .mesh, .obj or .off file is skipped.
#   bash end_and_bom.sh HEXCP SOURCE_DIR
source "$(dirname "${BASH_SOURCE[0]}")/lib/common.sh" "$@"

"$hexcp" info "$data/pyramid.mesh" --json >"$tmp/ref" || fail "info of the pyramid exited $?"
quads="$(json_get "$tmp/ref" quads)"

# cut after the Quadrilaterals section (End removed): refused
grep -v '^End$' "$data/pyramid.mesh" >"$tmp/cut.mesh"
rc=0
"$hexcp" info "$tmp/cut.mesh" >/dev/null 2>"$tmp/err" || rc=$?
[[ $rc -eq 2 ]] || fail "a file without End: exit $rc, expected 2"
grep -q "cut.mesh:[0-9]*: the file ends without End" "$tmp/err" || fail "a file without End: $(cat "$tmp/err")"
# a cube solution cut before its Hexahedra section: check refuses it (2)
awk '/^Hexahedra/ {exit} {print}' "$data/grids/block_2x1x1.mesh" >"$tmp/sol.mesh"
rc=0
"$hexcp" check "$data/block_2x1x1.mesh" "$tmp/sol.mesh" >/dev/null 2>"$tmp/err" || rc=$?
[[ $rc -eq 2 ]] || fail "a solution cut at a section boundary: exit $rc, expected 2 (as if whole)"
grep -q "sol.mesh:[0-9]*: the file ends without End" "$tmp/err" || fail "the cut solution: $(cat "$tmp/err")"

# a byte-order mark, in each format
printf '\xef\xbb\xbf' | cat - "$data/pyramid.mesh" >"$tmp/bom.mesh"
"$hexcp" convert "$data/pyramid.mesh" "$tmp/plain.obj" || fail "convert to .obj exited $?"
"$hexcp" convert "$data/pyramid.mesh" "$tmp/plain.off" || fail "convert to .off exited $?"
printf '\xef\xbb\xbf' | cat - "$tmp/plain.obj" >"$tmp/bom.obj"
printf '\xef\xbb\xbf' | cat - "$tmp/plain.off" >"$tmp/bom.off"
for f in bom.mesh bom.obj bom.off; do
  "$hexcp" info "$tmp/$f" --json >"$tmp/out" 2>"$tmp/err" || fail "info of $f (with a BOM) exited $?: $(cat "$tmp/err")"
  [[ "$(json_get "$tmp/out" quads)" == "$quads" ]] || fail "$f: $(json_get "$tmp/out" quads) quads, expected $quads"
done
printf '\xef\xbb\xbf' | cat - "$data/grids/block_2x1x1.mesh" >"$tmp/bomsol.mesh"
"$hexcp" check "$data/block_2x1x1.mesh" "$tmp/bomsol.mesh" >/dev/null || fail "check of a solution with a BOM exited $?"
echo "end_and_bom.sh: ok"

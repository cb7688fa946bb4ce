# hexcp shell / table / mesh (the Chapter 5 engine): results, files that
# pass `hexcp check`, bad input refused with exit 2, Ctrl-C stops cleanly.
#   bash shelling.sh HEXCP SOURCE_DIR
set -euo pipefail
hexcp="$1"
data="$2/examples/data"
fail() { echo "FAIL (shelling.sh): $*" >&2; exit 1; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
json() { tail -n 1 <<<"$1" | python3 -c "import json, sys; d = json.loads(sys.stdin.read()); $2" || fail "$3: $1"; }

# shell: the 2x2x1 block's shellable classes within H 10, V 8; every file valid
out="$("$hexcp" shell "$data/block_2x2x1.mesh" -H 10 -V 8 -o "$tmp/shell" --json 2>/dev/null)" || fail "shell exited $?"
json "$out" 'assert d["classes"] == 4 and d["complete"] and d["group_order"] == 16 and d["dominated"] > 0, d' "shell --json"
n=0
for m in "$tmp"/shell/mesh-*.mesh; do
  "$hexcp" check "$data/block_2x2x1.mesh" "$m" --topology | grep -qF "a 3-ball: yes" || fail "check $m"
  n=$((n + 1))
done
((n == 4)) || fail "shell wrote $n meshes, expected 4"

# bad boundaries: not a sphere, an odd number of quads
rc=0; out="$("$hexcp" shell "$data/torus_ring.mesh" -H 4 2>&1)" || rc=$?
[[ $rc -eq 2 ]] && grep -qF "not a sphere" <<<"$out" || fail "shell torus: exit $rc: $out"
cat >"$tmp/odd.mesh" <<'MESH'
MeshVersionFormatted 2
Dimension 3
Vertices
9
0 0 0 0
1 0 0 0
0 1 0 0
1 1 0 0
0 0 1 0
1 0 1 0
0 1 1 0
1 1 1 0
0.5 0.5 0 0
Quadrilaterals
7
1 3 4 9 0
1 9 4 2 0
5 6 8 7 0
1 2 6 5 0
2 4 8 6 0
4 3 7 8 0
3 1 5 7 0
End
MESH
rc=0; out="$("$hexcp" mesh "$tmp/odd.mesh" 2>&1)" || rc=$?
[[ $rc -eq 2 ]] && grep -qF "odd number of quads" <<<"$out" || fail "mesh odd: exit $rc: $out"
# a malformed --weights: refused with the option named
for w in "1,2" "1,2,x" "-1,1,1" "1,2,3,4" "1;2;3" "1,2,3/" "1,2,3//1,2,3" "/1,2,3" \
  "1,1,1/1,1,1/1,1,1/1,1,1/1,1,1/1,1,1/1,1,1/1,1,1/1,1,1"; do
  rc=0; out="$("$hexcp" mesh "$data/spindle.mesh" --weights "$w" 2>&1)" || rc=$?
  [[ $rc -eq 2 ]] && grep -qF -- "--weights" <<<"$out" || fail "mesh --weights $w: exit $rc: $out"
done
for w in "1,2" "nothing" "1,2,3/"; do
  rc=0; out="$("$hexcp" mesh "$data/spindle.mesh" --fallback "$w" 2>&1)" || rc=$?
  [[ $rc -eq 2 ]] && grep -qF -- "--fallback" <<<"$out" || fail "mesh --fallback $w: exit $rc: $out"
done
rc=0; out="$("$hexcp" mesh "$data/spindle.mesh" --fallback-after -1 2>&1)" || rc=$?
[[ $rc -eq 2 ]] && grep -qF -- "fallback-after" <<<"$out" || fail "mesh --fallback-after -1: exit $rc: $out"

# table: Table 5.1 up to 6 hexahedra, written and read back
out="$("$hexcp" table build --max-hexes 6 -o "$tmp/t6.bin" --json 2>/dev/null)" || fail "table build exited $?"
json "$out" 'assert d["up_to_level"] == [1, 2, 5, 17, 74, 489] and d["complete"], d' "table build --json"
out="$("$hexcp" table info "$tmp/t6.bin" --json)" || fail "table info exited $?"
json "$out" 'assert d["boundaries"] == 489 and d["levels"] == 6 and d["bytes_per_boundary"] > 0, d' "table info --json"

# damaged tables: a flipped byte, a cut file, a foreign file: exit 2, a message, never read
python3 -c "
import sys
b = bytearray(open(sys.argv[1], 'rb').read())
b[len(b) // 2] ^= 0x40
open(sys.argv[2], 'wb').write(b)
open(sys.argv[3], 'wb').write(b[: len(b) - 5])
" "$tmp/t6.bin" "$tmp/flipped.bin" "$tmp/cut.bin"
for bad in flipped:checksum cut:"cut short"; do
  file="${bad%%:*}"; why="${bad#*:}"
  for cmd in "table info $tmp/$file.bin" "mesh $data/spindle.mesh --table $tmp/$file.bin"; do
    rc=0; out="$("$hexcp" $cmd 2>&1)" || rc=$?
    [[ $rc -eq 2 ]] && grep -qF "$why" <<<"$out" || fail "$cmd: exit $rc: $out"
  done
done
rc=0; out="$("$hexcp" table info "$data/cube.mesh" 2>&1)" || rc=$?
[[ $rc -eq 2 ]] && grep -qF "not a hexcp table" <<<"$out" || fail "table info of a .mesh: exit $rc: $out"

# mesh: the spindle with the small table; the mesh written passes check and is a ball
out="$("$hexcp" mesh "$data/spindle.mesh" --table "$tmp/t6.bin" -o "$tmp/mesh" --json 2>/dev/null)" || fail "mesh exited $?"
json "$out" 'assert d["found"] and d["hexes"] == d["search_hexes"] + d["buffer_hexes"] + d["table_hexes"], d' "mesh --json"
default_hexes="$(tail -n 1 <<<"$out" | python3 -c 'import json, sys; print(json.loads(sys.stdin.read())["hexes"])')"
json "$out" 'assert d["fallback_started_after"] is None, d' "mesh: found before the fallback"
# the fallback scores at once (after 0 regions: the search starts again with both queues): a valid mesh
out="$("$hexcp" mesh "$data/spindle.mesh" --table "$tmp/t6.bin" --fallback-after 0 -o "$tmp/mesh-f" --json 2>/dev/null)" ||
  fail "mesh --fallback-after 0 exited $?"
json "$out" 'assert d["found"] and d["fallback_started_after"] == 0, d' "mesh --fallback-after 0"
"$hexcp" check "$data/spindle.mesh" "$tmp/mesh-f/mesh.mesh" --topology | grep -qF "a 3-ball: yes" || fail "check the fallback's mesh"
out="$("$hexcp" mesh "$data/spindle.mesh" --table "$tmp/t6.bin" --fallback none --fallback-after 0 --json 2>/dev/null)" ||
  fail "mesh --fallback none exited $?"
json "$out" "assert d['fallback_started_after'] is None and d['hexes'] == $default_hexes, d" "mesh --fallback none"
# other weights of the score (self-crossings first): still a valid mesh
out="$("$hexcp" mesh "$data/spindle.mesh" --table "$tmp/t6.bin" --weights 100,1,0 -o "$tmp/mesh-w" --json 2>/dev/null)" ||
  fail "mesh --weights exited $?"
json "$out" 'assert d["found"], d' "mesh --weights 100,1,0"
# (the weights are used: with this table the two scores reach meshes of different sizes)
json "$out" "assert d['hexes'] != $default_hexes, d" "mesh --weights 100,1,0 against the default"
"$hexcp" check "$data/spindle.mesh" "$tmp/mesh-w/mesh.mesh" --topology | grep -qF "a 3-ball: yes" || fail "check the weighted mesh"
# two scores, one queue each sharing the time: still a valid mesh
out="$("$hexcp" mesh "$data/spindle.mesh" --table "$tmp/t6.bin" --weights 0,1,0/100,1,0 -o "$tmp/mesh-2" --json 2>/dev/null)" ||
  fail "mesh --weights 0,1,0/100,1,0 exited $?"
json "$out" 'assert d["found"], d' "mesh --weights 0,1,0/100,1,0"
"$hexcp" check "$data/spindle.mesh" "$tmp/mesh-2/mesh.mesh" --topology | grep -qF "a 3-ball: yes" || fail "check the two-score mesh"
"$hexcp" check "$data/spindle.mesh" "$tmp/mesh/mesh.mesh" --topology | grep -qF "a 3-ball: yes" || fail "check the spindle's mesh"
# with cavities remeshed afterwards (thesis 4.2): never larger, still a valid ball
out="$("$hexcp" mesh "$data/spindle.mesh" --table "$tmp/t6.bin" --simplify 1 --cavity-time 0.5 -o "$tmp/mesh-s" \
  --json 2>/dev/null)" || fail "mesh --simplify exited $?"
json "$out" 'assert d["found"] and d["simplified_hexes"] <= d["hexes"] and d["cavities"] > 0, d' "mesh --simplify"
"$hexcp" check "$data/spindle.mesh" "$tmp/mesh-s/mesh.mesh" --topology | grep -qF "a 3-ball: yes" || fail "check the simplified mesh"
for bad in "--simplify -1" "--cavity-size 1" "--cavity-size 31" "--cavity-time 0"; do
  rc=0; out="$("$hexcp" mesh "$data/spindle.mesh" $bad 2>&1)" || rc=$?
  [[ $rc -eq 2 ]] && grep -qF -- "${bad%% *}" <<<"$out" || fail "mesh $bad: exit $rc: $out"
done
# the same directory again: refused (exit 2) unless --overwrite
rc=0; out="$("$hexcp" mesh "$data/spindle.mesh" --table "$tmp/t6.bin" -o "$tmp/mesh" 2>&1)" || rc=$?
[[ $rc -eq 2 ]] && grep -qF -- "--overwrite" <<<"$out" || fail "mesh into a used directory: exit $rc: $out"
"$hexcp" mesh "$data/spindle.mesh" --table "$tmp/t6.bin" -o "$tmp/mesh" --overwrite --quiet >/dev/null 2>&1 ||
  fail "mesh --overwrite exited $?"

# Ctrl-C: the search without a table only closes cubes and goes on; SIGINT stops it cleanly
# (the signal is sent once the search has said its first progress line, so that a slow start, as in
# the sanitizer build on a loaded machine, is not interrupted before its handler is set)
"$hexcp" mesh "$data/pyramid.mesh" --json >"$tmp/int.out" 2>"$tmp/int.err" &
pid=$!
for _ in $(seq 600); do [[ -s "$tmp/int.err" ]] && break; sleep 0.1; done
kill -INT "$pid"
rc=0; wait "$pid" || rc=$?
out="$(cat "$tmp/int.out")"
[[ $rc -eq 130 ]] || fail "mesh after SIGINT exited $rc, expected 130"
json "$out" 'assert d["interrupted"] is True, d' "mesh after SIGINT"
echo "shelling.sh: ok"

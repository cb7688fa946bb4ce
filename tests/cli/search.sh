# hexcp search: counts on tiny boxes, written solutions pass check, an odd
# quad count is answered at once, bad input exits 2, --json's last line
# parses, and SIGINT stops a long search with exit 130 and "complete":false.
#   bash search.sh HEXCP SOURCE_DIR
source "$(dirname "${BASH_SOURCE[0]}")/lib/common.sh" "$@"

# last_json FILE KEY=PYTHON_VALUE...: the last line of FILE is a JSON object
# with these values
last_json() {
  local file="$1"
  shift
  tail -n 1 "$file" | python3 -c '
import json, sys
line = sys.stdin.read()
try:
    d = json.loads(line)
except ValueError as e:
    sys.exit("last line is not JSON (%s): %r" % (e, line))
for kv in sys.argv[1:]:
    k, v = kv.split("=", 1)
    if d.get(k) != eval(v):
        sys.exit("%s is %r, expected %s, in %s" % (k, d.get(k), v, line.strip()))
' "$@"
}

# the cube with 1 hexahedron and no interior vertex: exactly 1 mesh; written
# as DIR/solution-000001.mesh (and .vtk), which passes check
"$hexcp" search "$data/cube.mesh" --max-hexes 1 --max-interior-vertices 0 --json \
  -o "$tmp/cube" --vtk >"$tmp/out" 2>"$tmp/err" || fail "search cube H=1 V=0 exited $?: $(cat "$tmp/err")"
last_json "$tmp/out" solutions=1 complete=True interrupted=False max_hexes=1 \
  max_interior_vertices=0 min_hexes_found=1 || fail "search cube H=1 V=0 --json"
[[ -f "$tmp/cube/solution-000001.mesh" ]] || fail "search -o wrote no solution-000001.mesh"
[[ -f "$tmp/cube/solution-000001.vtk" ]] || fail "search -o --vtk wrote no solution-000001.vtk"
[[ ! -e "$tmp/cube/solution-000002.mesh" ]] || fail "search -o wrote a second solution"
"$hexcp" check "$data/cube.mesh" "$tmp/cube/solution-000001.mesh" >/dev/null ||
  fail "the written cube solution does not pass check"

# the 2x1x1 block with 2 hexahedra, 0 interior vertices: 1 mesh, also with 2 threads
for t in 1 2; do
  "$hexcp" search "$data/block_2x1x1.mesh" -H 2 -V 0 -t "$t" --json -q >"$tmp/out" 2>/dev/null ||
    fail "search block_2x1x1 -t $t exited $?"
  last_json "$tmp/out" solutions=1 complete=True || fail "search block_2x1x1 -H 2 -V 0 -t $t"
done

# --limit stops early: "complete" is then false
"$hexcp" search "$data/cube.mesh" -H 3 -V 8 -n 1 --json -q >"$tmp/out" 2>/dev/null || fail "search -n 1 exited $?"
last_json "$tmp/out" solutions=1 complete=False || fail "search -n 1"

# a closed sphere with 11 quads (the 2x1x1 block with vertex 2 split in two
# and the new quad 1 2 3 13 between them): no mesh, known without searching
cat >"$tmp/odd.mesh" <<'EOF'
MeshVersionFormatted 2
Dimension 3
Vertices
13
0 0 0 0
1 0.3 0 0
2 0 0 0
0 1 0 0
1 1 0 0
2 1 0 0
0 0 1 0
1 0 1 0
2 0 1 0
0 1 1 0
1 1 1 0
2 1 1 0
1 0 0.3 0
Quadrilaterals
11
1 4 5 2 0
7 8 11 10 0
1 13 8 7 0
5 4 10 11 0
4 1 7 10 0
2 5 6 3 0
8 9 12 11 0
13 3 9 8 0
3 6 12 9 0
6 5 11 12 0
1 2 3 13 0
End
EOF
"$hexcp" info "$tmp/odd.mesh" --json >"$tmp/out" || fail "info of the odd sphere exited $?"
last_json "$tmp/out" quads=11 'genus=[0]' 'quad_parity=["odd"]' mesh_exists=False ||
  fail "info of the odd sphere"
rc=0
timeout 20 "$hexcp" search "$tmp/odd.mesh" -H 1000 -V 1000 --json >"$tmp/out" 2>"$tmp/err" || rc=$?
[[ $rc -eq 0 ]] || fail "search of the odd sphere exited $rc: $(cat "$tmp/err")"
last_json "$tmp/out" solutions=0 complete=True nodes=0 || fail "search of the odd sphere"
grep -qi "odd number of quads" "$tmp/err" || fail "search of the odd sphere does not say why: $(cat "$tmp/err")"

# bad input: exit 2
expect2() { # WHAT ARGS...
  local what="$1" rc=0
  shift
  "$hexcp" search "$@" >"$tmp/out" 2>"$tmp/err" || rc=$?
  [[ $rc -eq 2 ]] || fail "search with $what exited $rc, expected 2: $(cat "$tmp/err")"
  [[ -s "$tmp/err" ]] || fail "search with $what exited 2 without a message"
}
expect2 "a negative hexahedron limit" "$data/cube.mesh" -H -1 -V 0
expect2 "a negative interior-vertex limit" "$data/cube.mesh" -H 1 -V -1
expect2 "no interior-vertex limit" "$data/cube.mesh" -H 1
expect2 "a limit that is no number" "$data/cube.mesh" -H x -V 0
expect2 "an unknown option" "$data/cube.mesh" -H 1 -V 0 --no-such-option
expect2 "an unknown front heuristic" "$data/cube.mesh" -H 1 -V 0 --front no-such-heuristic
expect2 "a missing boundary" "$tmp/no-such-file.mesh" -H 1 -V 0
grep -v '^3 1 5 7 0$' "$data/cube.mesh" | sed 's/^6$/5/' >"$tmp/open.mesh" # the cube less a face
expect2 "an open surface" "$tmp/open.mesh" -H 2 -V 0
grep -qF "open.mesh:" "$tmp/err" || fail "search of an open surface: no 'open.mesh:' in: $(cat "$tmp/err")"

# SIGINT: a long search (the pyramid with up to 12 interior vertices) stops,
# exit 130, and the last stdout line is the JSON with "complete":false.
# Wait for the first progress line, so that the handler is surely installed.
"$hexcp" search "$data/pyramid.mesh" -H 200 -V 12 --json --progress 0.2 --time-limit 120 \
  >"$tmp/out" 2>"$tmp/err" &
bg=$!
for _ in $(seq 1 300); do
  grep -q . "$tmp/err" && break
  sleep 0.1
done
grep -q . "$tmp/err" || fail "the long search printed no progress in 30 s"
sleep 0.5
kill -INT "$bg"
rc=0
wait "$bg" || rc=$?
bg=""
[[ $rc -eq 130 ]] || fail "the interrupted search exited $rc, expected 130: $(tail -n 3 "$tmp/err")"
last_json "$tmp/out" complete=False interrupted=True solutions=0 || fail "the interrupted search's JSON"

echo "search.sh: ok"

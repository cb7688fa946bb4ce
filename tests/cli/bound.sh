#!/usr/bin/env bash
# hexcp bound: small cases with known answers.
set -euo pipefail
hexcp="$1"
root="$2"
data="$root/examples/data"
fail() { echo "FAIL (bound.sh): $*" >&2; exit 1; }
field() { python3 -c "import json,sys; print(json.loads(sys.stdin.read().strip().splitlines()[-1])['$1'])"; }

# the cube's minimum is 1 hexahedron
out="$("$hexcp" bound "$data/cube.mesh" --by hexes --to 4 --json -q 2>/dev/null)"
[[ "$(field minimum <<<"$out")" == 1 ]] || fail "cube minimum: $out"

# a 2x1x1 block needs 2 hexahedra: level 1 is proven empty
out="$("$hexcp" bound "$data/block_2x1x1.mesh" --by hexes --to 4 --json -q 2>/dev/null)"
[[ "$(field minimum <<<"$out")" == 2 ]] || fail "block_2x1x1 minimum: $out"
[[ "$(field proven_none_up_to <<<"$out")" == 1 ]] || fail "block_2x1x1 proven: $out"

# the pyramid has no mesh with at most 4 interior vertices
out="$("$hexcp" bound "$data/pyramid.mesh" --by interior-vertices --to 4 --json -q 2>/dev/null)"
[[ "$(field proven_none_up_to <<<"$out")" == 4 ]] || fail "pyramid proven: $out"
[[ "$(field minimum <<<"$out")" == None ]] || fail "pyramid minimum: $out"
lines="$(grep -c '"level"' <<<"$out")"
[[ "$lines" == 5 ]] || fail "pyramid: expected 5 level objects, got $lines"

# an odd boundary: no mesh at any level, at once
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
python3 - "$data/cube.mesh" "$tmp/odd.mesh" <<'PY'
import sys
src, dst = sys.argv[1], sys.argv[2]
tok = [l.split('#')[0] for l in open(src)]
words = " ".join(tok).split()
i = [w.lower() for w in words].index("vertices")
nv = int(words[i + 1]); pts = [words[i + 2 + 4 * k: i + 6 + 4 * k] for k in range(nv)]
j = [w.lower() for w in words].index("quadrilaterals")
nq = int(words[j + 1]); qs = [list(map(int, words[j + 2 + 5 * k: j + 6 + 5 * k])) for k in range(nq)]
a, b, c, d = qs[0]
pts.append(["0.5", "0.5", "0.5", "0"]); x = nv + 1
qs[0] = [a, b, c, x]; qs.append([a, x, c, d])
with open(dst, "w") as f:
    f.write("MeshVersionFormatted 2\nDimension 3\nVertices\n%d\n" % len(pts))
    for p in pts: f.write(" ".join(p[:3]) + " 0\n")
    f.write("Quadrilaterals\n%d\n" % len(qs))
    for q in qs: f.write(" ".join(map(str, q)) + " 0\n")
    f.write("End\n")
PY
out="$(timeout 20 "$hexcp" bound "$tmp/odd.mesh" --by hexes --to 30 --json -q 2>/dev/null)"
[[ "$(field proven_none_up_to <<<"$out")" == 30 ]] || fail "odd boundary: $out"

# non-ball meshes under --symmetry boundary (the default): the solid torus ring's meshes with at
# most 10 hexahedra and no interior vertex are not balls. The search reports one mesh per class;
# bound counts the classes and their meshes (the orbit sizes' sum), which search -H 10 -V 0 gives
# as "classes" and "solutions" (2 classes of 4 and 1: 5 meshes)
"$hexcp" bound "$data/torus_ring.mesh" --by hexes --from 10 --to 10 -V 0 --json -q >"$tmp/bound" 2>"$tmp/human"
"$hexcp" search "$data/torus_ring.mesh" -H 10 -V 0 --symmetry boundary --json -q >"$tmp/search" 2>/dev/null
level="$(head -n 1 "$tmp/bound")"
classes="$(field classes <"$tmp/search")" meshes="$(field solutions <"$tmp/search")"
[[ "$classes" -lt "$meshes" ]] || fail "torus ring: expected classes of several meshes: $(cat "$tmp/search")"
[[ "$(field non_ball_classes <<<"$level")" == "$classes" ]] || fail "torus ring non-ball classes: $level"
[[ "$(field non_ball_meshes <<<"$level")" == "$meshes" ]] || fail "torus ring non-ball meshes: $level"
grep -q "$meshes non-ball meshes ($classes classes)" "$tmp/human" || fail "torus ring: $(cat "$tmp/human")"
echo "bound.sh: ok"

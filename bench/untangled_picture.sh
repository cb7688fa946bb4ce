#!/usr/bin/env bash
# docs/img/untangled.png, from scratch: three meshes found by `hexcp search`,
# untangled by `hexcp untangle`, drawn by bench/render_mesh.py (python3-vtk9,
# under xvfb-run without a display).
#   1. the cube, up to 8 interior vertices: the 7-hexahedron mesh (a cube in
#      the cube), untangled from interior points scattered at random;
#   2. the 2x1x1 block, up to 8 interior vertices: the 4th mesh (8 hexahedra);
#   3. the 3x1x1 block rounded (bench/rounded.py), up to 4
#      interior vertices: the 2nd mesh (7 hexahedra), whose minimum is bounded
#      by a corner of boundary vertices only.
#
#   bash bench/untangled_picture.sh HEXCP [OUT.png]
set -euo pipefail
hexcp="$(realpath "$1")"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
data="$here/../examples/data"
out="$(realpath -m "${2:-$here/../docs/img/untangled.png}")"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"

"$hexcp" search "$data/cube.mesh" -H 200 -V 8 -o cube -q >/dev/null
python3 "$here/scatter_interior.py" cube/solution-000002.mesh scattered.mesh 8
"$hexcp" untangle "$data/cube.mesh" scattered.mesh -o p1.mesh --start file

"$hexcp" search "$data/block_2x1x1.mesh" -H 200 -V 8 -o b211 -q >/dev/null
"$hexcp" untangle "$data/block_2x1x1.mesh" b211/solution-000004.mesh -o p2.mesh

python3 "$here/rounded.py" "$data/block_3x1x1.mesh" rounded.mesh
"$hexcp" search rounded.mesh -H 200 -V 4 -o b311 -q >/dev/null
"$hexcp" untangle rounded.mesh b311/solution-000002.mesh -o p3.mesh

python3 "$here/render_mesh.py" "p1.mesh:cube, 7 hexahedra (from random points)" \
  "p2.mesh:2x1x1 block, 8 hexahedra" "p3.mesh:3x1x1 block, rounded: 7 hexahedra" -o "$out"

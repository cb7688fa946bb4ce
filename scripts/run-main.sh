#!/usr/bin/env bash
# Builds hexcp (Release, in build/) and runs the main job.
#
#   scripts/run-main.sh
#
# Installs the missing Debian packages first when run as root (see
# scripts/deps.sh); otherwise prints the apt-get line to run and stops.
# HEXCP_BUILD_DIR overrides the build folder.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(realpath -m "${HEXCP_BUILD_DIR:-$root/build}")"
data=examples/data # relative to $root, where the job runs

# ---------------------------------------------------------------- the job
# The one place that lists what the main job runs; each line goes through
# `run`, which echoes the command and stops the script if it fails.
main_job() {
  echo "== the bundled boundaries"
  for f in "$data"/*.mesh; do
    run "$hexcp" info "$f"
  done

  echo "== exhaustive search: small meshes that exist"
  run "$hexcp" search "$data/cube.mesh" --max-hexes 1 --max-interior-vertices 0
  run "$hexcp" search "$data/block_2x1x1.mesh" --max-hexes 2 --max-interior-vertices 0

  echo "== the example lower bounds (examples/pyramid_lower_bound.cpp, spindle_lower_bound.cpp)"
  run "$build/pyramid_lower_bound"
  run "$build/spindle_lower_bound"

  echo "== and meshes of both, by quad flips and the table of small shellable boundaries (thesis Chapter 5)"
  local out="$build/main-job"
  mkdir -p "$out"
  run "$hexcp" table build --max-hexes 7 -o "$out/table7.bin"
  for b in spindle pyramid; do
    run "$hexcp" mesh "$data/$b.mesh" --table "$out/table7.bin" -o "$out/$b" --overwrite
    run "$hexcp" check "$data/$b.mesh" "$out/$b/mesh.mesh" --topology
  done
}
# ------------------------------------------------------------------------

run() {
  echo "\$ $(basename "$1") ${*:2}"
  "$@"
  echo
}

source "$root/scripts/deps.sh"
hexcp_ensure_deps

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$(nproc)"
hexcp="$build/hexcp"

start=$SECONDS
cd "$root"
main_job
echo "main job done in $((SECONDS - start)) s"

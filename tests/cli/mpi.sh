# hexcp search --mpi: mpirun -np 3 --oversubscribe on this machine (a master
# and two workers) finds the meshes one process finds, with the same node
# count; with --work-dir a distributed run stopped by its time limit resumes,
# distributed or not, to the same result. Skipped, saying so, where hexcp was
# built without MPI (then --mpi must say it is off) or mpirun is missing.
#   bash mpi.sh HEXCP SOURCE_DIR
set -euo pipefail
hexcp="$1"
data="$2/examples/data"
fail() { echo "FAIL (mpi.sh): $*" >&2; exit 1; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

json_get() { tail -n 1 "$1" | python3 -c 'import json,sys; print(json.loads(sys.stdin.read())[sys.argv[1]])' "$2"; }

if ! "$hexcp" --version | grep -q "MPI search (search --mpi): on"; then
  status=0
  "$hexcp" search "$data/cube.mesh" -H 1 -V 0 --mpi >/dev/null 2>"$tmp/err" || status=$?
  [[ "$status" -eq 2 ]] || fail "--mpi in a build without MPI: exit $status, expected 2"
  grep -q "built without MPI" "$tmp/err" || fail "--mpi in a build without MPI: $(cat "$tmp/err")"
  echo "mpi.sh: SKIPPED: this hexcp was built without MPI (--mpi says so, as it should)"
  exit 0
fi
if ! command -v mpirun >/dev/null; then
  echo "mpi.sh: SKIPPED: mpirun is not installed (Debian: apt-get install openmpi-bin)"
  exit 0
fi
# Open MPI refuses root unless told; CI runs as root.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpirun_n() {
  local n="$1"
  shift
  timeout 240 mpirun -np "$n" --oversubscribe "$@"
}

for level in "block_3x1x1.mesh 12 6" "pyramid.mesh 200 6" "block_2x1x1.mesh 8 12"; do
  read -r name h v <<<"$level"
  "$hexcp" search "$data/$name" -H "$h" -V "$v" -q --json >"$tmp/one.out" 2>/dev/null ||
    fail "$name: one process exited $?"
  mpirun_n 3 "$hexcp" search "$data/$name" -H "$h" -V "$v" --mpi -q --json >"$tmp/mpi.out" 2>"$tmp/mpi.err" ||
    fail "$name: mpirun -np 3 exited $?: $(cat "$tmp/mpi.err")"
  # one JSON line only: the workers print nothing
  [[ "$(grep -c '^{' "$tmp/mpi.out")" -eq 1 ]] || fail "$name: more than one rank printed: $(cat "$tmp/mpi.out")"
  for key in solutions nodes complete; do
    [[ "$(json_get "$tmp/mpi.out" "$key")" == "$(json_get "$tmp/one.out" "$key")" ]] ||
      fail "$name -H $h -V $v: $key is $(json_get "$tmp/mpi.out" "$key") over MPI, $(json_get "$tmp/one.out" "$key") in one process"
  done
  [[ "$(json_get "$tmp/mpi.out" mpi_ranks)" == 3 ]] || fail "$name: mpi_ranks is not 3"
done

# a distributed run with a journal, stopped by its time limit, resumed over
# MPI and then (nothing left) in one process: the same count and nodes
box="$data/block_3x1x1.mesh"
"$hexcp" search "$box" -H 15 -V 11 -q --json >"$tmp/one.out" 2>/dev/null || fail "plain search exited $?"
status=0
mpirun_n 3 "$hexcp" search "$box" -H 15 -V 11 --split 30 --mpi --work-dir "$tmp/wd" --time-limit 1 -q --json \
  >"$tmp/part.out" 2>"$tmp/part.err" || status=$?
[[ "$status" -eq 0 ]] || fail "the time-limited MPI run exited $status: $(cat "$tmp/part.err")"
[[ "$(json_get "$tmp/part.out" complete)" == False ]] || fail "the time-limited MPI run finished: the level is too short"
mpirun_n 3 "$hexcp" search --resume "$tmp/wd" --mpi -q --json >"$tmp/res.out" 2>"$tmp/res.err" ||
  fail "the MPI resume exited $?: $(cat "$tmp/res.err")"
for key in solutions nodes; do
  [[ "$(json_get "$tmp/res.out" "$key")" == "$(json_get "$tmp/one.out" "$key")" ]] ||
    fail "MPI resume: $key is $(json_get "$tmp/res.out" "$key"), plain DFS $(json_get "$tmp/one.out" "$key")"
done
[[ "$(json_get "$tmp/res.out" subproblems_resumed)" -gt 0 ]] || fail "the MPI resume redid everything"
"$hexcp" search --resume "$tmp/wd" -q --json >"$tmp/again.out" 2>/dev/null || fail "the local resume exited $?"
[[ "$(json_get "$tmp/again.out" solutions)" == "$(json_get "$tmp/one.out" solutions)" ]] || fail "local resume: wrong count"

# a damaged plan ends the whole distributed job with the message, not a hang
sed -i '3s/expansion \([0-9]\)/expansion 9\1/' "$tmp/wd/plan"
status=0
mpirun_n 3 "$hexcp" search --resume "$tmp/wd" --mpi -q --json >/dev/null 2>"$tmp/dmg.err" || status=$?
[[ "$status" -ne 0 ]] || fail "a damaged plan: mpirun exited 0"
grep -q "the plan is damaged" "$tmp/dmg.err" || fail "a damaged plan: no message: $(cat "$tmp/dmg.err")"
echo "mpi.sh: all checks passed"

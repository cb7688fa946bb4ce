# Thread counts are range-checked: -t above the stated
# maximum (64 per core) gives exit 2 and a message stating it, for search and
# bound, instead of an abort; and a search never starts more threads or
# worker processes than it has subproblems.
#   bash thread_limit.sh HEXCP SOURCE_DIR
source "$(dirname "${BASH_SOURCE[0]}")/lib/common.sh" "$@"

cores="$(nproc)"
max=$((64 * cores))

too_many() {
  local rc=0
  timeout 60 "$hexcp" "$@" >"$tmp/out" 2>"$tmp/err" || rc=$?
  [[ $rc -eq 2 ]] || fail "$*: exit $rc, expected 2: $(head -c 300 "$tmp/err")"
  grep -q "must be from 0 to $max" "$tmp/err" || fail "$*: the message does not state the maximum $max: $(cat "$tmp/err")"
}
too_many search "$data/cube.mesh" -H 1 -V 0 -t 40000
too_many search "$data/cube.mesh" -H 1 -V 0 -t $((max + 1))
too_many search "$data/cube.mesh" -H 1 -V 0 -t 40000 --parallel threads
too_many search "$data/cube.mesh" -H 1 -V 0 -t 40000 --parallel gecode
too_many bound "$data/cube.mesh" --by hexes --to 1 -t 40000

# the maximum itself is accepted; a tree of a few nodes gets a few workers
for mode in processes threads; do
  "$hexcp" search "$data/cube.mesh" -H 3 -V 1 -t "$max" --parallel "$mode" --json -q >"$tmp/out" 2>"$tmp/err" ||
    fail "-t $max --parallel $mode exited $?: $(cat "$tmp/err")"
  threads="$(json_get "$tmp/out" threads)"
  subproblems="$(json_get "$tmp/out" subproblems)"
  [[ "$threads" -le "$subproblems" || "$threads" -eq 1 ]] ||
    fail "-t $max --parallel $mode on a tiny tree: $threads workers for $subproblems subproblems"
  [[ "$(json_get "$tmp/out" solutions)" == 1 ]] || fail "-t $max --parallel $mode: wrong count"
done
"$hexcp" search "$data/cube.mesh" -H 3 -V 1 -t "$max" -n 1 --json -q >"$tmp/out" 2>/dev/null || fail "-t $max -n 1 exited $?"
threads="$(json_get "$tmp/out" threads)"
[[ "$threads" -le "$(json_get "$tmp/out" subproblems)" || "$threads" -eq 1 ]] ||
  fail "-t $max -n 1: more threads than subproblems"
echo "thread_limit.sh: ok"

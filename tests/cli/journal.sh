# hexcp search --work-dir / --resume: a run killed with SIGKILL part-way and
# resumed ends with the same meshes and node count as one uninterrupted
# search; SIGINT stops cleanly and says how to resume; a damaged journal
# record is reported and its subproblem redone; misuse exits 2.
#   bash journal.sh HEXCP SOURCE_DIR
source "$(dirname "${BASH_SOURCE[0]}")/lib/common.sh" "$@"

# same_meshes DIR1 DIR2: both hold solution-000001.mesh ... solution-N.mesh,
# with the same hexahedra (as vertex lists) in some order
same_meshes() {
  python3 - "$1" "$2" <<'PY'
import collections, os, sys
def meshes(d):
    names = sorted(n for n in os.listdir(d) if n.endswith(".mesh"))
    want = ["solution-%06d.mesh" % (i + 1) for i in range(len(names))]
    if names != want:
        sys.exit("%s: the files are not solution-000001.mesh ... in sequence" % d)
    out = collections.Counter()
    for n in names:
        tok = open(os.path.join(d, n)).read().split()
        i = tok.index("Hexahedra")
        k = int(tok[i + 1])
        hexes = tuple(sorted(tuple(tok[i + 2 + 9 * j: i + 10 + 9 * j]) for j in range(k)))
        out[hexes] += 1
    return out
a, b = meshes(sys.argv[1]), meshes(sys.argv[2])
if a != b:
    sys.exit("the meshes differ: %d and %d, %d in common" % (sum(a.values()), sum(b.values()), sum((a & b).values())))
PY
}

box="$data/block_3x1x1.mesh"
level=(-H 15 -V 11)

# the reference: plain DFS
"$hexcp" search "$box" "${level[@]}" -q --json -o "$tmp/ref" >"$tmp/ref.out" 2>/dev/null ||
  fail "the plain search exited $?"
ref_n="$(json_get "$tmp/ref.out" solutions)"
ref_nodes="$(json_get "$tmp/ref.out" nodes)"
[[ "$ref_n" -gt 100 ]] || fail "the reference level has only $ref_n meshes"

# kill -9 after a few subproblems are recorded, then resume
"$hexcp" search "$box" "${level[@]}" -t 2 --split 40 --work-dir "$tmp/wd" -o "$tmp/out" -q --json \
  >"$tmp/killed.out" 2>"$tmp/killed.err" &
bg=$!
for _ in $(seq 600); do
  [[ -f "$tmp/wd/journal" && "$(wc -l <"$tmp/wd/journal")" -ge 5 ]] && break
  kill -0 "$bg" 2>/dev/null || break
  sleep 0.05
done
kill -KILL "$bg" 2>/dev/null || true
status=0
wait "$bg" || status=$?
bg=""
[[ "$status" -eq 137 ]] || fail "the search was not killed (exit $status): the level is too short for this test"
# the worker processes die with it
sleep 0.5
if pgrep -f -- "--work-dir $tmp/wd " >/dev/null; then fail "worker processes outlived hexcp after kill -9"; fi
recorded="$(wc -l <"$tmp/wd/journal")"
total="$(grep -c '^sub ' "$tmp/wd/plan")"
[[ "$recorded" -lt "$total" ]] || fail "every subproblem was recorded before the kill"

"$hexcp" search --resume "$tmp/wd" -t 2 -q --json >"$tmp/resumed.out" 2>"$tmp/resumed.err" ||
  fail "resume exited $?: $(cat "$tmp/resumed.err")"
[[ "$(json_get "$tmp/resumed.out" complete)" == True ]] || fail "the resumed search is not complete"
[[ "$(json_get "$tmp/resumed.out" solutions)" == "$ref_n" ]] ||
  fail "resumed: $(json_get "$tmp/resumed.out" solutions) meshes, plain DFS $ref_n"
[[ "$(json_get "$tmp/resumed.out" nodes)" == "$ref_nodes" ]] ||
  fail "resumed: $(json_get "$tmp/resumed.out" nodes) nodes, plain DFS $ref_nodes"
resumed="$(json_get "$tmp/resumed.out" subproblems_resumed)"
[[ "$resumed" -ge 5 && "$resumed" -lt "$total" ]] || fail "resumed $resumed of $total subproblems"
same_meshes "$tmp/ref" "$tmp/out" || fail "the resumed search wrote other meshes than plain DFS"

# SIGINT to hexcp alone (not its workers): a clean stop with exit 130, then
# resume finishes
"$hexcp" search "$box" "${level[@]}" -t 2 --split 40 --work-dir "$tmp/wd2" --json \
  >"$tmp/int.out" 2>"$tmp/int.err" &
bg=$!
for _ in $(seq 600); do
  [[ -f "$tmp/wd2/journal" && "$(wc -l <"$tmp/wd2/journal")" -ge 3 ]] && break
  sleep 0.05
done
kill -INT "$bg"
status=0
wait "$bg" || status=$?
bg=""
[[ "$status" -eq 130 ]] || fail "SIGINT: exit $status, expected 130"
[[ "$(json_get "$tmp/int.out" complete)" == False ]] || fail "SIGINT: complete is not false"
grep -q -- "--resume $tmp/wd2" "$tmp/int.err" || fail "SIGINT: no hint how to resume"
"$hexcp" search --resume "$tmp/wd2" -q --json >"$tmp/int2.out" 2>/dev/null || fail "resume after SIGINT exited $?"
[[ "$(json_get "$tmp/int2.out" solutions)" == "$ref_n" ]] || fail "resume after SIGINT: wrong count"

# a damaged last record (a write cut short) is dropped and redone
printf 'done 3 17 4 2' >>"$tmp/wd2/journal"
"$hexcp" search --resume "$tmp/wd2" -q --json >"$tmp/dmg.out" 2>"$tmp/dmg.err" || fail "resume of a damaged journal exited $?"
grep -q "record dropped (it is cut short)" "$tmp/dmg.err" || fail "the damaged record was not reported: $(cat "$tmp/dmg.err")"
[[ "$(json_get "$tmp/dmg.out" solutions)" == "$ref_n" ]] || fail "resume of a damaged journal: wrong count"

# a damaged plan is refused with a message naming it
cp -r "$tmp/wd2" "$tmp/wd4"
sed -i '3s/expansion \([0-9]\)/expansion 9\1/' "$tmp/wd4/plan"
status=0
"$hexcp" search --resume "$tmp/wd4" -q >/dev/null 2>"$tmp/plan.err" || status=$?
[[ "$status" -eq 1 ]] || fail "a damaged plan: exit $status, expected 1"
grep -q "wd4/plan: the plan is damaged (checksum mismatch)" "$tmp/plan.err" || fail "a damaged plan: $(cat "$tmp/plan.err")"

# misuse
expect_usage() {
  local what="$1"
  shift
  local status=0
  "$@" >/dev/null 2>"$tmp/err" || status=$?
  [[ "$status" -eq 2 ]] || fail "$what: exit $status, expected 2"
  [[ -s "$tmp/err" ]] || fail "$what: no message"
}
expect_usage "a second job in the same directory" "$hexcp" search "$box" -H 2 -V 0 --work-dir "$tmp/wd"
expect_usage "--resume with an option of the job" "$hexcp" search --resume "$tmp/wd" -H 3
expect_usage "--resume of a directory without a job" "$hexcp" search --resume "$tmp/nothing"
expect_usage "--limit with --work-dir" "$hexcp" search "$box" -H 2 -V 0 -n 1 --work-dir "$tmp/wd3"
echo "journal.sh: all checks passed"

# Every journal record is bound to its plan: a work
# directory whose plan is lost but whose journal is kept, resumed with
# another -t, is refused (exit 2, a message naming the journal) instead of
# merging old records into a new plan; a journal copied from another job is
# refused likewise; and the plan is a function of the job alone: made again
# with other threads, it has the same subproblems.
#   bash journal_plan.sh HEXCP SOURCE_DIR
source "$(dirname "${BASH_SOURCE[0]}")/lib/common.sh" "$@"

box="$data/block_3x1x1.mesh"
"$hexcp" search "$box" -H 12 -V 6 -q --json >"$tmp/ref.out" 2>/dev/null || fail "the plain search exited $?"
ref="$(json_get "$tmp/ref.out" solutions)"

# a finished job, made with 2 threads
"$hexcp" search "$box" -H 12 -V 6 -t 2 --split 16 --work-dir "$tmp/wd" -q --json >"$tmp/a.out" 2>/dev/null ||
  fail "the job exited $?"
[[ "$(json_get "$tmp/a.out" solutions)" == "$ref" ]] || fail "the job found $(json_get "$tmp/a.out" solutions), plain DFS $ref"
subproblems="$(json_get "$tmp/a.out" subproblems)"
[[ -s "$tmp/wd/journal" ]] || fail "the job left no journal"
cp -r "$tmp/wd" "$tmp/wd-copy"

# the plan lost, the journal kept, resumed with other threads: refused
rm "$tmp/wd/plan"
for t in 1 3; do
  rc=0
  "$hexcp" search --resume "$tmp/wd" -t "$t" -q --json >"$tmp/out" 2>"$tmp/err" || rc=$?
  [[ $rc -eq 2 ]] || fail "a journal without its plan (-t $t): exit $rc, expected 2: $(cat "$tmp/err"; tail -n 1 "$tmp/out")"
  grep -q "wd/journal: a journal without its plan" "$tmp/err" ||
    fail "a journal without its plan: the message does not say so: $(cat "$tmp/err")"
done

# the journal of another job (another level, so another plan): refused
"$hexcp" search "$box" -H 12 -V 5 -t 2 --split 16 --work-dir "$tmp/other" -q >/dev/null 2>&1 ||
  fail "the other job exited $?"
cp "$tmp/wd-copy/journal" "$tmp/other/journal"
rc=0
"$hexcp" search --resume "$tmp/other" -q >"$tmp/out" 2>"$tmp/err" || rc=$?
[[ $rc -eq 2 ]] || fail "another plan's journal: exit $rc, expected 2"
grep -q "other/journal:1: a record of another plan" "$tmp/err" ||
  fail "another plan's journal: the message does not say so: $(cat "$tmp/err")"

# the plan and the journal both lost: the plan made again with 1 thread has
# the subproblems of the first run's (the job keeps their number)
rm "$tmp/wd/journal"
"$hexcp" search --resume "$tmp/wd" -t 1 -q --json >"$tmp/b.out" 2>"$tmp/err" || fail "resume without plan and journal exited $?: $(cat "$tmp/err")"
[[ "$(json_get "$tmp/b.out" subproblems)" == "$subproblems" ]] ||
  fail "the plan made again with -t 1 has $(json_get "$tmp/b.out" subproblems) subproblems, the first $subproblems"
[[ "$(json_get "$tmp/b.out" solutions)" == "$ref" ]] || fail "the job searched again found $(json_get "$tmp/b.out" solutions), plain DFS $ref"
diff <(grep '^sub ' "$tmp/wd/plan") <(grep '^sub ' "$tmp/wd-copy/plan") >/dev/null ||
  fail "the plan made again has other subproblems"
echo "journal_plan.sh: ok"

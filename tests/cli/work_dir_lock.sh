# A work directory belongs to one run at a time: while a
# search writes DIR, a second `--resume DIR` and a new job in DIR are
# refused with exit 2 and a message naming the holder's pid, and the holder
# goes on undisturbed; once the holder is gone (SIGINT, or kill -9: the lock
# is the kernel's), a resume is let in.
#   bash work_dir_lock.sh HEXCP SOURCE_DIR
source "$(dirname "${BASH_SOURCE[0]}")/lib/common.sh" "$@"

# start_holder DIR: a long search (the pyramid, V <= 12, minutes) that
# writes DIR; returns once it has recorded a subproblem
start_holder() {
  "$hexcp" search "$data/pyramid.mesh" -H 200 -V 12 -t 2 --split 8 --work-dir "$1" -q \
    >"$tmp/holder.out" 2>"$tmp/holder.err" &
  bg=$!
  for _ in $(seq 600); do
    [[ -s "$1/journal" ]] && return 0
    kill -0 "$bg" 2>/dev/null || fail "the holder ended early: $(cat "$tmp/holder.err")"
    sleep 0.05
  done
  fail "the holder recorded nothing in 30 s"
}

# refused WHAT ARGS...: exit 2, and the message names the directory and the holder
refused() {
  local what="$1" rc=0
  shift
  timeout 30 "$hexcp" "$@" >"$tmp/out" 2>"$tmp/err" || rc=$?
  [[ $rc -eq 2 ]] || fail "$what while another run holds the directory: exit $rc, expected 2: $(tail -n 3 "$tmp/err")"
  grep -q "in use by another hexcp run (pid $bg)" "$tmp/err" ||
    fail "$what: the message does not name the holder (pid $bg): $(cat "$tmp/err")"
}

start_holder "$tmp/wd"
refused "a concurrent --resume" search --resume "$tmp/wd" -t 2 -q
refused "a second concurrent --resume" search --resume "$tmp/wd" -q --json
refused "a new job in the held directory" search "$data/cube.mesh" -H 1 -V 0 --work-dir "$tmp/wd" -q
kill -0 "$bg" 2>/dev/null || fail "the holder did not survive the refused runs"
grep -q "recorded twice" "$tmp/holder.err" && fail "the holder saw duplicate records"

# SIGINT: the holder stops cleanly (exit 130) and releases the directory
kill -INT "$bg"
rc=0
wait "$bg" || rc=$?
bg=""
[[ $rc -eq 130 ]] || fail "the holder exited $rc after SIGINT, expected 130"
rc=0
"$hexcp" search --resume "$tmp/wd" -t 2 -q --time-limit 0.5 --json >"$tmp/out" 2>"$tmp/err" || rc=$?
[[ $rc -eq 0 ]] || fail "a resume after the holder ended: exit $rc: $(cat "$tmp/err")"
if grep -q "in use" "$tmp/err"; then fail "the lock outlived its holder: $(cat "$tmp/err")"; fi
if grep -q "recorded twice" "$tmp/err"; then fail "the journal has duplicate records: $(cat "$tmp/err")"; fi

# kill -9: the kernel drops the lock with the process
start_holder "$tmp/wd2"
refused "a concurrent --resume (second holder)" search --resume "$tmp/wd2" -q
kill -KILL "$bg"
wait "$bg" 2>/dev/null || true
bg=""
sleep 0.3  # the worker processes die with it
rc=0
"$hexcp" search --resume "$tmp/wd2" -q --time-limit 0.5 >"$tmp/out" 2>"$tmp/err" || rc=$?
[[ $rc -eq 0 ]] || fail "a resume after kill -9 of the holder: exit $rc: $(cat "$tmp/err")"
echo "work_dir_lock.sh: ok"

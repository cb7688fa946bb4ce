# The test harness's own checks fail when the program fails: tests/expect_output.py (the
# wrapper of the ctest entries that look for a line of output) requires the exit status as well
# as the line, and bench/suite.py (bench.suite_smoke) counts a run that crashes or exits non-zero
# as an error, not as a run that did not finish.
#   bash expect_output.sh HEXCP SOURCE_DIR
source "$(dirname "${BASH_SOURCE[0]}")/lib/common.sh" "$@"
src="$(realpath "$2")"
ulimit -c 0  # the crashes below leave no core files

# wrapper STATUS ARGS...: tests/expect_output.py ARGS exits STATUS (0: passes, 1: fails)
wrapper() {
  local want="$1" rc=0
  shift
  python3 "$src/tests/expect_output.py" "$@" >"$tmp/out" 2>"$tmp/err" || rc=$?
  [[ $rc -eq $want ]] || fail "expect_output.py $*: exit $rc, expected $want: $(cat "$tmp/err")"
}
wrapper 0 'proven here' sh -c 'echo "proven here: no mesh"'
wrapper 1 'proven here' sh -c 'echo "proven here: no mesh"; exit 1'
wrapper 1 'proven here' sh -c 'echo "proven here: no mesh"; kill -SEGV $$'
grep -q "killed by SIGSEGV" "$tmp/err" || fail "the wrapper does not say the command crashed: $(cat "$tmp/err")"
wrapper 1 'proven here' sh -c 'echo "something else"'
wrapper 0 'proven here' sh -c 'echo "proven here" >&2'
wrapper 0 --status 2 'refused' sh -c 'echo refused; exit 2'
wrapper 1 --status 2 'refused' sh -c 'echo refused'
wrapper 1 'x' /nonexistent/program

# fake_hexcp NAME BODY: a hexcp whose `search` runs BODY (the real one for the rest)
fake_hexcp() {
  printf '#!/usr/bin/env bash\nif [[ "$1" == search ]]; then %s; fi\nexec "%s" "$@"\n' "$2" "$hexcp" >"$tmp/$1"
  chmod +x "$tmp/$1"
}
# suite STATUS HEXCP: bench/suite.py --smoke with HEXCP exits STATUS
suite() {
  local want="$1" rc=0
  python3 "$src/bench/suite.py" "$2" --smoke --cap 5 >"$tmp/out" 2>&1 || rc=$?
  [[ $rc -eq $want ]] || fail "suite.py with $(basename "$2"): exit $rc, expected $want: $(tail -n 5 "$tmp/out")"
}
json='{"solutions":1,"complete":true,"nodes":1,"failures":0,"time_s":0}'
# prints its statistics, then crashes: an error (it used to be counted, all runs agreeing)
fake_hexcp crashing "echo '$json'; kill -KILL \$\$"
suite 1 "$tmp/crashing"
grep -q "FAILED: .*killed by SIGKILL" "$tmp/out" || fail "suite.py does not report the crash: $(tail -n 5 "$tmp/out")"
# prints its statistics, then exits 1: an error
fake_hexcp failing "echo '$json'; exit 1"
suite 1 "$tmp/failing"
grep -q "FAILED: .*exit status 1" "$tmp/out" || fail "suite.py does not report the exit status: $(tail -n 5 "$tmp/out")"
# stopped by its own time limit (exit 0, not complete): not finished, not an error
fake_hexcp capped "echo '{\"solutions\":0,\"complete\":false,\"nodes\":9,\"failures\":0,\"time_s\":5}'; exit 0"
suite 0 "$tmp/capped"
grep -q "STOPPED" "$tmp/out" || fail "suite.py does not show the capped runs as stopped: $(tail -n 5 "$tmp/out")"
echo "expect_output.sh: ok"

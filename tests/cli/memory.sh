# hexcp search's memory does not grow with the nodes it visits: the rules
# posted at every node share one entry of Gecode's propagator information
# (prop::RulePostAnchor), so the peak of the pyramid at V <= 9 stays within
# 6000 KiB of its peak at V <= 7 (measured: docs/benchmarks/exhaustive-search.md).
#   bash memory.sh HEXCP SOURCE_DIR
set -euo pipefail
hexcp="$1"
pyramid="$2/examples/data/pyramid.mesh"
fail() { echo "FAIL (memory.sh): $*" >&2; exit 1; }
if [[ -n "${ASAN_OPTIONS:-}" ]]; then
  echo "memory.sh: skipped under the sanitizers (their allocator keeps freed memory)"
  exit 0
fi
peak_kib() {  # the peak resident set of one search, in KiB
  python3 - "$hexcp" "$pyramid" "$1" <<'PY'
import resource, subprocess, sys
subprocess.run([sys.argv[1], "search", sys.argv[2], "-H", "200", "-V", sys.argv[3], "-q", "--progress", "0"],
               check=True, stdout=subprocess.DEVNULL)
print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)
PY
}
small="$(peak_kib 7)" || fail "search V <= 7 exited $?"
large="$(peak_kib 9)" || fail "search V <= 9 exited $?"
((large - small < 6000)) || fail "peak memory grew from $small KiB (V <= 7) to $large KiB (V <= 9)"
echo "memory.sh: $small KiB at V <= 7, $large KiB at V <= 9"

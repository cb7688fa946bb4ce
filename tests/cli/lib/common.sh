# The frame of a command-line test, sourced by tests/cli/*.sh:
#   source "$(dirname "${BASH_SOURCE[0]}")/lib/common.sh" "$@"
# with the test's arguments HEXCP SOURCE_DIR. Sets `hexcp` and `data` (absolute paths) and `tmp`
# (a fresh folder, removed at exit, when the background job in `bg`, if any, is killed too);
# defines fail MESSAGE (prints "FAIL (NAME.sh): MESSAGE" and exits 1) and json_get FILE KEY (a
# value of the JSON object on FILE's last line).
set -euo pipefail
hexcp="$(realpath "$1")"
data="$(realpath "$2")/examples/data"
test_name="$(basename "$0")"
fail() { echo "FAIL ($test_name): $*" >&2; exit 1; }
tmp="$(mktemp -d)"
bg=""
cleanup() {
  if [[ -n "$bg" ]]; then kill -KILL "$bg" 2>/dev/null || true; fi
  rm -rf "$tmp"
}
trap cleanup EXIT
json_get() { tail -n 1 "$1" | python3 -c 'import json,sys; print(json.loads(sys.stdin.read())[sys.argv[1]])' "$2"; }

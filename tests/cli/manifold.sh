# The manifold rule (no pinched vertex or edge) from the command line: of the
# 100 meshes of the 3x1x1 block with H <= 12 and V <= 6, 96 are pinched; the
# default search finds the other 4, --no-manifold all 100; `hexcp check`
# calls the pinched ones invalid (exit 1) and says where they are pinched.
#   bash manifold.sh HEXCP SOURCE_DIR
set -euo pipefail
hexcp="$1"
box="$2/examples/data/block_3x1x1.mesh"
fail() { echo "FAIL (manifold.sh): $*" >&2; exit 1; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

summary() {  # solutions pinched manifold-rule-on
  python3 -c '
import json, sys
d = json.loads(sys.stdin.read().strip().splitlines()[-1])
print(d["solutions"], d["pinched"], "manifold" in d["rules"])'
}

on="$("$hexcp" search "$box" -H 12 -V 6 -q --json -o "$tmp/on" | summary)" || fail "search exited $?"
[[ "$on" == "4 0 True" ]] || fail "default search: solutions, pinched, rule on = $on (expected 4 0 True)"
off="$("$hexcp" search "$box" -H 12 -V 6 -q --json --no-manifold -o "$tmp/off" | summary)" ||
  fail "search --no-manifold exited $?"
[[ "$off" == "100 96 False" ]] || fail "--no-manifold: solutions, pinched, rule on = $off (expected 100 96 False)"

"$hexcp" check "$box" "$tmp"/on/*.mesh >"$tmp/on.txt" || fail "check of the manifold meshes exited $?"
[[ "$(grep -c ': valid:' "$tmp/on.txt")" == 4 ]] || fail "not 4 valid: $(cat "$tmp/on.txt")"

status=0
"$hexcp" check "$box" "$tmp"/off/*.mesh --json >"$tmp/off.json" || status=$?
[[ $status == 1 ]] || fail "check of pinched meshes exited $status, not 1"
python3 - "$tmp/off.json" <<'PY' || fail "check --json on the pinched meshes"
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
assert len(rows) == 100, len(rows)
pinched = [r for r in rows if r["pinched"]]
assert len(pinched) == 96, len(pinched)
for r in pinched:
    assert r["valid"] is False and r["pinched_vertices"] and any("pinched" in f for f in r["failures"]), r
    for a, b in r["pinched_edges"]:
        assert a in r["pinched_vertices"] and b in r["pinched_vertices"], r
assert all(r["valid"] for r in rows if not r["pinched"])
PY
"$hexcp" check "$box" "$tmp"/off/*.mesh >"$tmp/off.txt" || true
grep -q "INVALID: pinched .* at vertices" "$tmp/off.txt" || fail "no text report of a pinch"
echo "manifold.sh: ok"

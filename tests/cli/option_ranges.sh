# Options are range-checked before conversion: negative
# values of unsigned options are errors (not huge numbers), and time options
# must be finite numbers of seconds from 0 (none) to 1e9: each bad value
# gives exit 2 and a message naming the option, at once.
#   bash option_ranges.sh HEXCP SOURCE_DIR
source "$(dirname "${BASH_SOURCE[0]}")/lib/common.sh" "$@"

# refused OPTION VALUE CMD...: exit 2 within 10 s (a wrapped-around count
# would fill the memory for longer), and a message naming --OPTION
refused() {
  local opt="$1" value="$2" rc=0
  shift 2
  timeout 10 "$hexcp" "$@" "--$opt" "$value" >"$tmp/out" 2>"$tmp/err" || rc=$?
  [[ $rc -eq 2 ]] || fail "$* --$opt $value: exit $rc, expected 2: $(head -c 300 "$tmp/err")"
  grep -q -- "--$opt" "$tmp/err" || fail "$* --$opt $value: the message does not name --$opt: $(cat "$tmp/err")"
  [[ "$(wc -l <"$tmp/err")" -le 3 ]] || fail "$* --$opt $value: $(wc -l <"$tmp/err") lines on stderr"
}
search=(search "$data/pyramid.mesh" -H 200 -V 12)
bound=(bound "$data/cube.mesh" --by hexes --to 1)
for cmd in search bound; do
  declare -n args="$cmd"
  refused split -1 "${args[@]}"
  refused split 0 "${args[@]}"
  refused copy-distance -1 "${args[@]}"
  refused adaptive-distance -1 "${args[@]}"
  refused subproblems -1 "${args[@]}"
  refused threads -1 "${args[@]}"
  for v in nan inf -inf -1 1e10; do
    refused time-limit "$v" "${args[@]}"
    refused progress "$v" "${args[@]}"
  done
done
refused limit -1 "${search[@]}"

# the edges of the ranges are accepted: 0 means none
"$hexcp" search "$data/cube.mesh" -H 1 -V 0 --time-limit 0 --progress 0 --copy-distance 0 \
  --adaptive-distance 0 --split 1 -q >/dev/null 2>"$tmp/err" || fail "the smallest values were refused: $(cat "$tmp/err")"
"$hexcp" search "$data/cube.mesh" -H 1 -V 0 --time-limit 1e9 --progress 1e9 -t 2 -q >/dev/null 2>"$tmp/err" ||
  fail "the largest times were refused: $(cat "$tmp/err")"
echo "option_ranges.sh: ok"

# Every numeric option of every command is read by the same checked readers
# (app/options.hpp): an integer must be a whole decimal integer in its range
# (an overflow is an error, not a wrapped-around or undefined number), a real
# number finite and in its range (times: seconds from 0 to 1e9). Each bad
# value gives exit 2 and a message naming the option and the value, at once.
# (info, check, convert and table info have no numeric option.)
#   bash option_ranges.sh HEXCP SOURCE_DIR
source "$(dirname "${BASH_SOURCE[0]}")/lib/common.sh" "$@"

# refused OPTION VALUE CMD...: exit 2 within 10 s (a wrapped-around count
# would fill the memory for longer), and a message naming --OPTION and VALUE
refused() {
  local opt="$1" value="$2" rc=0
  shift 2
  timeout 10 "$hexcp" "$@" "--$opt" "$value" >/dev/null 2>"$tmp/err" || rc=$?
  local err newlines
  IFS= read -r -d '' err <"$tmp/err" || true  # no more processes: a few hundred runs stay fast
  [[ $rc -eq 2 ]] || fail "$* --$opt $value: exit $rc, expected 2: ${err:0:300}"
  [[ "$err" == *"--$opt"* ]] || fail "$* --$opt $value: the message does not name --$opt: $err"
  [[ "$err" == *"$value"* ]] || fail "$* --$opt $value: the message does not give the value: $err"
  newlines="${err//[!$'\n']/}"
  [[ ${#newlines} -le 3 ]] || fail "$* --$opt $value: ${#newlines} lines on stderr"
}

big=99999999999999999999  # more than any 64-bit integer
# Values no integer option takes, and none a time takes.
not_integers=(nan inf "$big" abc 1.5)
not_seconds=(nan inf -inf -1 1e10 abc)

# integer OPTION LO HI CMD...: the values above, LO - 1 and HI + 1 are refused
integer() {
  local opt="$1" lo="$2" hi="$3" v
  shift 3
  local above=$((hi + 1))
  [[ "$hi" != 9223372036854775807 ]] || above=9223372036854775808
  for v in "${not_integers[@]}" $((lo - 1)) "$above"; do refused "$opt" "$v" "$@"; done
}
# seconds OPTION CMD...: a time from 0 (or above 0) to 1e9
seconds() {
  local opt="$1" v
  shift
  for v in "${not_seconds[@]}"; do refused "$opt" "$v" "$@"; done
}

# a mesh of the cube, for quality and untangle
"$hexcp" search "$data/cube.mesh" -H 1 -V 0 -o "$tmp/cube" -q >/dev/null
cube="$tmp/cube/solution-000001.mesh"

search=(search "$data/pyramid.mesh" -H 200 -V 12)
bound=(bound "$data/cube.mesh" --by hexes --to 1)
for cmd in search bound; do
  declare -n args="$cmd"
  integer split 1 10000 "${args[@]}"
  integer subproblems 1 1000000 "${args[@]}"
  integer copy-distance 0 65536 "${args[@]}"
  integer adaptive-distance 0 65536 "${args[@]}"
  integer threads 0 99999 "${args[@]}"  # at most 64 per core: 100000 is too many here
  seconds time-limit "${args[@]}"
  seconds progress "${args[@]}"
  seconds untangle-time-limit "${args[@]}"
  for v in "$big,1" "1,$big" 0,1 1,1 1,2,3 a,b; do
    refused forbid-edge "$v" "${args[@]}"
  done
done
search_HV=(search "$data/pyramid.mesh")
integer max-hexes 0 1000000000 "${search_HV[@]}" -V 1
integer max-interior-vertices 0 1000000000 "${search_HV[@]}" -H 1
integer limit 0 9223372036854775807 "${search[@]}"
bound_by=(bound "$data/cube.mesh" --by hexes)
integer to 0 1000000000 "${bound_by[@]}"
integer from 0 1000000000 "${bound_by[@]}" --to 1
integer max-hexes 0 1000000000 "${bound[@]}"
integer max-interior-vertices 0 1000000000 "${bound[@]}"

mesh=(mesh "$data/cube.mesh")
seconds time-limit "${mesh[@]}"
seconds simplify "${mesh[@]}"
seconds cavity-time "${mesh[@]}"
refused cavity-time 0 "${mesh[@]}"
integer max-hexes 0 1000000000 "${mesh[@]}"
integer max-flips 1 4000 "${mesh[@]}"
integer descent-budget 0 1000000000 "${mesh[@]}"
integer descent-slack 0 64 "${mesh[@]}"
integer fallback-after 0 9223372036854775807 "${mesh[@]}"
integer cavity-size 2 30 "${mesh[@]}"
for opt in weights fallback; do
  for v in "$big,1,0" nan,1,0 0,-1,0 0,1,10001 0,1,0,0 abc; do
    refused "$opt" "$v" "${mesh[@]}"
  done
done

shell=(shell "$data/cube.mesh" -H 2)
integer max-hexes 1 1000000000 shell "$data/cube.mesh"
integer max-interior-vertices -1 1000000000 "${shell[@]}"
integer limit 0 9223372036854775807 "${shell[@]}"
seconds time-limit "${shell[@]}"
integer budget 1 1000000000 "${shell[@]}"

integer max-hexes 1 13 table build -o "$tmp/table.bin"
[[ ! -e "$tmp/table.bin" ]] || fail "table build wrote a table with a bad --max-hexes"

integer worst 0 1000000000 quality "$cube"

untangle=(untangle "$data/cube.mesh" "$cube" -o "$tmp/untangled.mesh")
seconds time-limit "${untangle[@]}"
for v in nan inf -1.5 1.5 1e999 abc; do refused min-quality "$v" "${untangle[@]}"; done
[[ ! -e "$tmp/untangled.mesh" ]] || fail "untangle wrote a mesh with a bad option"

# the edges of the ranges are accepted: 0 means none
"$hexcp" search "$data/cube.mesh" -H 1 -V 0 --time-limit 0 --progress 0 --copy-distance 0 \
  --adaptive-distance 0 --split 1 -q >/dev/null 2>"$tmp/err" || fail "the smallest values were refused: $(cat "$tmp/err")"
"$hexcp" search "$data/cube.mesh" -H 1 -V 0 --time-limit 1e9 --progress 1e9 -t 2 -q >/dev/null 2>"$tmp/err" ||
  fail "the largest times were refused: $(cat "$tmp/err")"
"$hexcp" search "$data/cube.mesh" -H 1 -V 0 --limit 9223372036854775807 --forbid-edge " 1 , 2 " -q \
  >/dev/null 2>"$tmp/err" || fail "the largest --limit or a spaced --forbid-edge was refused: $(cat "$tmp/err")"
"$hexcp" bound "$data/cube.mesh" --by hexes --from 0 --to 1 -V 0 -H 0 -q >/dev/null 2>"$tmp/err" ||
  fail "bound's smallest values were refused: $(cat "$tmp/err")"
"$hexcp" shell "$data/cube.mesh" -H 1 -V -1 --time-limit 1e9 --budget 1 -q >/dev/null 2>"$tmp/err" ||
  fail "shell's edge values were refused: $(cat "$tmp/err")"
"$hexcp" untangle "${untangle[@]:1}" --time-limit 0 --min-quality -1 >/dev/null 2>"$tmp/err" ||
  fail "untangle's edge values were refused: $(cat "$tmp/err")"
"$hexcp" quality "$cube" --worst 0 >/dev/null 2>"$tmp/err" ||
  fail "quality --worst 0 was refused: $(cat "$tmp/err")"
echo "option_ranges.sh: ok"

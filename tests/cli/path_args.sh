# Every path argument is checked: a directory (or a
# missing file, or a file where a directory is wanted) given as a boundary,
# a solution, an .obj or .off surface, a --resume, -o or --work-dir
# directory gives exit 2 and a message naming it, never an abort.
#   bash path_args.sh HEXCP SOURCE_DIR
source "$(dirname "${BASH_SOURCE[0]}")/lib/common.sh" "$@"

cd "$tmp"
mkdir d.mesh d.obj d.off
echo "not a directory" >file.txt

# bad WHAT EXPECTED_STATUS NAME ARGS...: exits with the status, and the message names NAME
bad() {
  local what="$1" want="$2" name="$3" rc=0
  shift 3
  "$hexcp" "$@" >out 2>err || rc=$?
  [[ $rc -eq $want ]] || fail "$what: exit $rc, expected $want: $(cat err)"
  grep -qF "$name" err || fail "$what: the message does not name $name: $(cat err)"
}
bad "info of a directory" 2 "d.mesh: is a directory" info d.mesh
bad "info of an .obj directory" 2 "d.obj: is a directory" info d.obj
bad "info of an .off directory" 2 "d.off: is a directory" info d.off
bad "info of a missing file" 2 "nothing.mesh: cannot open" info nothing.mesh
bad "check with a directory boundary" 2 "d.mesh: is a directory" check d.mesh "$data/cube.mesh"
bad "check with a directory solution" 2 "d.mesh: is a directory" check "$data/cube.mesh" d.mesh
rc=0
"$hexcp" check "$data/cube.mesh" d.mesh --json >out 2>err || rc=$?
[[ $rc -eq 2 ]] || fail "check --json with a directory solution: exit $rc, expected 2: $(cat err)"
grep -qF "d.mesh: is a directory" out || fail "check --json: the failure does not name d.mesh: $(cat out)"
bad "search of a directory" 2 "d.mesh: is a directory" search d.mesh -H 1 -V 0
bad "bound of a directory" 2 "d.off: is a directory" bound d.off --by hexes --to 1
bad "convert from a directory" 2 "d.obj: is a directory" convert d.obj x.mesh
bad "convert to a directory" 1 "d.mesh: cannot write" convert "$data/cube.mesh" d.mesh
bad "search -o a regular file" 2 "file.txt: exists and is not a directory" \
  search "$data/cube.mesh" -H 1 -V 0 -o file.txt
bad "bound -o a regular file" 2 "file.txt: exists and is not a directory" \
  bound "$data/cube.mesh" --by hexes --to 1 -o file.txt
bad "--work-dir a regular file" 2 "file.txt: exists and is not a directory" \
  search "$data/cube.mesh" -H 1 -V 0 --work-dir file.txt
bad "--resume of a regular file" 2 "file.txt/job" search --resume file.txt
bad "--resume of a missing directory" 2 "nowhere/job: no job here" search --resume nowhere
mkdir -p wd/job
bad "--resume of a directory whose job is a directory" 2 "wd/job: is a directory" search --resume wd
echo "path_args.sh: ok"

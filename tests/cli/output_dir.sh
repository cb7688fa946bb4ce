# An output directory that already holds solutions is refused: `-o DIR`
# with solution-* files of an earlier run gives exit 2 and leaves them as
# they were, unless --overwrite, which removes them first (so
# that DIR then holds this run's meshes only); temporary files left by a
# killed run are removed, and said, by the next run and by --resume; those of
# a process still running are left alone. `bound -o` does the same for its
# level-* files.
#   bash output_dir.sh HEXCP SOURCE_DIR
source "$(dirname "${BASH_SOURCE[0]}")/lib/common.sh" "$@"

box="$data/block_3x1x1.mesh"
count() { find "$1" -name "$2" | wc -l; }

"$hexcp" search "$box" -H 7 -V 4 -q -o "$tmp/o" 2>/dev/null || fail "the first run exited $?"
first="$(count "$tmp/o" 'solution-*.mesh')"
[[ "$first" -ge 3 ]] || fail "the first run wrote $first meshes"
sum="$(cat "$tmp/o"/solution-* | cksum)"

# another run into the same directory: refused, nothing touched
for args in "-H 3 -V 0" "-H 7 -V 4 --front first"; do
  rc=0
  # shellcheck disable=SC2086
  "$hexcp" search "$box" $args -q -o "$tmp/o" >/dev/null 2>"$tmp/err" || rc=$?
  [[ $rc -eq 2 ]] || fail "a run into a directory with $first solutions ($args): exit $rc, expected 2"
  grep -q "already holds $first solution-\* files" "$tmp/err" || fail "the refusal does not say why: $(cat "$tmp/err")"
  [[ "$(cat "$tmp/o"/solution-* | cksum)" == "$sum" ]] || fail "the refused run changed the earlier files"
done

# a running process's temporary file: that process is writing there; refused
# even with --overwrite, and the file is left alone
touch "$tmp/o/solution-000013.mesh.tmp.$$.0"
rc=0
"$hexcp" search "$box" -H 3 -V 0 -q -o "$tmp/o" --overwrite >/dev/null 2>"$tmp/err" || rc=$?
[[ $rc -eq 2 ]] || fail "a directory another process writes to: exit $rc, expected 2"
[[ -e "$tmp/o/solution-000013.mesh.tmp.$$.0" ]] || fail "a running process's temporary file was removed"
grep -q "solution-000013.mesh.tmp.$$.0: a temporary file of process $$, which is running: left alone" "$tmp/err" ||
  fail "the running process's temporary file was not reported: $(cat "$tmp/err")"
rm "$tmp/o/solution-000013.mesh.tmp.$$.0"

# --overwrite: the earlier files are removed first; a killed run's temporary
# file is removed and reported
touch "$tmp/o/solution-000012.mesh.tmp.999999999.0"
"$hexcp" search "$box" -H 3 -V 0 -q -o "$tmp/o" --overwrite >/dev/null 2>"$tmp/err" ||
  fail "--overwrite exited $?: $(cat "$tmp/err")"
[[ "$(count "$tmp/o" 'solution-*')" == 1 ]] || fail "--overwrite left $(ls "$tmp/o")"
grep -q "solution-000012.mesh.tmp.999999999.0: removed" "$tmp/err" || fail "the removal was not reported: $(cat "$tmp/err")"

# --resume: its own solutions are not refused; stale temporary files in the
# output and work directories are removed and reported
"$hexcp" search "$box" -H 7 -V 4 -t 2 --split 4 --work-dir "$tmp/wd" -o "$tmp/r" -q >/dev/null 2>&1 ||
  fail "the job exited $?"
touch "$tmp/r/solution-000099.mesh.tmp.999999999.1" "$tmp/wd/journal.tmp.999999999.2"
"$hexcp" search --resume "$tmp/wd" -q >/dev/null 2>"$tmp/err" || fail "--resume exited $?: $(cat "$tmp/err")"
for f in r/solution-000099.mesh.tmp.999999999.1 wd/journal.tmp.999999999.2; do
  [[ ! -e "$tmp/$f" ]] || fail "--resume kept the stale $f"
  grep -q "$f: removed" "$tmp/err" || fail "--resume did not report removing $f: $(cat "$tmp/err")"
done
[[ "$(count "$tmp/r" 'solution-*.mesh')" == "$first" ]] || fail "--resume left $(count "$tmp/r" 'solution-*.mesh') meshes, expected $first"

# bound -o: level-* files likewise
"$hexcp" bound "$box" --by hexes --to 3 -q -o "$tmp/b" >/dev/null 2>&1 || fail "bound exited $?"
[[ -e "$tmp/b/level-3.mesh" ]] || fail "bound wrote no level-3.mesh"
rc=0
"$hexcp" bound "$box" --by hexes --to 3 -q -o "$tmp/b" >/dev/null 2>"$tmp/err" || rc=$?
[[ $rc -eq 2 ]] || fail "bound into a directory with level files: exit $rc, expected 2"
"$hexcp" bound "$box" --by hexes --to 3 -q -o "$tmp/b" --overwrite >/dev/null 2>&1 || fail "bound --overwrite exited $?"
echo "output_dir.sh: ok"

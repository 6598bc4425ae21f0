#!/usr/bin/env bash
# The multipath program never destroys an output: every output path is checked before the
# solve (refused with one line, exit status 2, nothing written), and the outputs are written
# to temporaries and renamed into place together, so a failed write (here: past `ulimit -f`)
# leaves the earlier files as they were and no temporary behind.
# Usage: output_files.sh path/to/multipath
set -u
multipath=$1
source "$(dirname "$0")/output_test_common.sh"

# The outputs of a good run, to compare against after each refusal or failure.
run "${scene[@]}" --out-csv "$out/r.csv" --out-png "$out/r.png" --out-json "$out/r.json" 2>/dev/null || fail "good run: exit status $?"
before=$(snapshot)

# refused NAME FRAGMENT ARGS...: refused_run on the scene.
refused() { refused_run "$1" "$2" "${scene[@]}" "${@:3}"; }

refused same_path "--out-json $out/r.csv: the same file as --out-csv $out/r.csv" \
  --out-csv "$out/r.csv" --out-json "$out/r.csv"
refused same_path_spelled_otherwise "the same file as --out-csv" --out-csv "$out/r.csv" --out-png "$out/../out/r.csv"
ln -s r.csv "$out/alias.csv"
ln "$out/r.json" "$work/hard.json"
before=$(snapshot)
refused same_through_link "the same file as --out-csv" --out-csv "$out/r.csv" --out-json "$out/alias.csv"
refused same_through_hard_link "the same file as --out-csv $work/hard.json" --out-json "$out/r.json" --out-csv "$work/hard.json"
refused input_scene "--out-csv $work/scene.obj: the same file as the input file $work/scene.obj" --out-csv "$work/scene.obj"
refused input_material "the same file as the input file $work/scene.mtl" --out-json "$work/scene.mtl"
refused folder "--out-png $out: names a folder, not a file" --out-png "$out"
refused folder_slash "names a folder, not a file" --out-png "$out/new/"
refused device "--out-csv /dev/null: not a regular file" --out-csv /dev/null
refused missing_folder "--out-csv $work/none/r.csv: cannot create a file in $work/none: No such file or directory" \
  --out-csv "$work/none/r.csv"
refused parent_is_a_file "cannot create a file in $work/scene.obj: Not a directory" --out-png "$work/scene.obj/r.png"
ln -s "$work/none/r.csv" "$out/dangling.csv"
before=$(snapshot)
refused dangling_link "--out-csv $out/dangling.csv: a symbolic link to a missing file" --out-csv "$out/dangling.csv"

# A write that fails late (the PNG of about 100 kB, after the CSV of 9 kB was written): the exit
# status says so, the earlier outputs are all as they were, no temporary is left. `ulimit -f`
# stops root too.
run --scene cornell_box --out-csv "$out/r.csv" --out-png "$out/r.png" --out-json "$out/r.json" 2>/dev/null ||
  fail "cornell box: exit status $?"
before=$(snapshot)
(ulimit -f 40; run --scene cornell_box --out-csv "$out/r.csv" --out-png "$out/r.png" --out-json "$out/r.json" \
  2> "$work/full.err")
status=$?
[ "$status" -eq 1 ] || fail "file too large: exit status $status, expected 1"
grep -qF -- "--out-png $out/r.png: cannot write" "$work/full.err" || { fail "file too large: no message:"; cat "$work/full.err"; }
[ "$(snapshot)" = "$before" ] || fail "file too large: files changed"

# A symbolic link is written through: the link stays, its target gets the output.
mkdir "$work/real"
echo old > "$work/real/r.csv"
ln -s ../real/r.csv "$out/link.csv"
run "${scene[@]}" --out-csv "$out/link.csv" 2>/dev/null || fail "link: exit status $?"
[ -L "$out/link.csv" ] || fail "link: the symbolic link was replaced"
head -1 "$work/real/r.csv" | grep -q '^patch,' || fail "link: the target did not get the CSV"

[ "$failures" -eq 0 ] && echo "no output destroyed"
exit $((failures > 0))

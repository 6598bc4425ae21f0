#!/usr/bin/env bash
# The multipath program on bad input: one error line naming file, line and problem, exit
# status 2, and no output file left behind. Usage: bad_inputs.sh path/to/multipath
set -u
multipath=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

# expect NAME EXPECTED_FRAGMENT -- ARGS...
expect() {
  local name=$1 fragment=$2; shift 3
  local out="$work/$name"
  "$multipath" "$@" --lines 1000 --out-csv "$out.csv" --out-png "$out.png" --out-json "$out.json" 2> "$out.err"
  local status=$?
  local lines; lines=$(grep -c . "$out.err")
  if [ "$status" -ne 2 ]; then echo "FAIL $name: exit status $status, expected 2"; failures=$((failures + 1)); fi
  if ! grep -qF -- "$fragment" "$out.err"; then echo "FAIL $name: stderr lacks '$fragment':"; cat "$out.err"; failures=$((failures + 1)); fi
  if [ "$lines" -ne 1 ]; then echo "FAIL $name: $lines lines on stderr, expected one"; failures=$((failures + 1)); fi
  if ls "$out".csv* "$out".png* "$out".json* >/dev/null 2>&1; then echo "FAIL $name: an output file was left behind"; failures=$((failures + 1)); fi
}

printf 'newmtl white\nKd 0.5 0.5 0.5\nnewmtl lamp\nKd 0 0 0\nKe 1 1 1\n' > "$work/ok.mtl"
square='mtllib ok.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n'
printf "${square}usemtl white\nf 1 2 3 4\n" > "$work/dark.obj"
printf "${square}usemtl lamp\nf 1 2 9\n" > "$work/index.obj"
printf 'mtllib ok.mtl\nv 0 0 0\nv nan 1 0\n' > "$work/nan.obj"
printf 'newmtl white\nKd 1.2 0.5 0.5\n' > "$work/bright.mtl"
printf 'mtllib bright.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nusemtl white\nf 1 2 3\n' > "$work/bright.obj"
printf "${square}" > "$work/empty.obj"
printf "${square}usemtl lamp\nf 1 2 3 4\n" > "$work/lamp.obj"

expect missing "$work/none.obj: cannot open file" -- --scene "$work/none.obj"
expect no_emitter "no face emits light" -- --scene "$work/dark.obj"
expect index "index.obj:7: face index 9 out of range" -- --scene "$work/index.obj"
expect nan "nan.obj:3: vertex coordinate 'nan' is not a finite number" -- --scene "$work/nan.obj"
expect reflectance "bright.mtl:2: reflectance Kd must lie in [0, 1]" -- --scene "$work/bright.obj"
expect empty "empty.obj: the scene has no faces" -- --scene "$work/empty.obj"
expect bad_option "--unshot" -- --scene "$work/lamp.obj" --unshot sometimes
expect bad_camera "--camera: expected" -- --scene "$work/lamp.obj" --camera 1,2,3
expect hierarchy_word "--hierarchy: expected off, auto or a number of levels from 1 to 16, got 'x'" -- --hierarchy x
expect hierarchy_zero "--hierarchy: expected off, auto or a number of levels from 1 to 16, got '0'" -- --hierarchy 0
expect vp_grid "--vp-grid: Value 0 not in range 1 to 64" -- --vp-grid 0
expect ar_grid "--ar-grid: Value 100 not in range 1 to 64" -- --ar-grid 100
expect line_sharing "--line-sharing" -- --line-sharing evenly

# And a good run writes all three outputs.
"$multipath" --scene "$work/lamp.obj" --lines 1000 --out-csv "$work/good.csv" --out-json "$work/good.json" \
  --out-png "$work/good.png" 2>/dev/null || { echo "FAIL good: exit status $?"; failures=$((failures + 1)); }
for f in good.csv good.json good.png; do [ -s "$work/$f" ] || { echo "FAIL good: no $f"; failures=$((failures + 1)); }; done

[ "$failures" -eq 0 ] && echo "all bad inputs rejected cleanly"
exit $((failures > 0))

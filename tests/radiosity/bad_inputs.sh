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
  "$multipath" "$@" --lines "${EXPECT_LINES:-1000}" --out-csv "$out.csv" --out-png "$out.png" --out-json "$out.json" 2> "$out.err"
  local status=$?
  local lines; lines=$(grep -c . "$out.err")
  if [ "$status" -ne 2 ]; then echo "FAIL $name: exit status $status, expected 2"; failures=$((failures + 1)); fi
  if ! grep -qF -- "$fragment" "$out.err"; then echo "FAIL $name: stderr lacks '$fragment':"; cat "$out.err"; failures=$((failures + 1)); fi
  if [ "$lines" -ne 1 ]; then echo "FAIL $name: $lines lines on stderr, expected one"; failures=$((failures + 1)); fi
  if ls "$out".csv* "$out".png* "$out".json* >/dev/null 2>&1; then echo "FAIL $name: an output file was left behind"; failures=$((failures + 1)); fi
}

printf 'newmtl white\nKd 0.5 0.5 0.5\nnewmtl lamp\nKd 0 0 0\nKe 1 1 1\n' > "$work/ok.mtl"
# triangle LIBRARY MATERIAL: an OBJ of one triangle of that material from that library.
triangle() { printf 'mtllib %s\nv 0 0 0\nv 1 0 0\nv 1 1 0\nusemtl %s\nf 1 2 3\n' "$1" "$2"; }
square='mtllib ok.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n'
printf "${square}usemtl white\nf 1 2 3 4\n" > "$work/dark.obj"
printf "${square}usemtl lamp\nf 1 2 9\n" > "$work/index.obj"
printf 'mtllib ok.mtl\nv 0 0 0\nv nan 1 0\n' > "$work/nan.obj"
printf 'newmtl white\nKd 1.2 0.5 0.5\n' > "$work/bright.mtl"
triangle bright.mtl white > "$work/bright.obj"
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
expect vp_grid "--vp-grid: '0' is not a whole number from 1 to 64" -- --vp-grid 0
expect ar_grid "--ar-grid: '100' is not a whole number from 1 to 64" -- --ar-grid 100

# Numbers out of range, not finite or not whole: refused with the option, the value and the
# range before any work (nan passed CLI11's own range checks; --patch-area nan meshed forever).
expect tolerance_nan "--tolerance: 'nan' is not a number in (0, 1]" -- --tolerance nan
expect tolerance_above_one "--tolerance: '2' is not a number in (0, 1]" -- --tolerance 2
expect patch_area_nan "--patch-area: 'nan' is not a finite number above 0" -- --patch-area nan
expect patch_area_negative "--patch-area: '-1' is not a finite number above 0" -- --patch-area -1
expect patch_area_zero "--patch-area: '0' is not a finite number above 0" -- --patch-area 0
expect patch_area_inf "--patch-area: 'inf' is not a finite number above 0" -- --patch-area inf
expect patch_area_underflow "--patch-area: '1e-400' is not a finite number above 0" -- --patch-area 1e-400
expect bundle_huge "--lines-per-bundle: '9223372036854775807' is not a whole number from 1 to 1000000000" \
  -- --lines-per-bundle 9223372036854775807
expect first_shot_huge "--first-shot-lines: '1e20' is not a whole number from 1 to 1000000000000" \
  -- --first-shot-lines 1e20
expect first_shot_fraction "--first-shot-lines: '10.5' is not a whole number" -- --first-shot-lines 10.5
expect iterations_negative "--iterations: '-1' is not a whole number from 0 to 1000000000" -- --iterations -1
expect seed_negative "--seed: '-1' is not a whole number from 0 to 18446744073709551615" -- --seed -1
expect seed_too_big "--seed: '18446744073709551616' is not" -- --seed 18446744073709551616
expect image_empty "--image-size: expected WIDTHxHEIGHT, each from 1 to 16384, got '0x0'" -- --image-size 0x0
expect image_huge "--image-size: expected WIDTHxHEIGHT, each from 1 to 16384, got '100000x100000'" \
  -- --image-size 100000x100000
expect image_trailing "--image-size: expected WIDTHxHEIGHT" -- --image-size 512x512x3
expect camera_word "--camera: expected" -- --camera 1,2,3,4,5,6,x
# An empty output path was taken for the option not given: exit 0, no CSV, not a word.
"$multipath" --lines 1000 --out-csv "" 2> "$work/empty_path.err"
status=$?
if [ "$status" -ne 2 ] || [ "$(cat "$work/empty_path.err")" != "multipath: error: --out-csv: an empty path names no file (see --help)" ]; then
  echo "FAIL empty_output_path: exit status $status:"; cat "$work/empty_path.err"; failures=$((failures + 1))
fi

# Runs too big for the machine: refused with the numbers in well under a second, where they
# used to run into std::bad_alloc or the OOM killer after minutes.
expect_quickly() {
  local start; start=$(date +%s%N)
  expect "$@"
  local took=$(( ($(date +%s%N) - start) / 1000000 ))
  if [ "$took" -gt 2000 ]; then echo "FAIL $1: took $took ms to refuse"; failures=$((failures + 1)); fi
}
expect_quickly tiny_patches "the solver indexes at most 2^31 - 1 patches" -- --scene "$work/lamp.obj" --patch-area 1e-12
expect_quickly memory_patches "of memory (1.94e+09 patches" -- --patch-area 1e-9
EXPECT_LINES=1e10 expect_quickly memory_lines "(59 patches, 1.33e+10 stored line crossings) but" --
expect_quickly memory_regions "1.01e+09 angular regions) but" -- --scene office --hierarchy 2 --vp-grid 64 --ar-grid 64

# Cameras that cannot render: refused before the solve, where they used to abort in Embree
# after the CSV was written.
printf "${square}# camera eye 0 0 1 target 0 0 1 up 0 1 0 fov 40\nusemtl lamp\nf 1 2 3 4\n" > "$work/same_point.obj"
printf "${square}# camera eye 0 5 0 target 0 0 0 up 0 1 0 fov 40\nusemtl lamp\nf 1 2 3 4\n" > "$work/up_along_view.obj"
printf "${square}# camera eye 0 0 5 target 0 0 0 fov 180\nusemtl lamp\nf 1 2 3 4\n" > "$work/wide.obj"
expect camera_same_point "same_point.obj:6: the camera's eye and target are the same point" -- --scene "$work/same_point.obj"
expect camera_up_along_view "up_along_view.obj:6: the camera's up vector lies along its view direction" \
  -- --scene "$work/up_along_view.obj"
expect camera_fov "wide.obj:6: the camera's field of view must lie in (0, 180) degrees" -- --scene "$work/wide.obj"
expect camera_option_up "--camera: the camera's up vector lies along its view direction" \
  -- --scene "$work/lamp.obj" --camera 0,5,0,0,0,0,0,-2,0,40
expect camera_option_fov "--camera: the camera's field of view" -- --scene "$work/lamp.obj" --camera 0,0,5,0,0,0,0
expect camera_option_far "--camera: the camera's eye coordinate 1e+39 is beyond +-1e+12" \
  -- --scene "$work/lamp.obj" --camera 1e39,0,0,0,0,0,40
expect camera_option_up_huge "--camera: the camera's up vector 1e+300 is beyond the range of float" \
  -- --scene "$work/lamp.obj" --camera 0,0,5,0,0,0,0,1e300,0,40
expect line_sharing "--line-sharing" -- --line-sharing evenly

# Scene files: numbers the ray tracer cannot hold, faces the old reader cut, material errors
# at the OBJ line that names them.
printf "${square}v 0 1e39 0\nusemtl lamp\nf 1 2 3 4\n" > "$work/beyond_float.obj"
printf "${square}v 0 1e13 0\nusemtl lamp\nf 1 2 3 4\n" > "$work/beyond_embree.obj"
printf "${square}v 0x1p3 0 0\nusemtl lamp\nf 1 2 3 4\n" > "$work/hex.obj"
printf 'newmtl lamp\nKe 1e300 1 1\n' > "$work/blinding.mtl"
triangle blinding.mtl lamp > "$work/blinding.obj"
{ printf 'mtllib ok.mtl\n'; for i in $(seq 0 1024); do echo "v $i $((i * i)) 0"; done
  printf 'usemtl lamp\nf'; for i in $(seq 1 1025); do printf ' %d' "$i"; done; echo; } > "$work/many_corners.obj"
printf "${square}usemtl chrome\nf 1 2 3 4\n" > "$work/undefined.obj"
triangle none.mtl lamp > "$work/missing_mtl.obj"
: > "$work/empty.mtl"
triangle empty.mtl lamp > "$work/empty_mtl.obj"
triangle /dev/zero lamp > "$work/device_mtl.obj"
expect beyond_float "beyond_float.obj:6: vertex coordinate '1e39' is beyond the range of float" -- --scene "$work/beyond_float.obj"
expect beyond_embree "beyond_embree.obj:6: vertex coordinate '1e13' is beyond +-1e+12" -- --scene "$work/beyond_embree.obj"
expect hex "hex.obj:6: vertex coordinate '0x1p3' is a hexadecimal number" -- --scene "$work/hex.obj"
expect blinding "blinding.mtl:2: emission Ke '1e300' is beyond the range of float" -- --scene "$work/blinding.obj"
expect many_corners "many_corners.obj:1028: a face of 1025 corners: at most 1024" -- --scene "$work/many_corners.obj"
expect device_mtl "it is not a regular file (a device, a pipe or a socket)" -- --scene "$work/device_mtl.obj"
expect device_scene "/dev/zero: cannot open file" -- --scene /dev/zero
expect undefined_material "undefined.obj:6: usemtl 'chrome': no material library defines it" -- --scene "$work/undefined.obj"
expect missing_mtl "missing_mtl.obj:1: cannot open material library $work/none.mtl" -- --scene "$work/missing_mtl.obj"
expect empty_mtl "empty_mtl.obj:1: material library $work/empty.mtl defines no material" -- --scene "$work/empty_mtl.obj"

# Valid scene files that were refused: a byte-order mark, a comment after a face, a comment
# that starts with "camera", an absolute mtllib path, a one-value Kd, a denormal, a line
# continuation. They run, with nothing on stderr but the summary line.
printf 'newmtl lamp\nKd 0.5\nKe 1\n' > "$work/grey.mtl"
printf '\xef\xbb\xbf# camera settings: none\nmtllib %s\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 1e-310 1 0\nusemtl lamp\nf 1 2 \\\n 3 4 # lid\n' \
  "$work/grey.mtl" > "$work/odd_but_valid.obj"
"$multipath" --scene "$work/odd_but_valid.obj" --lines 1000 --out-csv "$work/odd.csv" 2> "$work/odd.err" ||
  { echo "FAIL odd_but_valid: exit status $?"; cat "$work/odd.err"; failures=$((failures + 1)); }
if grep -qv '^multipath: [0-9]* patches' "$work/odd.err"; then echo "FAIL odd_but_valid: stderr:"; cat "$work/odd.err"; failures=$((failures + 1)); fi

# Faces without a material (issue 16): grey, with one warning line that counts them.
printf "${square}f 1 2 3 4\nf 4 3 2 1\nusemtl lamp\nf 1 2 3\n" > "$work/unpainted.obj"
"$multipath" --scene "$work/unpainted.obj" --lines 1000 --out-csv "$work/unpainted.csv" 2> "$work/unpainted.err" ||
  { echo "FAIL unpainted: exit status $?"; failures=$((failures + 1)); }
warnings=$(grep -c 'warning: .*unpainted.obj: faces without a material (no usemtl before them): 2, made grey' "$work/unpainted.err")
[ "$warnings" -eq 1 ] && [ "$(grep -c warning "$work/unpainted.err")" -eq 1 ] ||
  { echo "FAIL unpainted: expected one warning line counting 2 faces:"; cat "$work/unpainted.err"; failures=$((failures + 1)); }

# And a good run writes all three outputs.
"$multipath" --scene "$work/lamp.obj" --lines 1000 --out-csv "$work/good.csv" --out-json "$work/good.json" \
  --out-png "$work/good.png" 2>/dev/null || { echo "FAIL good: exit status $?"; failures=$((failures + 1)); }
for f in good.csv good.json good.png; do [ -s "$work/$f" ] || { echo "FAIL good: no $f"; failures=$((failures + 1)); }; done

# A camera looking straight down or up with no up given renders: the image's up becomes -z or +z.
printf "${square}# camera eye 0.5 5 0.5 target 0.5 0 0.5 fov 40\nusemtl lamp\nf 1 2 3 4\nf 4 3 2 1\n" > "$work/down.obj"
for view in "--scene $work/down.obj" "--scene $work/lamp.obj --camera 0.5,-5,0.5,0.5,0,0.5,40" \
            "--scene $work/lamp.obj --camera 0.5,5,0.5,0.5,0,0.5,0,0,1,40"; do
  # shellcheck disable=SC2086
  "$multipath" $view --lines 1000 --out-png "$work/view.png" 2>/dev/null && [ -s "$work/view.png" ] ||
    { echo "FAIL vertical view '$view': no image"; failures=$((failures + 1)); }
  rm -f "$work/view.png"
done

[ "$failures" -eq 0 ] && echo "all bad inputs rejected cleanly"
exit $((failures > 0))

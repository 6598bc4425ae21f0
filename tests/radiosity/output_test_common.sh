# Sourced by the command-line output tests (output_files.sh, mesh_outputs.sh), with $multipath
# set: a work folder removed on exit, a failure count, a scene of a lamp back to back with a
# white quad in it, `run` (few lines: these tests are about files, not answers), `snapshot` of
# the files an output could touch, and `refused_run`.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }

printf 'newmtl white\nKd 0.5 0.5 0.5\nnewmtl lamp\nKd 0 0 0\nKe 1 1 1\n' > "$work/scene.mtl"
printf 'mtllib scene.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nusemtl lamp\nf 1 2 3 4\nusemtl white\nf 4 3 2 1\n' \
  > "$work/scene.obj"
out="$work/out"
mkdir "$out"
run() { "$multipath" --lines 1000 "$@"; }
scene=(--scene "$work/scene.obj")
snapshot() { (cd "$work" && ls -lA out && md5sum scene.obj scene.mtl $(find out -type f | sort)); }

# refused_run NAME FRAGMENT ARGS...: exit status 2, one line naming the problem, no solve run,
# and nothing in the folder or the inputs changed since `before=$(snapshot)`.
refused_run() {
  local name=$1 fragment=$2; shift 2
  run "$@" 2> "$work/$name.err"
  local status=$?
  [ "$status" -eq 2 ] || fail "$name: exit status $status, expected 2"
  grep -qF -- "$fragment" "$work/$name.err" || { fail "$name: stderr lacks '$fragment':"; cat "$work/$name.err"; }
  [ "$(grep -c . "$work/$name.err")" -eq 1 ] || { fail "$name: not one line on stderr:"; cat "$work/$name.err"; }
  [ "$(snapshot)" = "$before" ] || fail "$name: files changed"
}

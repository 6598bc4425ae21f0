#!/usr/bin/env bash
# msspc's inputs and outputs: a program that is no regular file is refused (a pipe was waited on
# forever, a folder reached Clang as a linker input); an output that is the program, a header it
# includes, another output, or a folder is refused before anything is written (--dependency-file
# naming the program overwrote it); a write that fails leaves every file as it was, with no
# temporary beside it.
# Usage: output_paths.sh MSSPC PROGRAM_DIR (a folder holding program.cpp, which includes state.h)
set -uo pipefail
msspc=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cp "$source_dir"/* "$work"/
cd "$work"
mkdir out
cp program.cpp program.before
cp state.h state.before

refused() {  # refused EXPECTED_LINE ARGS...: exit 2, that one line, nothing written
  local expected=$1
  shift
  local printed
  printed=$("$msspc" "$@" 2>&1 >/dev/null)
  local status=$?
  [ "$status" -eq 2 ] || fail "msspc $*: exit status $status, not 2: $printed"
  grep -qF -- "$expected" <<<"$printed" || fail "msspc $*: printed '$printed', not '$expected'"
  cmp -s program.cpp program.before && cmp -s state.h state.before || fail "msspc $*: changed an input"
  [ -z "$(ls out)" ] || fail "msspc $*: wrote $(ls out)"
  echo "ok: msspc $*: $expected"
}

mkfifo pipe.cpp
refused "msspc: error: 'pipe.cpp' is not a regular file" pipe.cpp -o out -- -std=c++17
refused "msspc: error: '.' is a folder" . -o out -- -std=c++17
refused "msspc: error: '/dev/zero' is not a regular file" /dev/zero -o out -- -std=c++17
refused "msspc: error: --dependency-file 'program.cpp' is the program, '$work/program.cpp'" \
  program.cpp -o out --dependency-file program.cpp -- -std=c++17
refused "msspc: error: --dependency-file './state.h' is a file the program includes" \
  program.cpp -o out --dependency-file ./state.h -- -std=c++17
refused "msspc: error: --dependency-file 'out/program_master.cpp' is also the master 'out/program_master.cpp'" \
  program.cpp -o out --dependency-file out/program_master.cpp -- -std=c++17
refused "msspc: error: --dependency-file 'out' is a folder" program.cpp -o out --dependency-file out -- -std=c++17
ln -s ../program.cpp out/program_master.cpp
printed=$("$msspc" program.cpp -o out -- -std=c++17 2>&1)
[ $? -eq 2 ] && grep -qF "the master 'out/program_master.cpp' is the program" <<<"$printed" \
  || fail "a master that links to the program: $printed"
cmp -s program.cpp program.before || fail "a master that links to the program: the program was overwritten"
rm out/program_master.cpp
echo "ok: a master that links to the program is refused"

# A good translation, then one that cannot be written whole (ulimit -f: 4 KB a file, less than
# the dependency file): the first outputs stay as they were, and no temporary is left.
"$msspc" program.cpp -o out --dependency-file out/program.d -- -std=c++17 || fail "the translation failed"
cp -r out kept
printed=$(ulimit -f 4; "$msspc" program.cpp -o out --dependency-file out/program.d -- -std=c++17 2>&1)
status=$?
[ "$status" -eq 1 ] || fail "a write past ulimit -f: exit status $status, not 1: $printed"
grep -Eq "^msspc: error: cannot write (the master|the slave|--dependency-file) '[^']*': File too large$" <<<"$printed" \
  || fail "a write past ulimit -f: printed '$printed'"
diff -r kept out >/dev/null || fail "a write past ulimit -f changed the outputs: $(ls -a out)"
echo "ok: a write that fails leaves the outputs as they were"

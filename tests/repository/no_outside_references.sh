#!/usr/bin/env bash
# Fails when a tracked file refers to something a clone does not have: a path into the
# workspace beside the repository, or a numbered section of a design document that lived
# there. The design is docs/DESIGN.md; cite it by path ("docs/DESIGN.md") and, if need be, by
# a heading's name, never by a section number.
# Usage: no_outside_references.sh [REPOSITORY]   (default: the repository holding this script)
set -u
root=${1:-$(cd "$(dirname "$0")/../.." && pwd)}
cd "$root" || exit 1
if ! git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  echo "repository_no_outside_references: $root is not a git work tree; nothing to check"
  exit 77  # skipped (SKIP_RETURN_CODE): without git there is no list of tracked files
fi
# The patterns are spelled so that this file does not match them itself.
patterns=(
  -e '\.\./shared'            # the workspace folder beside the repository
  -e '/work/share[d]'         # the same, by its absolute path
  -e 'DESIGN\.md,\? *section' # a section number of the old design, which is not in the repository
)
# Tracked files as they are in the working tree: -H -n give file:line, -I skips binary files,
# -s passes over a tracked file deleted in the working tree.
offending=$(git ls-files -z | xargs -0 -r grep -H -n -I -i -s "${patterns[@]}" --)
if [ -n "$offending" ]; then
  echo "repository_no_outside_references: these lines refer to files outside the repository"
  echo "(the design is docs/DESIGN.md; say what an outside note said instead of citing it):"
  printf '%s\n' "$offending"
  exit 1
fi
echo "repository_no_outside_references: no tracked file refers outside the repository"

#!/usr/bin/env bash
# Usage: install_test.sh BUILD_DIR CONSUMER_SOURCE_DIR
# cmake --install, find_package(helicoseir) from another project, and the installed binary away from the
# source tree: no path into the source or build tree in it, and `reproduce` compares with the example data
# it carries.
set -euo pipefail
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
build_dir=$(cd "$1" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
test -x "$work/prefix/bin/helicoseir"
test -f "$work/prefix/include/helicoseir/shooting/ShootingSolver.hpp"
cmake -S "$2" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/consumer" >/dev/null
"$work/consumer/paper_case"

# What the program carries, without the debug information of a -g build (which names the sources for a
# debugger, and which `cmake --install --strip` removes).
objcopy --strip-debug "$work/prefix/bin/helicoseir" "$work/program"
for tree in "$source_dir" "$build_dir"; do
  if grep -aqF "$tree" "$work/program"; then
    echo "FAIL: the installed binary contains the path $tree:" >&2
    strings "$work/program" | grep -F "$tree" | head -5 >&2
    exit 1
  fi
done

# The installation moved elsewhere and run from there, with the source tree hidden under an empty tmpfs
# in a private mount namespace where user namespaces allow it (without them the path check above
# already rules out reading the source tree).
mv "$work/prefix" "$work/moved"
mkdir "$work/run"
reproduce=("$work/moved/bin/helicoseir" reproduce --out "$work/run/out" --quiet)
if unshare --mount --map-root-user true 2>/dev/null; then
  (cd "$work/run" && unshare --mount --map-root-user sh -c \
    'mount -t tmpfs none "$0" && test ! -e "$0/analysis" && exec "$@"' "$source_dir" "${reproduce[@]}") >/dev/null
else
  echo "note: no user namespaces, the source tree stays visible to reproduce" >&2
  (cd "$work/run" && "${reproduce[@]}") >/dev/null
fi
grep -qF 'The model against the points of `example-comparison.csv`' "$work/run/out/report.md"
test -s "$work/run/out/comparison/residuals.csv"
echo "1 passed, 0 failed"

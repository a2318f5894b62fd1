#!/usr/bin/env bash
# Usage: install_test.sh BUILD_DIR CONSUMER_SOURCE_DIR
set -euo pipefail
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$1" --prefix "$work/prefix" >/dev/null
test -x "$work/prefix/bin/helicoseir"
test -f "$work/prefix/include/helicoseir/shooting/ShootingSolver.hpp"
cmake -S "$2" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/consumer" >/dev/null
"$work/consumer/paper_case"
echo "1 passed, 0 failed"

#!/usr/bin/env bash
# Runs the README's "Plot it yourself" snippets on fresh outputs and checks what they draw and print against
# values the tool gives by another route (solve's shooting, simulate's history), so a snippet that picks the
# wrong column, branch or block fails here.
# Usage: plot_snippets_test.sh HELICOSEIR README.md
set -euo pipefail
bin=$(realpath "$1")
readme=$(realpath "$2")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

fail() { echo "FAIL: $*" >&2; exit 1; }

# The fenced blocks of one language between the section's heading and the next heading of its level.
extract_blocks() {
  awk -v lang="$1" '
    /^## Plot it yourself/ { in_section = 1; next }
    in_section && /^## / { in_section = 0 }
    in_section && $0 == "```" lang { n++; inside = 1; next }
    inside && /^```$/ { inside = 0; next }
    inside { print > ("block_" lang "_" n) }
  ' "$readme"
}
extract_blocks gnuplot
extract_blocks python
[ -f block_gnuplot_1 ] && [ -f block_gnuplot_2 ] && [ -f block_python_1 ] || fail "snippets not found in $readme"

"$bin" diagram --modes 1-3 --alpha-max 40 --out dia --no-figures --quiet > /dev/null
"$bin" simulate --omega 12 --mode 2 --time 1 --out sim --no-figures --quiet > /dev/null

is_png() { [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "$1 is not a PNG"; }
(cd dia && gnuplot ../block_gnuplot_1) || fail "the branches snippet failed"
is_png dia/branches.png
(cd sim && gnuplot ../block_gnuplot_2) || fail "the trajectory snippet failed"
is_png sim/chain.png

out=$(/usr/bin/python3 block_python_1) || fail "the pandas snippet failed"
echo "$out"
read -r alpha y_snippet < <(sed -n 's/^mode 2 at alpha = \([^:]*\): y_free = \(.*\)$/\1 \2/p' <<< "$out")
[ -n "${alpha:-}" ] || fail "the pandas snippet printed no mode-2 line"
y_solve=$("$bin" solve --alpha "$alpha" --mode 2 --json | /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["y_free"])')
# branches.csv holds the continuation's corrected points (15 digits); solve shoots anew: agree to 1e-9
/usr/bin/python3 -c "import sys; a, b = float('$y_snippet'), float('$y_solve'); sys.exit(abs(a - b) > 1e-9 * abs(b))" \
  || fail "the snippet's mode-2 y_free $y_snippet differs from solve's $y_solve at alpha $alpha"

read -r kept y_end < <(sed -n 's/^kept times: \([0-9]*\), free end at t = 1 s: y = \(.*\) m$/\1 \2/p' <<< "$out")
[ "${kept:-}" = 101 ] || fail "the snippet counted ${kept:-no} kept times, expected 101 (0 to 1 s every 0.01 s)"
y_history=$(awk -F, 'NR > 1 && $1 + 0 == 1 { print $3 }' sim/history.csv)
[ -n "$y_history" ] || fail "history.csv has no row at t = 1 s"
/usr/bin/python3 -c "import sys; sys.exit(abs($y_end - $y_history) > 1e-6)" \
  || fail "the snippet's free end $y_end m differs from history.csv's $y_history m at t = 1 s"
echo "plot snippets: ok"

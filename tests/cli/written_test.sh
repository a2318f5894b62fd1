#!/usr/bin/env bash
# Usage: written_test.sh PATH/TO/helicoseir. Every command's "wrote" line names exactly the files in its
# folder, with figures and with --no-figures (then no PNG, SVG or PDF is written or named); every link of a
# report.md names a file that is there. Prints one line per failed check and 'N passed, M failed'.
set -u
bin=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source "$(dirname "$0")/checks.sh"

# The names of the "wrote" line, sorted (a name listed twice stays twice: the folder has it once).
listed() { sed -n 's/.*wrote [^{]*{\(.*\)}$/\1/p' "$1" | tr ',' '\n' | LC_ALL=C sort; }
# The files of a folder, relative to it, subfolders included.
files_in() { (cd "$1" && find . -type f | sed 's|^\./||' | LC_ALL=C sort); }
# Every Markdown link target of report.md in folder $1 that is not there.
missing_links() {
  grep -o '](\([^)]*\))' "$1/report.md" | sed 's/^](\(.*\))$/\1/' | while read -r target; do
    [ -e "$1/$target" ] || echo "$target"
  done
}

# run NAME FIGURES_FLAG ARGS...: runs the command into $work/NAME (stdout and stderr kept) and checks its list.
run() {
  local name=$1 flag=$2
  shift 2
  "$bin" $flag "$@" --out "$work/$name" --quiet >"$work/$name.out" 2>&1
  expect "$name: exit 0" test $? -eq 0
  expect "$name: wrote lists every file" test "$(listed "$work/$name.out")" = "$(files_in "$work/$name")"
  if [ -n "$flag" ]; then
    expect "$name: no figure drawn" test -z "$(find "$work/$name" -name '*.png' -o -name '*.svg' -o -name '*.pdf' -o -name '*.gif')"
  fi
  if [ -e "$work/$name/report.md" ]; then
    expect "$name: report.md links only files that are there" test -z "$(missing_links "$work/$name")"
  fi
}

for flag in "" --no-figures; do
  tag=${flag:+-nofig}
  run "diagram$tag" "$flag" diagram --modes 1-2 --alpha-max 10 --at 5 --onset
  run "compare$tag" "$flag" compare
  run "simulate$tag" "$flag" simulate --alpha 14.6789 --mode 2 --time 0.2 --elements 8
  run "simulate-3d$tag" "$flag" simulate --3d --alpha 14.6789 --mode 2 --time 0.2 --elements 8
  run "stability$tag" "$flag" stability --modes 1-2 --alpha-max 10 --points 5
done
expect "figures drawn" test -s "$work/diagram/diagram.png" -a -s "$work/compare/comparison.svg" \
  -a -s "$work/simulate/animation.gif" -a -s "$work/stability/eigenvalues.pdf"
# The animation's title breaks its line before the time: gnuplot reads \n only in double quotes (in single
# quotes the title showed a literal "\nt = 0.00 s"), in the plane and in space.
for d in simulate simulate-3d; do
  expect "$d: animation title in double quotes" grep -q '^  set title sprintf("[^"]*\\nt = %.2f s", k' "$work/$d/animation.gp"
done
expect "simulate: its stdout is still the summary's JSON" \
  test "$("$bin" simulate --alpha 14.6789 --mode 2 --time 0.05 --elements 8 --no-gif --quiet --out "$work/json" 2>/dev/null | head -c 1)" = "{"

# The paper's cases (mode 2 at alpha = 14.6789, mode 3 at 40.7747) only inside the sweep's modes and range.
expect "modes 1-2 to 10: no paper case" test -z "$(ls "$work/stability" | grep unstable_modes)"
expect "modes 1-2 to 10: report says why" grep -q "None inside this sweep: mode 2 at alpha = 14.6789" "$work/stability/report.md"
run stability-1-3 --no-figures stability --modes 1-3 --alpha-max 20 --points 5
expect "modes 1-3 to 20: mode 2's case only" test "$(ls "$work/stability-1-3" | grep '^unstable_modes' | LC_ALL=C sort | tr '\n' ' ')" = \
  "unstable_modes.gp unstable_modes_alpha14.6789_mode2.csv "

# reproduce --no-figures: report.md links no missing PNG (the figures' scripts instead).
"$bin" --no-figures reproduce --out "$work/rep" --quiet >/dev/null 2>&1
expect "reproduce --no-figures: exit 0" test $? -eq 0
expect "reproduce --no-figures: report.md links only files that are there" test -z "$(missing_links "$work/rep")"
expect "reproduce --no-figures: no png named" test -z "$(grep -F '.png' "$work/rep/report.md")"
expect "reproduce --no-figures: the scripts linked" grep -qF "(diagram/diagram.gp)" "$work/rep/report.md"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]

#!/usr/bin/env bash
# Usage: cli_test.sh PATH/TO/helicoseir. Prints one line per failed check and 'N passed, M failed'.
set -u
bin=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0

check() {  # check NAME EXPECTED_EXIT PATTERN -- ARGS...: exit code and a pattern in stderr+stdout
  local name=$1 expected=$2 pattern=$3
  shift 4
  local output code
  output=$("$bin" "$@" 2>&1)
  code=$?
  if [ "$code" -ne "$expected" ]; then
    echo "FAIL $name: exit $code, expected $expected: $output" | head -c 600; echo
    failed=$((failed + 1))
  elif [ -n "$pattern" ] && ! grep -qE -- "$pattern" <<<"$output"; then
    echo "FAIL $name: output lacks /$pattern/: $output" | head -c 600; echo
    failed=$((failed + 1))
  else
    passed=$((passed + 1))
  fi
}

expect() {  # expect NAME CONDITION...
  local name=$1
  shift
  if "$@"; then passed=$((passed + 1)); else echo "FAIL $name"; failed=$((failed + 1)); fi
}

# Help and version on every command.
check version 0 "helicoseir [0-9]" -- --version
for cmd in $("$bin" --help | awk '/^Subcommands:/{on=1; next} on && NF {print $1}'); do
  check "help $cmd" 0 "Usage|OPTIONS" -- "$cmd" --help
done

# Bad input: exit code 2 with a message naming the value and the valid range.
check "no subcommand" 2 "subcommand" --
check "unknown option" 2 "--bogus" -- solve --alpha 10 --mode 1 --bogus
check "not a number" 2 "abc" -- solve --alpha abc --mode 1
check "alpha <= 0" 2 "alpha" -- solve --alpha -3 --mode 1
check "alpha and omega" 2 "excludes" -- solve --alpha 3 --omega 4 --mode 1
check "no rate" 2 "alpha" -- solve --mode 1
check "mode 0" 2 "mode" -- solve --alpha 10 --mode 0
check "mode absent at alpha" 2 "alpha_3 = 18.72175169767" -- solve --alpha 10 --mode 3
check "negative length" 2 "length" -- solve --omega 12 --length -1 --mode 1
check "critical modes 0" 2 "modes" -- critical --modes 0
check "unwritable shape" 2 "cannot write" -- solve --alpha 10 --mode 1 --shape /proc/none/shape.csv

# Results: JSON that parses, SI keys with SI input, CSV with a header.
check "solve json" 0 '"y_free"' -- solve --alpha 40.8 --mode 3 --json
check "solve si" 0 '"omega_rad_s": 12' -- solve --omega 12 --mode 2 --json
check "critical json" 0 '"j0": 2.40482555769577' -- critical --modes 3 --json
"$bin" solve --alpha 14.7 --mode 2 --shape "$work/shape.csv" >/dev/null 2>&1
expect "shape header" grep -qx "s,x,y,phi,tension" "$work/shape.csv"
expect "shape rows" test "$(wc -l <"$work/shape.csv")" -eq 202
expect "no temporary left" test -z "$(find "$work" -name '.*tmp*')"

# Same inputs, same bytes.
"$bin" solve --alpha 40.8 --mode 3 --json >"$work/a.json" 2>/dev/null
"$bin" solve --alpha 40.8 --mode 3 --json >"$work/b.json" 2>/dev/null
expect "json byte-identical" cmp -s "$work/a.json" "$work/b.json"

# Every numeric option of critical, solve, diagram, compare and stability: non-numbers and out-of-range
# values name the value and the valid range (no CLI11 "Value x not in range" or DBL_MAX in full).
check "critical modes abc" 2 "'abc' is not an integer; valid: an integer from 1 to 100000" -- critical --modes abc
check "critical modes 1.5" 2 "'1.5' is not an integer" -- critical --modes 1.5
check "critical modes too many" 2 "200000 is out of range; valid: an integer from 1 to 100000" -- critical --modes 200000
check "critical length 0" 2 "--length: 0 is out of range; valid: > 0" -- critical --length 0
check "critical gravity abc" 2 "--gravity: 'abc' is not a number; valid: > 0" -- critical --gravity abc
check "critical unknown" 2 "--alpha" -- critical --alpha 3
check "alpha 0" 2 "--alpha: 0 is out of range; valid: 0 < alpha <= 1e4" -- solve --alpha 0 --mode 1
check "alpha inf" 2 "'inf' is not a number" -- solve --alpha inf --mode 1
check "alpha nan" 2 "'nan' is not a number" -- solve --alpha nan --mode 1
check "alpha above 1e4" 2 "2e4 is out of range; valid: 0 < alpha <= 1e4" -- solve --alpha 2e4 --mode 1
check "omega 0" 2 "--omega: 0 is out of range; valid: > 0" -- solve --omega 0 --mode 1
check "omega gives alpha > 1e4" 2 "--omega 400 rad/s is out of range.*alpha = 16309.9; valid: 0 < omega <= 313.209 rad/s" -- solve --omega 400 --mode 1
check "omega mode absent" 2 "mode 3 does not exist at alpha = 0.917" -- solve --omega 3 --mode 3
check "solve mode abc" 2 "'abc' is not an integer" -- solve --alpha 10 --mode abc
check "samples 1" 2 "--samples: 1 is out of range; valid: an integer from 2 to 100000" -- solve --alpha 10 --mode 1 --samples 1
check "gravity 0" 2 "--gravity: 0 is out of range" -- solve --omega 12 --gravity 0 --mode 1
check "shape is a folder" 2 "cannot write '$work': it is a folder" -- solve --alpha 10 --mode 1 --shape "$work"
check "shape folder missing" 2 "the folder '$work/none' does not exist" -- solve --alpha 10 --mode 1 --shape "$work/none/s.csv"
check "diagram modes 3-1" 2 "--modes '3-1' is not a valid range: give N or N-M with 1 <= N <= M" -- diagram --modes 3-1
check "diagram modes 0" 2 "--modes '0'" -- diagram --modes 0
check "diagram modes 1-" 2 "--modes '1-'" -- diagram --modes 1-
check "diagram modes > 60" 2 "modes 1-61 .*1 <= first <= last <= 60" -- diagram --modes 1-61
check "diagram alpha-max abc" 2 "--alpha-max: 'abc' is not a number; valid: alpha_M" -- diagram --modes 1 --alpha-max abc
check "diagram alpha-max < alpha_M" 2 "alpha-max = 5 is out of range: mode 2 needs alpha-max in \(alpha_2 = 7.6178" -- diagram --modes 2 --alpha-max 5
check "diagram alpha-max > 1e4" 2 "1e5 is out of range; valid: .*<= 1e4" -- diagram --modes 1 --alpha-max 1e5
check "diagram at abc" 2 "--at: 'x' is not a number; valid: > 0" -- diagram --modes 1 --alpha-max 5 --at 2,x
check "diagram at below alpha_N" 2 "labelled alpha 1 is out of range: need alpha_1 = 1.4457" -- diagram --modes 1 --alpha-max 5 --at 1
check "diagram at above alpha-max" 2 "labelled alpha 6 is out of range.*alpha-max = 5" -- diagram --modes 1 --alpha-max 5 --at 6
check "diagram omega-max too small" 2 "alpha-max = 0.4077.*from the rad/s input" -- diagram --modes 1 --omega-max 2
check "diagram omega-max too large" 2 "--omega-max 1000 rad/s is out of range" -- diagram --modes 1 --omega-max 1000
check "diagram at-omega 0" 2 "--at-omega: 0 is out of range; valid: > 0" -- diagram --modes 1 --alpha-max 5 --at-omega 0
check "diagram alpha and omega max" 2 "excludes" -- diagram --modes 1 --alpha-max 5 --omega-max 3
check "diagram unknown" 2 "--bogus" -- diagram --bogus
check "stability neither form" 2 "give either --mode N" -- stability
check "stability no rate" 2 "--alpha A" -- stability --mode 1
check "stability mode -1" 2 "--mode: -1 is out of range; valid: an integer from 0 to 50" -- stability --mode -1 --alpha 5
check "stability mode absent" 2 "mode 3 does not exist at alpha = 5: it needs alpha > alpha_3 = 18.72" -- stability --mode 3 --alpha 5
check "stability elements 0" 2 "--elements: 0 is out of range; valid: an integer from 1 to 100000" -- stability --mode 1 --alpha 5 --elements 0
check "stability ea 0" 2 "--ea: 0 is out of range; valid: > 0" -- stability --mode 1 --alpha 5 --ea 0
check "stability ei -1" 2 "--ei: -1 is out of range; valid: >= 0 " -- stability --mode 1 --alpha 5 --ei -1
check "stability ei abc" 2 "--ei: 'abc' is not a number; valid: >= 0" -- stability --mode 1 --alpha 5 --ei abc
check "stability density 0" 2 "--density: 0 is out of range" -- stability --mode 1 --alpha 5 --density 0
check "stability eigenvalues 51" 2 "--eigenvalues: 51 is out of range; valid: an integer from 1 to 50" -- stability --mode 1 --alpha 5 --eigenvalues 51
check "stability points 0" 2 "--points: 0 is out of range" -- stability --modes 1 --points 0
check "stability modes 3-1" 2 "--modes '3-1'" -- stability --modes 3-1
check "stability alpha-max 0" 2 "--alpha-max: 0 is out of range; valid: 0 < alpha-max <= 1e4" -- stability --modes 1 --alpha-max 0
check "stability omega-max large" 2 "--omega-max 1000 rad/s is out of range" -- stability --modes 1 --omega-max 1000
check "stability point and sweep" 2 "--mode excludes --modes" -- stability --mode 1 --modes 1-2
check "stability sweep ignores alpha" 2 "--alpha excludes --modes" -- stability --modes 1 --alpha 5
check "stability point ignores out" 2 "excludes --out" -- stability --mode 1 --alpha 5 --out "$work/x"
check "stability sweep ignores json" 2 "--modes excludes --json" -- stability --modes 1 --json
check "compare no data" 2 "--data is required" -- compare
check "compare missing data" 2 "cannot read the data file '$work/none.csv'" -- compare --data "$work/none.csv" --out "$work/c"
check "compare data is a folder" 2 "cannot read the data file" -- compare --data "$work" --out "$work/c"
printf 'source,mode,alpha,quantity,value\ntest,1,5,y_free,0.8\ntest,1,abc,y_free,0.8\n' >"$work/bad.csv"
check "compare malformed names the line" 2 "bad.csv line 3: alpha 'abc' is not a finite number" -- compare --data "$work/bad.csv" --out "$work/c"
: >"$work/empty.csv"
check "compare empty data" 2 "no header line" -- compare --data "$work/empty.csv" --out "$work/c"
expect "bad input writes nothing" test ! -e "$work/c"

# Help with units; the version.
check "critical help units" 0 "m/s\^2" -- critical --help
check "solve help units" 0 "rad/s" -- solve --help
check "diagram help units" 0 "omega in rad/s" -- diagram --help
check "stability help units" 0 "kg/m" -- stability --help
# The default mesh follows alpha: 64 elements up to 100, 256 above (high modes turn sharply there).
check "stability default mesh" 0 '"elements": 64,' -- stability --mode 3 --alpha 100 --json
check "stability fine mesh above 100" 0 '"elements": 256,' -- stability --mode 4 --alpha 170 --json
check "stability mesh as given" 0 '"elements": 32,' -- stability --mode 2 --alpha 170 --elements 32 --json
check "compare help format" 0 "source,mode,alpha,quantity,value" -- compare --help

# An unwritable --out fails before any work (these jobs take about 1 s and 6 s) and creates nothing.
exit_code() { "$@" >/dev/null 2>&1; echo $?; }
expect "diagram unwritable out is quick" test "$(exit_code timeout 0.5 "$bin" diagram --modes 1-20 --alpha-max 1e4 --out /proc/x)" -eq 2
expect "stability unwritable out is quick" test "$(exit_code timeout 3 "$bin" stability --modes 1-3 --alpha-max 100 --points 2000 --out /proc/x)" -eq 2
printf 'source,mode,alpha,quantity,value,uncertainty\ntest,1,5,y_free,0.8,0.01\ntest,2,,alpha_critical,7.6,0.1\n' >"$work/good.csv"
check "compare unwritable out" 2 "--out '/proc/x' is not a folder" -- compare --data "$work/good.csv" --out /proc/x
check "diagram out is a file" 2 "is not a folder that can be created" -- diagram --modes 1 --alpha-max 5 --out /dev/null
expect "unwritable out creates nothing" test ! -e /proc/x

# Numerical failure: exit 3 with a diagnosis and what to try.
check "stability not converged" 3 "did not converge.*residual.*Try more elements" -- stability --mode 5 --alpha 200 --elements 8

# SI and dimensionless input give the same results (l = g = 1 makes alpha = omega^2 exact).
"$bin" diagram --modes 1-2 --alpha-max 16 --at 9 --out "$work/da" --quiet >/dev/null 2>&1
"$bin" diagram --modes 1-2 --omega-max 4 --at-omega 3 --length 1 --gravity 1 --out "$work/dw" --quiet >/dev/null 2>&1
expect "diagram SI = dimensionless" cmp -s "$work/da/branches.csv" "$work/dw/branches.csv"
expect "diagram SI labels" cmp -s "$work/da/special_points.csv" "$work/dw/special_points.csv"
expect "diagram SI label shapes" cmp -s "$work/da/shapes.csv" "$work/dw/shapes.csv"
check "stability SI stiffness" 0 '"axial_stiffness": 100000.0' -- stability --mode 1 --alpha 5 --elements 16 --ea 1e6 --density 0.5 --gravity 10 --length 2 --json
check "stability omega" 0 '"omega_rad_s": 12' -- stability --mode 2 --omega 12 --elements 16 --json

# Byte-identical reruns and no temporaries left in output folders.
"$bin" diagram --modes 1-2 --alpha-max 20 --at 10 --out "$work/d1" --quiet >/dev/null 2>&1
"$bin" diagram --modes 1-2 --alpha-max 20 --at 10 --out "$work/d2" --quiet >/dev/null 2>&1
for f in branches.csv special_points.csv shapes.csv diagram.gp; do
  expect "diagram $f byte-identical" cmp -s "$work/d1/$f" "$work/d2/$f"
done
"$bin" stability --mode 2 --alpha 14.7 --elements 16 --json >"$work/s1.json" 2>/dev/null
"$bin" stability --mode 2 --alpha 14.7 --elements 16 --json >"$work/s2.json" 2>/dev/null
expect "stability json byte-identical" cmp -s "$work/s1.json" "$work/s2.json"
expect "stability json parses" grep -q '"unstable_count": 1' "$work/s1.json"
for run in s1 s2; do
  "$bin" stability --modes 1-2 --alpha-max 16 --points 3 --elements 16 --out "$work/$run" --quiet >/dev/null 2>&1
done
expect "stability.csv written" test -s "$work/s1/stability.csv"
expect "stability.csv byte-identical" cmp -s "$work/s1/stability.csv" "$work/s2/stability.csv"
"$bin" stability --modes 1-2 --omega-max 4 --length 1 --gravity 1 --points 3 --elements 16 --out "$work/sw" --quiet >/dev/null 2>&1
"$bin" stability --modes 1-2 --alpha-max 16 --length 1 --gravity 1 --points 3 --elements 16 --out "$work/sa" --quiet >/dev/null 2>&1
expect "stability SI = dimensionless" cmp -s "$work/sa/stability.csv" "$work/sw/stability.csv"
check "compare runs" 0 "2 data rows" -- compare --data "$work/good.csv" --out "$work/c1" --quiet
expect "compare residuals" test -s "$work/c1/residuals.csv"
expect "no temporaries in output folders" test -z "$(find "$work" -name '.*.tmp.*')"

# Ctrl-C keeps the previous files: each is the old or a complete new version (the CSVs are byte-identical
# across runs, so their checksums do not change) and no temporary remains.
(cd "$work/d1" && md5sum ./*.csv ./*.gp >"$work/d1.md5")
set -m  # own process group, with SIGINT not ignored, as a foreground job at a terminal
"$bin" diagram --modes 1-2 --alpha-max 20 --at 10 --out "$work/d1" --quiet >/dev/null 2>&1 &
pid=$!
set +m
sleep 0.05
kill -INT -- -"$pid" 2>/dev/null
wait "$pid"
status=$?
sleep 0.3  # gnuplot children end once their input is closed
expect "interrupt reached the run" test "$status" -eq 130
expect "interrupted run keeps the CSVs" bash -c "cd '$work/d1' && md5sum --quiet -c '$work/d1.md5'"
expect "interrupted run keeps the figures" test -s "$work/d1/diagram.png" -a -s "$work/d1/shapes.svg"
expect "interrupted run leaves no temporary" test -z "$(find "$work/d1" -name '.*.tmp.*')"

# simulate: bad input is refused before any integration.
check "simulate mode absent" 2 "alpha_3 = 18.72175169767" -- simulate --omega 12 --mode 3 --time 1 --out "$work/sim"
check "simulate time <= 0" 2 "--time" -- simulate --omega 12 --mode 2 --time -1 --out "$work/sim"
check "simulate elements" 2 "--elements 1 is out of range" -- simulate --omega 12 --mode 2 --time 1 --elements 1 --out "$work/sim"
check "simulate damping" 2 "damping" -- simulate --omega 12 --mode 2 --time 1 --damping -1 --out "$work/sim"
check "simulate unwritable out" 2 "/proc/x" -- simulate --omega 12 --mode 2 --time 1 --out /proc/x
check "simulate no time" 2 "--time" -- simulate --omega 12 --mode 2 --out "$work/sim"
expect "simulate wrote nothing on bad input" test ! -e "$work/sim/summary.json"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]

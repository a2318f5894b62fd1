#!/usr/bin/env bash
# Usage: cli_test.sh PATH/TO/helicoseir. Prints one line per failed check and 'N passed, M failed'.
set -u
bin=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source "$(dirname "$0")/checks.sh"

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
check "solve counts its iterations" 0 '"newton_iterations": [1-9]' -- solve --alpha 40.8 --mode 3 --json
# Without --json: a table of the JSON's keys, aligned, not key = value lines.
check "solve text is a table" 0 "^y_free +0\.[0-9]{10}" -- solve --alpha 40.8 --mode 3
check "solve text subchains" 0 "^subchains\[2\] +node 0\.[0-9]+, length" -- solve --alpha 40.8 --mode 3
check "stability text si" 0 "^si\.omega_rad_s +12$" -- stability --omega 12 --mode 2 --elements 16
expect "solve text has no key = value" test -z "$("$bin" solve --alpha 40.8 --mode 3 | grep ' = ')"
# --help states every default.
for c in "critical|--modes .*default 5" "solve|--mode .*default 1" "solve|--samples .*default 201" \
  "simulate|--mode .*default 2" "simulate|overlaid positions in frames.png.*default 0.05" "reproduce|--out .*default: results" \
  "diagram|--out .*default: the current folder" "compare|--out .*default: the current folder" \
  "stability|sweep: output folder.*default: the current folder" "diagram|where N is the first mode of --modes"; do
  check "help ${c%%|*}: ${c#*|}" 0 "${c#*|}" -- "${c%%|*}" --help
done
# Mode 3 has two nodes, each with the part below it as a subchain.
check "solve nodes" 0 '"subchains"' -- solve --alpha 40.8 --mode 3 --json
expect "solve two nodes" test "$("$bin" solve --alpha 40.8 --mode 3 --json 2>/dev/null | grep -c '"node":')" = 2
check "solve si" 0 '"omega_rad_s": 12' -- solve --omega 12 --mode 2 --json
# The zeros of J0 as printed in Abramowitz & Stegun, Table 9.5 (the value is compared, not its spelling:
# JSON may spell a double with more digits): j0,1 to the 15 significant digits the JSON is rounded to, the
# next ones to 5e-15 relative, half a unit in the 15th digit (GSL's zeros are about 1e-15 off).
"$bin" critical --modes 3 --json >"$work/critical.json" 2>/dev/null
json_j0() { sed -n 's/^ *"j0": \([^,]*\),$/\1/p' "$work/critical.json" | sed -n "${1}p"; }
expect "critical json j0,1 = A&S to 15 digits" test "$(printf '%.15g' "$(json_j0 1)")" = "$(printf '%.15g' 2.404825557695773)"
for row in "1 2.404825557695773" "2 5.520078110286311" "3 8.653727912911012"; do
  read -r n tabulated <<<"$row"
  expect "critical json j0,$n = A&S to 5e-15" awk -v v="$(json_j0 "$n")" -v t="$tabulated" \
    'BEGIN { d = v / t - 1; exit !(v != "" && d < 5e-15 && d > -5e-15) }'
done
check "critical pitchfork" 0 '"onset_coefficient": 1.2183538267' -- critical --modes 1 --json
check "critical pitchfork beyond 1e4 is null" 0 '"a2": null' -- critical --modes 64 --json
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
check "critical modes abc" 2 "'abc' is not an integer in decimal notation; valid: an integer from 1 to 100000" -- critical --modes abc
check "critical modes 1.5" 2 "'1.5' is not an integer" -- critical --modes 1.5
check "critical modes too many" 2 "200000 is out of range; valid: an integer from 1 to 100000" -- critical --modes 200000
check "critical length 0" 2 "--length: 0 is out of range; valid: > 0" -- critical --length 0
check "critical gravity abc" 2 "--gravity: 'abc' is not a number in decimal notation; valid: > 0" -- critical --gravity abc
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
check "diagram modes 3-1" 2 "--modes: '3-1' is not a range of modes; valid: N or N-M with 1 <= N <= M <= 63" -- diagram --modes 3-1
check "diagram modes 0" 2 "--modes: 0 is out of range; valid: N or N-M" -- diagram --modes 0
check "diagram modes 1-" 2 "--modes: '1-' is not a range of modes" -- diagram --modes 1-
check "diagram modes > 63" 2 "--modes: 1-64 is out of range; valid: N or N-M with 1 <= N <= M <= 63" -- diagram --modes 1-64
check "stability modes > 63" 2 "--modes: 1-64 is out of range; valid: N or N-M with 1 <= N <= M <= 63" -- stability --modes 1-64
check "diagram alpha-max abc" 2 "--alpha-max: 'abc' is not a number in decimal notation; valid: alpha_N of the first mode" -- diagram --modes 1 --alpha-max abc
check "diagram alpha-max < alpha_N" 2 "alpha-max = 5 is out of range: mode 2 needs alpha-max in \(alpha_2 = 7.6178" -- diagram --modes 2 --alpha-max 5
# One rule for diagram and both sweeps: a mode born above alpha-max is skipped with one note (alpha_5 = 55.7331),
# exit 2 only when none of --modes exists there.
for cmd in "diagram --modes 1-5" "stability --points 2 --modes 1-5" "stability --3d --modes 4-5"; do
  check "$cmd --alpha-max 50: mode 5 skipped" 0 "note: mode 5 is born above alpha-max = 50 \(alpha_5 = 55.7331\): skipped" -- \
    --no-figures $cmd --alpha-max 50 --out "$work/skip" --quiet
  [[ $cmd == *--3d* ]] || check "$cmd --alpha-max 30: modes 4-5 skipped" 0 \
    "note: modes 4-5 are born above alpha-max = 30 \(alpha_4 = 34.7601\)" -- --no-figures $cmd --alpha-max 30 --out "$work/skip" --quiet
  check "$cmd --alpha-max 10: none exists" 2 "alpha-max = 10 is out of range: mode [14] needs alpha-max in \(alpha_[14] = " -- \
    --no-figures ${cmd/--modes 1-5/--modes 4-5} --alpha-max 10 --out "$work/skip-none" --quiet
done
expect "skipped: nothing written when none exists" test ! -e "$work/skip-none"
"$bin" --no-figures diagram --modes 1-5 --alpha-max 50 --out "$work/skip-diagram" --quiet >/dev/null 2>&1
expect "skipped: the diagram has modes 1-4, no 5" test "$(awk -F, 'NR > 1 && !seen[$1]++ { printf "%s ", $1 }' "$work/skip-diagram/branches.csv")" = "0 1 2 3 4 "
"$bin" --no-figures stability --points 2 --modes 4-5 --alpha-max 50 --out "$work/skip-sweep" --quiet >/dev/null 2>&1
expect "skipped: report.md says so" grep -q "Exists only above alpha_5 = 55.7331, beyond the sweep" "$work/skip-sweep/report.md"
check "diagram alpha-max > 1e4" 2 "1e5 is out of range; valid: .*<= 1e4" -- diagram --modes 1 --alpha-max 1e5
check "diagram at abc" 2 "--at: 'x' is not a number in decimal notation; valid: > 0" -- diagram --modes 1 --alpha-max 5 --at 2,x
check "diagram at below alpha_N" 2 "labelled alpha 1 is out of range: need alpha_1 = 1.4457" -- diagram --modes 1 --alpha-max 5 --at 1
check "diagram at above alpha-max" 2 "labelled alpha 6 is out of range.*alpha-max = 5" -- diagram --modes 1 --alpha-max 5 --at 6
check "diagram omega-max too small" 2 "alpha-max = 0.4077.*from the rad/s input" -- diagram --modes 1 --omega-max 2
check "diagram omega-max too large" 2 "--omega-max 1000 rad/s is out of range" -- diagram --modes 1 --omega-max 1000
check "diagram at-omega 0" 2 "--at-omega: 0 is out of range; valid: > 0" -- diagram --modes 1 --alpha-max 5 --at-omega 0
check "diagram alpha and omega max" 2 "excludes" -- diagram --modes 1 --alpha-max 5 --omega-max 3
check "diagram unknown" 2 "--bogus" -- diagram --bogus
check "stability neither form" 2 "give either --mode N" -- stability
check "stability no rate" 2 "--alpha A" -- stability --mode 1
check "stability mode -1" 2 "--mode: -1 is out of range; valid: an integer from 0 to 63" -- stability --mode -1 --alpha 5
check "stability mode absent" 2 "mode 3 does not exist at alpha = 5: it needs alpha > alpha_3 = 18.72" -- stability --mode 3 --alpha 5
check "stability elements 0" 2 "--elements: 0 is out of range; valid: an integer from 1 to 100000" -- stability --mode 1 --alpha 5 --elements 0
check "stability ea 0" 2 "--ea: 0 is out of range; valid: > 0" -- stability --mode 1 --alpha 5 --ea 0
check "stability ei -1" 2 "--ei: -1 is out of range; valid: >= 0 " -- stability --mode 1 --alpha 5 --ei -1
check "stability ei abc" 2 "--ei: 'abc' is not a number in decimal notation; valid: >= 0" -- stability --mode 1 --alpha 5 --ei abc
check "stability density 0" 2 "--density: 0 is out of range" -- stability --mode 1 --alpha 5 --density 0
check "stability eigenvalues 51" 2 "--eigenvalues: 51 is out of range; valid: an integer from 1 to 50" -- stability --mode 1 --alpha 5 --eigenvalues 51
check "stability points 0" 2 "--points: 0 is out of range" -- stability --modes 1 --points 0
check "stability modes 3-1" 2 "--modes: '3-1' is not a range of modes" -- stability --modes 3-1
check "stability alpha-max 0" 2 "--alpha-max: 0 is out of range; valid: 0 < alpha-max <= 1e4" -- stability --modes 1 --alpha-max 0
check "stability omega-max large" 2 "--omega-max 1000 rad/s is out of range" -- stability --modes 1 --omega-max 1000
# Mode 10 at alpha_10 (1 + 1e-3) on 256 elements, once beyond the statics (exit 3 with advice), is reached
# since the statics take a Newton step even from a start within their round-off floor: its 9 unstable
# directions (Spectra and the LDL^T inertia agree) and the continuum's free-end radius within 1e-3.
check "stability near alpha_10 reached" 0 '"inertia_unstable_count": 9,' -- stability --alpha 234.854398147292 --mode 10 --elements 256 --json
# Issue 15, item 14: mode 10 at alpha 1e4 exited 3 on the default 256 elements, whose corners it turns at
# up to 19 rad per element length. It is solved again on the mesh that follows the shape (a warning says so)
# and must agree with the continuum as traced by `diagram` (pseudo-arclength continuation, another solver):
# y_free to 1e-4 (measured 9.3e-6) and 9 unstable directions in the plane, by Spectra and by the LDL^T inertia.
"$bin" stability --alpha 1e4 --mode 10 --json >"$work/mode10.json" 2>"$work/mode10.err"
expect "stability mode 10 at 1e4 converges" test $? -eq 0
expect "stability mode 10 at 1e4 says it refined the mesh" grep -qE "warning: the statics did not converge on 256 elements of the ANCF cable, too few for the shape: solved on [0-9]{5} " "$work/mode10.err"
expect "stability mode 10 at 1e4 lists the refinement among its warnings" grep -q '"the statics did not converge on 256 elements' "$work/mode10.json"
# In space the planar statics take the same refinement (they exited 3 naming the element count), and the
# spectrum is that of the refined mesh: the continuum's 9 negative directions in each block (mode 10 at
# 1e3, 4799 elements, about a second).
check "stability --3d refines a mesh too coarse for the shape" 0 "elements +4799 ANCF elements" -- stability --3d --alpha 1e3 --mode 10
check "stability --3d on the refined mesh has the continuum's counts" 0 "negative stiffness +9 in plane, 9 out of plane" -- stability --3d --alpha 1e3 --mode 10
if command -v python3 >/dev/null; then
  "$bin" diagram --modes 10 --alpha-max 1e4 --out "$work/diagram10" >/dev/null 2>&1
  expect "stability mode 10 at 1e4 is the diagram's" python3 -c "
import csv, json, sys
row = [r for r in csv.DictReader(open('$work/diagram10/branches.csv')) if r['mode'] == '10' and float(r['alpha']) == 1e4][0]
p = json.load(open('$work/mode10.json'))
sys.exit(not (abs(p['y_free'] / float(row['y_free']) - 1) <= 1e-4 and p['unstable_count'] == 9 and p['inertia_unstable_count'] == 9))"
fi
check "stability point and sweep" 2 "--mode excludes --modes" -- stability --mode 1 --modes 1-2
check "stability sweep ignores alpha" 2 "--alpha excludes --modes" -- stability --modes 1 --alpha 5
check "stability point ignores out" 2 "excludes --out" -- stability --mode 1 --alpha 5 --out "$work/x"
check "stability sweep ignores json" 2 "--modes excludes --json" -- stability --modes 1 --json
# Without --data: the shipped example, compiled in, from any folder; the same residuals as the repository's file.
example_csv="$(cd "$(dirname "$0")/../.." && pwd)/analysis/data/example-comparison.csv"
(cd / && "$bin" compare --out "$work/cmp-default" --quiet >"$work/cmp-default.out" 2>&1)
expect "compare without --data from / exits 0" test $? -eq 0
expect "compare without --data names the example" grep -q "example-comparison.csv" "$work/cmp-default.out"
"$bin" compare --data "$example_csv" --out "$work/cmp-file" --quiet >/dev/null 2>&1
expect "compare without --data: the example's residuals" cmp -s "$work/cmp-default/residuals.csv" "$work/cmp-file/residuals.csv"
check "compare missing data" 2 "cannot read the data file '$work/none.csv'" -- compare --data "$work/none.csv" --out "$work/c"
check "compare data is a folder" 2 "cannot read the data file" -- compare --data "$work" --out "$work/c"
printf 'source,mode,alpha,quantity,value\ntest,1,5,y_free,0.8\ntest,1,abc,y_free,0.8\n' >"$work/bad.csv"
check "compare malformed names the line" 2 "bad.csv line 3: alpha 'abc' is not a finite decimal number" -- compare --data "$work/bad.csv" --out "$work/c"
: >"$work/empty.csv"
check "compare empty data" 2 "no header line" -- compare --data "$work/empty.csv" --out "$work/c"
expect "bad input writes nothing" test ! -e "$work/c"
printf 'source,mode,alpha,quantity,value\ntest,3,10,y_free,0.1\n' >"$work/nomode.csv"
check "compare names the file for a mode absent at alpha" 2 "nomode.csv line 2: mode 3 does not exist at alpha = 10" -- compare --data "$work/nomode.csv" --out "$work/c"
printf 'source,mode,alpha,quantity,value\ntest,1,5,y_free,0x10\n' >"$work/hex.csv"
check "compare hex value" 2 "hex.csv line 2: value '0x10' is not a finite decimal number" -- compare --data "$work/hex.csv" --out "$work/c"
printf 'source,mode,alpha,quantity,value\ntest,1,5,y_free,1e-320\n' >"$work/tiny.csv"
check "compare subnormal value" 2 "tiny.csv line 2: value '1e-320' is out of range" -- compare --data "$work/tiny.csv" --out "$work/c"
printf ' \nsource,mode,alpha,quantity,value\n  \t \ntest,010,20,y_free,0.8\n\t\n' >"$work/spaces.csv"
check "compare whitespace lines are blank, 010 is mode 10" 2 "spaces.csv line 4: mode 10 does not exist at alpha = 20" -- compare --data "$work/spaces.csv" --out "$work/c"
expect "bad data writes nothing" test ! -e "$work/c"

# reproduce checks its --data before any work (the run takes about 10 s): exit 2 naming the file and the
# line, and no output folder.
check "reproduce missing data" 2 "cannot read the data file '$work/none.csv'" -- reproduce --data "$work/none.csv" --out "$work/rep" --quiet
check "reproduce malformed data" 2 "bad.csv line 3: alpha 'abc'" -- reproduce --data "$work/bad.csv" --out "$work/rep" --quiet
check "reproduce mode absent in data" 2 "nomode.csv line 2: mode 3 does not exist" -- reproduce --data "$work/nomode.csv" --out "$work/rep" --quiet
expect "reproduce bad data is quick" test "$(exit_code timeout 3 "$bin" reproduce --data "$work/bad.csv" --out "$work/rep" --quiet)" -eq 2
expect "reproduce bad data creates nothing" test ! -e "$work/rep"

# One rule for numbers (README; common/DecimalText.hpp): decimal only, leading zeros decimal (010 is 10),
# an optional sign. Every numeric option of every command but simulate, fed hostile values, fails with
# exit 2 and a message naming the option and the valid range. Each command line is valid without it.
hostile_common=("" " " " 5" "5 " "0x10" "0x1p3" "12abc" "inf" "nan" "+-1" "++1")
hostile_real=("${hostile_common[@]}" "1e309" "-1e309" "1e-320" "1e-400")
hostile_integer=("${hostile_common[@]}" "1e3" "1.5" "1e309" "1e-320" "99999999999999999999")
hostile_range=("${hostile_common[@]}" "1e3" "1e1" "1.5" "1e309" "3-1" "1-" "-" "-3" "0x1" "0x1-0x3" "1-0x3" " 1" "1 -2"
  "a-b" "1-2-3")
never="$work/never"
real_options=(
  "critical|--length" "critical|--gravity"
  "solve --mode 1|--alpha" "solve --mode 1|--omega"
  "solve --alpha 10 --mode 1|--length" "solve --alpha 10 --mode 1|--gravity"
  "diagram --modes 1 --out $never|--alpha-max" "diagram --modes 1 --out $never|--omega-max"
  "diagram --modes 1 --alpha-max 5 --out $never|--at" "diagram --modes 1 --alpha-max 5 --out $never|--at-omega"
  "diagram --modes 1 --out $never|--length" "diagram --modes 1 --out $never|--gravity"
  "stability --mode 1|--alpha" "stability --mode 1|--omega"
  "stability --mode 1 --alpha 5|--length" "stability --mode 1 --alpha 5|--gravity"
  "stability --mode 1 --alpha 5|--ea" "stability --mode 1 --alpha 5|--ei" "stability --mode 1 --alpha 5|--density"
  "stability --modes 1 --out $never|--alpha-max" "stability --modes 1 --out $never|--omega-max"
)
integer_options=(
  "critical|--modes" "solve --alpha 10|--mode" "solve --alpha 10 --mode 1|--samples" "stability --alpha 5|--mode"
  "stability --mode 1 --alpha 5|--elements" "stability --mode 1 --alpha 5|--eigenvalues"
  "stability --modes 1 --out $never|--points"
)
range_options=("diagram --out $never|--modes" "stability --out $never|--modes")
feed_hostile() {  # feed_hostile KIND ENTRIES...: KIND names the array of hostile values
  local -n values=$1
  local kind=$1
  shift
  local entry option value output code base want
  for entry in "$@"; do
    read -ra base <<<"${entry%|*}"
    option=${entry##*|}
    for value in "${values[@]}"; do
      output=$("$bin" "${base[@]}" "$option" "$value" 2>&1)
      code=$?
      want="valid: "
      # Magnitudes a double cannot hold are out of range, not "not a number".
      [ "$kind" = hostile_real ] && [[ $value == *e309 || $value == *e-320 || $value == *e-400 ]] && want="out of range.*valid: "
      if [ "$code" -eq 2 ] && grep -qF -- "$option: " <<<"$output" && grep -q -- "$want" <<<"$output"; then
        passed=$((passed + 1))
      else
        echo "FAIL hostile ${base[*]} $option '$value': exit $code: $output" | head -c 400; echo
        failed=$((failed + 1))
      fi
    done
  done
}
feed_hostile hostile_real "${real_options[@]}"
feed_hostile hostile_integer "${integer_options[@]}"
feed_hostile hostile_range "${range_options[@]}"
expect "hostile values wrote nothing" test ! -e "$never"
check "alpha 1e309 is out of range" 2 "--alpha: 1e309 is out of range for a double .*; valid: 0 < alpha <= 1e4" -- solve --alpha 1e309 --mode 1
check "ei 1e-320 is out of range" 2 "--ei: 1e-320 is out of range for a double .*; valid: >= 0" -- stability --mode 1 --alpha 5 --ei 1e-320
check "alpha hex" 2 "--alpha: '0x10' is not a number in decimal notation; valid: 0 < alpha <= 1e4" -- solve --alpha 0x10 --mode 1
check "elements hex" 2 "--elements: '0x10' is not an integer in decimal notation; valid: an integer from 1 to 100000" -- stability --mode 1 --alpha 5 --elements 0x10
check "elements 1e3" 2 "--elements: '1e3' is not an integer in decimal notation; valid: an integer from 1 to 100000" -- stability --mode 1 --alpha 5 --elements 1e3
check "mode 12abc" 2 "--mode: '12abc' is not an integer in decimal notation; valid: an integer from 1 to 1000000" -- solve --alpha 10 --mode 12abc
check "alpha -0" 2 "--alpha: -0 is out of range; valid: 0 < alpha <= 1e4" -- solve --alpha -0 --mode 1
# Accepted spellings are read as written (CLI11 alone would read 010 as octal 8).
expect "critical modes 010 is ten rows" test "$("$bin" critical --modes 010 2>&1 | grep -c '^[0-9]')" -eq 10
expect "critical modes +5 is five rows" test "$("$bin" critical --modes +5 2>&1 | grep -c '^[0-9]')" -eq 5
check "solve mode 010 is mode 10" 0 '"mode": 10,' -- solve --alpha 300 --mode 010 --json
check "solve alpha 010.5" 0 '"alpha": 10.5,' -- solve --alpha 010.5 --mode 1 --json
"$bin" solve --alpha 10 --mode 1 --samples 010 --shape "$work/s10.csv" >/dev/null 2>&1
expect "solve samples 010 is ten points" test "$(grep -c '^[0-9]' "$work/s10.csv")" -eq 10
check "stability elements 010 is 10" 0 '"elements": 10,' -- stability --mode 1 --alpha 5 --elements 010 --json
check "stability mode -0 is the vertical state" 0 '"mode": 0,' -- stability --mode -0 --alpha 5 --elements 8 --json
"$bin" stability --modes 1 --alpha-max 5 --points 010 --elements 8 --out "$work/p10" --quiet >/dev/null 2>&1
expect "stability points 010 is ten points" test "$(grep -c '^1,' "$work/p10/stability.csv")" -eq 10
"$bin" diagram --modes 08-09 --alpha-max 200 --out "$work/m89" --quiet >/dev/null 2>&1
expect "diagram modes 08-09" test "$(tail -n +2 "$work/m89/branches.csv" | cut -d, -f1 | sort -un | tr '\n' ' ')" = "0 8 9 "

# The option validators, as the former unit test of cli/Validators.hpp had them, through the binary.
# Integers are decimal with an optional sign; each refusal names the value and the range exactly.
expect "critical modes 0099 is 99 rows" test "$("$bin" critical --modes 0099 2>&1 | grep -c '^[0-9]')" -eq 99
expect "critical modes +7 is seven rows" test "$("$bin" critical --modes +7 2>&1 | grep -c '^[0-9]')" -eq 7
check "stability mode -010 is an integer, out of range" 2 "^helicoseir: --mode: -010 is out of range; valid: an integer from 0 to 63 " -- stability --mode -010 --alpha 5
check "critical modes 0x10" 2 "^helicoseir: --modes: '0x10' is not an integer in decimal notation; valid: an integer from 1 to 100000 " -- critical --modes 0x10
check "critical modes 100001" 2 "^helicoseir: --modes: 100001 is out of range; valid: an integer from 1 to 100000 " -- critical --modes 100001
check "alpha ' 5'" 2 "^helicoseir: --alpha: ' 5' is not a number in decimal notation; valid: 0 < alpha <= 1e4 " -- solve --alpha " 5" --mode 1
check "alpha 2e4" 2 "^helicoseir: --alpha: 2e4 is out of range; valid: 0 < alpha <= 1e4 " -- solve --alpha 2e4 --mode 1
for tiny_or_huge in 1e-320 1e309; do
  check "alpha $tiny_or_huge" 2 "^helicoseir: --alpha: $tiny_or_huge is out of range for a double \(magnitudes 2.2e-308 to 1.8e308, or 0\); valid: 0 < alpha <= 1e4 " -- solve --alpha $tiny_or_huge --mode 1
done
expect "length +2.5e-3 is 0.0025" test "$("$bin" critical --modes 3 --length +2.5e-3 2>&1)" = "$("$bin" critical --modes 3 --length 0.0025 2>&1)"
# Mode ranges: N or N-M, decimal, 1 <= N <= M <= 63 (the modes born below alpha = 1e4).
check "diagram modes 0-3" 2 "^helicoseir: --modes: 0-3 is out of range; valid: N or N-M with 1 <= N <= M <= 63 " -- diagram --modes 0-3
check "diagram modes 3-1" 2 "^helicoseir: --modes: '3-1' is not a range of modes; valid: N or N-M with 1 <= N <= M <= 63 " -- diagram --modes 3-1
check "diagram modes 010-012 is 10-12" 2 "alpha-max = 5 is out of range: mode 10 needs alpha-max in \(alpha_10 = .*none of --modes 10-12" -- diagram --modes 010-012 --alpha-max 5
check "diagram modes 7" 2 "mode 7 needs alpha-max" -- diagram --modes 7 --alpha-max 5
check "diagram modes 63" 2 "mode 63 needs alpha-max in \(alpha_63 = 9715.60854395304, 10000\]" -- diagram --modes 63 --alpha-max 5
# A value arrives in the option as the very double its text names, not a neighbour: CLI11 reads the text
# again after the validator. At alpha_n (printed to 17 digits by the refusal right above it) a label is
# refused and one double above it is accepted (the run then stops at its unwritable --out), for five modes
# from 1 to 63 (alpha_n from 1.4 to 9716; all 63 take minutes on a loaded machine). And across
# the whole range of doubles, --length reaches the library as given (echoed to 15 digits in a refusal).
if command -v python3 >/dev/null; then
  for n in 1 2 10 30 63; do
    approx=$("$bin" critical --modes $n 2>/dev/null | tail -1 | cut -d, -f3)
    alpha_n=$("$bin" solve --alpha "$(python3 -c "print('%.17g' % ($approx * (1 + 2e-14)))")" --mode $n 2>&1 |
      sed -n "s/.*farther from alpha_$n = \([0-9.e+-]*\)$/\1/p")
    above=$(python3 -c "import math; print('%.17g' % math.nextafter($alpha_n, math.inf))")
    check "label at alpha_$n = $alpha_n refused" 2 "labelled alpha .* is out of range: need alpha_$n" -- diagram --modes $n --alpha-max 1e4 --at "$alpha_n" --out /proc/none/x
    check "label one double above alpha_$n accepted" 2 "^helicoseir: --out '/proc/none/x' is not a folder" -- diagram --modes $n --alpha-max 1e4 --at "$above" --out /proc/none/x
  done
  lengths=$(python3 -c "
import random, struct
r = random.Random(20261215)
print(' '.join('%.17g' % struct.unpack('<d', struct.pack('<Q', r.randint(0x0410000000000000, 0x7fefffffffffffff)))[0] for _ in range(40)))")
  for l in $lengths; do
    echoed=$("$bin" solve --omega 1e150 --length "$l" --mode 1 2>&1 | sed -n 's/.*with l = \([^ ]*\) m and.*/\1/p')
    expect "length $l arrives" python3 -c "import sys; sys.exit(float('$echoed') != float('%.15g' % $l))"
  done
fi

# Results that cannot be written are a failure, not a success: exit 2 and the reason on stderr.
unwritable_stdout() {  # unwritable_stdout NAME TARGET ARGS...: TARGET a file or 'closed'
  local name=$1 target=$2
  shift 2
  local message code
  if [ "$target" = closed ]; then message=$("$bin" "$@" 2>&1 >&-); else message=$("$bin" "$@" 2>&1 >"$target"); fi
  code=$?
  if [ "$code" -eq 2 ] && grep -q "^helicoseir: cannot write to standard output: " <<<"$message"; then
    passed=$((passed + 1))
  else
    echo "FAIL $name: exit $code: $message" | head -c 400; echo
    failed=$((failed + 1))
  fi
}
for target in /dev/full closed; do
  [ "$target" = closed ] || [ -w "$target" ] || continue
  unwritable_stdout "critical 1000 to $target" "$target" critical --modes 1000
  unwritable_stdout "critical to $target" "$target" critical --modes 3
  unwritable_stdout "solve to $target" "$target" solve --alpha 10 --mode 1
  unwritable_stdout "stability json to $target" "$target" stability --mode 1 --alpha 5 --elements 8 --json
  unwritable_stdout "help to $target" "$target" critical --help
done
if [ -w /dev/full ]; then
  expect "stdout full names the reason" grep -q "No space left on device" <<<"$("$bin" solve --alpha 10 --mode 1 2>&1 >/dev/full)"
fi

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
expect "diagram unwritable out is quick" test "$(exit_code timeout 0.5 "$bin" diagram --modes 1-20 --alpha-max 1e4 --out /proc/x)" -eq 2
expect "stability unwritable out is quick" test "$(exit_code timeout 3 "$bin" stability --modes 1-3 --alpha-max 100 --points 2000 --out /proc/x)" -eq 2
printf 'source,mode,alpha,quantity,value,uncertainty\ntest,1,5,y_free,0.8,0.01\ntest,2,,alpha_critical,7.6,0.1\n' >"$work/good.csv"
check "compare unwritable out" 2 "--out '/proc/x' is not a folder" -- compare --data "$work/good.csv" --out /proc/x
check "diagram out is a file" 2 "is not a folder that can be created" -- diagram --modes 1 --alpha-max 5 --out /dev/null
# An --out (or --shape) below a regular file cannot be created: each command refuses it and creates or
# changes nothing in the folder around it.
printf 'keep\n' >"$work/plain"
before=$(cd "$work" && find . | sort && md5sum plain)
check "diagram out below a file" 2 "plain/out" -- diagram --modes 1 --alpha-max 5 --out "$work/plain/out"
check "stability out below a file" 2 "plain/out" -- stability --modes 1 --alpha-max 5 --points 2 --out "$work/plain/out"
check "compare out below a file" 2 "plain/out" -- compare --data "$work/good.csv" --out "$work/plain/out"
check "solve shape below a file" 2 "plain/s.csv" -- solve --alpha 10 --mode 1 --shape "$work/plain/s.csv"
expect "unwritable out creates nothing" test "$(cd "$work" && find . | sort && md5sum plain)" = "$before"

# Numerical failure: exit 3 with a diagnosis and what to try.
# Near a branch point (issue 15, items 1, 2, 14): the vertical state's count is never reported for a mode,
# an amplitude that cannot be given to the stated accuracy is exit 3 naming the reachable accuracy, single
# points that the statics miss from their own start are reached along the branch.
check "stability just above alpha_1" 0 '"unstable_count": 0' -- stability --alpha 1.4458 --mode 1 --json
check "stability just above alpha_2" 0 '"unstable_count": 1' -- stability --alpha 7.6179 --mode 2 --json
check "stability 4e-15 above alpha_1" 0 '"unstable_count": 0' -- stability --alpha 1.4457964907367 --mode 1 --accuracy 0.5 --json
check "stability 4e-15 above alpha_1 needs --accuracy" 3 "determined only to 0.155 relative.*--accuracy" -- stability --alpha 1.4457964907367 --mode 1 --json
check "solve 1e-9 above alpha_10 refuses" 3 "determined only to [0-9.e-]+ relative" -- solve --alpha 234.61977860354335 --mode 10 --json
check "solve 1e-9 above alpha_10 on request" 0 '"y_free": 9.354' -- solve --alpha 234.61977860354335 --mode 10 --accuracy 1e-5 --json
check "diagram label 3e-15 above alpha_1 refused" 3 "labelled point alpha = 1.4457964907367 on mode 1 cannot be given" -- diagram --modes 1 --alpha-max 5 --at 1.4457964907367 --out "$work/dl" --no-figures
check "diagram label on request" 0 "1 UZ" -- diagram --modes 1 --alpha-max 5 --at 1.4457964907367 --accuracy 0.5 --out "$work/dl" --no-figures
check "diagram --onset writes the law" 0 "onset_law.csv" -- diagram --modes 1-2 --alpha-max 10 --onset --out "$work/onset" --no-figures
expect "onset_law.csv: header and 41 rows per mode" test "$(head -1 "$work/onset/onset_law.csv"),$(wc -l <"$work/onset/onset_law.csv")" = "mode,alpha,y_free_law,83"
expect "diagram label = solve" test "$(grep '^UZ' "$work/dl/special_points.csv" | cut -d, -f5)" = \
  "$("$bin" solve --alpha 1.4457964907367 --mode 1 --accuracy 0.5 --json | sed -n 's/.*"y_free": \([^,]*\),/\1/p')"
check "stability mode 4 at alpha 130" 0 '"unstable_count": 3' -- stability --alpha 130 --mode 4 --elements 64 --json
check "stability mode 5 at alpha 200" 0 '"unstable_count": 4' -- stability --alpha 200 --mode 5 --elements 256 --json
check "stability stiff mode absent" 3 "may not exist at this alpha" -- stability --alpha 14.7 --mode 2 --ei 16 --json
# The advice names the mesh that follows the shape, and that mesh converges.
check "stability not converged" 3 "did not converge.*residual.*11 rad per element length on 8 elements.*use --elements 908 or more" -- stability --mode 5 --alpha 200 --elements 8
check "stability advised mesh converges" 0 '"unstable_count": 4' -- stability --mode 5 --alpha 200 --elements 908 --json

# SI and dimensionless input give the same results (l = g = 1 makes alpha = omega^2 exact).
"$bin" diagram --modes 1-2 --alpha-max 16 --at 9 --out "$work/da" --quiet >/dev/null 2>&1
"$bin" diagram --modes 1-2 --omega-max 4 --at-omega 3 --length 1 --gravity 1 --out "$work/dw" --quiet >/dev/null 2>&1
expect "diagram SI = dimensionless" cmp -s "$work/da/branches.csv" "$work/dw/branches.csv"
expect "diagram SI labels" cmp -s "$work/da/special_points.csv" "$work/dw/special_points.csv"
expect "diagram SI label shapes" cmp -s "$work/da/shapes.csv" "$work/dw/shapes.csv"
check "stability SI stiffness" 0 '"axial_stiffness": 100000,' -- stability --mode 1 --alpha 5 --elements 16 --ea 1e6 --density 0.5 --gravity 10 --length 2 --json
check "stability omega" 0 '"omega_rad_s": 12' -- stability --mode 2 --omega 12 --elements 16 --json
expect "stability: si only with SI input" test "$("$bin" stability --mode 2 --alpha 14.7 --elements 16 --json | grep -c '"si"')" -eq 0
# --ea/--ei: EA/(mu g l), EI/(mu g l^3), or N and N m^2 with --density: EA = 2e5 N, EI = 0.5 N m^2, mu = 0.5 kg/m,
# l = 2 m, g = 10 m/s^2 are the ratios 2e4 and 0.0125 (exact in binary), so the outputs are byte-identical.
expect "stability stiffness SI = dimensionless" test \
  "$("$bin" stability --mode 2 --alpha 20 --elements 16 --ea 2e5 --ei 0.5 --density 0.5 --length 2 --gravity 10 --json)" = \
  "$("$bin" stability --mode 2 --alpha 20 --elements 16 --ea 2e4 --ei 0.0125 --json)"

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

# simulate: bad input is refused before any integration.
check "simulate mode absent" 2 "alpha_3 = 18.72175169767" -- simulate --omega 12 --mode 3 --time 1 --out "$work/sim"
check "simulate time <= 0" 2 "--time" -- simulate --omega 12 --mode 2 --time -1 --out "$work/sim"
check "simulate elements" 2 "--elements:? 1 is out of range" -- simulate --omega 12 --mode 2 --time 1 --elements 1 --out "$work/sim"
check "simulate damping" 2 "damping" -- simulate --omega 12 --mode 2 --time 1 --damping -1 --out "$work/sim"
check "simulate unwritable out" 2 "/proc/x" -- simulate --omega 12 --mode 2 --time 1 --out /proc/x
check "simulate no time" 2 "--time" -- simulate --omega 12 --mode 2 --out "$work/sim"
expect "simulate wrote nothing on bad input" test ! -e "$work/sim/summary.json"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]

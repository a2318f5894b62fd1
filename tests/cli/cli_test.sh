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

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]

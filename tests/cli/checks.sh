# The checks of the command-line test scripts, sourced by them after setting `bin`: each check counts into
# `passed` or prints one FAIL line and counts into `failed`; the script ends with 'N passed, M failed'.
passed=0
failed=0

check() {  # check NAME EXPECTED_EXIT PATTERN -- ARGS...: exit code and a pattern in stderr+stdout
  local name=$1 expected=$2 pattern=$3
  shift 4
  local output code runner=()
  [ -n "${limit:-}" ] && runner=(timeout "$limit")  # a script that sets `limit` bounds every command
  output=$("${runner[@]}" "$bin" "$@" 2>&1)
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

exit_code() { "$@" >/dev/null 2>&1; echo $?; }  # exit_code COMMAND...: its exit code

expect() {  # expect NAME CONDITION...
  local name=$1
  shift
  if "$@"; then passed=$((passed + 1)); else echo "FAIL $name"; failed=$((failed + 1)); fi
}

#!/usr/bin/env bash
# Usage: files_test.sh PATH/TO/helicoseir. What the command line does to files: hostile output paths,
# symlinks, FIFOs and devices as targets, long names, concurrent runs and signals. Prints one line per failed
# check and 'N passed, M failed'.
set -u
bin=$(realpath "$1")  # absolute: the hostile-name checks run from another folder
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# shellcheck source=checks.sh
source "$(dirname "${BASH_SOURCE[0]}")/checks.sh"

no_temporaries() { test -z "$(find "$1" -name '.*.tmp.*' -o -name '.helicoseir.lock')"; }
small_diagram=(diagram --modes 1 --alpha-max 5 --at 2 --quiet)

# Output folders whose names would run a command if pasted into a gnuplot script or a shell command line:
# the command would create $HELICOSEIR_MARK. Each run must draw its figures and run nothing.
export HELICOSEIR_MARK="$work/command-ran"
mkdir -p "$work/hostile"
cd "$work/hostile" || exit 1
mkdir q  # the issue's case: the injected text names an existing folder
hostile=(
  "q'; system 'touch \"\$HELICOSEIR_MARK\"'; print '"
  $'nl\nsystem \'touch "$HELICOSEIR_MARK"\'\n'
  "sh'; touch \"\$HELICOSEIR_MARK\"; '"
  "dq\"; system \"touch \$HELICOSEIR_MARK\"; \""
  "dollar \$(touch \"\$HELICOSEIR_MARK\")"
  "back \`touch \"\$HELICOSEIR_MARK\"\` tick"
  'back\slash\'
  $'ch\xc3\xa2\xc3\xaene \xe6\x97\x8b'
)
for name in "${hostile[@]}"; do
  label=$(printf %q "$name")
  check "hostile out $label" 0 "diagram.png" -- "${small_diagram[@]}" --out "$name"
  expect "hostile out ran nothing $label" test ! -e "$HELICOSEIR_MARK"
  expect "hostile out figures $label" test -s "$name/diagram.png" -a -s "$name/shapes.svg" -a -s "$name/shapes.csv"
  expect "hostile out no temporaries $label" no_temporaries "$name"
done
cd "$work" || exit 1

# Symlinks are written through: the link stays, its final target gets the content.
mkdir "$work/real"
echo old >"$work/real/shape.csv"
ln -s real/shape.csv "$work/link.csv"
ln -s "$work/link.csv" "$work/chain.csv"
check "shape through symlinks" 0 "" -- solve --alpha 10 --mode 1 --shape "$work/chain.csv"
expect "symlink kept" test -L "$work/chain.csv" -a -L "$work/link.csv"
expect "symlink target written" grep -qx "s,x,y,phi,tension" "$work/real/shape.csv"
ln -s new.csv "$work/real/dangling.csv"
check "shape through a dangling symlink" 0 "" -- solve --alpha 10 --mode 1 --shape "$work/real/dangling.csv"
expect "dangling symlink kept" test -L "$work/real/dangling.csv" -a -s "$work/real/new.csv"
expect "symlinks leave no temporaries" no_temporaries "$work/real"
mkdir -p "$work/dlink-real"
echo old >"$work/dlink-real/branches.csv"
mkdir "$work/dl" && ln -s "$work/dlink-real/branches.csv" "$work/dl/branches.csv"
check "diagram through a symlinked file" 0 "" -- "${small_diagram[@]}" --out "$work/dl"
expect "diagram symlink kept" test -L "$work/dl/branches.csv"
expect "diagram symlink target written" grep -q "^mode,alpha" "$work/dlink-real/branches.csv"

# FIFOs and devices are written directly and stay what they are.
mkfifo "$work/pipe"
timeout 20 cat "$work/pipe" >"$work/from-pipe.csv" &
reader=$!
check "shape into a FIFO" 0 "" -- solve --alpha 10 --mode 1 --shape "$work/pipe"
wait "$reader"
expect "FIFO stays a FIFO" test -p "$work/pipe"
expect "FIFO delivered the shape" test "$(wc -l <"$work/from-pipe.csv")" -eq 202
# Device nodes made in the test folder (as root); otherwise the real ones, which then cannot be renamed over.
null=$work/null full=$work/full
mknod "$null" c 1 3 2>/dev/null || null=/dev/null
mknod "$full" c 1 7 2>/dev/null || full=/dev/full
check "shape into a null device" 0 "" -- solve --alpha 10 --mode 1 --shape "$null"
expect "null device stays a device" test -c "$null"
check "shape into a full device" 2 "writing '$full' failed" -- solve --alpha 10 --mode 1 --shape "$full"
expect "full device stays a device" test -c "$full"
"$bin" solve --alpha 10 --mode 1 --shape /dev/stdout >"$work/stdout.csv" 2>/dev/null
expect "shape to /dev/stdout" test "$(grep -c , "$work/stdout.csv")" -eq 202  # with the summary lines
expect "devices leave no temporaries" no_temporaries "$work"

# Long names: 250 bytes work (the temporary is short); a name the file system refuses fails before any work.
long=$(printf 'n%.0s' {1..250})
check "shape with a 250-byte name" 0 "" -- solve --alpha 10 --mode 1 --shape "$work/$long"
expect "250-byte name written" test -s "$work/$long"
check "shape with a 300-byte name" 2 "cannot write .*File name too long" -- solve --alpha 10 --mode 1 --shape "$work/$long$long"
expect "long names leave no temporaries" no_temporaries "$work"

# Two runs into one folder: the second is refused at once (exit 2) naming the folder; the first completes.
"$bin" diagram --modes 1-20 --alpha-max 1e4 --out "$work/busy" --quiet >/dev/null 2>&1 &
first=$!
for _ in $(seq 100); do [ -e "$work/busy/.helicoseir.lock" ] && break; sleep 0.02; done
sleep 0.1
check "second run refused" 2 "--out '$work/busy' is in use by another helicoseir run" -- "${small_diagram[@]}" --out "$work/busy"
wait "$first"
expect "first run completes" test "$?" -eq 0 -a -s "$work/busy/branches.csv"
expect "lock removed after the run" no_temporaries "$work/busy"

# A signal during a run leaves the folder as the previous run wrote it, or (after the commit) as this run
# wrote it: never a mix, never a temporary. The runs differ (--at 10 before, --at 5 now), so every file that
# differs between them tells which run it came from.
run_old=(diagram --modes 1-2 --alpha-max 20 --at 10 --quiet)
run_new=(diagram --modes 1-2 --alpha-max 20 --at 5 --quiet)
"$bin" "${run_old[@]}" --out "$work/old" >/dev/null 2>&1
"$bin" "${run_new[@]}" --out "$work/new" >/dev/null 2>&1
distinct=()
for f in "$work"/old/*; do
  name=${f##*/}
  [[ $name == *.pdf ]] && continue  # cairo writes the time into every PDF: two runs' PDFs always differ
  cmp -s "$f" "$work/new/$name" || distinct+=("$name")
done
expect "the two runs differ in most files" test "${#distinct[@]}" -ge 5
version_of() {  # version_of FOLDER: old, new or mixed
  local old=0 new=0 name
  for name in "${distinct[@]}"; do
    if cmp -s "$1/$name" "$work/old/$name"; then old=$((old + 1)); elif cmp -s "$1/$name" "$work/new/$name"; then new=$((new + 1)); fi
  done
  if [ "$old" -eq "${#distinct[@]}" ]; then echo old; elif [ "$new" -eq "${#distinct[@]}" ]; then echo new; else echo mixed; fi
}
interrupted_old=0
for sig in INT TERM HUP QUIT; do
  for delay in 0.03 0.05 0.08 0.12 0.2 0.4 0.6 0.9; do
    rm -rf "$work/run" && cp -r "$work/old" "$work/run"
    set -m  # own process group, signals not ignored, as a foreground job at a terminal
    "$bin" "${run_new[@]}" --out "$work/run" >/dev/null 2>&1 &
    pid=$!
    set +m
    sleep "$delay"
    kill -"$sig" -- -"$pid" 2>/dev/null
    wait "$pid"
    status=$?
    sleep 0.2  # gnuplot children end once their input is closed
    version=$(version_of "$work/run")
    if [ "$status" -ne 0 ]; then
      expect "SIG$sig after ${delay}s ends the run by the signal" test "$status" -eq $((128 + $(kill -l "$sig")))
      expect "SIG$sig after ${delay}s leaves one run's files ($version)" test "$version" != mixed
      [ "$version" = old ] && interrupted_old=$((interrupted_old + 1))
    else
      expect "SIG$sig after ${delay}s: the completed run wrote every file" test "$version" = new
    fi
    expect "SIG$sig after ${delay}s leaves no temporary" no_temporaries "$work/run"
  done
done
expect "some signals came before the commit" test "$interrupted_old" -ge 4

# simulate (the issue's case: .trajectory.csv.tmp.PID stayed after SIGHUP): the summary, the history and the
# trajectory stay those of the previous run (--time 0.5), or all are the new run's (--time 3).
"$bin" simulate --omega 12 --mode 2 --time 0.5 --no-gif --out "$work/sim" >/dev/null 2>&1
sim_files=(summary.json history.csv trajectory.csv)
(cd "$work/sim" && md5sum "${sim_files[@]}") >"$work/sim.md5"
set -m
"$bin" simulate --omega 12 --mode 2 --time 3 --out "$work/sim" >/dev/null 2>&1 &
pid=$!
set +m
sleep 0.5
kill -HUP -- -"$pid" 2>/dev/null
wait "$pid"
status=$?
sleep 0.2
unchanged=$(cd "$work/sim" && md5sum --quiet -c "$work/sim.md5" 2>/dev/null | grep -c FAILED)
expect "simulate SIGHUP ends the run" test "$status" -eq 129
expect "simulate SIGHUP leaves one run's files ($unchanged of 3 changed)" test "$unchanged" -eq 0 -o "$unchanged" -eq 3
expect "simulate SIGHUP leaves no temporary" no_temporaries "$work/sim"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]

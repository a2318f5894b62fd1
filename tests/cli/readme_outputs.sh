#!/usr/bin/env bash
# The README's example commands run into OUTDIR, one folder per command, and a sha256 list of every text
# output (CSV, JSON, Markdown, gnuplot scripts, SVG, stdout; wall-clock times masked; not the PNG, GIF and
# PDF figures, the PDFs carry cairo's creation time) in OUTDIR/outputs.sha256. Run it with the
# binaries before and after a change that should not change results: `diff` of the two lists must be empty.
#   tests/cli/readme_outputs.sh BINARY OUTDIR [EXPECTED]
# With EXPECTED (a list as this script writes it), the run fails printing the diff when the lists differ:
# the ctest cli.readme_outputs_unchanged compares with tests/cli/golden/readme_outputs.sha256, the list
# made by the binary before the refactoring into src/report (a Release build, gnuplot installed: the SVGs
# are hashed too). After a deliberate change of an output, regenerate the committed list and commit it
# with the change, naming the changed files (the diff shows them) in the message:
#   tests/cli/readme_outputs.sh build/src/cli/helicoseir /tmp/readme-outputs &&
#     cp /tmp/readme-outputs/outputs.sha256 tests/cli/golden/readme_outputs.sha256
set -u
bin=$1
out=$2
expected=${3:-}
data=$(cd "$(dirname "$0")/../../analysis/data" && pwd)/example-comparison.csv
rm -rf "$out" && mkdir -p "$out"
run() {  # run NAME ARGS...: stdout into NAME/stdout, exit code into NAME/exit
  local name=$1
  shift
  mkdir -p "$out/$name"
  (cd "$out/$name" && "$bin" "$@" >stdout 2>/dev/null; echo $? >exit)
}
run critical critical --modes 5 --json
run solve solve --omega 12 --mode 2 --json --shape shape.csv
run diagram diagram --modes 1-5 --alpha-max 200 --at 2,5,10,14.7,20,40.8 --out . --quiet
run stability-point stability --omega 12 --mode 2 --json
run stability-sweep stability --modes 1-3 --alpha-max 30 --points 8 --out . --quiet
run simulate simulate --omega 12 --mode 2 --time 0.5 --out . --quiet
mkdir -p "$out/compare" && cp "$data" "$out/compare/"  # a relative path: no machine path in the outputs
run compare compare --data example-comparison.csv --out . --quiet
run reproduce reproduce --out . --quiet
# Wall-clock times are the only outputs that differ between two runs of one binary: they are masked.
mask_times() { sed -E 's/(seconds": |real_time_factor": | in )[0-9.e+-]+/\1T/g' "$1"; }
(cd "$out" && find . -type f ! -name '*.png' ! -name '*.gif' ! -name '*.pdf' ! -name outputs.sha256 | LC_ALL=C sort |
  while read -r f; do echo "$(mask_times "$f" | sha256sum | cut -c1-64)  $f"; done >outputs.sha256)
echo "$(wc -l <"$out/outputs.sha256") files hashed into $out/outputs.sha256"
[ -z "$expected" ] && exit 0
diff -u "$expected" "$out/outputs.sha256" || {
  echo "readme outputs changed (- expected, + now); the files are in $out; see the header to accept a deliberate change"
  exit 1
}

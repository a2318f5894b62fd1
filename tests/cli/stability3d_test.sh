#!/usr/bin/env bash
# Usage: stability3d_test.sh PATH/TO/helicoseir. `stability --3d` through the binary: hostile input (exit 2
# naming option, value and range), the verdicts of issue 12, the vertical state's frequencies against the
# zeros of J0 as tabulated (Abramowitz & Stegun, Table 9.5), SI only with SI input, the table against the JSON.
# Prints one line per failed check and 'N passed, M failed'.
set -u
bin=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")  # absolute: one check runs in another folder
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source "$(dirname "$0")/checks.sh"

# Bad input: exit 2, the option, the value and the valid range.
range="0 to 1000 \(sqrt\(g/l\), or 1/s with --omega or --omega-max\)"
check "damping empty" 2 "--damping: '' is not a number in decimal notation; valid: $range" -- stability --3d --mode 1 --alpha 5 --damping ''
check "damping -1" 2 "--damping: -1 is out of range; valid: $range" -- stability --3d --mode 1 --alpha 5 --damping -1
check "damping 1e309" 2 "--damping: 1e309 is out of range for a double .*; valid: $range" -- stability --3d --mode 1 --alpha 5 --damping 1e309
check "damping nan" 2 "--damping: 'nan' is not a number in decimal notation" -- stability --3d --mode 1 --alpha 5 --damping nan
check "damping 1001" 2 "--damping: 1001 is out of range" -- stability --3d --mode 1 --alpha 5 --damping 1001
check "damping without --3d" 2 "--damping requires --3d" -- stability --mode 1 --alpha 5 --damping 1
check "3d sweep threads 0" 2 "--threads: 0 is out of range; valid: an integer from 1 to 256" -- stability --3d --modes 1-2 --threads 0 --out "$work/never"
check "3d sweep threads without --3d" 2 "--threads requires --3d" -- stability --modes 1-2 --threads 2 --out "$work/never"
check "3d point ignores threads" 2 "excludes --threads" -- stability --3d --mode 1 --alpha 5 --threads 2
check "3d sweep ignores points" 2 "--points excludes --3d" -- stability --3d --modes 1-2 --points 5 --out "$work/never"
check "3d sweep ignores eigenvectors" 2 "excludes" -- stability --3d --modes 1-2 --eigenvectors "$work/v.csv" --out "$work/never"
check "3d sweep damping nan" 2 "--damping: 'nan' is not a number" -- stability --3d --modes 1-2 --damping nan --out "$work/never"
expect "3d sweep refused wrote nothing" test ! -e "$work/never"
check "3d no rate" 2 "--alpha A" -- stability --3d --mode 1
check "3d mode absent" 2 "mode 3 does not exist at alpha = 5" -- stability --3d --mode 3 --alpha 5
check "3d eigenvalues 0" 2 "--eigenvalues: 0 is out of range; valid: an integer from 1 to 50" -- stability --3d --mode 1 --alpha 5 --eigenvalues 0
check "3d alpha too large" 2 "--alpha: 1e5 is out of range" -- stability --3d --mode 1 --alpha 1e5
check "3d elements 0" 2 "--elements: 0 is out of range" -- stability --3d --mode 1 --alpha 5 --elements 0
check "3d and out" 2 "excludes --out" -- stability --3d --mode 1 --alpha 5 --out "$work/x"

json() { "$bin" stability --3d "$@" --json 2>/dev/null; }
holds() { jq -e "$@" >/dev/null; }  # holds FILTER FILE: the JSON in FILE satisfies FILTER

# The vertical state below alpha_1 = 1.446: every eigenvalue on the axis, the rotating-frame frequencies
# |W_k - omega| and W_k + omega, W_k = j0k / 2 (sqrt(g/l)), to 1e-3 on the default mesh.
json --alpha 1 --mode 0 --eigenvalues 16 >"$work/vertical.json"
expect "vertical json parses" holds . "$work/vertical.json"
expect "vertical stable" test "$(jq -r .verdict "$work/vertical.json")" = stable
expect "vertical on the axis" test "$(jq '[.eigenvalues[][0] | select(. != 0)] | length' "$work/vertical.json")" = 0
expect "vertical no symmetry removed" test "$(jq .symmetry_removed "$work/vertical.json")" = false
for j0 in 2.404825557695773 5.520078110286311 8.653727912911012; do
  for f in "$(awk -v z=$j0 'BEGIN { d = z / 2 - 1; print (d < 0 ? -d : d) }')" "$(awk -v z=$j0 'BEGIN { print z / 2 + 1 }')"; do
    expect "vertical frequency $f (j0 = $j0)" holds --argjson f "$f" \
      '[.eigenvalues[][1] | select(. - $f < 1e-3 and $f - . < 1e-3)] | length == 1' "$work/vertical.json"
  done
done

# Mode 1 is stable, damped or not.
expect "mode 1 stable" test "$(json --alpha 10 --mode 1 | jq -r .verdict)" = stable
expect "mode 1 stable damped" test "$(json --alpha 10 --mode 1 --damping 0.5 | jq -r '[.verdict, .unstable_count] | join(" ")')" = "stable 0"

# Mode 2 at alpha = 20 flutters: one complex quadruple, a frequency, the most unstable eigenvalue listed.
json --alpha 20 --mode 2 >"$work/flutter.json"
expect "mode 2 alpha 20 flutter" test "$(jq -r .verdict "$work/flutter.json")" = flutter
expect "flutter growth and frequency" holds '.max_real_part > 0 and .flutter_frequency > 0 and .unstable_count == 2' "$work/flutter.json"
expect "flutter eigenvalue listed" holds '. as $j | [.eigenvalues[] | select(.[0] == $j.max_real_part and .[1] == $j.flutter_frequency)] | length == 1' "$work/flutter.json"
expect "flutter keys" test "$(jq -r 'keys_unsorted | join(",")' "$work/flutter.json")" = \
  "alpha,mode,elements,model,verdict,max_real_part,flutter_frequency,negative_in_plane,negative_out_of_plane,unstable_count,eigenvalues,krein,damping,symmetry_removed,warnings"
expect "krein per eigenvalue" holds '(.krein | length) == (.eigenvalues | length)' "$work/flutter.json"

# Kelvin-Tait-Chetaev: damped, as many unstable eigenvalues as negative stiffness directions (form 3 of the
# paper: two in plane, two out of plane).
expect "KTC form 3 damped" test "$(json --omega 20 --mode 3 --damping 1 | jq -r '[.negative_in_plane, .negative_out_of_plane, .unstable_count] | join(" ")')" = "2 2 4"

# SI only with SI input; the damping is then in 1/s: 1 1/s on l = 1 m, g = 9.81 is 1 / sqrt(9.81) sqrt(g/l).
json --omega 12 --mode 2 --damping 1 >"$work/si.json"
expect "si with omega" holds '.si.omega_rad_s == 12 and .si.damping_per_s == 1' "$work/si.json"
expect "si damping dimensionless" holds '(.damping - 1 / (9.81 | sqrt)) | fabs < 1e-14' "$work/si.json"
expect "no si with alpha" holds 'has("si") | not' "$work/flutter.json"

# The text form is a table with the JSON's numbers (to the 9 digits it prints), not key = value lines.
"$bin" stability --3d --alpha 20 --mode 2 >"$work/flutter.txt" 2>/dev/null
expect "table not key = value" test -z "$(grep -E '^[a-z_]+ = ' "$work/flutter.txt")"
expect "table verdict" grep -qE '^verdict +flutter$' "$work/flutter.txt"
expect "table eigenvalues are the json's" awk -v json="$(jq -r '.eigenvalues[] | "\(.[0]) \(.[1])"' "$work/flutter.json" | tr '\n' ';')" '
  function off(a, b) { return (a - b) ^ 2 > (1e-8 * (1 + (a < 0 ? -a : a))) ^ 2 }  # 9 digits printed
  BEGIN { n = split(json, pairs, ";") - 1 }
  $1 ~ /^[0-9]+$/ && NF == 4 { k = $1; split(pairs[k], v, " "); rows++
    if (off(v[1], $2) || off(v[2], $3)) bad++ }
  END { exit !(rows == n && n > 0 && bad == 0) }' "$work/flutter.txt"

# --eigenvectors: one row per node and listed eigenvector (128 elements in space: 129 nodes), the top fixed; checked
# before any work; only with --3d.
"$bin" stability --3d --alpha 20 --mode 2 --eigenvalues 3 --eigenvectors "$work/vectors.csv" >/dev/null 2>&1
expect "eigenvectors header" test "$(head -1 "$work/vectors.csv")" = "k,re_lambda,im_lambda,s,x,y,z,dx_re,dy_re,dz_re,dx_im,dy_im,dz_im"
expect "eigenvectors rows" test "$(($(wc -l <"$work/vectors.csv") - 1))" -eq $((129 * 3))
expect "eigenvectors top fixed" test "$(awk -F, '$4 == 0 && ($8 != 0 || $9 != 0 || $10 != 0 || $11 != 0 || $12 != 0 || $13 != 0)' "$work/vectors.csv" | wc -l)" -eq 0
check "eigenvectors unwritable" 2 "cannot write" -- stability --3d --alpha 20 --mode 2 --eigenvectors /proc/none/v.csv
# In the plane: a row per node and listed eigenvector, the negative eigenvalues those of the JSON's
# unstable_count (form 3 at alpha = 40.7747: 2), the top fixed, the unit shape's largest node 1.
"$bin" stability --omega 20 --mode 3 --eigenvalues 4 --eigenvectors "$work/v2.csv" --json >"$work/v2.json" 2>/dev/null
expect "planar eigenvectors header" test "$(head -1 "$work/v2.csv")" = "k,lambda,s,x,y,dx,dy,dx_unit,dy_unit"
expect "planar eigenvectors rows" test "$(($(wc -l <"$work/v2.csv") - 1))" -eq $((65 * 4))
expect "planar eigenvectors: negative ones = unstable_count = 2" test \
  "$(awk -F, 'NR > 1 && $2 < 0 && !seen[$1]++' "$work/v2.csv" | wc -l)" -eq "$(sed -n 's/^ *"unstable_count": \([0-9]*\),$/\1/p' "$work/v2.json")" -a \
  "$(sed -n 's/^ *"unstable_count": \([0-9]*\),$/\1/p' "$work/v2.json")" -eq 2
expect "planar eigenvectors top fixed" test "$(awk -F, '$3 == 0 && ($6 != 0 || $7 != 0)' "$work/v2.csv" | wc -l)" -eq 0
expect "planar eigenvectors unit shape" awk -F, 'NR > 1 { r = sqrt($8 * $8 + $9 * $9); if (r > m[$1]) m[$1] = r }
  END { for (k in m) if (m[k] < 1 - 1e-12 || m[k] > 1 + 1e-12) exit 1 }' "$work/v2.csv"
check "planar eigenvectors unwritable" 2 "cannot write" -- stability --alpha 20 --mode 2 --eigenvectors /proc/none/v.csv

# The sweep in space: modes 1-2 to alpha = 22 crosses mode 2's flutter window (about [19.388, 20.865], the
# lumped model's bisection in tests/lumped to 1e-2); the files are identical for 1 and 2 threads; "wrote"
# names every file written; --no-figures draws none and report.md links none; without --out the current folder.
sweep() { "$bin" stability --3d --modes 1-2 --alpha-max 22 --quiet "$@"; }
sweep --threads 1 --out "$work/s1" >"$work/s1.out" 2>"$work/s1.err"
expect "sweep exit 0" test $? -eq 0
sweep --threads 2 --out "$work/s2" >/dev/null 2>&1
# (PDFs carry their creation time: compared are every other file.)
expect "sweep files for 1 and 2 threads identical" diff -r -x '*.pdf' "$work/s1" "$work/s2"
expect "windows header" test "$(head -1 "$work/s1/flutter_windows.csv")" = "mode,alpha_start,alpha_end,max_growth,alpha_at_max,frequency"
expect "mode 2 window edges" awk -F, 'NR > 1 && $1 == 2 { n++; ok = $2 > 19.378 && $2 < 19.398 && $3 > 20.855 && $3 < 20.875 }
  END { exit !(n == 1 && ok) }' "$work/s1/flutter_windows.csv"
expect "stability3d.csv fixed columns" awk -F, '{ c[NF]++ } END { n = 0; for (k in c) n++; exit !(n == 1 && NF == 26) }' "$work/s1/stability3d.csv"
expect "no mesh flags on 128 elements" awk -F, 'NR > 1 && $26 != "" { bad++ } END { exit bad > 0 }' "$work/s1/stability3d.csv"
expect "stability3d.csv verdicts" awk -F, 'NR > 1 && $4 != "stable" && $4 != "flutter" && $4 != "divergence" { bad++ } END { exit bad > 0 }' "$work/s1/stability3d.csv"
listed() { sed -n 's/.*wrote [^{]*{\(.*\)}$/\1/p' "$1" | tr ',' '\n' | LC_ALL=C sort; }
expect "wrote lists every file" test "$(listed "$work/s1.out")" = "$(ls -A "$work/s1" | LC_ALL=C sort)"
expect "figures drawn" test -s "$work/s1/diagram_3d.png" -a -s "$work/s1/krein.svg" -a -s "$work/s1/growth_rate.pdf"
sweep --out "$work/nofig" --no-figures >"$work/nofig.out" 2>/dev/null
expect "no-figures: no png" test -z "$(find "$work/nofig" -name '*.png' -o -name '*.svg' -o -name '*.pdf')"
expect "no-figures: report links none" test -z "$(grep -F '.png' "$work/nofig/report.md")"
expect "no-figures: wrote lists every file" test "$(listed "$work/nofig.out")" = "$(ls -A "$work/nofig" | LC_ALL=C sort)"
mkdir -p "$work/cwd" && (cd "$work/cwd" && sweep >"$work/cwd.out" 2>/dev/null)
expect "no --out: the current folder, said" test -s "$work/cwd/flutter_windows.csv" -a -n "$(grep -F 'wrote ./{' "$work/cwd.out")"

# --model lumped, the second discretization (a bead-spring chain, 1600 beads by default): bad input, then through
# the command line the agreement issue 12 asks of the two models: the same verdicts and negative counts at
# sampled states (the paper's cases among them, every window of modes 2-4 visited), the growth inside the
# windows of modes 2-4 within 1% (not at mode 4's second window, 0.043 wide: its edges move by 1e-2 with the
# beads), and the edges of mode 2's window from the sweep within 1e-2 of the ANCF sweep's above.
check "model unknown" 2 "^helicoseir: --model: 'beads' is not a model; valid: ancf \(the ANCF cable\) or lumped" -- stability --3d --mode 1 --alpha 5 --model beads
check "model without --3d" 2 "--model requires --3d" -- stability --mode 1 --alpha 5 --model lumped
check "lumped refuses ei" 2 "--ei: EI/\(mu g l\^3\) = 0.01 is out of range with --model lumped; valid: 0" -- stability --3d --mode 1 --alpha 5 --model lumped --ei 0.01
check "lumped refuses pointwise strain" 2 "--pointwise-strain: .*valid only with --model ancf" -- stability --3d --mode 1 --alpha 5 --model lumped --pointwise-strain
json --alpha 20 --mode 2 --model lumped >"$work/lumped.json"
expect "lumped json names its model and beads" holds '.model == "lumped" and .elements == 1600' "$work/lumped.json"
expect "ancf json names its model" holds '.model == "ancf" and .elements == 128' "$work/flutter.json"
"$bin" stability --3d --alpha 20 --mode 2 --model lumped >"$work/lumped.txt" 2>/dev/null
expect "lumped table names the beads" grep -qE '^elements +1600 beads \(lumped chain\)$' "$work/lumped.txt"
"$bin" stability --3d --alpha 20 --mode 2 --model lumped --elements 100 --eigenvalues 2 --eigenvectors "$work/lumped_vectors.csv" >/dev/null 2>&1
expect "lumped eigenvectors: a row per bead and the top" test "$(($(wc -l <"$work/lumped_vectors.csv") - 1))" -eq $((101 * 2))
expect "lumped eigenvectors: the top fixed" test "$(awk -F, '$4 == 0 && ($8 != 0 || $9 != 0 || $10 != 0 || $11 != 0 || $12 != 0 || $13 != 0)' "$work/lumped_vectors.csv" | wc -l)" -eq 0
state() { jq -c '[.verdict, .negative_in_plane, .negative_out_of_plane, .unstable_count]' "$1"; }
for point in "0.5 0" "20 1" "14.6789 2" "20 2" "30 2" "30.4 3" "40.7747 3" "53.9 3" "48.75 4" "58.706 4" "50 5"; do
  set -- $point
  json --alpha "$1" --mode "$2" >"$work/a.json"
  json --alpha "$1" --mode "$2" --model lumped >"$work/b.json"
  expect "alpha $1 mode $2: same verdict and counts" test "$(state "$work/a.json")" = "$(state "$work/b.json")"
  case $point in "20 2" | "30.4 3" | "53.9 3" | "48.75 4")
    expect "alpha $1 mode $2: growth within 1%" holds -n --slurpfile a "$work/a.json" --slurpfile b "$work/b.json" \
      '$a[0].verdict == "flutter" and ($b[0].max_real_part / $a[0].max_real_part - 1 | fabs) < 1e-2' ;;
  esac
done
"$bin" stability --3d --modes 2 --alpha-max 22 --model lumped --quiet --no-figures --out "$work/lumped" >/dev/null 2>&1
expect "lumped sweep: mode 2's window as the ANCF cable's" awk -F, '
  FNR == 1 { file++; next }
  $1 == 2 { n[file]++; start[file] = $2; end[file] = $3; growth[file] = $4 }
  function off(a, b, tolerance) { return (a - b > tolerance || b - a > tolerance) }
  END { exit !(n[1] == 1 && n[2] == 1 && !off(start[1], start[2], 1e-2) && !off(end[1], end[2], 1e-2) &&
               !off(growth[2] / growth[1], 1, 1e-2)) }' "$work/s1/flutter_windows.csv" "$work/lumped/flutter_windows.csv"
expect "lumped sweep report names the beads" grep -qF "1600 beads (lumped chain)" "$work/lumped/report.md"
# 400 beads reverse mode 5's frequency pairs at its branch point and flutter where the continuum is stable
# (alpha 55.78): the verdict comes with the warning; 1600 beads do not (the sweep's flags: tests/report).
json --alpha 55.78 --mode 5 --model lumped --elements 400 >"$work/reversed.json"
expect "400 beads: the reversed pair is warned" holds '.verdict == "flutter" and any(.warnings[]; test("reverse of the continuum.s order"))' "$work/reversed.json"
json --alpha 55.78 --mode 5 --model lumped >"$work/kept.json"
expect "1600 beads: no pair warning" holds '.verdict == "stable" and all(.warnings[]; test("reverse") | not)' "$work/kept.json"

# A coarse mesh ends (a 16-element sweep of modes 1-5 was reported to hang; measured: 19 s on one thread to
# alpha 60, 43 s to alpha 200; 7 s on two threads since the Krein-gap refinement, over 120 s under
# AddressSanitizer beside other tests): within 600 s, exit 3 naming the states whose statics fail. The state next
# to the branch point lies above the mesh's own alpha_5^h = 55.7391 and converges; the first two uniform
# samples, at 55.97 and 56.21, fail: the amplitude-constrained Newton from the onset start is sensitive
# there to the last bits of the start's scaling (the continuum radius or the start's own, equal to 1e-12,
# reach 55.97 or not), and so does a refinement state between them and the branch point (55.7659), for which
# the statics no longer return a neighbour's shape unchanged (StaticSolver.cpp, forced_step).
limit=600 check "16-element sweep of modes 1-5 ends" 3 "did not converge \(mode 5 at alpha 55\.7659 55\.9701 56\.2072\)" -- \
  stability --3d --modes 1-5 --alpha-max 60 --elements 16 --quiet --no-figures --out "$work/coarse"

# Near the branch points (1e-9 to 1e-3 relative above alpha_n, modes 1-3, both models): a verdict with the
# negative counts of the mode, n - 1 in and n - 1 out of the plane, or exit 3 naming the mode and why;
# never the vertical state's counts (0, 0) from Newton fallen off the branch. 1e-3 above is reached on the
# ANCF cable (measured: its statics give up below 1e-7 for mode 1, 1e-6 for 2, 1e-5 for 3, where alpha's
# rounding or the discrete branch point, up to 5e-7 relative off the continuum's, decide; mode 1's counts are
# the vertical state's, its amplitude is checked by the statics).
for n in 1 2 3; do
  alpha_n=$("$bin" critical --modes 3 --json | jq -r ".[$((n - 1))].alpha")
  for eps in 1e-9 1e-8 1e-7 1e-6 1e-5 1e-4 1e-3; do
    for model in ancf lumped; do
      alpha=$(awk -v a="$alpha_n" -v e="$eps" 'BEGIN { printf "%.17g", a * (1 + e) }')
      "$bin" stability --3d --alpha "$alpha" --mode $n --model $model --json >"$work/near.json" 2>"$work/near.err"
      code=$?
      if [ $code -eq 0 ]; then
        expect "mode $n, $eps above alpha_n, $model: the mode's counts" \
          holds --argjson m $((n - 1)) '.negative_in_plane == $m and .negative_out_of_plane == $m' "$work/near.json"
      else
        expect "mode $n, $eps above alpha_n, $model: exit 3 naming the mode ($code)" \
          test $code -eq 3 -a -n "$(grep -E "^helicoseir: .*mode $n" "$work/near.err")"
      fi
      [ "$eps" = 1e-3 ] && [ $model = ancf ] && expect "mode $n, 1e-3 above alpha_n: reached" test $code -eq 0
    done
  done
done

# Same inputs, same bytes.
json --alpha 20 --mode 2 >"$work/again.json"
expect "json byte-identical" cmp -s "$work/flutter.json" "$work/again.json"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]

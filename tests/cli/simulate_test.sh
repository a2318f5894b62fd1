#!/usr/bin/env bash
# Usage: simulate_test.sh PATH/TO/helicoseir. `simulate` as a hostile user meets it (issue 15, items 5, 11
# and 12): every bad value is exit 2 naming the option, the value and the range; no run is unbounded in
# time or size. Every command runs under `timeout`, so one that hangs again fails instead of blocking.
# Prints one line per failed check and 'N passed, M failed'.
set -u
bin=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
limit=120  # s per command (checks.sh runs each under timeout): ample for the sanitizer build
# shellcheck source=checks.sh
source "$(dirname "${BASH_SOURCE[0]}")/checks.sh"

frames_in() {  # frames_in FILE: number of distinct times in a centerline CSV
  tail -n +2 "$1" | cut -d, -f1 | grep -v '^$' | uniq | wc -l
}

sim=(simulate --omega 12 --mode 2 --no-gif --no-figures --quiet --out "$work/sim")

# Item 5: an empty value was read as 0 (undamped, unperturbed) with exit 0.
check "damping empty" 2 "--damping: '' is not a number.*valid: 0 to 1000 1/s" -- "${sim[@]}" --time 1 --damping ''
check "perturb empty" 2 "--perturb: '' is not a number.*valid: -0.5 to 0.5" -- "${sim[@]}" --time 1 --perturb ''
check "time empty" 2 "--time: '' is not a number.*valid: 0.01 to 1000 s" -- "${sim[@]}" --time ''
check "damping abc" 2 "--damping: 'abc' is not a number" -- "${sim[@]}" --time 1 --damping abc
check "damping negative" 2 "--damping: -1 is out of range; valid: 0 to 1000 1/s" -- "${sim[@]}" --time 1 --damping -1
check "damping too large" 2 "--damping: 1e4 is out of range" -- "${sim[@]}" --time 1 --damping 1e4
check "perturb too large" 2 "--perturb: 0.6 is out of range; valid: -0.5 to 0.5" -- "${sim[@]}" --time 1 --perturb 0.6
check "perturb hex" 2 "--perturb: '0x1p-4' is not a number" -- "${sim[@]}" --time 1 --perturb 0x1p-4
check "elements empty" 2 "--elements: '' is not an integer.*2 to 2000" -- "${sim[@]}" --time 1 --elements ''
check "elements 1e3" 2 "--elements: '1e3' is not an integer" -- "${sim[@]}" --time 1 --elements 1e3
check "elements 1" 2 "--elements: 1 is out of range; valid: an integer from 2 to 2000" -- "${sim[@]}" --time 1 --elements 1
check "mode 0" 2 "--mode: 0 is out of range" -- "${sim[@]}" --time 1 --mode 0
check "density empty" 2 "--density: '' is not a number.*valid: > 0" -- "${sim[@]}" --time 1 --density ''
check "ea empty" 2 "--ea: '' is not a number.*valid: > 0" -- "${sim[@]}" --time 1 --ea ''
check "frame interval empty" 2 "--frame-interval: '' is not a number.*0.01 to 1000 s" -- "${sim[@]}" --time 1 --frame-interval ''
check "frame interval 0" 2 "--frame-interval: 0 is out of range" -- "${sim[@]}" --time 1 --frame-interval 0
expect "nothing written on bad input" test ! -e "$work/sim/summary.json"

# Item 11: runs that never ended (or took minutes) are refused before any work.
check "frame interval 1e300" 2 "--frame-interval: 1e300 is out of range; valid: 0.01 to 1000 s" -- "${sim[@]}" --time 1 --frame-interval 1e300
check "time 1e8" 2 "--time: 1e8 is out of range; valid: 0.01 to 1000 s" -- "${sim[@]}" --time 1e8
check "time 1e309" 2 "--time: 1e309 is out of range" -- "${sim[@]}" --time 1e309
check "density 0" 2 "--density: 0 is out of range; valid: > 0" -- "${sim[@]}" --time 1 --density 0
# --ea means one thing in every command: EA/(mu g l), or EA in N with --density (the paper's 1e5 N by default).
check "stiffness ratio too high" 2 "--ea: EA/\(mu g l\) = 1.02e\+10 \(EA = 100000 N, mu = 1e-06 kg/m.*valid: EA/\(mu g l\) from 10 to 1e9" -- "${sim[@]}" --time 1 --density 1e-6
check "stiffness ratio too low" 2 "--ea: EA/\(mu g l\) = 1.3 .*valid: EA/\(mu g l\) from 10 to 1e9" -- "${sim[@]}" --time 1 --density 7850
check "dimensionless ea too low" 2 "--ea: EA/\(mu g l\) = 5 .*valid: EA/\(mu g l\) from 10 to 1e9" -- "${sim[@]}" --time 1 --ea 5
check "si ea too low" 2 "--ea: EA/\(mu g l\) = 5 \(EA = 7.848 N, mu = 0.16 kg/m" -- "${sim[@]}" --time 1 --ea 7.848 --density 0.16
check "work too large" 2 "--time 1000 s with --elements 2000 needs at least 50000 steps.*valid: steps x elements <= 5e\+06" -- "${sim[@]}" --time 1000 --elements 2000
expect "nothing written on refused work" test ! -e "$work/sim/summary.json"
# Item 12: a NaN in Newton.
check "time 1e-300" 2 "--time: 1e-300 is out of range; valid: 0.01 to 1000 s" -- "${sim[@]}" --time 1e-300
check "time below the minimum" 2 "--time: 0.001 is out of range" -- "${sim[@]}" --time 0.001

# The ranges are stated in --help, with units.
check "help time" 0 "0.01 to 1000 \(required\)" -- simulate --help
check "help damping" 0 "gamma in 1/s, 0 to 1000" -- simulate --help
check "help stiffness" 0 "EA/\(mu g l\) must lie in 10 to 1e9" -- simulate --help

# The shortest run and a frame interval beyond the run: one frame, exit 0.
check "time 0.01" 0 '"time_s": 0.01' -- "${sim[@]}" --time 0.01
check "one frame" 0 '"final_mode"' -- simulate --omega 12 --mode 2 --no-gif --quiet --out "$work/one" --time 0.5 --frame-interval 1000
expect "one frame in frames.csv" test "$(frames_in "$work/one/frames.csv")" -eq 1
expect "trajectory every 0.01 s" test "$(frames_in "$work/one/trajectory.csv")" -eq 51

# The default run keeps every sample (the paper's files are unchanged by the bounds).
check "default 3 s" 0 '"steps": 484' -- "${sim[@]}" --time 3
expect "3 s: 301 trajectory frames" test "$(frames_in "$work/sim/trajectory.csv")" -eq 301
# The timings are apart (timing.json), so two identical runs write the same summary.json byte for byte.
expect "planar: timing.json apart" grep -q '"real_time_factor"' "$work/sim/timing.json"
expect "planar: no timing in summary.json" test "$(grep -c 'seconds\|real_time' "$work/sim/summary.json")" -eq 0
check "default 3 s again" 0 '"steps": 484' -- simulate --omega 12 --mode 2 --no-gif --no-figures --quiet --out "$work/sim_again" --time 3
expect "planar: identical runs, identical summary.json" cmp -s "$work/sim/summary.json" "$work/sim_again/summary.json"

# --time 100 wrote a 68 MB trajectory.csv: now at most 1515 positions of 32 elements, below 12 MB, with a
# note; the history keeps every 0.01 s.
check "time 100" 0 "note: trajectory.csv shows 1429 positions 0.07 s apart" -- simulate --omega 12 --mode 2 --no-gif --no-figures --out "$work/long" --time 100
expect "100 s: trajectory below 12 MB" test "$(stat -c %s "$work/long/trajectory.csv")" -lt 12000000
expect "100 s: 1429 trajectory frames" test "$(frames_in "$work/long/trajectory.csv")" -eq 1429
expect "100 s: at most 201 overlaid frames" test "$(frames_in "$work/long/frames.csv")" -le 201
expect "100 s: history every 0.01 s" test "$(wc -l <"$work/long/history.csv")" -eq 10002

# A run that needs far smaller steps than estimated (a 1e-8 m chain: time unit 3e-5 s) stops at the hard
# cap with exit 3 and says why, instead of running for hours.
check "step cap" 3 "hard cap of 12000 steps.*time unit sqrt\(l/g\) = 3.19e-05" -- simulate --alpha 14.7 --mode 2 --no-gif --no-figures --quiet --out "$work/cap" --time 0.1 --length 1e-8 --ea 1e-3 --density 0.0785 --elements 8

# In space (issue 13): the direction options mean one thing, the timings stay out of summary.json.
check "out-of-plane without 3d" 2 "--out-of-plane is a direction in space: add --3d" -- "${sim[@]}" --time 1 --out-of-plane --perturb 1e-4
check "eigenvector without 3d" 2 "--eigenvector is a direction in space: add --3d" -- "${sim[@]}" --time 1 --eigenvector 2 --perturb 1e-4
check "two directions" 2 "--out-of-plane and --eigenvector 2 are two directions" -- "${sim[@]}" --time 1 --3d --eigenvector 2 --out-of-plane --perturb 1e-4
check "eigenvector 13" 2 "--eigenvector: 13 is out of range" -- "${sim[@]}" --time 1 --3d --eigenvector 13 --perturb 1e-4
check "out-of-plane without perturb" 2 "--out-of-plane needs --perturb EPS with EPS != 0" -- "${sim[@]}" --time 1 --3d --out-of-plane
check "3d undamped run" 0 '"scheme": "midpoint"' -- simulate --omega 12 --mode 2 --no-gif --no-figures --quiet --out "$work/space" --time 1 --elements 8 --3d --damping 0 --perturb 1e-4 --out-of-plane
expect "3d: timing.json apart" grep -q '"real_time_factor"' "$work/space/timing.json"
expect "3d: no timing in summary.json" test "$(grep -c seconds "$work/space/summary.json")" -eq 0
check "3d undamped run again" 0 '"scheme": "midpoint"' -- simulate --omega 12 --mode 2 --no-gif --no-figures --quiet --out "$work/space_again" --time 1 --elements 8 --3d --damping 0 --perturb 1e-4 --out-of-plane
expect "3d: identical runs, identical summary.json" cmp -s "$work/space/summary.json" "$work/space_again/summary.json"
# A weakly damped runaway beyond the midpoint rule's reach hands over to generalized-alpha (exit 0, not 3).
check "3d weakly damped runaway" 0 '"handover_s": 5.8' -- simulate --omega 12 --mode 2 --no-gif --no-figures --quiet --out "$work/space_whip" --time 15 --elements 8 --3d --damping 1 --perturb 1e-3 --out-of-plane
expect "3d: no handover in the undamped run" grep -q '"handover_s": null' "$work/space/summary.json"
expect "3d: history has z" grep -q '^t_s,x_free_m,y_free_m,z_free_m,radius_free_m,energy_J,distance$' "$work/space/history.csv"
check "3d eigenvector start" 0 '"start": "eigenvector 1"' -- simulate --omega 12 --mode 2 --no-gif --no-figures --quiet --out "$work/space1" --time 0.5 --elements 8 --3d --damping 0 --perturb 1e-4
expect "3d: trajectory has z" grep -q '^t_s,p_m,x_m,y_m,z_m$' "$work/space/trajectory.csv"

# --perturb 0 starts exactly at the discrete equilibrium: the first history row has no unstable amplitude and the
# unstable form 2 stays within 1e-9 l of it for 0.3 s; the first trajectory's nodes are the equilibrium's nodes
# as `stability --eigenvectors` writes them for the same chain (EA/(mu g l) from the summary, 8 elements), to
# Newton's tolerance (1e-9 l). Without --perturb (the paper's start, the shooting shape) the amplitude is not 0.
"$bin" simulate --alpha 14.6789 --mode 2 --elements 8 --time 0.3 --perturb 0 --no-gif --no-figures --quiet \
  --out "$work/zero" >"$work/zero.json" 2>/dev/null
expect "perturb 0: summary says 0" grep -q '"perturbation": 0,' "$work/zero.json"
expect "perturb 0: first amplitude exactly 0" test "$(sed -n '2p' "$work/zero/history.csv" | cut -d, -f5)" = 0
expect "perturb 0: stays there to round-off" awk -F, 'NR > 1 { a = $5 < 0 ? -$5 : $5; if (a > 1e-9) bad++ } END { exit bad > 0 }' "$work/zero/history.csv"
ratio=$(sed -n 's/^ *"ea_over_mu_g_l": \([^,]*\),$/\1/p' "$work/zero.json")
"$bin" stability --alpha 14.6789 --mode 2 --elements 8 --ea "$ratio" --eigenvalues 1 --eigenvectors "$work/eq.csv" >/dev/null 2>&1
expect "perturb 0: first trajectory = the equilibrium's nodes" awk -F, '
  FNR == 1 { next }
  NR == FNR { if ($1 == 1) { x[$3 + 0] = $4; y[$3 + 0] = $5 }; next }
  $1 == 0 && ($2 + 0) in x { n++; dx = $3 - x[$2 + 0]; dy = $4 - y[$2 + 0]; if (dx * dx + dy * dy > 1e-18) bad++ }
  END { exit !(n == 9 && bad == 0) }' "$work/eq.csv" "$work/zero/trajectory.csv"
"$bin" simulate --alpha 14.6789 --mode 2 --elements 8 --time 0.05 --no-gif --no-figures --quiet --out "$work/paper" >"$work/paper.json" 2>/dev/null
expect "no --perturb: the paper's start, summary null" grep -q '"perturbation": null,' "$work/paper.json"
expect "no --perturb: the shooting shape, off the equilibrium" test "$(sed -n '2p' "$work/paper/history.csv" | cut -d, -f5)" != 0

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]

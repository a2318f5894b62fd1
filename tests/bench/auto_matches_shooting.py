#!/usr/bin/python3
"""A small version of the AUTO-07p job of analysis/bench (modes 1-2 to alpha = 20) against
`helicoseir critical` and `helicoseir solve`: the branch points and labelled points must agree to the
benchmark's tolerances, so the AUTO problem, its driver and the comparison cannot rot unnoticed.
usage: auto_matches_shooting.py HELICOSEIR_BINARY    (exit 77: AUTO-07p is not installed, test skipped)"""
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "analysis", "bench"))
import benchjob  # noqa: E402

SKIPPED = 77


def main(binary):
    if shutil.which("auto-07p") is None:
        print("auto-07p is not installed (apt-get install auto-07p python3-numpy): skipped")
        return SKIPPED
    job = benchjob.Job(modes=2, alpha_max=20.0, labels=(5, 10, 14.7, 20))
    with tempfile.TemporaryDirectory(prefix="helicoseir-auto-test-") as scratch:
        out = os.path.join(scratch, "auto.json")
        subprocess.run(benchjob.auto_command(job, benchjob.AutoSettings(), scratch, out), check=True,
                       stdout=subprocess.DEVNULL)
        auto_bps, auto_points, auto_specials = benchjob.read_auto(out)
    critical = benchjob.critical_alphas(binary, job.alpha_max)
    ours = [benchjob.solve_point(c) for c in benchjob.solve_commands(binary, job, critical)]
    comparison = benchjob.Comparison(auto_bps, auto_points, auto_specials, critical, ours)
    print("%d branch points (max relative difference %.2g), %d labelled points (%.2g)"
          % (len(auto_bps), comparison.bp_difference, comparison.points, comparison.point_difference))
    for problem in comparison.problems:
        print("FAIL: " + problem)
    return 0 if comparison.agree() else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))

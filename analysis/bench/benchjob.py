"""The diagram job run by both tools, and the comparison of their answers. Shared by analysis/bench/run
(the timed benchmark) and tests/bench (a small version that keeps the AUTO problem honest)."""
import csv
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
QUANTITIES = ("tau_free", "y_free", "t_top", "phi_top_deg")
# Labelled points must agree to POINT_TOLERANCE for the comparison to be at equal accuracy. AUTO locates
# the branch points at alpha > 100 only to a few 1e-7 whatever NTST and EPSS (its location iteration,
# not the discretization, limits it), so they are checked for presence and to BRANCH_POINT_TOLERANCE.
POINT_TOLERANCE = 1e-9
BRANCH_POINT_TOLERANCE = 1e-6


class Job:
    def __init__(self, modes=5, alpha_max=200.0, labels=(2, 5, 10, 14.7, 20, 40.8, 50, 100, 200)):
        self.modes = modes
        self.alpha_max = alpha_max
        self.labels = [float(a) for a in labels]

    def at_option(self):
        return ",".join("%.15g" % a for a in self.labels)


class AutoSettings:
    """NTST, NCOL, EPSL = EPSU, EPSS and DSMAX of every AUTO run in the job."""

    def __init__(self, ntst=40, ncol=7, eps=1e-12, epss=1e-10, dsmax=10.0):
        self.ntst, self.ncol, self.eps, self.epss, self.dsmax = ntst, ncol, eps, epss, dsmax

    def options(self):
        return ["--ntst", str(self.ntst), "--ncol", str(self.ncol), "--eps", repr(self.eps),
                "--epss", repr(self.epss), "--dsmax", repr(self.dsmax)]


def auto_command(job, settings, workdir, out):
    # One thread: AUTO's OpenMP threads spin-wait, which on a loaded two-core machine costs it up to
    # ten times the wall time; helicoseir is single-threaded too. auto_job.py runs on Debian's python3,
    # where AUTO's Python layer and NumPy are installed.
    return ["env", "OMP_NUM_THREADS=1", os.path.join(HERE, "auto_job.py"),
            "--workdir", workdir, "--out", out, "--modes", str(job.modes),
            "--alpha-max", repr(job.alpha_max), "--at", job.at_option()] + settings.options()


def read_auto(out):
    with open(out) as f:
        result = json.load(f)
    for p in result["points"]:
        p["phi_top_deg"] = math.degrees(math.atan(p["t_top"]))
    return result["branch_points"], result["points"], result["mode_branch_specials"]


def auto_fortran_seconds(out):
    with open(out) as f:
        return json.load(f)["fortran_seconds"]


def diagram_command(binary, job, outdir):
    return [binary, "diagram", "--modes", "1-%d" % job.modes, "--alpha-max", repr(job.alpha_max),
            "--at", job.at_option(), "--out", outdir, "--quiet"]


def read_diagram(outdir):
    bps, points = [], []
    with open(os.path.join(outdir, "special_points.csv")) as f:
        for row in csv.DictReader(f):
            if row["type"] == "BP":
                bps.append(float(row["alpha"]))
            elif row["type"] == "UZ" and int(row["mode"]) > 0:
                p = {"mode": int(row["mode"]), "alpha": float(row["alpha"])}
                p.update({q: float(row[q]) for q in QUANTITIES})
                points.append(p)
    return sorted(bps), points


def critical_alphas(binary, alpha_max):
    """The alpha_n below alpha_max; alpha_n ~ (pi (n - 1/4))^2 / 4 bounds how many to ask for."""
    modes = int(2.0 * math.sqrt(alpha_max) / math.pi) + 2
    table = subprocess.run([binary, "critical", "--modes", str(modes), "--json"], capture_output=True,
                           text=True, check=True).stdout
    return [row["alpha"] for row in json.loads(table) if row["alpha"] < alpha_max]


def solve_commands(binary, job, critical):
    """Until `helicoseir diagram` exists: every labelled point from scratch by `helicoseir solve`."""
    return [[binary, "solve", "--alpha", "%.15g" % alpha, "--mode", str(mode), "--json", "--samples", "2"]
            for mode in range(1, job.modes + 1) for alpha in job.labels if alpha > critical[mode - 1]]


def solve_point(command):
    e = json.loads(subprocess.run(command, capture_output=True, text=True, check=True).stdout)
    return {"mode": e["mode"], "alpha": e["alpha"], **{q: e[q] for q in QUANTITIES}}


def relative_difference(a, b):
    return abs(a - b) / max(abs(b), sys.float_info.min)


class Comparison:
    """AUTO's branch points and labelled points against helicoseir's."""

    def __init__(self, auto_bps, auto_points, auto_specials, our_bps, our_points):
        self.problems = []
        # helicoseir finds none on modes 1-5 (no folds there; it looks for branch points on the vertical
        # state only), so AUTO must not either.
        for s in auto_specials:
            self.problems.append("AUTO found a %s on mode %d at alpha = %.10g" % (s["type"], s["mode"], s["alpha"]))
        self.branch_points = len(auto_bps)
        if len(auto_bps) != len(our_bps):
            self.problems.append("AUTO found %d branch points, helicoseir %d" % (len(auto_bps), len(our_bps)))
        self.bp_difference = max((relative_difference(a, b) for a, b in zip(auto_bps, our_bps)), default=0.0)
        if self.bp_difference > BRANCH_POINT_TOLERANCE:
            self.problems.append("the branch points differ by %.2g relative" % self.bp_difference)
        ours = {(p["mode"], round(p["alpha"], 6)): p for p in our_points}
        theirs = {(p["mode"], round(p["alpha"], 6)): p for p in auto_points}
        for key in sorted(set(ours) ^ set(theirs)):
            who = "AUTO" if key in theirs else "helicoseir"
            self.problems.append("only %s has the labelled point mode %d, alpha = %g" % (who, key[0], key[1]))
        for p in auto_points:
            if not p.get("nodes_ok", True):
                self.problems.append("AUTO's mode-%d point at alpha = %g has the wrong node count"
                                     % (p["mode"], p["alpha"]))
        self.point_difference = 0.0
        self.worst = None
        for key in set(ours) & set(theirs):
            for q in QUANTITIES:
                d = relative_difference(theirs[key][q], ours[key][q])
                if d > self.point_difference:
                    self.point_difference, self.worst = d, (key[0], key[1], q)
        self.points = len(set(ours) & set(theirs))
        if self.point_difference > POINT_TOLERANCE:
            self.problems.append("the labelled points differ by %.2g relative (worst: mode %d alpha %g %s)"
                                 % ((self.point_difference,) + self.worst))

    def agree(self):
        return not self.problems

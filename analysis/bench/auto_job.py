#!/usr/bin/python3
"""The helicoseir diagram job in AUTO-07p: the vertical branch to ALPHA_MAX with its branch points, a
branch switch at each of the first MODES of them, every branch continued to ALPHA_MAX with labelled
points (UZ) at the given alpha values. Writes one JSON object (settings, branch points, labelled points,
folds and branch points found on the mode branches, AUTO's run time) to OUT; AUTO's own output goes to
WORKDIR/auto.log.

Runs in WORKDIR (AUTO writes its fort.* files into the current directory); the equations file is
compiled there on the first call, so time the later calls."""
import argparse
import json
from contextlib import contextmanager
import os
import shutil
import sys
import time

import numpy

# Debian's AUTO 0.9.2 Python layer still names numpy.bool, which NumPy 1.24 removed.
if "bool" not in vars(numpy):
    numpy.bool = bool
sys.path.insert(0, os.environ.get("AUTO_DIR", "/usr/lib/auto-07p") + "/python")

HERE = os.path.dirname(os.path.abspath(__file__))
PROBLEM = "helicoseir"


def parse_args():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--workdir", required=True)
    p.add_argument("--out", required=True, help="JSON result file")
    p.add_argument("--modes", type=int, required=True)
    p.add_argument("--alpha-max", type=float, required=True)
    p.add_argument("--at", required=True, help="comma-separated alpha values of the labelled points")
    # Without these, c.helicoseir's values hold.
    p.add_argument("--ntst", type=int)
    p.add_argument("--ncol", type=int)
    p.add_argument("--eps", type=float, help="EPSL = EPSU (Newton tolerances)")
    p.add_argument("--epss", type=float, help="EPSS (special point location)")
    p.add_argument("--dsmax", type=float)
    return p.parse_args()


def prepare(workdir):
    os.makedirs(workdir, exist_ok=True)
    for name in (PROBLEM + ".f90", "c." + PROBLEM):
        target = os.path.join(workdir, name)
        source = os.path.join(HERE, name)
        if not os.path.exists(target) or os.path.getmtime(source) > os.path.getmtime(target):
            shutil.copy2(source, target)


def interior_sign_changes(solution):
    """Sign changes of y on the open interval: the mode is one more."""
    y = numpy.asarray(solution["y"])[:-1]  # the top, where y = 0, excluded
    y = y[numpy.abs(y) > 1e-9 * numpy.abs(y).max()]
    return int(numpy.count_nonzero(numpy.diff(numpy.sign(y)) != 0))


def point_record(solution, mode):
    tau_free = solution["tau_free"]
    sign = 1.0 if tau_free >= 0.0 else -1.0  # report the mirror image with y_free > 0, as helicoseir does
    return {"mode": mode, "alpha": solution["alpha"], "tau_free": sign * tau_free,
            "y_free": sign * solution["y_free"], "t_top": sign * solution["t_top"],
            "nodes_ok": interior_sign_changes(solution) == mode - 1}


@contextmanager
def output_to(log):
    """AUTO's progress and the Fortran runtime's notes go to LOG, at the descriptor level so that AUTO
    still runs its executable without piping it through Python; LOG is shown if the job fails."""
    sys.stdout.flush()
    saved = [os.dup(1), os.dup(2)]
    with open(log, "w") as f:
        os.dup2(f.fileno(), 1)
        os.dup2(f.fileno(), 2)
    try:
        yield
    except BaseException:
        restore(saved)
        with open(log) as f:
            sys.stderr.write(f.read()[-4000:])
        raise
    restore(saved)


def restore(saved):
    sys.stdout.flush()
    for fd, copy in zip((1, 2), saved):
        os.dup2(copy, fd)
        os.close(copy)


def run_job(a):
    given = dict(NTST=a.ntst, NCOL=a.ncol, EPSL=a.eps, EPSU=a.eps, EPSS=a.epss, DSMAX=a.dsmax)
    settings = {key: value for key, value in given.items() if value is not None}
    labels = [float(x) for x in a.at.split(",") if x]
    with output_to("auto.log"):
        import auto  # here: it greets on stdout
        # The vertical branch to alpha_max with all its branch points, as helicoseir traces it.
        vertical = auto.run(e=PROBLEM, c=PROBLEM, RL1=a.alpha_max, **settings)
        bps = [s for s in vertical() if s["TY"] == "BP"]
        points, on_branches = [], []
        for mode, bp in enumerate(bps[: a.modes], start=1):
            # UZSTOP ends the branch exactly at alpha_max; RL1 there would end it at an unlabelled EP.
            branch = auto.run(bp, ISW=-1, RL1=2 * a.alpha_max, UZR={"alpha": labels},
                              UZSTOP={"alpha": a.alpha_max}, **settings)
            points += [point_record(s, mode) for s in branch() if s["TY"] == "UZ"]
            on_branches += [{"mode": mode, "type": s["TY"], "alpha": s["alpha"]}
                            for s in branch() if s["TY"] in ("BP", "LP")]
    return {"settings": settings, "branch_points": [s["alpha"] for s in bps], "points": points,
            "mode_branch_specials": on_branches}


def fortran_seconds(log):
    """Sum of the "Total Time" AUTO's executable reports per run: the job without the Python layer."""
    with open(log) as f:
        return sum(float(line.split()[-1]) for line in f if line.strip().startswith("Total Time"))


def main():
    a = parse_args()
    out = os.path.abspath(a.out)
    prepare(a.workdir)
    os.chdir(a.workdir)
    start = time.perf_counter()
    result = run_job(a)
    result["seconds"] = time.perf_counter() - start
    result["fortran_seconds"] = fortran_seconds("auto.log")
    with open(out, "w") as f:
        json.dump(result, f, indent=1)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""The bifurcation diagram of modes 1-5 with the verdict in space drawn on it, and a data table against
the model, from the helicoseir Python module.

    PYTHONPATH=build/python python3 analysis/python/diagram_and_data.py [--data FILE.csv] [--out FIGURE.png]

Left: y_free against alpha along every branch (helicoseir.diagram), with markers at points of each branch
where helicoseir.stability(space=3) gives the verdict of the chain in space (stable, divergence, flutter).
Right: each row of the data table (default: the shipped analysis/data/example-comparison.csv; the format of
`helicoseir compare --data`) against the model's value, with its residual: alpha_critical rows against
helicoseir.critical() and the branch points the continuation detected; rows at an alpha (tau_free, y_free,
x_free, t_top, phi_top_deg, top_tension) against helicoseir.solve(alpha, mode).
"""
import argparse
import csv
import pathlib

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import helicoseir  # noqa: E402

REPOSITORY = pathlib.Path(__file__).resolve().parents[2]
EXAMPLE_DATA = REPOSITORY / "analysis" / "data" / "example-comparison.csv"
VERDICT_STYLE = {"stable": ("o", "tab:green"), "divergence": ("x", "tab:red"), "flutter": ("^", "tab:orange")}
MODES, ALPHA_MAX, VERDICT_POINTS = 5, 80.0, 5  # verdicts at 5 alphas per branch, evenly inside it


def read_data(path):
    """The rows of a data table in the format of `helicoseir compare --data` (comment lines start with #)."""
    with open(path, newline="") as f:
        lines = [line for line in f if not line.lstrip().startswith("#")]
    return list(csv.DictReader(lines))


def model_value(row, critical, diagram):
    """The model's value for a data row, and the branch point the diagram detected (NaN where none)."""
    mode = int(row["mode"])
    if row["quantity"] == "alpha_critical":
        detected = [p.alpha for p in diagram.special_points if p.type == "BP" and p.mode == mode]
        return critical.alpha[mode - 1], detected[0] if detected else np.nan
    equilibrium = helicoseir.solve(alpha=float(row["alpha"]), mode=mode)
    return getattr(equilibrium, row["quantity"]), np.nan


def draw_diagram(ax, diagram):
    for branch in diagram.branches:
        label = "vertical state" if branch.mode == 0 else f"mode {branch.mode}"
        ax.plot(branch.alpha, branch.y_free, lw=1.2, label=label)
        if branch.mode == 0:
            continue
        low, high = branch.alpha[0], branch.alpha[-1]
        for alpha in np.linspace(low, high, VERDICT_POINTS + 2)[1:-1]:
            state = helicoseir.stability(alpha=alpha, mode=branch.mode, space=3, elements=32)
            marker, color = VERDICT_STYLE[state.verdict]
            ax.plot(alpha, state.y_free, marker, color=color, ms=7, mfc="none" if marker == "o" else color)
    for verdict, (marker, color) in VERDICT_STYLE.items():
        ax.plot([], [], marker, color=color, label=f"in space: {verdict}", ls="none")
    ax.set_xlabel(r"$\alpha = \omega^2 l / g$")
    ax.set_ylabel(r"free-end radius $y_{free} / l$")
    ax.set_title(f"modes 1-{MODES}, verdict of the undamped chain in space")
    ax.legend(fontsize=7, loc="upper left")


def draw_comparison(ax, rows, critical, diagram):
    values = [model_value(r, critical, diagram) for r in rows]
    data = np.array([float(r["value"]) for r in rows])
    model = np.array([v[0] for v in values])
    detected = np.array([v[1] for v in values])
    x = np.arange(len(rows))
    ax.semilogy(x, np.abs(model - data) + 1e-17, "o", label="|model - data| (exact model)")
    ax.semilogy(x, np.abs(detected - data) + 1e-17, "s", mfc="none", label="|detected BP - data| (continuation)")
    ax.set_xticks(x, [f'{r["quantity"]}\nmode {r["mode"]}' for r in rows], fontsize=6)
    ax.set_ylabel("residual")
    ax.set_title(f"{len(rows)} data rows against the model")
    ax.legend(fontsize=7)
    return np.max(np.abs(model - data) / np.abs(data))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default=str(EXAMPLE_DATA), help="data table (compare --data format)")
    parser.add_argument("--out", default="diagram_and_data.png", help="figure file (PNG)")
    args = parser.parse_args()
    rows = read_data(args.data)
    diagram = helicoseir.diagram(modes=(1, MODES), alpha_max=ALPHA_MAX)
    critical = helicoseir.critical(max([MODES] + [int(r["mode"]) for r in rows]))
    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 5))
    draw_diagram(left, diagram)
    worst = draw_comparison(right, rows, critical, diagram)
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    print(f"{args.out}: {len(diagram.branches)} branches, {len(rows)} data rows, largest relative residual {worst:.3g}")


if __name__ == "__main__":
    main()

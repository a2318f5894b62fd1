#!/usr/bin/env python3
"""Writes the synthetic rows of example-comparison.csv (the ones whose source says "synthetic").

They show what `compare` draws for data along the branches: free-end radii of modes 1-3 at a few alpha,
each the model's value (`helicoseir solve`) times (1 + e) with e a Gaussian of standard deviation 1.5%
(Python's random.Random(2026)), rounded to 4 significant digits, with an uncertainty of 2% of the value.
They are not measurements: every such row says so. Usage: make-example-comparison.py HELICOSEIR_BINARY
"""
import json
import random
import subprocess
import sys

POINTS = [(1, 2.0), (1, 4.0), (1, 10.0), (2, 9.0), (2, 14.6789), (2, 30.0), (3, 22.0), (3, 40.7747), (3, 60.0)]


def model_y_free(binary, mode, alpha):
    out = subprocess.run([binary, "solve", "--alpha", repr(alpha), "--mode", str(mode), "--json"],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)["y_free"]


def main():
    binary = sys.argv[1]
    noise = random.Random(2026)
    for mode, alpha in POINTS:
        e = noise.gauss(0.0, 0.015)
        value = float(f"{model_y_free(binary, mode, alpha) * (1 + e):.4g}")
        print(f'"synthetic, not measured: model x (1 {e:+.4f})",{mode},{alpha},y_free,{value},'
              f"{float(f'{0.02 * value:.2g}')}")


if __name__ == "__main__":
    main()

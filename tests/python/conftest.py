"""What the module's tests share: the command-line binary they compare with (HELICOSEIR_BINARY, set by
ctest) and the rule that a number agrees with the command line's to its last printed digit."""
import csv
import json
import os
import subprocess

import pytest


@pytest.fixture(scope="session")
def binary():
    return os.environ["HELICOSEIR_BINARY"]


class Cli:
    def __init__(self, binary):
        self.binary = binary

    def run(self, *args):
        """(exit code, stdout, stderr) of `helicoseir ARGS`."""
        p = subprocess.run([self.binary, *map(str, args)], capture_output=True, text=True, timeout=600)
        return p.returncode, p.stdout, p.stderr

    def json(self, *args):
        code, out, err = self.run(*args, "--json")
        assert code == 0, err
        return json.loads(out)

    def error(self, *args):
        """The exit code and the message of a refused command, without the tool's prefix and the help hint."""
        code, _, err = self.run(*args)
        message = err.strip().splitlines()[-1]
        assert message.startswith("helicoseir: "), err
        return code, message[len("helicoseir: "):].removesuffix(" (see --help)")


@pytest.fixture(scope="session")
def cli(binary):
    return Cli(binary)


def printed(value):
    """`value` as the command line prints it: 15 significant digits (common/Format.hpp), read back."""
    return float(f"{value:.15g}")


def read_csv(path):
    with open(path, newline="") as f:
        return [row for row in csv.DictReader(f) if row and any(row.values())]

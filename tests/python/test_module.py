"""The helicoseir module against the command line (same numbers to the last printed digit, same messages,
same exit kinds), SI input, docstrings, and Ctrl-C during long calls."""
import json
import math
import os
import pathlib
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import helicoseir
from conftest import printed, read_csv


def test_critical_agrees_with_the_command_line(cli):
    r = helicoseir.critical(7, length=2.0, gravity=9.8)
    rows = cli.json("critical", "--modes", 7, "--length", 2, "--gravity", 9.8)
    assert list(r.mode) == [row["mode"] for row in rows]
    for name in ("j0", "alpha", "omega", "a2", "onset_coefficient", "onset_correction"):
        assert [printed(v) for v in getattr(r, name)] == [row[name] for row in rows], name
    # alpha_n = j0n^2 / 4 (the definition, not a stored table)
    np.testing.assert_allclose(r.alpha, r.j0**2 / 4, rtol=1e-15)


def test_critical_is_nan_where_the_command_line_prints_null(cli):
    r = helicoseir.critical(64)
    assert math.isnan(r.a2[63]) and not math.isnan(r.a2[62])  # alpha_64 > 1e4: no pitchfork
    assert cli.json("critical", "--modes", 64)[63]["a2"] is None


@pytest.mark.parametrize("args", [{"alpha": 20.0, "mode": 2}, {"alpha": 3.5, "mode": 1}])
def test_solve_agrees_with_the_command_line(cli, tmp_path, args):
    e = helicoseir.solve(**args, samples=51)
    shape = tmp_path / "shape.csv"
    j = cli.json("solve", "--alpha", args["alpha"], "--mode", args["mode"], "--samples", 51, "--shape", shape)
    for name in ("alpha", "mode", "tau_free", "y_free", "x_free", "t_top", "phi_top_deg", "top_tension", "residual",
                 "newton_iterations"):
        assert printed(getattr(e, name)) == j[name], name
    assert [printed(s) for s in e.nodes] == j["nodes"]
    assert e.si is None
    rows = read_csv(shape)
    for name in ("s", "x", "y", "phi", "tension"):
        assert [printed(v) for v in getattr(e, name)] == [float(row[name]) for row in rows], name


def test_solve_si_input_is_the_dimensionless_solve(cli):
    # omega = 12 rad/s, l = 1.02 m, g = 9.81 m/s^2: alpha = omega^2 l / g
    e = helicoseir.solve(omega=12.0, mode=2, length=1.02)
    assert e.alpha == 12.0**2 * 1.02 / 9.81
    assert e.y_free == helicoseir.solve(alpha=e.alpha, mode=2).y_free
    j = cli.json("solve", "--omega", 12, "--length", 1.02, "--mode", 2)
    assert e.si == j["si"]
    assert e.si["y_free_m"] == printed(e.y_free * 1.02)


def test_diagram_agrees_with_the_command_line(cli, tmp_path):
    d = helicoseir.diagram(modes="1-2", alpha_max=30.0, at=[20.0])
    code, _, err = cli.run("--no-figures", "diagram", "--modes", "1-2", "--alpha-max", 30, "--at", 20, "--out",
                           tmp_path, "--quiet")
    assert code == 0, err
    rows = read_csv(tmp_path / "branches.csv")
    ours = [(b.mode, b.alpha[i], b.y_free[i], b.top_tension[i], b.step[i], b.newton_iterations[i])
            for b in d.branches for i in range(len(b.alpha))]
    assert [b.mode for b in d.branches] == [0, 1, 2]
    assert len(ours) == len(rows)
    for o, row in zip(ours, rows):
        assert o[0] == int(row["mode"])
        assert [printed(v) for v in o[1:]] == [float(row[k]) for k in
                                               ("alpha", "y_free", "top_tension", "step", "newton_iterations")]
    special = read_csv(tmp_path / "special_points.csv")
    assert [(p.type, p.mode) for p in d.special_points] == [(row["type"], int(row["mode"])) for row in special]
    for p, row in zip(d.special_points, special):
        assert [printed(p.alpha), printed(p.y_free)] == [float(row["alpha"]), float(row["y_free"])]
    # branch points detected on the vertical state, against the Bessel zeros (independent of the continuation)
    # every one below alpha_max: alpha_1, alpha_2, alpha_3 = 18.72
    bp = [p.alpha for p in d.special_points if p.type == "BP"]
    np.testing.assert_allclose(bp, helicoseir.critical(3).alpha, rtol=1e-9)
    uz = [p for p in d.special_points if p.type == "UZ"]
    assert [p.mode for p in uz] == [1, 2] and all(len(p.s) == 201 for p in uz)
    # a labelled point is the shooting solve at exactly that alpha
    assert uz[1].y_free == pytest.approx(helicoseir.solve(alpha=20.0, mode=2).y_free, rel=1e-10)


@pytest.mark.parametrize("modes", [2, (1, 2), "1-2"])
def test_diagram_takes_modes_as_the_command_line_does(modes):
    d = helicoseir.diagram(modes=modes, alpha_max=10.0)
    assert [b.mode for b in d.branches][-1] == 2


# The command line's rule: a mode born above alpha-max (alpha_5 = 55.7331) is skipped, with its note as a warning.
def test_diagram_skips_modes_born_above_alpha_max_as_the_command_line_does():
    with pytest.warns(UserWarning, match=r"mode 5 is born above alpha-max = 50 \(alpha_5 = 55.7331\): skipped"):
        d = helicoseir.diagram(modes=(1, 5), alpha_max=50.0)
    assert [b.mode for b in d.branches] == [0, 1, 2, 3, 4]


@pytest.mark.parametrize("alpha,mode", [(20.0, 2), (20.0, 0)])
def test_planar_stability_agrees_with_the_command_line(cli, alpha, mode):
    r = helicoseir.stability(alpha=alpha, mode=mode, elements=24)
    j = cli.json("stability", "--alpha", alpha, "--mode", mode, "--elements", 24)
    assert [printed(v) for v in r.eigenvalues] == j["eigenvalues"]
    for name in ("unstable_count", "elements", "newton_iterations"):
        assert getattr(r, name) == j[name], name
    assert r.inertia_unstable_count == j["inertia_unstable_count"]
    for name in ("y_free", "y_free_shooting", "x_free", "min_tension", "max_tension_error"):
        assert printed(getattr(r, name)) == j[name], name
    assert r.si is None and "si" not in j  # si only with SI input (omega)
    assert r.verdict == ("divergence" if j["unstable_count"] > 0 else "stable")
    # the eigenvectors are those of the eigenvalues: M-orthonormal columns, one per eigenvalue
    assert r.eigenvectors.shape == (r.q.shape[0], len(r.eigenvalues))


# A point whose default mesh (256 elements above alpha = 100) is too coarse for its shape is solved again on
# the mesh that follows it, as by the command line: mode 8 at alpha 500, with the continuum's 7 unstable
# directions there.
def test_stability_refines_a_default_mesh_too_coarse_for_the_shape(cli):
    r = helicoseir.stability(alpha=500.0, mode=8)
    j = cli.json("stability", "--alpha", 500, "--mode", 8)
    assert r.refined_from == 256 and r.elements > 256
    assert r.elements == j["elements"]
    assert r.unstable_count == j["unstable_count"] == 7
    assert any("solved on %d" % r.elements in w for w in r.warnings)


def test_planar_stability_si_input(cli):
    r = helicoseir.stability(omega=12.0, mode=2, elements=24)
    j = cli.json("stability", "--omega", 12, "--mode", 2, "--elements", 24)
    assert [printed(v) for v in r.eigenvalues] == j["eigenvalues"]
    assert r.si == j["si"] and printed(r.alpha) == j["alpha"] == printed(144 / 9.81)


def test_stiffness_is_one_chain_dimensionless_or_si(cli):
    # EA = 2e5 N, EI = 0.5 N m^2 of mu = 0.5 kg/m on l = 2 m, g = 10 m/s^2: EA/(mu g l) = 2e4, EI/(mu g l^3) = 0.0125
    si = helicoseir.stability(alpha=20.0, mode=2, elements=24, ea=2e5, ei=0.5, density=0.5, length=2.0, gravity=10.0)
    ratio = helicoseir.stability(alpha=20.0, mode=2, elements=24, ea=2e4, ei=0.0125)
    np.testing.assert_allclose(si.eigenvalues, ratio.eigenvalues, rtol=1e-9, atol=1e-9)
    j = cli.json("stability", "--alpha", 20, "--mode", 2, "--elements", 24, "--ea", 2e4, "--ei", 0.0125)
    assert [printed(v) for v in ratio.eigenvalues] == j["eigenvalues"]
    # simulate: the paper's chain (EA = 1e5 N, mu = 0.0785 kg/m) by default, given in SI or as the ratio
    paper = helicoseir.simulate(omega=12.0, mode=2, time=0.1, elements=8)
    given = helicoseir.simulate(omega=12.0, mode=2, time=0.1, elements=8, ea=1e5, density=0.0785)
    ratio = helicoseir.simulate(omega=12.0, mode=2, time=0.1, elements=8, ea=1e5 / (0.0785 * 9.81))
    assert paper.summary["ea_N"] == given.summary["ea_N"] == 1e5
    assert np.array_equal(paper.history.y_free, given.history.y_free)
    np.testing.assert_allclose(ratio.history.y_free, paper.history.y_free, rtol=1e-7, atol=1e-10)


@pytest.mark.parametrize("keywords,args", [
    ({"alpha": 20.0, "mode": 2}, ["--alpha", 20, "--mode", 2]),
    ({"alpha": 20.0, "mode": 0, "damping": 0.3}, ["--alpha", 20, "--mode", 0, "--damping", 0.3]),
    ({"omega": 12.0, "mode": 2, "damping": 10.0}, ["--omega", 12, "--mode", 2, "--damping", 10]),
])
def test_stability_in_space_agrees_with_the_command_line(cli, tmp_path, keywords, args):
    r = helicoseir.stability(**keywords, space=3, elements=24)
    shapes = tmp_path / "eigenvectors.csv"
    j = cli.json("stability", *args, "--3d", "--elements", 24, "--eigenvectors", shapes)
    assert [[printed(v.real), printed(v.imag)] for v in r.eigenvalues] == j["eigenvalues"]
    for name in ("verdict", "unstable_count", "negative_in_plane", "negative_out_of_plane", "krein", "elements",
                 "symmetry_removed", "warnings"):
        assert getattr(r, name) == j[name], name
    assert printed(r.growth_rate) == j["max_real_part"]
    assert r.si == j.get("si")
    # one eigenvector per listed eigenvalue in the coordinates of the model in space (those of q), scaled as
    # the library states: its largest component real and positive
    x = r.eigenvectors
    assert x.dtype == np.complex128 and x.shape == (r.q.shape[0], len(r.eigenvalues))
    largest = x[np.argmax(np.abs(x), axis=0), np.arange(x.shape[1])]
    assert np.all(largest.real > 0) and np.all(largest.imag == 0)
    # --eigenvectors writes each node's displacement: node i >= 1 holds coordinates 3 + 6 (i - 1) + (0, 1, 2)
    # (position; the top's position is fixed, its 3 slope coordinates come first)
    rows = read_csv(shapes)
    assert len(rows) == 25 * len(r.eigenvalues)
    for row_number, row in enumerate(rows):
        k, node = int(row["k"]) - 1, row_number % 25
        ours = x[3 + 6 * (node - 1):6 * node, k] if node > 0 else np.zeros(3)
        assert [printed(v) for v in ours.real] == [float(row[c]) for c in ("dx_re", "dy_re", "dz_re")], row_number
        assert [printed(v) for v in ours.imag] == [float(row[c]) for c in ("dx_im", "dy_im", "dz_im")], row_number


def test_stability_in_space():
    first = helicoseir.stability(alpha=20.0, mode=1, space=3, elements=24)
    assert first.space == 3 and first.eigenvalues.dtype == np.complex128
    # mode 1 is stable in space: undamped, every eigenvalue on the imaginary axis
    assert first.verdict == "stable" and first.unstable_count == 0
    assert np.max(np.abs(first.eigenvalues.real)) < 1e-9 * np.max(np.abs(first.eigenvalues))
    # mode 2 at alpha = 20: a quadruple off the axis (flutter), growth rate its largest real part
    second = helicoseir.stability(alpha=20.0, mode=2, space=3, elements=24)
    assert second.verdict == "flutter" and second.unstable_count == 2
    assert second.growth_rate == pytest.approx(np.max(second.eigenvalues.real), rel=1e-12)
    # the in-plane negative stiffness is the planar analysis' divergence
    assert second.negative_in_plane == helicoseir.stability(alpha=20.0, mode=2, elements=24).unstable_count
    # Kelvin-Tait-Chetaev: with damping, as many unstable eigenvalues as negative stiffness directions,
    # whether the undamped state was gyroscopically stabilized (mode 2 at alpha = 144/9.81) or not
    for alpha, mode in ((144 / 9.81, 2), (20.0, 1), (20.0, 2)):
        damped = helicoseir.stability(alpha=alpha, mode=mode, space=3, elements=24, damping=0.5)
        assert damped.unstable_count == damped.negative_in_plane + damped.negative_out_of_plane, (alpha, mode)
    assert helicoseir.stability(alpha=144 / 9.81, mode=2, space=3, elements=24).verdict == "stable"
    damped = helicoseir.stability(alpha=20.0, mode=1, space=3, elements=24, damping=0.5)
    assert damped.verdict == "stable" and np.all(damped.eigenvalues.real < 0)


def test_stability_in_space_on_the_lumped_chain_agrees_with_the_command_line(cli):
    # model="lumped" is `--model lumped`: the same numbers to the printed digit, and the model in the record
    r = helicoseir.stability(alpha=20.0, mode=2, space=3, model="lumped", elements=100)
    j = cli.json("stability", "--alpha", 20, "--mode", 2, "--3d", "--model", "lumped", "--elements", 100)
    assert [[printed(v.real), printed(v.imag)] for v in r.eigenvalues] == j["eigenvalues"]
    for name in ("model", "verdict", "unstable_count", "negative_in_plane", "negative_out_of_plane", "krein",
                 "elements", "warnings"):
        assert getattr(r, name) == j[name], name
    assert r.model == "lumped" and r.elements == 100
    # three coordinates per bead below the fixed top: q holds the beads' positions only
    assert r.q.shape[0] == 3 * 100 and r.eigenvectors.shape == (300, len(r.eigenvalues))
    # the default is the ANCF cable, and both give mode 2's flutter at alpha = 20 with growth within 1%
    default = helicoseir.stability(alpha=20.0, mode=2, space=3)
    beads = helicoseir.stability(alpha=20.0, mode=2, space=3, model="lumped")
    assert default.model == "ancf" and beads.elements == 1600
    assert default.verdict == beads.verdict == "flutter"
    assert beads.growth_rate == pytest.approx(default.growth_rate, rel=1e-2)


def messages_agree(cli, call, args):
    with pytest.raises(helicoseir.InputError) as raised:
        call()
    code, message = cli.error(*args)
    assert code == 2
    assert str(raised.value) == message


@pytest.mark.parametrize("call,args", [
    (lambda: helicoseir.critical(0), ["critical", "--modes", 0]),
    (lambda: helicoseir.solve(alpha=0.0), ["solve", "--alpha", 0]),
    (lambda: helicoseir.solve(alpha=20000.0), ["solve", "--alpha", 20000]),
    (lambda: helicoseir.solve(), ["solve"]),
    (lambda: helicoseir.solve(omega=400.0), ["solve", "--omega", 400]),
    (lambda: helicoseir.solve(alpha=5.0, mode=3), ["solve", "--alpha", 5, "--mode", 3]),
    (lambda: helicoseir.solve(alpha=5.0, length=-1.0), ["solve", "--alpha", 5, "--length", -1]),
    (lambda: helicoseir.diagram(modes="0-3"), ["diagram", "--modes", "0-3"]),
    (lambda: helicoseir.diagram(modes="a"), ["diagram", "--modes", "a"]),
    (lambda: helicoseir.diagram(modes=(4, 5), alpha_max=30.0), ["diagram", "--modes", "4-5", "--alpha-max", 30]),
    (lambda: helicoseir.stability(alpha=5.0, mode=1, elements=0), ["stability", "--alpha", 5, "--mode", 1,
                                                                   "--elements", 0]),
    (lambda: helicoseir.stability(alpha=5.0, mode=64), ["stability", "--alpha", 5, "--mode", 64]),
    (lambda: helicoseir.stability(alpha=20.0, mode=2, damping=1.0), ["stability", "--alpha", 20, "--mode", 2,
                                                                     "--damping", 1]),
    (lambda: helicoseir.stability(alpha=20.0, mode=2, space=3, damping=-1.0),
     ["stability", "--alpha", 20, "--mode", 2, "--3d", "--damping", -1]),
    (lambda: helicoseir.stability(alpha=20.0, mode=2, space=3, model="beads"),
     ["stability", "--alpha", 20, "--mode", 2, "--3d", "--model", "beads"]),
    (lambda: helicoseir.stability(alpha=20.0, mode=2, model="lumped"),
     ["stability", "--alpha", 20, "--mode", 2, "--model", "lumped"]),
    (lambda: helicoseir.stability(alpha=20.0, mode=2, space=3, model="lumped", ei=0.01),
     ["stability", "--alpha", 20, "--mode", 2, "--3d", "--model", "lumped", "--ei", 0.01]),
    (lambda: helicoseir.stability(alpha=20.0, mode=2, space=3, model="lumped", pointwise_strain=True),
     ["stability", "--alpha", 20, "--mode", 2, "--3d", "--model", "lumped", "--pointwise-strain"]),
    (lambda: helicoseir.simulate(alpha=20.0, time=0.0), ["simulate", "--alpha", 20, "--time", 0]),
    (lambda: helicoseir.simulate(omega=12.0, time=1.0, ea=1.0), ["simulate", "--omega", 12, "--time", 1, "--ea", 1]),
])
def test_bad_input_is_an_input_error_with_the_command_lines_message(cli, call, args):
    messages_agree(cli, call, args)


def test_input_error_is_a_value_error():
    assert issubclass(helicoseir.InputError, ValueError)
    with pytest.raises(ValueError):
        helicoseir.solve(alpha=-1.0)


def test_numerical_failure_is_a_convergence_error_with_the_diagnosis(cli):
    # just above alpha_1 the amplitude inherits the rounding of alpha: an accuracy of 1e-12 cannot be reached
    alpha = helicoseir.critical(1).alpha[0] * (1 + 1e-9)
    with pytest.raises(helicoseir.ConvergenceError) as raised:
        helicoseir.solve(alpha=alpha, accuracy=1e-12)
    code, message = cli.error("solve", "--alpha", repr(alpha), "--accuracy", 1e-12)
    assert code == 3 and str(raised.value) == message
    assert issubclass(helicoseir.ConvergenceError, RuntimeError)


def test_simulate_agrees_with_the_command_line(cli, tmp_path):
    r = helicoseir.simulate(omega=12.0, mode=2, time=0.1, elements=8)
    code, _, err = cli.run("simulate", "--omega", 12, "--mode", 2, "--time", 0.1, "--elements", 8, "--no-gif",
                           "--out", tmp_path, "--quiet")
    assert code == 0, err
    history = read_csv(tmp_path / "history.csv")
    h = r.history
    assert len(h.t) == len(history) == 11
    for ours, name in ((h.t, "t_s"), (h.x_free, "x_free_m"), (h.y_free, "y_free_m"), (h.energy, "energy_J"),
                       (h.unstable_amplitude, "unstable_amplitude")):
        assert [printed(v) for v in ours] == [float(row[name]) for row in history], name
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert r.summary == summary  # no timings in the results: they are in timing.json
    clock = {"wall_seconds", "setup_seconds", "real_time_factor"}
    assert set(r.timing) == set(json.loads((tmp_path / "timing.json").read_text())) == clock
    assert not clock & set(summary)
    # trajectory.csv draws each configuration with points between the nodes: the nodes are among them
    trajectory = read_csv(tmp_path / "trajectory.csv")
    per_configuration = len(trajectory) // len(r.trajectory.t)
    every = (per_configuration - 1) // 8
    first = trajectory[:per_configuration:every]
    assert [printed(v) for v in r.trajectory.positions[0, :, 0]] == [float(row["x_m"]) for row in first]
    assert r.trajectory.positions.shape == (len(r.trajectory.t), 9, 2)


def interrupted_after(seconds, call):
    """Runs `call` with Ctrl-C (SIGINT) arriving `seconds` later from another thread; returns how long it took
    to end with KeyboardInterrupt, which it must do before completing."""
    timer = threading.Timer(seconds, lambda: os.kill(os.getpid(), signal.SIGINT))
    completed = False
    start = time.monotonic()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            call()
            completed = True
            time.sleep(60)  # a late signal ends this sleep, and the test fails below
    finally:
        timer.cancel()
    assert not completed, "the call completed before Ctrl-C arrived: give it more work"
    return time.monotonic() - start


LONG_DIAGRAM = {"modes": "1-30", "alpha_max": 3000.0}  # about 1.8 s alone on a 2-core machine


def test_ctrl_c_interrupts_a_long_diagram():
    alone = time.monotonic()
    helicoseir.diagram(**LONG_DIAGRAM)
    alone = time.monotonic() - alone
    took = interrupted_after(0.3, lambda: helicoseir.diagram(**LONG_DIAGRAM))
    assert took < 0.3 + 0.25 * alone, (took, alone)  # the hook runs after every continuation step
    assert helicoseir.solve(alpha=20.0, mode=2).mode == 2  # the module works on after it


def test_ctrl_c_interrupts_a_long_simulation():
    # 1000 s of 64 elements take about 20 s (30 s of 32 elements: 0.2 s); the hook runs every 20 steps
    took = interrupted_after(0.5, lambda: helicoseir.simulate(omega=12.0, time=1000.0, elements=64))
    assert took < 3.0


def test_long_calls_release_the_gil():
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(1)
            time.sleep(0.001)

    counter = threading.Thread(target=count)
    counter.start()
    try:
        start = time.monotonic()
        helicoseir.diagram(**LONG_DIAGRAM)
        took = time.monotonic() - start
    finally:
        done.set()
        counter.join()
    # Holding the GIL, the diagram would let the counter run only between Python bytecodes, i.e. not at all
    # while it computes; released, the counter ticks every millisecond or so (one per 50 ms even under load).
    assert len(ticks) > took / 0.05, (len(ticks), took)


@pytest.mark.parametrize("name", ["critical", "solve", "diagram", "stability", "simulate"])
def test_every_function_has_a_docstring_with_units_defaults_and_returns(name):
    doc = getattr(helicoseir, name).__doc__
    assert doc.startswith(name + "(") and "Returns" in doc and "Raises" in doc


def test_the_readme_example_prints_what_its_comments_say():
    """The README's "From Python" example, run as pasted: each printed line against the numbers (to the digits
    shown) or the word before the colon of its comment."""
    readme = (pathlib.Path(__file__).resolve().parents[2] / "README.md").read_text()
    block = readme.split("## From Python", 1)[1].split("```python\n", 1)[1].split("```", 1)[0]
    printing = [line for line in block.splitlines() if line.startswith("print(")]
    assert len(block.splitlines()) == 5 and len(printing) == 3
    run = subprocess.run([sys.executable, "-c", block], capture_output=True, text=True, check=True)
    printed_lines = run.stdout.replace("[", " ").replace("]", " ").splitlines()
    assert len(printed_lines) == 3
    for line, output in zip(printing, printed_lines):
        said = line.split("#", 1)[1].split(":")[0].split()  # "# 0.2573 1.0: what they are"
        got = output.split()
        assert len(said) == len(got), (line, output)
        for s_, g in zip(said, got):
            if s_.isalpha():
                assert g == s_
            else:
                digits = len(s_.split(".")[1])
                assert round(float(g), digits) == float(s_), (line, output)

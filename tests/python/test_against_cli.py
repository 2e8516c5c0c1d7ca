"""The module returns the CLI's documents: every file of cases/ through both, compared field by
field (only the timing fields may differ), then the keyword overrides against the CLI's options
and the NumPy columns against the CLI's own CSV output."""
import csv
import io
import math
import warnings

import numpy as np
import pytest

from conftest import CASES, SOURCE, command_of, load, without_timing

SECTION5 = SOURCE / "cases" / "curve-section5.json"
ADHESIVE = SOURCE / "cases" / "collide-adhesive.json"
STICKING = SOURCE / "cases" / "sweep-sticking.json"
NOISY = SOURCE / "cases" / "fit-noisy.json"


def call(lc, command, doc, **keywords):
    with warnings.catch_warnings():  # a fit's warnings are compared as the result's "warnings"
        warnings.simplefilter("ignore", lc.FitWarning)
        return getattr(lc, command)(doc, **keywords)


@pytest.mark.parametrize("path", CASES, ids=lambda p: p.name)
def test_every_case_gives_the_cli_document(cli, lc, path):
    command = command_of(path)
    expected = cli.json(command, path)
    got = call(lc, command, load(path))
    assert without_timing(got) == without_timing(expected)


@pytest.mark.parametrize("path", [SECTION5, ADHESIVE, STICKING, NOISY], ids=lambda p: p.name)
def test_a_file_name_reads_like_the_cli(cli, lc, path):
    command = command_of(path)
    assert without_timing(call(lc, command, str(path))) == without_timing(cli.json(command, path))
    assert without_timing(call(lc, command, path)) == without_timing(cli.json(command, path))  # os.PathLike


def test_fit_warnings_are_python_warnings(lc):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        result = lc.fit(load(SOURCE / "cases" / "fit-sticking-window.json"))
    issued = [str(w.message) for w in caught if issubclass(w.category, lc.FitWarning)]
    assert issued == result["warnings"]


def test_solver_keywords_are_the_cli_options(cli, lc):
    expected = cli.json("collide", ADHESIVE, "--method", "rk8pd", "--rel-tol", "1e-8", "--abs-tol", "1e-13")
    got = lc.collide(load(ADHESIVE), method="rk8pd", rel_tol=1e-8, abs_tol=1e-13)
    assert without_timing(got) == without_timing(expected)
    assert got["solver"]["method"] == "rk8pd"  # the override took effect (the case asks for auto)
    assert got["configuration"]["solver"] == {"method": "rk8pd", "rel_tol": 1e-8, "abs_tol": 1e-13}


def test_sweep_threads_and_events_are_the_cli_options(cli, lc):
    expected = cli.json("sweep", STICKING, "--threads", "1", "--events", "--method", "verlet")
    got = lc.sweep(load(STICKING), threads=1, events=True, method="verlet")
    assert without_timing(got) == without_timing(expected)
    assert all("events" in p for p in got["points"])


def test_fit_keywords_are_the_cli_options(cli, lc):
    expected = cli.json("fit", NOISY, "--algorithm", "sbplx", "--seed", "3", "--max-evaluations", "300")
    got = call(lc, "fit", load(NOISY), algorithm="sbplx", seed=3, max_evaluations=300)
    assert without_timing(got) == without_timing(expected)
    assert got["optimizer"]["max_evaluations"] == 300 and got["optimizer"]["seed"] == 3


def test_synth_keywords_are_the_cli_options(cli, lc):
    spec = SOURCE / "cases" / "fit-noisy.synth.json"
    expected = cli.json("synth", spec, "--noise", "off", "--seed", "7")
    assert lc.synth(load(spec), noise=False, seed=7) == expected


def test_dense_curve_points_are_the_cli_points(cli, lc):
    got = lc.curve(load(SECTION5), points=7)
    assert without_timing(got) == without_timing(cli.json("curve", SECTION5, "--points", "7"))
    arrays = got["arrays"]
    for name, rows in (("vertices", got["vertices"]), ("points", got["points"])):
        for field in ("overlap", "force", "f_hys"):
            assert arrays[name][field].tolist() == [r[field] for r in rows]
        assert arrays[name]["branch"].tolist() == [r["branch"] for r in rows]
    assert arrays["vertices"]["kind"].tolist() == [r["kind"] for r in got["vertices"]]
    assert arrays["vertices"]["delta_max"].tolist() == [r["delta_max"] for r in got["vertices"]]


def csv_rows(text):
    # CSV headers carry units ("velocity [m/s]"): the column name is the part before them.
    return [{k.split(" [")[0]: v for k, v in row.items()} for row in csv.DictReader(io.StringIO(text))]


def test_sweep_columns_are_the_cli_csv(cli, lc):
    got = lc.sweep(load(STICKING))
    rows = csv_rows(cli.run("sweep", STICKING, "--csv", "-q").stdout)
    arrays = got["arrays"]
    assert len(rows) == len(got["points"]) == arrays["velocity"].size
    for field in ("velocity", "restitution", "max_overlap", "max_force", "residual_overlap", "exit_velocity"):
        assert arrays[field].tolist() == [float(r[field]) if r[field] != "" else math.nan for r in rows], field
    assert arrays["stuck"].tolist() == [r["stuck"] == "1" for r in rows]
    # contact_time: NaN in the column where the document has null (stuck points)
    for t, p in zip(arrays["contact_time"], got["points"]):
        assert (math.isnan(t) and p["contact_time"] is None) or t == p["contact_time"]
    assert arrays["stuck"].any() and not arrays["stuck"].all()  # the case has a sticking window


def test_collision_trajectory_is_the_cli_csv(cli, lc):
    got = lc.collide(load(ADHESIVE), trajectory=True)
    rows = csv_rows(cli.run("collide", ADHESIVE, "--csv", "-q").stdout)
    t = got["arrays"]["trajectory"]
    assert len(rows) > 10 and t["t"].size == len(rows)
    for field in ("t", "overlap", "rate", "force"):
        assert t[field].tolist() == [float(r[field]) for r in rows], field
    assert t["branch"].tolist() == [r["branch"] for r in rows]
    # the trajectory does not change the document
    assert without_timing(got) == without_timing(cli.json("collide", ADHESIVE))
    assert "arrays" not in lc.collide(load(ADHESIVE))


def test_restitution_fast_path_equals_the_sweep(lc):
    case = load(STICKING)
    swept = lc.sweep(case)
    v = swept["arrays"]["velocity"]
    e = lc.restitution(case, v)
    assert np.array_equal(e, swept["arrays"]["restitution"])
    assert (e[swept["arrays"]["stuck"]] == 0).all()  # stuck impacts give 0 (docs/python.md)

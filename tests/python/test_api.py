"""The module's surface: version, parameter table, signatures of the public functions."""
import inspect

from conftest import SOURCE, load


def test_version_is_the_cli_version(cli, lc):
    assert cli.run("--version").stdout.strip() == f"ludingcal {lc.__version__}"


def test_params_are_the_cli_table(cli, lc):
    lines = cli.run("params").stdout.strip().splitlines()[2:]  # past the header and the rule
    rows = [[cell.strip() for cell in line.strip("|").split(" | ")] for line in lines]
    got = [[p["name"], p["symbol"], p["unit"], p["restriction"], p["doc"]] for p in lc.params()]
    assert got == rows
    assert any(p["name"] == "elasticStiffness" for p in lc.params())


def test_public_functions():
    import ludingcal
    for name in ("curve", "collide", "sweep", "fit", "synth", "export", "params", "restitution"):
        assert callable(getattr(ludingcal, name)), name
        assert getattr(ludingcal, name).__doc__, name
    assert issubclass(ludingcal.InputError, ValueError)


def test_fit_passes_its_keywords_through(lc):
    assert "algorithm" in lc._core.fit.__doc__ and "max_evaluations" in lc._core.fit.__doc__
    assert inspect.signature(lc.fit).parameters["target"].kind == inspect.Parameter.POSITIONAL_OR_KEYWORD


def test_results_are_fresh_objects(lc):
    case = load(SOURCE / "cases" / "collide-adhesive.json")
    a = lc.collide(case)
    a["restitution"] = -1.0
    assert lc.collide(case)["restitution"] != -1.0
    assert case == load(SOURCE / "cases" / "collide-adhesive.json")  # the input dict is not modified

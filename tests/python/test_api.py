"""The module's surface: version, parameter table, signatures of the public functions."""
import inspect

from conftest import SOURCE, load


def test_version_is_the_cli_version(cli, lc):
    assert cli.run("--version").stdout.strip() == f"ludingcal {lc.__version__}"


def test_params_are_the_cli_table(cli, lc):
    # `ludingcal params`: | contact key | symbol | unit | restriction | default | fit `free` | meaning |
    lines = [l for l in cli.run("params").stdout.splitlines() if l.startswith("| ") and not l.startswith("| contact key")]
    rows = [[cell.strip() for cell in line.strip().strip("|").split(" | ")] for line in lines]
    table = lc.params()
    assert len(table) == len(rows) > 0
    for p, row in zip(table, rows):
        key = p["name"] + (f" or {p['symbol']} (absolute)" if p["symbol_in_contact"] else "")
        assert [key, p["symbol"], p["unit"], p["restriction"], p["doc"]] == [row[0], row[1], row[2], row[3], row[6]]
        assert p["fit_free"] in ("yes", "no", "later")
    assert any(p["name"] == "elasticStiffness" and p["default"] is None for p in table)  # required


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

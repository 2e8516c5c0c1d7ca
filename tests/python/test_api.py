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


def test_functions_and_options_are_the_command_table(cli, lc):
    # One table (src/app/table.cpp) builds both front ends: each row shown in Python is a function
    # whose parameters are the row's Python options; each command-line option is in its --help.
    rows = lc._core.commands()
    assert {r["name"] for r in rows} >= {"curve", "collide", "sweep", "fit", "synth", "export", "params"}
    for row in rows:
        help_text = cli.run(row["name"], "--help").stdout
        for o in row["options"]:
            if o["cli"]:
                assert o["cli"].split(",")[-1] in help_text, (row["name"], o)
            if o["range"]:
                lo, hi = o["range"]
                assert f"[{lo}, {hi}]" in help_text or not o["cli"], (row["name"], o)
        if not row["python"]:
            assert not hasattr(lc._core, row["name"]), row["name"]
            continue
        params = list(inspect.signature(getattr(lc._core, row["name"])).parameters)
        expected = [o["python"] for o in row["options"] if o["python"]]
        assert params[-len(expected):] == expected if expected else True, (row["name"], params)


def test_unknown_and_repeated_keywords_are_type_errors(lc):
    import pytest
    case = load(SOURCE / "cases" / "sweep-sticking.json")
    with pytest.raises(TypeError, match="unexpected keyword argument 'thread'"):
        lc.sweep(case, thread=1)
    with pytest.raises(TypeError, match="multiple values for argument 'threads'"):
        lc.sweep(case, 1, threads=1)
    with pytest.raises(TypeError, match="missing required argument 'code'"):
        lc.export(load(SOURCE / "cases" / "collide-adhesive.json"))

"""Invalid input raises InputError (a ValueError) whose message is the CLI's: the malformed-input
corpora of tests/io and tests/fit through both, as file names and as dicts; then what only a
dict can get wrong (types JSON has not, NaN, cycles) and the keyword arguments."""
import json
import math

import numpy as np
import pytest

from conftest import SOURCE, load

CURVE_CORPUS = SOURCE / "tests" / "io" / "malformed"
FIT_CORPUS = SOURCE / "tests" / "fit" / "malformed"
ADHESIVE = SOURCE / "cases" / "collide-adhesive.json"


def corpus(directory):
    files = []
    for line in (directory / "expected.tsv").read_text().splitlines():
        if line and not line.startswith("#"):
            files.append(directory / line.split("\t")[0])
    return files


def strict_load(path):
    """The file as a dict when a dict can say the same (strict JSON, no duplicate keys, no
    overflow), else None: the file name form covers those."""
    def no_duplicates(pairs):
        keys = [k for k, _ in pairs]
        if len(keys) != len(set(keys)):
            raise ValueError("duplicate key")
        return dict(pairs)

    def no_constant(name):
        raise ValueError(name)

    def finite(text):  # 1e999: an overflow to the CLI's reader, inf to Python's
        if not math.isfinite(float(text)):
            raise ValueError(text)
        return float(text)
    try:
        return json.loads(path.read_text(), object_pairs_hook=no_duplicates, parse_constant=no_constant,
                          parse_float=finite)
    except (ValueError, UnicodeDecodeError):
        return None


def check(cli, function, command, path):
    expected = cli.error(command, path)
    with pytest.raises(ValueError) as by_name:
        function(str(path))
    assert str(by_name.value) == expected
    doc = strict_load(path)
    if doc is not None:  # the same document as a dict: the same message, without " (in FILE)"
        with pytest.raises(ValueError) as by_dict:
            function(doc)
        assert str(by_dict.value) == expected.replace(f" (in {path})", "").replace(f" in {path}", "")


@pytest.mark.parametrize("path", corpus(CURVE_CORPUS), ids=lambda p: p.name)
def test_malformed_case_gives_the_cli_message(cli, lc, path):
    check(cli, lc.curve, "curve", path)


@pytest.mark.parametrize("path", corpus(FIT_CORPUS), ids=lambda p: p.name)
def test_malformed_target_gives_the_cli_message(cli, lc, path):
    check(cli, lc.fit, "fit", path)


def test_input_error_is_a_value_error_with_the_path(lc):
    case = load(ADHESIVE)
    case["impact"]["velocity"] = -1
    with pytest.raises(lc.InputError) as e:
        lc.collide(case)
    assert isinstance(e.value, ValueError)
    assert e.value.path == "impact.velocity"
    assert str(e.value).startswith("impact.velocity: ") and "-1" in str(e.value)


def test_unknown_method_keyword_gives_the_cli_message(cli, lc):
    expected = cli.error("collide", ADHESIVE, "--method", "rk9")
    with pytest.raises(lc.InputError) as e:
        lc.collide(load(ADHESIVE), method="rk9")
    assert str(e.value) == expected
    with pytest.raises(lc.InputError, match="solver.rel_tol"):
        lc.collide(load(ADHESIVE), rel_tol=2.0)


@pytest.mark.parametrize("value, message", [
    (float("nan"), "contact.elasticStiffness: must be finite, got nan"),
    (float("inf"), "contact.elasticStiffness: must be finite, got inf"),
    ({1, 2}, "contact.elasticStiffness: a set cannot be written as JSON"),
    (b"100", "contact.elasticStiffness: a bytes cannot be written as JSON"),
])
def test_values_json_cannot_hold_are_refused_with_their_path(lc, value, message):
    case = load(ADHESIVE)
    case["contact"]["elasticStiffness"] = value
    with pytest.raises(lc.InputError) as e:
        lc.collide(case)
    assert str(e.value).startswith(message)


def test_non_string_keys_and_cycles_are_refused(lc):
    case = load(ADHESIVE)
    case["contact"][3] = 1.0
    with pytest.raises(lc.InputError, match=r"^contact: keys must be strings, got 3"):
        lc.collide(case)
    loop = []
    loop.append(loop)
    case = load(ADHESIVE)
    case["description"] = loop
    with pytest.raises(lc.InputError, match=r"^description(\[0\])+: nested deeper than 64 levels"):
        lc.collide(case)


def test_numpy_values_in_a_document_are_their_python_values(lc):
    case = load(ADHESIVE)
    plain = lc.collide(case)
    case["impact"]["velocity"] = np.float64(case["impact"]["velocity"])
    case["bodies"][0]["density"] = np.int64(case["bodies"][0]["density"])  # an int in the file
    assert lc.collide(case)["restitution"] == plain["restitution"]
    sweep = load(SOURCE / "cases" / "sweep-sticking.json")
    velocities = lc.sweep(sweep)["arrays"]["velocity"]
    sweep["sweep"]["velocities"] = velocities  # an ndarray where the file has a list
    assert lc.sweep(sweep)["arrays"]["restitution"].tolist() == lc.restitution(sweep, velocities).tolist()


def test_a_document_must_be_a_dict_or_a_file(lc):
    with pytest.raises(lc.InputError, match=r"^\(top level\): must be an object, got \[1,2\]"):
        lc.collide([1, 2])
    with pytest.raises(lc.InputError, match="cannot read /nonexistent/case.json"):
        lc.collide("/nonexistent/case.json")


def test_keyword_ranges_are_the_cli_ranges(lc):
    with pytest.raises(ValueError, match="threads: must be >= 1"):
        lc.sweep(load(SOURCE / "cases" / "sweep-sticking.json"), threads=0)
    with pytest.raises(ValueError, match=r"points: must be in \[0, 100000\]"):
        lc.curve(load(SOURCE / "cases" / "curve-section5.json"), points=-1)
    with pytest.raises(ValueError, match=r"max_evaluations: must be in \[10, 100000000\]"):
        lc.fit(load(SOURCE / "cases" / "fit-noisy.json"), max_evaluations=5)


def test_restitution_velocities_are_checked_like_a_sweep(cli, lc, tmp_path):
    case = load(ADHESIVE)
    with pytest.raises(lc.InputError, match=r"^velocities\[1\]: must be finite, got nan"):
        lc.restitution(case, [0.5, math.nan])
    swept = dict(case, sweep={"velocities": [0.5, -0.5]})
    (tmp_path / "case.json").write_text(json.dumps(swept))
    expected = cli.error("sweep", tmp_path / "case.json")  # sweep.velocities[1]: ... (in FILE)
    with pytest.raises(lc.InputError) as e:
        lc.restitution(case, [0.5, -0.5])
    assert "sweep." + str(e.value) + f" (in {tmp_path / 'case.json'})" == expected
    with pytest.raises(ValueError, match="velocities: must be one-dimensional"):
        lc.restitution(case, np.ones((2, 2)))


def test_export_is_the_cli_export_or_refused_clearly(cli, lc, tmp_path):
    if not lc._core._export_available:
        # The DEM-code export (issue 10) is not in this build's library: a clear refusal, not a stub.
        with pytest.raises(NotImplementedError, match="no DEM-code export"):
            lc.export(load(ADHESIVE), "yade")
        return
    r = cli.run("export", ADHESIVE, "--to", "yade")
    assert r.returncode == 0, r.stderr
    assert lc.export(load(ADHESIVE), "yade") == r.stdout

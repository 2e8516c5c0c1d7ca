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
    with pytest.raises(lc.InputError, match=r"^description(\[0\])+: nesting deeper than 32 levels"):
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


def test_keyword_ranges_are_the_cli_ranges(cli, lc):
    # One declaration (the command table, src/app/table.cpp): the CLI refuses with the same words.
    refused = cli.run("sweep", str(SOURCE / "cases" / "sweep-sticking.json"), "--threads", "300")
    assert refused.returncode == 2 and "--threads: must be an integer in [0, 256] (0 or None: all cores), got 300" in refused.stderr
    with pytest.raises(ValueError, match=r"^threads: must be an integer in \[0, 256\] \(0 or None: all cores\), got 300"):
        lc.sweep(load(SOURCE / "cases" / "sweep-sticking.json"), threads=300)
    assert lc.sweep(load(SOURCE / "cases" / "sweep-sticking.json"), threads=0)["points"]  # 0: all cores, as --threads 0
    with pytest.raises(ValueError, match=r"points: must be an integer in \[0, 100000\]"):
        lc.curve(load(SOURCE / "cases" / "curve-section5.json"), points=-1)
    with pytest.raises(ValueError, match=r"max_evaluations: must be an integer in \[10, 100000000\]"):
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


def test_export_is_the_cli_export(cli, lc, tmp_path):
    r = cli.run("export", ADHESIVE, "--to", "yade")
    assert r.returncode == 0, r.stderr
    assert lc.export(load(ADHESIVE), "yade") == r.stdout


# Issue 21: the conversion reads every object once, with strong references, before anything
# runs; its limits are the CLI's; every refusal is an InputError naming the path.
class _Mutator:
    """A value whose tolist() empties and refills the dict being converted (a use-after-free
    of the borrowed keys and values before)."""

    def __init__(self, owner):
        self.owner = owner

    def tolist(self):
        self.owner.clear()
        self.owner.update({"x" * i: i for i in range(64)})
        return 0.5


def test_a_value_that_mutates_its_dict_during_conversion_is_read_safely(lc):
    doc = {"a": 1.0, "b": None, "c": [1, 2]}
    doc["b"] = _Mutator(doc)
    assert lc._core._echo(doc) == {"a": 1.0, "b": 0.5, "c": [1, 2]}
    items = [1.0, None, 3.0]
    items[1] = _Mutator({})
    items_owner = {"v": items}
    items[1].owner = items_owner
    assert lc._core._echo(items_owner) == {"v": [1.0, 0.5, 3.0]}


def test_huge_keys_and_values_beyond_a_double_are_input_errors(lc):
    big = {"a": [{"k" * (4 << 20): 1}]}
    assert list(lc._core._echo(big)["a"][0]) == ["k" * (4 << 20)]
    case = load(ADHESIVE)
    case["contact"]["k" * (4 << 20)] = 1
    with pytest.raises(lc.InputError, match=r"^contact\.k+\.\.\.: unknown key"):
        lc.collide(case)
    for where, value in (("impact", 10**400), ("contact", -(10**400))):
        case = load(ADHESIVE)
        key = "velocity" if where == "impact" else "pullOffForce"
        case[where][key] = value
        with pytest.raises(lc.InputError, match=rf"^{where}\.{key}: must be finite, got an integer (above|below)"):
            lc.collide(case)
    assert lc._core._echo({"n": 2**64 + 1}) == {"n": float(2**64 + 1)}  # as a file reads it


def test_lone_surrogates_and_longdouble_are_refused_with_their_path(lc):
    with pytest.raises(lc.InputError, match=r"^description: a string is not valid Unicode"):
        lc._core._echo({"description": "\ud800"})
    with pytest.raises(lc.InputError, match=r"^contact: a key is not valid Unicode"):
        lc._core._echo({"contact": {"\udc00": 1}})
    with pytest.raises(lc.InputError, match=r"^impact\.velocity: a numpy\.\w+ .*convert it with float"):
        lc._core._echo({"impact": {"velocity": np.longdouble(0.5)}})


def test_result_keys_holding_nul_are_kept_whole(lc):
    assert lc._core._echo({"a\0b": 1, "a": 2}) == {"a\0b": 1, "a": 2}


def test_integer_keywords_are_refused_out_of_range_never_wrapped(lc):
    sweep = load(SOURCE / "cases" / "sweep-sticking.json")
    for threads in (2**32 + 1, 2**32, 300, 2**70, True, 1.5):
        with pytest.raises(lc.InputError, match=r"^threads: must be an integer in \[0, 256\]"):
            lc.sweep(sweep, threads=threads)
    assert lc.sweep(sweep, threads=np.int64(1))["points"]  # a NumPy integer is an integer
    with pytest.raises(lc.InputError, match=r"^seed: must be an integer in \[0, 4294967295\]"):
        lc.fit(load(SOURCE / "cases" / "fit-noisy.json"), seed=2**32)


def test_restitution_checks_the_case_even_without_velocities(lc):
    with pytest.raises(lc.InputError, match=r"^bodies: "):
        lc.restitution({"bodies": 1}, [])
    assert lc.restitution(load(ADHESIVE), []).size == 0

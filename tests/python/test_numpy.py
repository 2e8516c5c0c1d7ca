"""NumPy in and out: dtypes and shapes of restitution() and of the "arrays" columns."""
import numpy as np
import pytest

from conftest import SOURCE, load

STICKING = SOURCE / "cases" / "sweep-sticking.json"


@pytest.fixture(scope="module")
def case():
    return load(STICKING)


def test_restitution_returns_float64_of_the_input_length(lc, case):
    v = np.linspace(0.05, 2.0, 37)
    e = lc.restitution(case, v)
    assert isinstance(e, np.ndarray) and e.dtype == np.float64 and e.shape == v.shape
    assert ((e >= 0) & (e <= 1)).all()


@pytest.mark.parametrize("make", [
    lambda v: v.tolist(),                   # a list
    lambda v: tuple(v.tolist()),            # a tuple
    lambda v: v.astype(np.float32).astype(np.float64),  # float32 values, widened first (same numbers)
    lambda v: v[::-1].copy()[::-1],         # a non-contiguous view
])
def test_restitution_accepts_any_sequence_of_numbers(lc, case, make):
    v = np.linspace(0.05, 2.0, 11)
    w = np.asarray(make(v), dtype=np.float64)
    assert lc.restitution(case, make(v)).tolist() == lc.restitution(case, w).tolist()


def test_restitution_of_float32_input_is_float64_of_the_same_numbers(lc, case):
    v32 = np.linspace(0.05, 2.0, 11, dtype=np.float32)
    e = lc.restitution(case, v32)
    assert e.dtype == np.float64
    assert e.tolist() == lc.restitution(case, v32.astype(np.float64)).tolist()


def test_restitution_of_an_empty_array_is_empty(lc, case):
    e = lc.restitution(case, np.array([]))
    assert e.dtype == np.float64 and e.shape == (0,)


def test_restitution_threads_do_not_change_the_numbers(lc, case):
    v = np.geomspace(0.05, 2.0, 200)
    assert lc.restitution(case, v, threads=1).tolist() == lc.restitution(case, v, threads=2).tolist()


def test_sweep_column_dtypes(lc, case):
    a = lc.sweep(case)["arrays"]
    for name in ("velocity", "restitution", "contact_time", "max_overlap", "max_force", "residual_overlap",
                 "exit_velocity"):
        assert a[name].dtype == np.float64 and a[name].ndim == 1, name
    assert a["stuck"].dtype == np.bool_


def test_curve_and_trajectory_column_dtypes(lc):
    c = lc.curve(load(SOURCE / "cases" / "curve-section5.json"), points=3)["arrays"]
    for part in ("vertices", "points"):
        assert c[part]["overlap"].dtype == np.float64
        assert c[part]["branch"].dtype.kind == "U"
    assert (c["vertices"]["branch"] == "loading").any()  # a str column compares to a name
    t = lc.collide(load(SOURCE / "cases" / "collide-adhesive.json"), trajectory=True)["arrays"]["trajectory"]
    assert t["t"].dtype == np.float64 and t["branch"].dtype.kind == "U"
    assert np.all(np.diff(t["t"]) >= 0)  # samples in time order

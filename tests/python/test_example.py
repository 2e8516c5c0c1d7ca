"""The example's calibration recovers the truth of its synthetic data: kp and kc within three
standard deviations of the values cases/fit-example.json states (its "truth", from which
`ludingcal synth` made the CSV's restitution data), with no warning at all: the example's own
parameters are physically sane (k1 from the material, overlaps of a few per cent of R*)."""
import importlib.util
import warnings

import pytest

from conftest import SOURCE, load

EXAMPLE = SOURCE / "python" / "examples" / "fit_from_csv.py"


def example():
    spec = importlib.util.spec_from_file_location("fit_from_csv", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_csv_is_the_synthetic_data_of_the_case():
    ex = example()
    v, e, sigma = ex.read_measurements(EXAMPLE.parent / "restitution.csv")
    data = load(SOURCE / "cases" / "fit-example.json")["targets"]["restitution"]
    assert v.tolist() == [d["velocity"] for d in data]
    assert e.tolist() == [d["value"] for d in data]
    assert sigma.tolist() == [d["sigma"] for d in data]


def test_example_fit_recovers_the_truth(lc):
    ex = example()
    truth = load(SOURCE / "cases" / "fit-example.json")["truth"]
    assert ex.PHI_F == truth["phi_f"]  # the fixed parameters are the truth: phi_f, and k1 by eq. (1)
    target = ex.target_document(*ex.read_measurements(EXAMPLE.parent / "restitution.csv"))
    with warnings.catch_warnings():
        warnings.simplefilter("error", lc.FitWarning)  # a well-posed, physically sane fit: no warning
        result = lc.fit(target)
    assert result["converged"]
    assert abs(result["parameters"]["k1"] - truth["k1"]) < 1e-9 * truth["k1"]
    for name in ("kp", "kc"):
        value, iv = result["parameters"][name], result["intervals"][name]
        sd = 0.5 * (iv["upper"] - iv["lower"])  # the 1 sigma the example prints (linearised here)
        assert iv["interval_kind"] == "linearised" and sd < 0.2 * value, name
        assert abs(value - truth[name]) < 3 * sd, (name, value, sd, truth[name])
        assert f"({iv['interval_kind']})" in ex.interval_line(name, value, iv, result["parameters"]["k1"])
    # the model curve of the plot is the fitted contact
    case = ex.fitted_case(target, result)
    e = lc.restitution(case, [d["velocity"] for d in target["targets"]["restitution"]])
    # the case gives kp and kc as ratios to k1 (the manual's names), which round the fitted kp, kc by
    # up to an ulp: the curve agrees with the fit's own model to round-off, not bit for bit
    assert [r["model"] for r in result["residuals"]] == pytest.approx(e.tolist(), rel=1e-12, abs=1e-14)

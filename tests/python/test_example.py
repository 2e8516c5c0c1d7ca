"""The example's calibration recovers the truth of its synthetic data: kp and kc within three
standard deviations of the values cases/fit-noisy.json states (its "truth", from which
`ludingcal synth` made the CSV's restitution data)."""
import importlib.util
import warnings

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
    data = load(SOURCE / "cases" / "fit-noisy.json")["targets"]["restitution"]
    assert v.tolist() == [d["velocity"] for d in data]
    assert e.tolist() == [d["value"] for d in data]
    assert sigma.tolist() == [d["sigma"] for d in data]


def test_example_fit_recovers_the_truth(lc):
    ex = example()
    truth = load(SOURCE / "cases" / "fit-noisy.json")["truth"]
    assert (ex.K1, ex.PHI_F) == (truth["k1"], truth["phi_f"])  # the fixed parameters are the truth
    target = ex.target_document(*ex.read_measurements(EXAMPLE.parent / "restitution.csv"))
    with warnings.catch_warnings():
        warnings.simplefilter("error", lc.FitWarning)  # a well-posed fit: no warning but one:
        # the example's truth (k1 = 1000 N/m on 1 mm beads) is soft enough for the physical-sanity
        # warning on overlap / R* (docs/fit.md "Sanity"); it says so, it does not hide the fit.
        warnings.filterwarnings("ignore", message="implausible overlap", category=lc.FitWarning)
        result = lc.fit(target)
    assert result["converged"]
    for name in ("kp", "kc"):
        value, sd = result["parameters"][name], result["uncertainty"]["std"][name]
        assert sd is not None and sd < 0.2 * value, name
        assert abs(value - truth[name]) < 3 * sd, (name, value, sd, truth[name])
    # the model curve of the plot is the fitted contact
    case = ex.fitted_case(target, result)
    e = lc.restitution(case, [d["velocity"] for d in target["targets"]["restitution"]])
    assert [r["model"] for r in result["residuals"]] == e.tolist()

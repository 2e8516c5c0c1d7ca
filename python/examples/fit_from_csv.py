#!/usr/bin/env python3
"""Calibrate the Luding contact law to a measured restitution curve e(v), from Python.

Reads a CSV of measured e(v) (columns velocity, e, sigma; '#' lines are comments), fits kp and kc
with k1 and phi_f fixed, plots the data against the fitted model and prints the fitted contact
for one DEM code. Restitution below v* alone fixes only a combination of kp and phi_f (the fit
says so in a warning when both are free): phi_f is taken as known here, as k1 is.

    PYTHONPATH=build/python python3 python/examples/fit_from_csv.py \
        [python/examples/restitution.csv] [--plot fit_e_of_v.png] [--code yade]

The bundled CSV is synthetic (cases/fit-example.json: 2 mm polystyrene-like beads, truth kp/k1 = 5,
kc/k1 = 0.5, phi_f = 0.007, k1 the Hertz-equivalent stiffness of the material), so the fit should
land within its uncertainties of kp = 5 k1 and kc = 0.5 k1. Each parameter is printed with the
1-sigma interval the result's "intervals" reports, and its kind (linearised or profile).
"""
import argparse
import csv
import pathlib
import sys
import warnings

import numpy as np

import ludingcal

HERE = pathlib.Path(__file__).resolve().parent

# The particles of the measurement: two 2 mm polystyrene-like beads (R = 1 mm, 1050 kg/m^3,
# Y = 3.4 GPa, nu = 0.35). k1 comes from the material: eq. (1), the linear spring that reaches the
# Hertz overlap at V = 1 m/s (the case key characteristicVelocity); phi_f is taken as known (the
# synthetic data's truth).
BEAD = {"radius": 1e-3, "density": 1050, "youngsModulus": 3.4e9, "poissonsRatio": 0.35}
PAIR = [dict(BEAD), dict(BEAD)]
V_HERTZ = 1.0   # m/s, characteristicVelocity: k1 by eq. (1)
PHI_F = 0.007   # coefficientPlasticityDepth


def read_measurements(path):
    with open(path) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    return tuple(np.array([float(r[k]) for r in rows]) for k in ("velocity", "e", "sigma"))


def target_document(v, e, sigma):
    """The TARGET document `ludingcal fit` reads (docs/cli.md), built from the arrays."""
    return {
        "case": {"bodies": PAIR, "contact": {"characteristicVelocity": V_HERTZ, "coefficientPlasticityDepth": PHI_F,
                                             "contact_distance_factor": 1.0}},
        "free": {"kp": "auto", "kc": "auto"},  # bounds from k1: kp/k1 in (1.01, 100], kc/k1 up to 10
        "targets": {"restitution": [{"velocity": float(a), "value": float(b), "sigma": float(s)}
                                    for a, b, s in zip(v, e, sigma)]},
        "optimizer": {"seed": 1},
    }


def interval_line(name, value, iv, k1):
    """'kp = 4.98e+05 N/m, 1 sigma [4.88e+05, 5.09e+05] (linearised); kp/k1 = 4.98': the interval of
    result["intervals"] (the one the CLI table and the plot print), with its kind."""
    if iv["lower"] is None or iv["upper"] is None:
        span = "undetermined"
    else:
        ends = ", ".join(f"{x:.4g}" for x in (iv["lower"], iv["upper"]))
        span = f"1 sigma [{ends}] ({iv['interval_kind']}{', at a bound' if iv['lower_at_bound'] or iv['upper_at_bound'] else ''})"
    return f"{name:3s} = {value:.5g} N/m, {span}; {name}/k1 = {value / k1:.4g}"


def fitted_case(target, result):
    """The measured pair with the fitted contact, in the manual's names (result["manual"])."""
    contact = dict(target["case"]["contact"])
    contact.update(result["manual"])
    return {"bodies": target["case"]["bodies"], "contact": contact}


def plot(v, e, sigma, case, file):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    grid = np.geomspace(v.min(), v.max(), 400)
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.errorbar(v, e, yerr=sigma, fmt="o", color="black", label="measured")
    ax.plot(grid, ludingcal.restitution(case, grid), color="#1f77b4", label="fitted Luding model")
    ax.set_xscale("log")
    ax.set_xlabel("impact velocity $v_0$ [m/s]")
    ax.set_ylabel("normal restitution $e_n$")
    ax.set_ylim(0, 1.05)
    ax.legend()
    fig.tight_layout()
    fig.savefig(file, dpi=120)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv", nargs="?", default=HERE / "restitution.csv")
    ap.add_argument("--plot", default="fit_e_of_v.png", help="PNG or SVG file of data vs model")
    ap.add_argument("--code", default="yade", help="DEM code of the printed export")
    args = ap.parse_args()

    v, e, sigma = read_measurements(args.csv)
    target = target_document(v, e, sigma)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", ludingcal.FitWarning)
        result = ludingcal.fit(target)
    p, k1 = result["parameters"], result["parameters"]["k1"]
    print(f"fit {'converged' if result['converged'] else 'did NOT converge'}: chi2 = {result['objective']:.3g} "
          f"for {len(v)} points; k1 = {k1:.5g} N/m from the material (eq. 1)")
    for name in target["free"]:
        print("  " + interval_line(name, p[name], result["intervals"][name], k1))
    for w in caught:
        print(f"  warning: {w.message}")

    case = fitted_case(target, result)
    plot(v, e, sigma, case, args.plot)
    print(f"plot: {args.plot}")
    print(f"--- {args.code} ---\n{ludingcal.export(result, args.code)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

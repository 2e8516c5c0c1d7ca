#!/usr/bin/env python3
"""Calibrate the Luding contact law to a measured restitution curve e(v), from Python.

Reads a CSV of measured e(v) (columns velocity, e, sigma; '#' lines are comments), fits kp and kc
with k1 and phi_f fixed, plots the data against the fitted model and prints the fitted contact
for one DEM code. Restitution below v* alone fixes only a combination of kp and phi_f (the fit
says so in a warning when both are free): phi_f is taken as known here, as k1 is.

    PYTHONPATH=build/python python3 python/examples/fit_from_csv.py \
        [python/examples/restitution.csv] [--plot fit_e_of_v.png] [--code yade]

The bundled CSV is synthetic (cases/fit-noisy.json, truth kp/k1 = 5, kc/k1 = 0.5, phi_f = 0.1),
so the fit should land within its uncertainties of kp = 5000 N/m and kc = 500 N/m.
"""
import argparse
import csv
import pathlib
import sys
import warnings

import numpy as np

import ludingcal

HERE = pathlib.Path(__file__).resolve().parent

# The particles of the measurement: two 1 mm spheres of density 2000 kg/m^3; k1 (from the elastic
# modulus or a force-displacement test) and phi_f taken as known (the synthetic data's truth).
PAIR = [{"radius": 1e-3, "density": 2000}, {"radius": 1e-3, "density": 2000}]
K1 = 1000.0   # N/m, elasticStiffness
PHI_F = 0.1   # coefficientPlasticityDepth


def read_measurements(path):
    with open(path) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    return tuple(np.array([float(r[k]) for r in rows]) for k in ("velocity", "e", "sigma"))


def target_document(v, e, sigma):
    """The TARGET document `ludingcal fit` reads (docs/cli.md), built from the arrays."""
    return {
        "case": {"bodies": PAIR, "contact": {"elasticStiffness": K1, "coefficientPlasticityDepth": PHI_F,
                                             "contact_distance_factor": 1.0}},
        "free": {"kp": [1.01 * K1, 100 * K1], "kc": [0.0, 10 * K1]},
        "targets": {"restitution": [{"velocity": float(a), "value": float(b), "sigma": float(s)}
                                    for a, b, s in zip(v, e, sigma)]},
        "optimizer": {"seed": 1},
    }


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
    p, sd = result["parameters"], result["uncertainty"]["std"]
    print(f"fit {'converged' if result['converged'] else 'did NOT converge'}: chi2 = {result['objective']:.3g} "
          f"for {len(v)} points")
    for name in target["free"]:
        print(f"  {name:6s} = {p[name]:.5g} +- {sd[name] if sd[name] is not None else float('nan'):.2g}")
    for w in caught:
        print(f"  warning: {w.message}")

    case = fitted_case(target, result)
    plot(v, e, sigma, case, args.plot)
    print(f"plot: {args.plot}")
    try:
        print(f"--- {args.code} ---\n{ludingcal.export(result, args.code)}")
    except NotImplementedError as err:
        print(f"export for {args.code}: {err}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())

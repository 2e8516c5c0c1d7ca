#!/usr/bin/env python3
"""Recovery study of `ludingcal fit` (docs/fit.md "Recovery study"): N seeded random truths with six
free parameters (k1, kp, kc, phi_f, e, f0), noisy data from `ludingcal synth` (12 restitution,
4 pull-off, 4 contact-time targets), fitted with the defaults. Reports the recovery rate (every
parameter within 10 % of its truth), the 2-sigma coverage (truth inside the reported 2-sigma
interval, linearised or profile: docs/fit.md "Intervals") per parameter and for all six at once,
the coverage six exact marginal 2-sigma intervals would have jointly (Gaussian with the fitted
correlation; needs numpy), the optimisation failures (chi^2 at the fit above chi^2 at the truth,
which `synth` with the noise off gives), and the wall and CPU (user + sys) time per fit.

usage: tools/bench/fit_study.py BUILD/ludingcal [N=100] [FIRST_SEED=1] [RECORDS.jsonl]
(RECORDS: one JSON line per replicate, for a closer look.) Run it with an interpreter that has
numpy (/usr/bin/python3 here) for the joint-coverage column.
"""
import json, math, os, random, resource, subprocess, sys, tempfile, time

SYMBOLS = ["k1", "kp", "kc", "phi_f", "e", "f0"]
BOUNDS = {"k1": [100, 1e5], "kp": [101, 1e7], "kc": [0, 1e5], "phi_f": [1e-4, 0.5], "e": [0.3, 1.0], "f0": [-1e-2, 0]}


def log_uniform(r, lo, hi):
    return math.exp(r.uniform(math.log(lo), math.log(hi)))


def spec(seed, noise="on"):
    r = random.Random(seed)
    k1 = log_uniform(r, 500, 5000)
    contact = {"elasticStiffness": k1, "coefficientMaxElasticStiffness": log_uniform(r, 2, 10),
               "coefficientAdhesionStiffness": log_uniform(r, 0.02, 0.3),
               "coefficientPlasticityDepth": log_uniform(r, 0.02, 0.2),
               "coefficientRestitution": r.uniform(0.6, 0.95), "pullOffForce": -log_uniform(r, 2e-4, 2e-3),
               "contact_distance_factor": 1.0}
    return {"description": f"fit study truth {seed}",
            "case": {"bodies": [{"radius": 1e-3, "density": 2000}, {"radius": 1e-3, "density": 2000}], "contact": contact},
            "free": BOUNDS, "optimizer": {"seed": 1},
            "synth": {"seed": seed, "noise": noise,
                      "restitution": {"velocities": {"from": 0.05, "to": 3.0, "count": 12, "spacing": "log"}, "sigma": 0.01},
                      "pull_off": {"preload_forces": [0.01, 0.03, 0.1, 0.3], "relative_sigma": 0.02},
                      "contact_time": {"velocities": [0.05, 0.1, 0.2, 0.4], "relative_sigma": 0.01}}}


def chi2_at_truth(exe, d, seed, res):
    """chi^2 of the noisy data at the truth: the noise-free synth values are the model at the truth."""
    sp, tg = os.path.join(d, "spec0.json"), os.path.join(d, "target0.json")
    json.dump(spec(seed, "off"), open(sp, "w"))
    if subprocess.run([exe, "synth", sp, "-o", tg], capture_output=True).returncode != 0:
        return float("nan")
    exact = json.load(open(tg))["targets"]
    chi2 = 0.0
    for r in res["residuals"]:
        if r["target"] in exact:
            chi2 += ((exact[r["target"]][r["index"]]["value"] - r["measured"]) / r["sigma"]) ** 2
    return chi2


def joint_coverage(corr, rng):
    """P(all |z_i| <= 2) for z ~ N(0, corr): what six exact marginal 2-sigma intervals cover jointly."""
    try:
        import numpy as np
    except ImportError:
        return float("nan")
    if rng is None:
        return float("nan")
    c = np.array([[float("nan") if v is None else v for v in row] for row in corr])
    if not np.all(np.isfinite(c)):
        return float("nan")
    z = rng.multivariate_normal(np.zeros(len(c)), c, size=20000, method="eigh")
    return float(np.mean(np.all(np.abs(z) <= 2.0, axis=1)))


def run_fit(exe, tg, out):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.time()
    run = subprocess.run([exe, "fit", tg, "-q", "-o", out], capture_output=True, text=True)
    wall = time.time() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return run, wall, cpu


def record(seed, res, chi2_truth, wall, cpu, rng):
    truth = res["truth"]["values"]
    rec = {"seed": seed, "chi2_fit": res["objective"], "chi2_truth": chi2_truth, "dof": res["uncertainty"]["dof"], "wall": wall, "cpu": cpu,
           "evaluations": res["evaluations"], "profile_evaluations": res.get("profile_evaluations", 0),
           "agreed": res["optimizer"]["agreed"], "joint_ideal": joint_coverage(res["uncertainty"]["correlation"], rng),
           "params": {}}
    for s in SYMBOLS:
        iv = res["intervals"][s]
        lo, hi, x = iv["lower_2sigma"], iv["upper_2sigma"], truth[s]
        rec["params"][s] = {"truth": x, "fit": res["parameters"][s], "lo": lo, "hi": hi,
                            "kind": iv["interval_kind"], "reason": iv["reason"],
                            "inside": lo is not None and hi is not None and lo <= x <= hi,
                            "within_10pc": abs(res["parameters"][s] - x) <= 0.1 * abs(x)}
    return rec


def summary(recs, failed, skipped, first, last):
    n = len(recs) + len(failed)
    inside = {s: sum(r["params"][s]["inside"] for r in recs) for s in SYMBOLS}
    kinds = {}
    for r in recs:
        for s in SYMBOLS:
            kinds[r["params"][s]["kind"]] = kinds.get(r["params"][s]["kind"], 0) + 1
    all_inside = sum(all(p["inside"] for p in r["params"].values()) for r in recs)
    recovered = sum(all(p["within_10pc"] for p in r["params"].values()) for r in recs)
    opt_fail = [r for r in recs if r["chi2_fit"] > r["chi2_truth"] + 1e-6 * (1 + r["chi2_truth"])]
    ideal = [r["joint_ideal"] for r in recs if math.isfinite(r["joint_ideal"])]
    # The joint 90 % region of six parameters: chi2_truth - chi2_fit <= 10.645 s (the chi2_6 90 %
    # quantile; s = max(1, chi2/dof), the fit's convention, docs/fit.md "Uncertainty").
    region = sum(r["chi2_truth"] - r["chi2_fit"] <= 10.645 * max(1.0, r["chi2_fit"] / max(1, r["dof"])) for r in recs)
    med = lambda v: sorted(v)[len(v) // 2]
    q90 = lambda v: sorted(v)[int(0.9 * (len(v) - 1))]
    walls, cpus = [r["wall"] for r in recs], [r["cpu"] for r in recs]
    for f in failed:
        print("FAILED", f)
    print(f"replicates {n}, seeds {first}..{last}, {skipped} truths skipped (they stick at a contact-time "
          f"velocity)  (load: {os.getloadavg()[0]:.2f})")
    print(f"recovered (all six within 10 %): {recovered}/{n}")
    print(f"all six truths inside 2 sigma:   {all_inside}/{n}")
    if ideal:
        print(f"  exact marginal 2 sigma would give jointly (fitted correlations): {100 * sum(ideal) / len(ideal):.1f} %")
    print(f"truth inside the joint 90 % region (delta chi2 <= 10.645 s): {region}/{n}")
    print("per parameter inside 2 sigma:    " + ", ".join(f"{s} {inside[s]}" for s in SYMBOLS))
    print("interval kinds:                  " + ", ".join(f"{k} {v}" for k, v in sorted(kinds.items())))
    print(f"optimisation failures (chi2 fit > chi2 truth): {len(opt_fail)}"
          + "".join(f"\n  seed {r['seed']}: {r['chi2_fit']:.3f} > {r['chi2_truth']:.3f}" for r in opt_fail))
    print(f"agreed (two minima agree): {sum(r['agreed'] for r in recs)}/{len(recs)}")
    print(f"evaluations per fit: median {med([r['evaluations'] for r in recs])} + profiles "
          f"{med([r['profile_evaluations'] for r in recs])}")
    print(f"wall per fit [s]: median {med(walls):.3f}, 90 % {q90(walls):.3f}, max {max(walls):.3f}")
    print(f"CPU (user+sys) per fit [s]: median {med(cpus):.3f}, 90 % {q90(cpus):.3f}, max {max(cpus):.3f}")


def main():
    exe = sys.argv[1]
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 100
    first = int(sys.argv[3]) if len(sys.argv) > 3 else 1
    records_path = sys.argv[4] if len(sys.argv) > 4 else None
    try:
        import numpy as np
        rng = np.random.default_rng(1)
    except ImportError:
        rng = None
    recs, failed, skipped = [], [], 0
    with tempfile.TemporaryDirectory() as d:
        seed = first - 1
        while len(recs) + len(failed) < n:
            seed += 1
            sp, tg, out = (os.path.join(d, f) for f in ("spec.json", "target.json", "result.json"))
            json.dump(spec(seed), open(sp, "w"))
            if subprocess.run([exe, "synth", sp, "-o", tg], capture_output=True).returncode != 0:
                skipped += 1  # the truth sticks at a contact-time velocity: no contact time exists
                continue
            run, wall, cpu = run_fit(exe, tg, out)
            if run.returncode != 0:  # counted as neither recovered nor covered
                failed.append(f"seed {seed}: exit {run.returncode}: {run.stderr.strip()[:300]}")
                continue
            res = json.load(open(out))
            recs.append(record(seed, res, chi2_at_truth(exe, d, seed, res), wall, cpu, rng))
    if records_path:
        with open(records_path, "w") as f:
            for r in recs:
                f.write(json.dumps(r) + "\n")
    summary(recs, failed, skipped, first, seed)


if __name__ == "__main__":
    main()

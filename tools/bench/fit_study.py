#!/usr/bin/env python3
"""Recovery study of `ludingcal fit` (docs/fit.md "Recovery study"): N seeded random truths with six
free parameters (k1, kp, kc, phi_f, e, f0), noisy data from `ludingcal synth` (12 restitution,
4 pull-off, 4 contact-time targets), fitted with the defaults. Reports the recovery rate (every
parameter within 10 % of its truth), the 2-sigma coverage (truth inside the reported 2-sigma
interval, linearised or profile: docs/fit.md "Intervals") per parameter and for all six at once,
and the wall time per fit.

usage: tools/bench/fit_study.py BUILD/ludingcal [N=100] [FIRST_SEED=1]
"""
import json, math, os, random, subprocess, sys, tempfile, time

SYMBOLS = ["k1", "kp", "kc", "phi_f", "e", "f0"]
BOUNDS = {"k1": [100, 1e5], "kp": [101, 1e7], "kc": [0, 1e5], "phi_f": [1e-4, 0.5], "e": [0.3, 1.0], "f0": [-1e-2, 0]}


def log_uniform(r, lo, hi):
    return math.exp(r.uniform(math.log(lo), math.log(hi)))


def spec(seed):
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
            "synth": {"seed": seed, "noise": "on",
                      "restitution": {"velocities": {"from": 0.05, "to": 3.0, "count": 12, "spacing": "log"}, "sigma": 0.01},
                      "pull_off": {"preload_forces": [0.01, 0.03, 0.1, 0.3], "relative_sigma": 0.02},
                      "contact_time": {"velocities": [0.05, 0.1, 0.2, 0.4], "relative_sigma": 0.01}}}


def main():
    exe = sys.argv[1]
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 100
    first = int(sys.argv[3]) if len(sys.argv) > 3 else 1
    inside = {s: 0 for s in SYMBOLS}
    kinds = {}
    all_inside = recovered = done = skipped = 0
    walls, failed = [], []
    with tempfile.TemporaryDirectory() as d:
        seed = first - 1
        while done < n:
            seed += 1
            sp, tg, out = (os.path.join(d, f) for f in ("spec.json", "target.json", "result.json"))
            json.dump(spec(seed), open(sp, "w"))
            if subprocess.run([exe, "synth", sp, "-o", tg], capture_output=True).returncode != 0:
                skipped += 1  # the truth sticks at a contact-time velocity: no contact time exists
                continue
            t0 = time.time()
            run = subprocess.run([exe, "fit", tg, "-q", "-o", out], capture_output=True, text=True)
            walls.append(time.time() - t0)
            if run.returncode != 0:  # counted as neither recovered nor covered
                failed.append(f"seed {seed}: exit {run.returncode}: {run.stderr.strip()[:300]}")
                done += 1
                continue
            res = json.load(open(out))
            truth = res["truth"]["values"]
            ok_all, rec = True, True
            for s in SYMBOLS:
                iv = res["intervals"][s]
                kinds[iv["interval_kind"]] = kinds.get(iv["interval_kind"], 0) + 1
                lo, hi, x = iv["lower_2sigma"], iv["upper_2sigma"], truth[s]
                ok = lo is not None and hi is not None and lo <= x <= hi
                inside[s] += ok
                ok_all &= ok
                rec &= abs(res["parameters"][s] - x) <= 0.1 * abs(x)
            all_inside += ok_all
            recovered += rec
            done += 1
    walls.sort()
    for f in failed:
        print("FAILED", f)
    print(f"replicates {done}, seeds {first}..{seed}, {skipped} truths skipped (they stick at a contact-time "
          f"velocity)  (load: {os.getloadavg()[0]:.2f})")
    print(f"recovered (all six within 10 %): {recovered}/{done}")
    print(f"all six truths inside 2 sigma:   {all_inside}/{done}")
    print("per parameter inside 2 sigma:    " + ", ".join(f"{s} {inside[s]}" for s in SYMBOLS))
    print("interval kinds:                  " + ", ".join(f"{k} {v}" for k, v in sorted(kinds.items())))
    print(f"wall per fit [s]: median {walls[len(walls) // 2]:.3f}, 90 % {walls[int(0.9 * (len(walls) - 1))]:.3f}, max {walls[-1]:.3f}")


if __name__ == "__main__":
    main()

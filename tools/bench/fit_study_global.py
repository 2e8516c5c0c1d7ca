#!/usr/bin/env python3
"""Global-minimum study of `ludingcal fit` (issue 18, docs/fit.md "Recovery study", "The global
minimum"): N seeded random truths (k1 300-3e4 N/m, kp/k1 1.5-8, kc/k1 0.05-1, phi_f 0.02-0.3,
e 0.6-0.95, f0 where the code has it) x {continuum, the DEM codes}, noisy data from `ludingcal
synth` (10 restitution 0.005-0.3 m/s sigma 0.01: the truths overlap at most ~0.1 R* there, inside the auto k1 bounds, 4 pull-off 2 %; the continuum also 3 contact times
1 %), fitted with the defaults and `auto` bounds (no material: bounds from the bodies and the
data), DEM fits at dem.steps_per_period 25-60 (the dt follows kp) with 8 start phases.

Pass = chi^2_fit <= chi^2_truth + 1e-6 (chi^2_truth from `synth` with the noise off), or
`converged: false` with a reason. A failure = `converged: true` above the truth.

usage: tools/bench/fit_study_global.py BUILD/ludingcal [N=50] [FIRST_SEED=1] [KINDS=continuum,mercurydpm,...]
[RECORDS.jsonl]. Run it bounded (nice; N x 7 fits of 0.2-10 s each).
"""
import json, math, os, random, resource, subprocess, sys, tempfile, time

CODES = ["mercurydpm", "liggghts-luding", "liggghts-hysteresis", "aspherix", "yade", "woo"]
HAS_F0 = {"liggghts-luding", "aspherix", "continuum"}


def log_uniform(r, lo, hi):
    return math.exp(r.uniform(math.log(lo), math.log(hi)))


def spec(seed, kind, noise="on"):
    r = random.Random(seed)
    k1 = log_uniform(r, 300, 3e4)
    contact = {"elasticStiffness": k1, "coefficientMaxElasticStiffness": log_uniform(r, 1.5, 8),
               "coefficientAdhesionStiffness": log_uniform(r, 0.05, 1),
               "coefficientPlasticityDepth": log_uniform(r, 0.02, 0.3),
               "coefficientRestitution": r.uniform(0.6, 0.95), "contact_distance_factor": 1.0}
    f0 = -log_uniform(r, 1e-5, 1e-3)
    n = r.uniform(25, 60)
    free = {s: "auto" for s in ["k1", "kp", "kc", "phi_f", "e"]}
    if kind in HAS_F0:
        contact["pullOffForce"] = f0
        free["f0"] = "auto"
    case = {"bodies": [{"radius": 1e-3, "density": 2000}, {"radius": 1e-3, "density": 2000}], "contact": contact}
    synth = {"seed": seed, "noise": noise,
             "restitution": {"velocities": {"from": 0.005, "to": 0.3, "count": 10, "spacing": "log"}, "sigma": 0.01},
             "pull_off": {"preload_forces": [0.01, 0.03, 0.1, 0.3], "relative_sigma": 0.02}}
    if kind == "continuum":
        synth["contact_time"] = {"velocities": [0.05, 0.1, 0.2], "relative_sigma": 0.01}
    else:
        case["dem"] = {"code": kind, "steps_per_period": n, "phase": "average", "phases": 8}
    return {"description": f"global study truth {seed} {kind}", "case": case, "free": free,
            "optimizer": {"seed": 1}, "synth": synth}


def synth(exe, d, seed, kind, noise, name):
    sp, tg = os.path.join(d, name + ".spec.json"), os.path.join(d, name + ".json")
    json.dump(spec(seed, kind, noise), open(sp, "w"))
    run = subprocess.run(["nice", exe, "synth", sp, "-o", tg], capture_output=True, text=True)
    return tg if run.returncode == 0 else None


def chi2_truth(exact_path, res):
    exact = json.load(open(exact_path))["targets"]
    return sum(((exact[r["target"]][r["index"]]["value"] - r["measured"]) / r["sigma"]) ** 2
               for r in res["residuals"] if r["target"] in exact)


def run_fit(exe, tg, out):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.time()
    run = subprocess.run(["nice", exe, "fit", tg, "-q", "-o", out], capture_output=True, text=True, timeout=600)
    wall = time.time() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return run, wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main():
    exe = sys.argv[1]
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 50
    first = int(sys.argv[3]) if len(sys.argv) > 3 else 1
    kinds = sys.argv[4].split(",") if len(sys.argv) > 4 else ["continuum"] + CODES
    records = open(sys.argv[5], "a") if len(sys.argv) > 5 else None
    stats = {k: {"n": 0, "below": 0, "honest": 0, "fail": [], "error": [], "skipped": 0, "wall": [], "cpu": []} for k in kinds}
    with tempfile.TemporaryDirectory() as d:
        for seed in range(first, first + n):
            for kind in kinds:
                st = stats[kind]
                noisy, exact = synth(exe, d, seed, kind, "on", "noisy"), synth(exe, d, seed, kind, "off", "exact")
                if not noisy or not exact:
                    st["skipped"] += 1  # e.g. the truth sticks at a contact-time velocity
                    continue
                out = os.path.join(d, "result.json")
                run, wall, cpu = run_fit(exe, noisy, out)
                st["n"] += 1
                if run.returncode != 0:
                    st["error"].append(f"seed {seed}: exit {run.returncode}: {run.stderr.strip()[:200]}")
                    continue
                res = json.load(open(out))
                c2t, c2f = chi2_truth(exact, res), res["objective"]
                below = c2f <= c2t + 1e-6
                st["below"] += below
                st["honest"] += (not below) and not res["converged"]
                if not below and res["converged"]:
                    st["fail"].append(f"seed {seed}: chi2 {c2f:.4g} > truth {c2t:.4g}, converged")
                st["wall"].append(wall)
                st["cpu"].append(cpu)
                rec = {"seed": seed, "kind": kind, "chi2_fit": c2f, "chi2_truth": c2t, "converged": res["converged"],
                       "not_converged": res["optimizer"].get("not_converged"), "wall": wall, "cpu": cpu,
                       "evaluations": res["evaluations"], "profile_evaluations": res.get("profile_evaluations", 0),
                       "warnings": [w[:80] for w in res["warnings"]]}
                if records:
                    records.write(json.dumps(rec) + "\n")
                    records.flush()
    print(f"seeds {first}..{first + n - 1} (load {os.getloadavg()[0]:.2f})")
    for k, st in stats.items():
        w, c = sorted(st["wall"]) or [float("nan")], sorted(st["cpu"]) or [float("nan")]
        ok = st["below"] + st["honest"]
        print(f"{k:22s} fits {st['n']:3d} (skipped {st['skipped']}): at/below truth {st['below']}, "
              f"above but converged:false {st['honest']}, pass {ok}/{st['n']}, errors {len(st['error'])}; "
              f"wall median {w[len(w) // 2]:.2f} max {w[-1]:.2f} s, CPU median {c[len(c) // 2]:.2f} max {c[-1]:.2f} s")
        for f in st["fail"] + st["error"]:
            print("   ", f)


if __name__ == "__main__":
    main()

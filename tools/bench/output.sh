#!/bin/bash
# Output speed and memory of `sweep` (issue 9 item 5 targets), end to end: process start to
# a new file written (the last rows: onto an existing file). Prints one table (wall, and user+sys
# of the best run); record it with the machine load (uptime) in docs/benchmarks.md.
#   tools/bench/output.sh [LUDINGCAL] [REPEATS]      (default build/ludingcal, best of 3)
# The case is cases/sweep-sticking.json (exact solver) with its velocity count raised; outputs go
# to a scratch directory (not /dev/null, so the file system write is counted).
set -euo pipefail
bin=$(realpath "${1:-build/ludingcal}")
reps=${2:-3}
here=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for n in 40000 400000 1000000; do
  sed "s/\"count\": 41/\"count\": $n/" "$here/cases/sweep-sticking.json" > "$work/s$n.json"
done
python3 - "$bin" "$work" "$reps" <<'PY'
import json, os, resource, shutil, subprocess, sys, time
bin, work, reps = sys.argv[1], sys.argv[2], int(sys.argv[3])
def case(n): return os.path.join(work, f"s{n}.json")
def out(name): return os.path.join(work, name)
cpu = {}  # wall of a run -> user + sys of that run (the CPU time does not depend on the load as much)
def run(args, pin=False):
    cmd = (["taskset", "-c", "0"] if pin and shutil.which("taskset") else []) + [bin] + args
    # Each run writes a new file: replacing an existing one makes ext4 free the old file inside
    # rename(2) (18 ms for 55 MB here, the same for any program); overwrite() measures that apart.
    if "-o" in args and os.path.exists(args[args.index("-o") + 1]):
        os.remove(args[args.index("-o") + 1])
        os.sync()
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu[wall] = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    return wall
def best(args, pin=False): return min(run(args, pin) for _ in range(reps))
def timing(args):  # the least of REPEATS runs' own timing.seconds (as the walls: best of)
    seconds = []
    for _ in range(reps):
        run(args + ["-o", out("t.json")])
        seconds.append(json.load(open(out("t.json")))["timing"]["seconds"])
    return min(seconds)
def row(what, value, ref, verdict, wall=None):
    extra = f"   (user+sys {cpu[wall]:.4f} s)" if wall in cpu else ""
    print(f"{what:<46} {value:>12} {ref:>12}   {verdict}{extra}")
print(f"load: {os.getloadavg()}   cores: {os.cpu_count()}   binary: {bin}   best of {reps}")
row("measurement", "value", "reference", "target")
t = timing(["sweep", case(40000), "-q"])
for fmt, extra in (("CSV", ["--csv"]), ("JSON", [])):
    w = best(["sweep", case(40000), "-q", "-o", out("a")] + extra)
    row(f"sweep 4e4 {fmt}: end to end / timing.seconds", f"{w:.4f} s", f"{t:.4f} s", f"{w / t:.2f}x (<= 3)", w)
w1 = best(["sweep", case(400000), "-q", "--csv", "--threads", "1", "-o", out("b")], pin=True)
row("one core, CSV, 4e5 points: collisions/s", f"{400000 / w1:.3g}", f"{w1:.3f} s", ">= 4e5", w1)
peak = subprocess.run(["/usr/bin/time", "-f", "%M", bin, "sweep", case(1000000), "-q", "--csv", "-o", out("c")],
                      check=True, stderr=subprocess.PIPE, text=True).stderr.split()[-1]  # KB
row("1e6-point sweep to CSV: peak RSS", f"{int(peak) / 1024:.1f} MB", "", "< 200 MB")
w2 = best(["sweep", case(400000), "-q", "--csv", "--threads", "2", "-o", out("b")])
w1u = best(["sweep", case(400000), "-q", "--csv", "--threads", "1", "-o", out("b")])
row("4e5, CSV end to end: 1 thread / 2 threads", f"{w1u / w2:.2f}x", f"{w2:.3f} s", ">= 1.8", w2)
t1 = timing(["sweep", case(400000), "-q", "--threads", "1"])
t2 = timing(["sweep", case(400000), "-q", "--threads", "2"])
row("4e5, timing.seconds: 1 thread / 2 threads", f"{t1 / t2:.2f}x", f"{t2:.3f} s", ">= 1.8")
def overwrite(args):  # the same run onto the file the previous run left
    subprocess.run([bin] + args, check=True, stdout=subprocess.DEVNULL)
    os.sync()
    walls = []
    for _ in range(reps):
        t0 = time.perf_counter()
        subprocess.run([bin] + args, check=True, stdout=subprocess.DEVNULL)
        walls.append(time.perf_counter() - t0)
        os.sync()
    return min(walls)
for fmt, extra in (("CSV", ["--csv"]), ("JSON", [])):
    w = overwrite(["sweep", case(40000), "-q", "-o", out("o")] + extra)
    row(f"sweep 4e4 {fmt}, over an existing file", f"{w:.4f} s", f"{t:.4f} s", f"{w / t:.2f}x")
print(f"load: {os.getloadavg()}")
PY

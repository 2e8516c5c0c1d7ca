#!/usr/bin/env python3
"""Fresh attack of the issue-21 classes (docs/benchmarks.md "Hardening"): injection through plot
names and texts, the Python conversion, lost or wrong outputs, unbounded work, messages and
exported values. New cases, none of the issue's own. Each case is bounded (timeout 60 s) and
classified: signal, wrong exit code, stray file or scratch directory, injected command run,
slow (over its own bound), wrong text (a message with raw bytes, a value off).
usage: tools/attack_issue21.py BUILD   (BUILD/ludingcal and BUILD/python)"""
import json, os, shutil, signal, socket, subprocess, sys, tempfile, time

BUILD = os.path.abspath(sys.argv[1])
BIN = os.path.join(BUILD, "ludingcal")
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CASES = os.path.join(ROOT, "cases")
PY = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable
GNUPLOT = shutil.which("gnuplot") is not None
load = lambda n: json.load(open(os.path.join(CASES, n)))
results = []  # (name, problems)


def run(args, cwd, env=None, timeout=60, stdin=None, **kw):
    t0 = time.monotonic()
    try:
        p = subprocess.run(args, cwd=cwd, env=env, capture_output=True, timeout=timeout, stdin=stdin, **kw)
        return p.returncode, p.stdout, p.stderr, time.monotonic() - t0
    except subprocess.TimeoutExpired:
        return "timeout", b"", b"", timeout


def raw_bytes(b):  # control bytes other than the message's own newlines, or 0xFF, on stderr
    return any((c < 0x20 and c not in (0x0a,)) or c in (0x7f, 0xff) for c in b)


def case(name, args, ok=(0,), files=None, want=None, slow=30.0, obj=None, text=None, env=None, setup=None,
         check=None):
    d = tempfile.mkdtemp(prefix="atk21-")
    scratch = os.path.join(d, "tmp")
    os.mkdir(scratch)
    e = dict(os.environ)
    e["TMPDIR"] = scratch
    e.update({k: v.replace("{d}", d) for k, v in (env or {}).items()})
    if obj is not None or text is not None:
        with open(os.path.join(d, "in.json"), "w", encoding="utf-8", errors="surrogateescape") as f:
            f.write(text if text is not None else json.dumps(obj))
    made = set(os.listdir(d))
    if setup: setup(d)
    before = set(os.listdir(d)) - made  # what the setup planted (not counted as left behind)
    rc, out, err, secs = run([BIN] + args, d, env=e)
    problems = []
    if rc == "timeout": problems.append("timeout")
    elif rc < 0 or rc >= 128: problems.append(f"signal {rc}")
    elif rc not in ok: problems.append(f"exit {rc} not in {ok}")
    if secs > slow: problems.append(f"slow {secs:.1f} s")
    if os.listdir(scratch): problems.append(f"scratch left {os.listdir(scratch)}")
    for root, _, fs in os.walk(d):
        if any(f.startswith("PWNED") for f in fs): problems.append("injected command ran")
    left = sorted(set(os.listdir(d)) - before - {"tmp"})
    if files is not None and left != sorted(files) and rc != "timeout": problems.append(f"files {left}, want {files}")
    if raw_bytes(err): problems.append("raw bytes on stderr")
    if want and want not in err.decode(errors="replace") + out.decode(errors="replace"):
        problems.append(f"missing {want!r}")
    if check:
        msg = check(d, rc, out, err)
        if msg: problems.append(msg)
    results.append((name, problems, rc, err.decode(errors="replace").strip()[:140]))
    shutil.rmtree(d, ignore_errors=True)


curve, adhesive, sticking, demcase = (load("curve-section5.json"), load("collide-adhesive.json"),
                                      load("sweep-sticking.json"), load("collide-dem-liggghts.json"))

# -- injection: names and texts never reach gnuplot as commands ------------------------------------
if GNUPLOT:
    for nm in ("it's.svg", "`touch PWNED1`.svg", "a\\b\\\".svg", "x'\nsystem('touch PWNED2')\n'.svg",
               "./-dash.svg", "%s%n%x.png", "\r\nset output 'PWNED3'\r\n.svg"):
        case(f"plot name {nm!r}", ["curve", "in.json", "--plot", nm, "-q", "-o", "r.json"], obj=curve,
             files=sorted(["in.json", "r.json", os.path.basename(nm)]))
    desc = dict(curve, description='t"\nsystem("touch PWNED4")\n#\r`touch PWNED5`\\\n')
    case("description with gnuplot commands", ["curve", "in.json", "--plot", "d.svg", "-o", "r.json"], obj=desc,
         files=["d.svg", "in.json", "r.json"])
    odd_tmp = "at'k\n21;`touch PWNED6`"
    case("TMPDIR with quote, newline and backquotes", ["curve", "in.json", "--plot", "p.svg", "-o", "r.json"],
         obj=curve, env={"TMPDIR": "{d}/" + odd_tmp}, setup=lambda d: os.mkdir(os.path.join(d, odd_tmp)),
         files=["in.json", "p.svg", "r.json"],
         check=lambda d, *a: None if not os.listdir(os.path.join(d, odd_tmp)) else "scratch left in TMPDIR")
    def planted(d):
        os.mkdir(os.path.join(d, "x;y'z"))
    case("plot into a directory named x;y'z", ["curve", "in.json", "--plot", "x;y'z/p.svg", "-o", "r.json"],
         obj=curve, setup=planted, files=["in.json", "r.json"])
    def victim(d):
        open(os.path.join(d, "victim"), "w").write("keep")
        os.symlink("victim", os.path.join(d, "link.svg"))
    case("plot onto a link replaces the link", ["curve", "in.json", "--plot", "link.svg", "-o", "r.json"], obj=curve,
         setup=victim, check=lambda d, *a: None if open(os.path.join(d, "victim")).read() == "keep" else "victim written")
    case("failed plot into a missing directory", ["sweep", "in.json", "-q", "--plot", "dir/x.png"],
         obj=sticking, ok=(1,), files=["in.json"])

# -- the Python conversion ----------------------------------------------------------------------------
PYCASES = r'''
import json, sys, math
sys.path.insert(0, sys.argv[1])
import ludingcal as lc, numpy as np
case = json.load(open(sys.argv[2]))
out = {}
def t(name, f, want):
    try:
        r = f(); got = "ok"
    except lc.InputError as e: got = "InputError"; r = str(e)
    except MemoryError: got = "MemoryError"; r = ""
    except Exception as e: got = type(e).__name__; r = str(e)
    out[name] = [got == want, got, str(r)[:120]]
class Appender:
    def __init__(s, lst): s.lst = lst
    def tolist(s): s.lst.extend([1.0] * 1000); s.lst.clear(); return 0.5
l = [1.0, None]; l[1] = Appender(l)
t("tolist empties its own list", lambda: lc._core._echo({"a": l}), "ok")
class Deleter:
    def __init__(s, d): s.d = d
    def tolist(s): s.d.clear(); return [Deleter2()]
class Deleter2:
    def item(s): return 2
outer = {"x": {"y": None}}; outer["x"]["y"] = Deleter(outer)
t("tolist clears the outer dict", lambda: lc._core._echo(outer), "ok")
class Selfish:
    def tolist(s): return s
t("tolist returns itself", lambda: lc._core._echo({"a": Selfish()}), "InputError")
class Raises:
    @property
    def tolist(s): raise RuntimeError("boom")
t("tolist property raises", lambda: lc._core._echo({"a": Raises()}), "InputError")
deep = 0.0
for _ in range(40): deep = [deep]
class Deep:
    def tolist(s): return deep
t("tolist returns 40 levels", lambda: lc._core._echo({"a": Deep()}), "InputError")
t("bytes value", lambda: lc._core._echo({"a": b"x"}), "InputError")
class F(float): pass
t("float subclass nan", lambda: lc._core._echo({"a": F("nan")}), "InputError")
import enum
class E(enum.IntEnum): A = 3
t("IntEnum value", lambda: lc._core._echo({"a": E.A}) == {"a": 3} or 1 / 0, "ok")
t("2**63 exactly", lambda: lc._core._echo({"a": 2**63})["a"] == 2**63 or 1 / 0, "ok")
t("-2**63-1 as a double", lambda: lc._core._echo({"a": -2**63 - 1})["a"] == float(-2**63 - 1) or 1 / 0, "ok")
t("object array with nan", lambda: lc._core._echo({"a": np.array([1.0, float("nan")], dtype=object)}), "InputError")
t("4e6+1 values", lambda: lc._core._echo({"a": [None] * 4000001}), "InputError")
t("33 MiB of text", lambda: lc._core._echo({"a": "x" * (33 << 20)}), "InputError")
t("threads np.int64(2**40)", lambda: lc.sweep(json.load(open(sys.argv[3])), threads=np.int64(2**40)), "InputError")
t("points np.uint64(3)", lambda: lc.curve(json.load(open(sys.argv[4])), points=np.uint64(3)), "ok")
t("seed -1", lambda: lc.synth(json.load(open(sys.argv[5])), seed=-1), "InputError")
t("restitution of a missing file", lambda: lc.restitution("/nonexistent/c.json", []), "InputError")
t("surrogate in a nested key", lambda: lc._core._echo({"a": [{"\udfff": 1}]}), "InputError")
dem = json.load(open(sys.argv[6])); dem["dem"]["steps_per_period"] = 1e4; dem["dem"]["phases"] = 64
t("restitution dem 1e4 velocities over budget", lambda: lc.restitution(dem, np.full(10000, 2.0)), "InputError")
t("longdouble array element", lambda: lc._core._echo({"a": np.array([1, 2], dtype=np.longdouble)}), "InputError")
print(json.dumps(out))
'''


def python_cases():
    with tempfile.TemporaryDirectory() as d:
        script = os.path.join(d, "p.py")
        open(script, "w").write(PYCASES)
        rc, out, err, secs = run([PY, script, os.path.join(BUILD, "python"), os.path.join(CASES, "collide-adhesive.json"),
                                  os.path.join(CASES, "sweep-sticking.json"), os.path.join(CASES, "curve-section5.json"),
                                  os.path.join(CASES, "fit-noisy.synth.json"), os.path.join(CASES, "collide-dem-liggghts.json")],
                                 d, timeout=120)
        if rc != 0:
            results.append(("python cases", [f"exit {rc}"], rc, err.decode(errors="replace")[-300:]))
            return
        for name, (good, got, msg) in json.loads(out).items():
            results.append((f"python: {name}", [] if good else [f"got {got}"], 0, msg))


if os.path.isdir(os.path.join(BUILD, "python", "ludingcal")): python_cases()

# -- outputs --------------------------------------------------------------------------------------
case("-o /dev/stderr is written through", ["curve", "in.json", "-q", "-o", "/dev/stderr"], obj=curve, files=["in.json"],
     want='"vertices"', check=lambda d, rc, out, err: None if not out else "stdout written")
def fd3(d):
    pass
rc, out, err, _ = run(["sh", "-c", f'"{BIN}" curve "{CASES}/curve-section5.json" -o /dev/fd/3 3>"$0"; echo $?',
                       os.path.join(tempfile.gettempdir(), "atk21-fd3.json")], "/tmp")
ok3 = out.strip() == b"0" and '"vertices"' in open("/tmp/atk21-fd3.json").read()
results.append(("-o /dev/fd/3 into a redirected descriptor", [] if ok3 else ["not written"], 0, ""))
os.remove("/tmp/atk21-fd3.json")
case("-o /dev/fd/9 not open", ["curve", "in.json", "-o", "/dev/fd/9"], obj=curve, ok=(1,), files=["in.json"],
     want="Bad file descriptor")
case("-o a dangling link into a missing directory", ["curve", "in.json", "-o", "l.json"], obj=curve, ok=(0,),
     setup=lambda d: os.symlink("nodir/x.json", os.path.join(d, "l.json")), files=["in.json"],
     check=lambda d, *a: None if not os.path.islink(os.path.join(d, "l.json")) else "link kept")  # replaced, never followed
case("-o 254-byte name of 2-byte characters", ["curve", "in.json", "-o", "é" * 124 + "x.json"], obj=curve,
     files=["in.json", "é" * 124 + "x.json"])
case("-o 256-byte name", ["curve", "in.json", "-o", "n" * 251 + ".json"], obj=curve, ok=(1,), files=["in.json"])
def readonly(d):
    os.mkdir(os.path.join(d, "ro")); os.chmod(os.path.join(d, "ro"), 0o500)
if os.geteuid() != 0:
    case("-o into a read-only directory", ["curve", "in.json", "-o", "ro/x.json"], obj=curve, ok=(1,), setup=readonly,
         check=lambda d, *a: None if not os.listdir(os.path.join(d, "ro")) else "left a file")
case("-o a/../x.svg --plot x.svg", ["curve", "in.json", "-o", "a/../x.svg", "--plot", "x.svg"], obj=curve, ok=(2,),
     setup=lambda d: os.mkdir(os.path.join(d, "a")), files=["in.json"], want="is the file -o writes too")
def hardlink(d):
    open(os.path.join(d, "h.svg"), "w").write("x"); os.link(os.path.join(d, "h.svg"), os.path.join(d, "h2.svg"))
case("--plot a hard link of the -o file", ["curve", "in.json", "-o", "h.svg", "--plot", "h2.svg"], obj=curve, ok=(2,),
     setup=hardlink, files=["in.json"], want="is the file -o writes too")
def odd_entries(d):
    r = os.path.join(d, "ref"); os.mkdir(r)
    shutil.copy(os.path.join(ROOT, "reference", "collide-adhesive.json"), r)
    os.mkdir(os.path.join(d, "cases")); shutil.copy(os.path.join(CASES, "collide-adhesive.json"), os.path.join(d, "cases"))
    s = socket.socket(socket.AF_UNIX); s.bind(os.path.join(r, "sock.json")); s.close()
    os.symlink("nowhere", os.path.join(r, "dangling.json")); os.mkdir(os.path.join(r, "dir.json"))
case("check with a socket, a dangling link and a directory", ["check", "ref"], setup=odd_entries, want="skipped sock.json")
for cmd, arg in (("synth", os.path.join(CASES, "fit-noisy.synth.json")), ("export", os.path.join(CASES, "collide-dem-liggghts.json"))):
    extra = ["--to", "yade"] if cmd == "export" else []
    rc, out, err, _ = run(["sh", "-c", f'"{BIN}" {cmd} "{arg}" {" ".join(extra)} > /dev/full'], "/tmp")
    results.append((f"{cmd} into /dev/full", [] if rc == 1 else [f"exit {rc}"], rc, err.decode(errors="replace")[:100]))
rc, out, err, _ = run(["sh", "-c", f'"{BIN}" sweep "{CASES}/sweep-sticking.json" -q --csv -o /dev/stdout | head -c 10 >/dev/null; echo "${{PIPESTATUS:-}}"'], "/tmp")
results.append(("sweep -o /dev/stdout into a closed pipe", [] if not raw_bytes(err) else ["raw"], 0, err.decode()[:100]))
def sigterm_plot():
    if not GNUPLOT: return
    d = tempfile.mkdtemp(prefix="atk21-")
    scratch = os.path.join(d, "tmp"); os.mkdir(scratch)
    big = dict(sticking); big["sweep"] = {"velocities": {"from": 1e-3, "to": 10, "count": 1000000, "spacing": "log"}}
    json.dump(big, open(os.path.join(d, "in.json"), "w"))
    p = subprocess.Popen([BIN, "sweep", "in.json", "-q", "--method", "rk8pd", "--plot", "p.svg", "-o", "r.json"], cwd=d,
                         env=dict(os.environ, TMPDIR=scratch), stderr=subprocess.DEVNULL)
    time.sleep(1.0); p.send_signal(signal.SIGTERM); rc = p.wait(30)
    left = sorted(set(os.listdir(d)) - {"in.json", "tmp"}) + os.listdir(scratch)
    results.append(("SIGTERM during a plotted sweep", [] if rc == -signal.SIGTERM and not left else [f"rc {rc}, left {left}"], rc, ""))
    shutil.rmtree(d, ignore_errors=True)
sigterm_plot()

# -- work budget ----------------------------------------------------------------------------------
demsweep = dict(demcase, sweep={"velocities": {"from": 0.1, "to": 10, "count": 1000000}})
case("dem sweep of 1e6 velocities", ["sweep", "in.json", "-q"], obj=demsweep, ok=(2,), slow=10, want="estimated work")
d4096 = json.loads(json.dumps(demcase)); d4096["dem"].update(phases=4096, steps_per_period=10000)
case("dem 4096 phases at 1e4 steps per period (6.6e7 steps)", ["collide", "in.json"], obj=d4096, slow=20)
dgap = json.loads(json.dumps(demcase)); dgap["dem"]["start_gap"] = 1.0; dgap["impact"]["velocity"] = 1e-3
case("dem start_gap 1 m at 1 mm/s", ["collide", "in.json"], obj=dgap, ok=(2,), want="dem.start_gap")
vsweep = dict(sticking, solver={"method": "verlet", "dt": 1e-10})
case("verlet sweep at dt 1e-10", ["sweep", "in.json", "-q"], obj=vsweep, ok=(2,), want="solver.dt", slow=10)
vok = dict(sticking, solver={"method": "verlet"}); vok["sweep"] = {"velocities": {"from": 0.01, "to": 1, "count": 20000}}
case("verlet sweep of 2e4 velocities (default step)", ["sweep", "in.json", "-q"], obj=vok, slow=30)
case("fit --max-evaluations 1e8", ["fit", os.path.join(CASES, "fit-noisy.json"), "-q", "--max-evaluations", "100000000"],
     ok=(2,), want="estimated work")
dfit = load("fit-dem-liggghts.json"); dfit["case"]["dem"]["phases"] = 4096
case("dem fit at 4096 phases", ["fit", "in.json", "-q"], obj=dfit, ok=(2,), want="dem.phases", slow=10)

# -- messages ---------------------------------------------------------------------------------------
dden = json.loads(json.dumps(demcase)); dden["dem"]["code"] = "mercurydpm"; dden["contact"]["pullOffForce"] = -1e-310
case("dem f0 denormal in mercurydpm", ["collide", "in.json"], obj=dden, ok=(2,), want="-1e-310")
dphi = json.loads(json.dumps(demcase)); dphi["dem"]["code"] = "mercurydpm"; dphi["contact"]["coefficientPlasticityDepth"] = 1.5
case("mercurydpm phi_f 1.5", ["collide", "in.json"], obj=dphi, ok=(2,))
case("unknown option with 0xFF", ["curve", os.path.join(CASES, "curve-section5.json"), os.fsdecode(b"--b\xffogus")], ok=(2,))
case("--method with a terminal escape", ["collide", os.path.join(CASES, "collide-adhesive.json"), "--method", "\x1b[2Jrk"], ok=(2,))
case("case file name with 0xFF", ["curve", os.fsdecode(b"/none/\xff\x1b.json")], ok=(2,), want="\\xff")
def options_neg_zero(d):
    r = os.path.join(d, "ref"); os.mkdir(r); os.mkdir(os.path.join(d, "cases"))
    ref = json.load(open(os.path.join(ROOT, "reference", "curve-f0.json"))); ref["options"] = {"points": -0.0}
    json.dump(ref, open(os.path.join(r, "curve-f0.json"), "w"))
    shutil.copy(os.path.join(CASES, "curve-f0.json"), os.path.join(d, "cases"))
case("check options.points -0.0", ["check", "ref"], setup=options_neg_zero, ok=(2,), want="options.points")

# -- exported values --------------------------------------------------------------------------------
def exact_e(e, code):
    c = json.loads(json.dumps(adhesive)); c["contact"].pop("gamma_n", None); c["contact"]["coefficientRestitution"] = e
    def chk(d, rc, out, err):
        txt = out.decode()
        s15 = "%.15g" % e
        want = s15 if float(s15) == e else "%.17g" % e
        return None if want in txt else f"e {want} not in the export"
    case(f"export {code} e = {e!r}", ["export", "in.json", "--to", code], obj=c, check=chk)
for code in ("liggghts-luding", "liggghts-hysteresis", "aspherix", "mercurydpm"):
    for e in (0.5, 0.050000001, 0.999999, 0.3333333333333333):
        exact_e(e, code)
for r1, r2 in ((1e-12, 1e-12), (1e6, 1e6), (1e6, 1e-12), (3e-7, 2e5)):
    c = json.loads(json.dumps(adhesive)); c["bodies"][0]["radius"] = r1; c["bodies"][1]["radius"] = r2
    def chk(d, rc, out, err, r1=r1, r2=r2):
        if rc != 0: return None  # refused with a reason is allowed
        t = out.decode(); y = float(t.split("young=")[1].split(",")[0])
        kp = float(t.split("kp = ")[1].split(" ")[0]); rr = min(r1, r2)
        import math
        back = y * math.pi * rr * rr / (r1 + r2)
        return None if math.isfinite(y) and abs(back - kp) <= 4e-16 * kp * 4 else f"young {y} gives kp {back} != {kp}"
    case(f"woo young at radii {r1:g}/{r2:g}", ["export", "in.json", "--to", "woo"], obj=c, ok=(0, 2), check=chk)
wall = json.loads(json.dumps(adhesive)); wall["bodies"][1] = {"wall": True}
case("woo export against a wall", ["export", "in.json", "--to", "woo"], obj=wall, ok=(0, 2))

failed = [r for r in results if r[1]]
for name, problems, rc, msg in results:
    print(f"{'FAIL' if problems else 'ok  '} {name[:60]:60s} rc={rc} {'; '.join(problems)} {msg[:100]!r}")
print(json.dumps({"cases": len(results), "failed": len(failed)}))
sys.exit(1 if failed else 0)

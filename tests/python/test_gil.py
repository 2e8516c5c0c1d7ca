"""Long runs release the GIL (another Python thread runs meanwhile) and a signal handler's
exception (Ctrl-C: KeyboardInterrupt) stops them within a fraction of a second."""
import os
import signal
import threading
import time

import pytest

from conftest import SOURCE, load

STICKING = SOURCE / "cases" / "sweep-sticking.json"
NOISY = SOURCE / "cases" / "fit-noisy.json"


def long_sweep(count):
    """The sweep case over `count` velocities with the GSL stepper at a tight tolerance (slow)."""
    case = load(STICKING)
    case["sweep"] = {"velocities": {"from": 0.05, "to": 2.0, "count": count}}
    return case, {"method": "rk8pd", "rel_tol": 1e-12}


def sweep_beside_a_ticking_thread(lc, count):
    """Runs the sweep in a worker while this thread sleeps 5 ms at a time; (span, wake-up times)."""
    case, solver = long_sweep(count)
    span = {}

    def run():
        span["start"] = time.monotonic()
        lc.sweep(case, threads=1, **solver)
        span["end"] = time.monotonic()

    worker = threading.Thread(target=run)
    ticks = []
    worker.start()
    while worker.is_alive():
        time.sleep(0.005)  # needs the GIL to wake up
        ticks.append(time.monotonic())
    worker.join()
    return span, ticks


def test_another_thread_runs_while_a_sweep_computes(lc):
    # The sweep must last long enough to show anything: its length grows until it takes > 0.4 s
    # (an idle machine computes 8000 points in ~0.35 s, a loaded one takes seconds).
    for count in (8000, 32000, 128000):
        span, ticks = sweep_beside_a_ticking_thread(lc, count)
        duration = span["end"] - span["start"]
        if duration > 0.4:
            break
    assert duration > 0.4, "the sweep is too short to show anything; raise its count"
    # Holding the GIL, the C++ computation would leave this thread no wake-up at all until it
    # returns (Python hands the GIL over only while running bytecode, i.e. during the short
    # conversions at the start and the end); released, it wakes every ~5 ms (fewer on a loaded
    # machine, so the bound is loose). Counted: wake-ups in the middle half of the sweep.
    middle = [t for t in ticks if span["start"] + duration / 4 < t < span["end"] - duration / 4]
    assert len(middle) >= 5, (len(middle), duration)


class Stop(Exception):
    pass


@pytest.fixture
def sigint_raises_stop():
    """SIGINT raises Stop (not KeyboardInterrupt, which would also end pytest if it came late)."""
    def handler(signum, frame):
        raise Stop()
    previous = signal.signal(signal.SIGINT, handler)
    yield lambda delay: threading.Timer(delay, os.kill, (os.getpid(), signal.SIGINT)).start()
    signal.signal(signal.SIGINT, previous)


def test_ctrl_c_stops_a_long_sweep(lc, sigint_raises_stop):
    case, solver = long_sweep(200000)  # minutes of work
    sigint_raises_stop(0.3)
    start = time.monotonic()
    with pytest.raises(Stop):
        lc.sweep(case, threads=1, **solver)  # one thread: the poll runs as each chunk of 256 points ends
    assert time.monotonic() - start < 3.0


def test_ctrl_c_stops_a_long_fit(lc, sigint_raises_stop):
    target = load(NOISY)
    sigint_raises_stop(0.3)
    start = time.monotonic()
    with pytest.raises(Stop):
        # 6e6 evaluations x 15 data: inside the work budget of 1e8 collisions, minutes of work
        lc.fit(target, max_evaluations=6000000, method="rk8pd", rel_tol=1e-12)
    assert time.monotonic() - start < 3.0


def test_keyboard_interrupt_is_what_ctrl_c_raises(lc):
    case, solver = long_sweep(200000)
    threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT)).start()
    with pytest.raises(KeyboardInterrupt):
        lc.sweep(case, threads=1, **solver)

"""Two analyses at once in threads (the GIL is released while the library works) give what one at a
time gives, to the bit."""

import json
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import zmpkit
from conftest import sample

JOBS = [("walk8-push", {}), ("walk4-stabilized", dict(lowpass_hz=8.0)), ("sway", {}),
        ("walk4-open", dict(no_savitzky_golay=True))]


def run(job):
    name, keywords = job
    analysis = zmpkit.analyze(zmpkit.import_trial(sample(name)), **keywords)
    return analysis, {k: np.array(v) for k, v in analysis.series.items()}


def test_two_analyses_in_threads_equal_one_at_a_time():
    alone = [run(job) for job in JOBS]
    with ThreadPoolExecutor(max_workers=2) as pool:
        together = list(pool.map(run, JOBS * 2))
    for (a, series_a), (b, series_b) in zip(alone * 2, together):
        assert json.dumps(a.metrics) == json.dumps(b.metrics)
        assert series_a.keys() == series_b.keys()
        for name in series_a:
            np.testing.assert_array_equal(series_a[name], series_b[name], err_msg=name)


def test_the_gil_is_released_while_the_library_works(walk4):
    # With a switch interval far longer than the test, threads change hands only where one lets go of
    # the GIL on its own: the main thread at each sleep(0), the worker only inside zmpkit's calls. So
    # the main thread runs while the worker is inside analyze exactly when analyze lets go.
    import sys
    import threading
    import time

    trial = zmpkit.import_trial(sample("walk8-push"))
    inside, done = threading.Event(), threading.Event()
    counts = []

    def worker():
        inside.set()
        for _ in range(3):
            zmpkit.analyze(trial)
        done.set()

    interval = sys.getswitchinterval()
    sys.setswitchinterval(30.0)
    try:
        thread = threading.Thread(target=worker)
        thread.start()
        inside.wait()
        ticks = 0
        while not done.is_set():
            ticks += 1
            time.sleep(0)
        counts.append(ticks)
        thread.join()
    finally:
        sys.setswitchinterval(interval)
    assert counts[0] > 10, counts

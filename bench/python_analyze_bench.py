#!/usr/bin/python3
"""`zmpkit.analyze` from Python against `zmpkit::Analyze` from C++ on the benchmark trial (60 s at 1 kHz of
the 29-DOF SampleRobot, bench/walking_trial.h), in one run (issue #22's target: Python at most 5 % slower).

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python_analyze_bench.py build/release [ROUNDS] [REPEATS]

The C++ program exports the trial once; both sides import that export and time only the analysis with
default options: ROUNDS rounds (default 8), each REPEATS analyses (default 3) in C++ (a fresh process,
its import not timed) then in Python, interleaved so that the host's load falls on both alike. It prints
the median wall and CPU time of each side and their ratios. Results: bench/RESULTS.md."""

import os
import statistics
import subprocess
import sys
import tempfile
import time
import warnings

import zmpkit


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else "build/release"
    rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 8
    repeats = int(sys.argv[3]) if len(sys.argv) > 3 else 3
    program = os.path.join(build, "bench", "python_analyze_bench")
    with tempfile.TemporaryDirectory() as scratch:
        trial_dir = os.path.join(scratch, "bench-trial")
        subprocess.run([program, "--export", trial_dir], check=True)
        # The bench trial's hand sensors make the feet's sides a guess: warned once here, not per round.
        warnings.simplefilter("once", zmpkit.ZmpkitWarning)
        trial = zmpkit.import_trial(trial_dir)
        zmpkit.analyze(trial)  # untimed, as the C++ side's first: pages, caches
        cpp, python, cpp_cpu, python_cpu = [], [], [], []
        for _ in range(rounds):
            out = subprocess.run([program, "--time", trial_dir, str(repeats)], check=True, capture_output=True,
                                 text=True).stdout
            for line in out.splitlines():
                wall, cpu = map(float, line.split())
                cpp.append(wall)
                cpp_cpu.append(cpu)
            for _ in range(repeats):
                cpu_start, start = time.process_time(), time.perf_counter()
                zmpkit.analyze(trial)
                python.append(time.perf_counter() - start)
                python_cpu.append(time.process_time() - cpu_start)
    c, p = statistics.median(cpp), statistics.median(python)
    print(f"trial: {len(trial)} samples, {trial.model.nq} DOF; {rounds} rounds x {repeats} analyses per side")
    print(f"C++    Analyze:        median {1000 * c:.1f} ms (min {1000 * min(cpp):.1f}, max {1000 * max(cpp):.1f})")
    print(f"Python zmpkit.analyze: median {1000 * p:.1f} ms (min {1000 * min(python):.1f}, max {1000 * max(python):.1f})")
    print(f"ratio Python / C++: {p / c:.3f} (medians), {min(python) / min(cpp):.3f} (minima)")
    cc, pc = statistics.median(cpp_cpu), statistics.median(python_cpu)
    print(f"CPU time: C++ median {1000 * cc:.1f} ms, Python median {1000 * pc:.1f} ms, ratio {pc / cc:.3f} "
          f"(minima {1000 * min(cpp_cpu):.1f} / {1000 * min(python_cpu):.1f} ms, ratio {min(python_cpu) / min(cpp_cpu):.3f})")
    print(f"load average at the end: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()

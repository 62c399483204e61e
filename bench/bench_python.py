#!/usr/bin/env python3
"""Cost of coopdyn from Python (the table "Python bindings" of bench/PERFORMANCE.md).

    build/pyvenv-python/bin/python bench/bench_python.py [--n 1000000] [--repeats 5]

Measures, for the paper's inverse dynamics (eq. 4.4):
  1. one call from Python on one state (numpy (9,), (4,), (4,) in, (4,) out), and the
     cheapest bound call (a read-only property), so the binding's overhead can be read off;
  2. a batch of n states in one call (numpy (n, 9), (n, 4), (n, 4) in, (n, 4) out);
  3. the same loop in C++ (bench/bench_python_loop.cpp, compiled here with -O3 -DNDEBUG
     as the library's Release build is), over the same n states (memory-bound at 1e6:
     17 doubles in and 4 out per state) and over 1000 states that stay in the cache;
  4. the numpy formulation written from docs/model.md's closed forms
     (bench/numpy_reference.py), vectorised over the n states.
Each figure is the best of --repeats runs (the least disturbed by other load); the
1000-state batch, like its C++ loop, the best of thousands of single calls.
"""

import argparse
import os
import pathlib
import shutil
import subprocess
import sys
import timeit

import numpy as np

import coopdyn

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))
import numpy_reference  # noqa: E402


def states(n, seed=12):
    rng = np.random.default_rng(seed)
    return (rng.uniform(-7, 7, (n, 9)), rng.uniform(-10, 10, (n, 4)), rng.uniform(-5, 5, (n, 4)))


def best(fn, number, repeats):
    return min(timeit.repeat(fn, number=number, repeat=repeats)) / number


def cpp_loop(n, repeats):
    source = ROOT / "bench/bench_python_loop.cpp"
    out = ROOT / "build/python-bench/bench_python_loop"
    out.parent.mkdir(parents=True, exist_ok=True)
    if not out.exists() or out.stat().st_mtime < source.stat().st_mtime:
        eigen = subprocess.run(["pkg-config", "--cflags", "eigen3"], capture_output=True, text=True).stdout.split()
        compiler = os.environ.get("CXX", "c++")
        launcher = [shutil.which("ccache")] if shutil.which("ccache") else []
        subprocess.run(launcher + [compiler, "-std=c++17", "-O3", "-DNDEBUG", f"-I{ROOT / 'include'}"]
                       + (eigen or ["-I/usr/include/eigen3"]) + [str(source), "-o", str(out)], check=True)
    run = subprocess.run([str(out), str(n), str(repeats)], capture_output=True, text=True, check=True)
    return float(run.stdout.split()[0]) * 1e-9


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=1_000_000)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()

    p = coopdyn.Parameters.defaults()
    model = coopdyn.PaperModel(p)
    Q, V, A = states(args.n)
    q, v, a = Q[0].copy(), V[0].copy(), A[0].copy()

    single = best(lambda: model.inverse_dynamics(q, v, a), 20000, args.repeats)
    trivial = best(lambda: model.width, 20000, args.repeats)
    ql, vl, al = list(q), list(v), list(a)
    from_lists = best(lambda: model.inverse_dynamics(ql, vl, al), 5000, args.repeats)
    batched = best(lambda: model.inverse_dynamics(Q, V, A), 1, args.repeats)
    cpp = cpp_loop(args.n, args.repeats)
    k = 1000  # a batch that stays in the cache, as a sampling-based MPC's would
    Qk, Vk, Ak = Q[:k].copy(), V[:k].copy(), A[:k].copy()
    small = best(lambda: model.inverse_dynamics(Qk, Vk, Ak), 1, 4000) / k  # best single call, as the C++ loop
    cpp_small = cpp_loop(k, 20000)
    m = min(args.n, 200_000)  # numpy's temporaries for 1e6 states would be 10 arrays of 128 MB
    vectorised = best(lambda: numpy_reference.inverse_dynamics(p, Q[:m], V[:m], A[:m]), 1, args.repeats) / m
    looped_n = 20000
    looped = best(lambda: [model.inverse_dynamics(Q[i], V[i], A[i]) for i in range(looped_n)], 1,
                  args.repeats) / looped_n

    per_state = batched / args.n
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} CPUs; numpy {np.__version__}")
    print(f"one call, one state (numpy in/out):      {single * 1e9:8.0f} ns")
    print(f"one call, one state (lists in):          {from_lists * 1e9:8.0f} ns")
    print(f"cheapest bound call (property read):     {trivial * 1e9:8.0f} ns")
    print(f"Python loop of single calls, per state:  {looped * 1e9:8.0f} ns")
    print(f"batched, {args.n} states in one call:  {batched * 1e3:8.1f} ms = {per_state * 1e9:6.1f} ns/state"
          f" = {1 / per_state / 1e6:5.1f} M states/s")
    print(f"C++ loop, per state:                     {cpp * 1e9:8.1f} ns = {1 / cpp / 1e6:5.1f} M states/s"
          f"  (batched : C++ = {per_state / cpp:.2f})")
    print(f"batched, {k} states in one call, per state: {small * 1e9:6.1f} ns = {1 / small / 1e6:5.1f} M states/s")
    print(f"C++ loop over {k} states, per state:     {cpp_small * 1e9:6.1f} ns = {1 / cpp_small / 1e6:5.1f} M states/s"
          f"  (batched : C++ = {small / cpp_small:.2f})")
    print(f"numpy closed forms, per state ({m}):  {vectorised * 1e9:8.1f} ns = {1 / vectorised / 1e6:5.2f} M states/s"
          f"  (numpy : batched = {vectorised / per_state:.1f})")


if __name__ == "__main__":
    main()

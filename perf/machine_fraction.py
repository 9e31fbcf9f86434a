#!/usr/bin/python3
"""The fused force kernel's fraction of this machine's limits: runs the
harness's force-kernel benchmarks (2D and 3D, ~1e5 particles, the defaults)
with the triad (memory bandwidth) and FMA (flop rate) benchmarks in one
invocation, and prints the kernel's flop rate and estimated DRAM traffic as
fractions of the two (cost model in perf/bench_solver.cpp).

  usage: perf/machine_fraction.py [PORESPH_BENCH]   (from the repository root)
"""
import json
import os
import subprocess
import sys

bench = sys.argv[1] if len(sys.argv) > 1 else "build/openmp/perf/poresph_bench"
env = dict(os.environ, OMP_PROC_BIND=os.environ.get("OMP_PROC_BIND", "spread"),
           OMP_PLACES=os.environ.get("OMP_PLACES", "threads"))
out = subprocess.run([bench, "--benchmark_format=json", "--benchmark_min_time=0.5",
                      "--benchmark_filter=BM_Triad|BM_FMA|BM_ForceKernel<3>/46/0/1/0|BM_ForceKernel<2>/316/0/1/0"],
                     check=True, capture_output=True, text=True, env=env).stdout
runs = {b["name"].split("/manual_time")[0]: b for b in json.loads(out)["benchmarks"]}
bandwidth = runs["BM_Triad/33554432"]["bytes_per_s"]
flops = runs["BM_FMA"]["flops_per_s"]
print(f"machine: triad {bandwidth / 1e9:.1f} GB/s, FMA loop {flops / 1e9:.1f} GFLOP/s "
      f"({int(runs['BM_ForceKernel<3>/46/0/1/0']['threads'])} threads)")
print("| force kernel | pairs/s | GFLOP/s | fraction of FMA loop | est. GB/s | fraction of triad |")
print("|---|---|---|---|---|---|")
for dim, name in ((2, "BM_ForceKernel<2>/316/0/1/0"), (3, "BM_ForceKernel<3>/46/0/1/0")):
    b = runs[name]
    print(f"| {dim}D, {b['particles']:.0f} particles | {b['pairs_per_s']:.3g} | {b['flops_per_s'] / 1e9:.1f} "
          f"| {b['flops_per_s'] / flops:.0%} | {b['dram_bytes_per_s'] / 1e9:.2f} | {b['dram_bytes_per_s'] / bandwidth:.1%} |")

#!/usr/bin/env bash
# On a machine with an NVIDIA GPU: the unit suite and the smoke case on the
# CUDA build, then the 3D harness (team and range traversal) on the CUDA
# build and on the OpenMP build (all CPU cores) for comparison, in one go (a
# few minutes); writes a short report to $1 (default gpu-report.txt) and the
# harness JSON beside it.
# Expects build/cuda and build/openmp built here (bash cmake/bootstrap.sh
# cuda-build / test); libcudart.so.11.0 beside the binaries or in
# LD_LIBRARY_PATH. The test binaries run directly, not through ctest, whose
# files hold the absolute paths of the machine that built them.
set -uo pipefail
report=${1:-gpu-report.txt}
dir=$(dirname "$report")
filter='BM_(ForceKernel|WallKernel|Binning|Step)<3>/(22|46|100)/[01]/1/0'
export OMP_PROC_BIND=spread OMP_PLACES=threads
{
  echo "# poresph GPU check, $(date -u +%Y-%m-%dT%H:%MZ)"
  nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader 2>&1 | sed 's/^/device: /'
  echo "host: $(nproc) CPU cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2-)"
  echo
  echo "## Unit tests (CUDA build)"
  build/cuda/tests/poresph_tests --gtest_brief=1 2>&1 | grep -E 'poresph tests|PASSED|FAILED|^\[  FAILED|error' | head -40
  echo
  echo "## Smoke case (CUDA build)"
  build/cuda/src/poresph run cases/smoke.toml -o "$dir/gpu-smoke" --overwrite --quiet 2>&1 | tail -3
  grep -o '"steps": [0-9]*\|"state_readbacks": [0-9]*\|"particle_steps_per_s": [0-9.e+]*' "$dir/gpu-smoke/result.json"
  for b in cuda openmp; do
    echo
    echo "## Harness ($b build)"
    build/$b/perf/poresph_bench --benchmark_min_time=0.3 --benchmark_filter="$filter" \
      --benchmark_out="$dir/bench-$b.json" --benchmark_out_format=json 2>&1 | grep -E 'poresph_backend'
    for t in team range; do python3 perf/harness_report.py --dim 3 --traversal $t "$dir/bench-$b.json" 2>&1; done
  done
} | tee "$report"

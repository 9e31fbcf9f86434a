#!/usr/bin/env bash
# On a machine with an NVIDIA GPU: the test suite and the performance harness
# on the CUDA build, and the harness on the OpenMP build for comparison, in one
# go (a few minutes); writes a short report to $1 (default gpu-report.txt).
# Expects build/cuda and build/openmp built here (bash cmake/bootstrap.sh
# cuda-build / test); libcudart.so.11.0 beside the binaries or in LD_LIBRARY_PATH.
set -uo pipefail
report=${1:-gpu-report.txt}
{
  echo "# poresph GPU check, $(date -u +%Y-%m-%dT%H:%MZ)"
  nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader 2>&1 | sed 's/^/device: /'
  echo
  echo "## Tests (CUDA build)"
  (cd build/cuda && ctest --output-on-failure 2>&1 | tail -4)
  for b in cuda openmp; do
    echo
    echo "## Harness ($b build)"
    build/$b/perf/poresph_bench --benchmark_min_time=0.3 \
      --benchmark_filter='BM_(ForceKernel|WallKernel|Binning|Step)<3>/(22|46|100)/0/1/0' 2>&1 |
      grep -E 'poresph_backend|^BM_' | sed -E 's/ +bytes_per_particle=[^ ]+//'
  done
} | tee "$report"

#!/usr/bin/env bash
# On a machine with an NVIDIA GPU: the unit suite and the smoke case on the
# CUDA build, then the 3D harness (team and range traversal) on the CUDA
# build and on the OpenMP build (all CPU cores) for comparison, in one go (a
# few minutes); writes a short report to $1 (default gpu-report.txt) and the
# harness JSON beside it.
#
# Runs the executables of build/gpu-bundle (perf/gpu-bundle.sh: executables
# plus the libraries a bare GPU machine lacks, libcudart.so.11.0 among them;
# unpacked from build/gpu-bundle.tar.xz if only that was carried) when it
# exists, else those of build/cuda and build/openmp. The test binary
# runs directly, not through ctest, whose files hold the absolute paths of the
# machine that built them.
#
# From a session lent a GPU: here `bash cmake/bootstrap.sh test && bash
# cmake/bootstrap.sh cuda-build && bash perf/gpu-bundle.sh`, then the device
# tool's run with command "bash perf/gpu-check.sh $OUT/gpu-report.txt" and
# carry ["build/gpu-bundle.tar.xz"].
set -uo pipefail
report=${1:-gpu-report.txt}
dir=$(dirname "$report")
mkdir -p "$dir"
bundle=build/gpu-bundle
[ ! -d "$bundle" ] && [ -f "$bundle.tar.xz" ] && tar -C build -xJf "$bundle.tar.xz"
# exe BACKEND NAME: the path of executable NAME (poresph, poresph_tests,
# poresph_bench) of build BACKEND (cuda, openmp).
exe() {
  if [ -d "$bundle" ]; then
    echo "$bundle/bin-$1/$2"
  else
    case $2 in poresph) echo "build/$1/src/$2" ;; poresph_tests) echo "build/$1/tests/$2" ;; *) echo "build/$1/perf/$2" ;; esac
  fi
}
# Runs one of ours with the bundled libraries (not python3 or the system's tools).
ours() { LD_LIBRARY_PATH="$PWD/$bundle/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" "$@"; }
filter='BM_(ForceKernel|WallKernel|Binning|Step)<3>/(22|46|100)/[01]/1/0'
export OMP_PROC_BIND=spread OMP_PLACES=threads CUDA_MODULE_LOADING=LAZY
{
  echo "# poresph GPU check, $(date -u +%Y-%m-%dT%H:%MZ)"
  nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader 2>&1 | sed 's/^/device: /'
  echo "host: $(nproc) CPU cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2-)"
  echo
  echo "## Unit tests (CUDA build)"
  ours "$(exe cuda poresph_tests)" --gtest_brief=1 2>&1 | grep -E 'poresph tests|PASSED|FAILED|error' | head -40
  echo
  echo "## Smoke case (CUDA build)"
  smoke=$(mktemp -d)
  ours "$(exe cuda poresph)" run cases/smoke.toml -o "$smoke/run" --quiet 2>&1 | tail -3
  grep -o '"steps": [0-9]*\|"state_readbacks": [0-9]*\|"particle_steps_per_s": [0-9.e+]*' "$smoke/run/result.json"
  for b in cuda openmp; do
    echo
    echo "## Harness ($b build)"
    ours "$(exe $b poresph_bench)" --benchmark_min_time=0.3 --benchmark_filter="$filter" \
      --benchmark_out="$dir/bench-$b.json" --benchmark_out_format=json 2>&1 | grep -E 'poresph_backend|rror'
    for t in team range; do python3 perf/harness_report.py --dim 3 --traversal $t "$dir/bench-$b.json" 2>&1; done
  done
} | tee "$report"

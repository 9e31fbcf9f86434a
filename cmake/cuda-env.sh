# Sourced by cmake/provide-kokkos-cuda.sh and `bootstrap.sh cuda-build`: the
# compiler environment of the CUDA build, the same for Kokkos and for poresph.
# Debian's CUDA 11.8 in /usr/bin, ahead of any other nvcc (13.x cannot build
# Kokkos 3.4), with g++-11 (CUDA 11.8 rejects g++ 12) behind nvcc_wrapper.
export NVCC_WRAPPER_DEFAULT_COMPILER=g++-11 PATH=/usr/bin:$PATH
# Native Hopper (sm_90) code beside the sm_80 code + compute_80 PTX that
# Kokkos_ARCH_AMPERE80 gives. Kokkos 3.4 has no Hopper arch, nvcc_wrapper takes
# one -arch only, and Kokkos::Cuda::initialize aborts when the arch its probe
# kernel runs as has another major version than the device: PTX of compute_80
# JIT-compiled on an H100 still reports 8.0. So Kokkos' own library needs the
# sm_90 code as much as poresph does.
export NVCC_APPEND_FLAGS=${NVCC_APPEND_FLAGS--gencode=arch=compute_90,code=sm_90}

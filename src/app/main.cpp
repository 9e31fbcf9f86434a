#include <cstdio>

#include "core/config.hpp"

int main(int argc, char* argv[]) {
  poresph::compat::initialize(argc, argv);
  std::printf("poresph on %s\n", poresph::backend_description().c_str());
  Kokkos::finalize();
  return 0;
}

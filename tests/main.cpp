// GoogleTest entry point: initialises Kokkos once and names the backend.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/config.hpp"

int main(int argc, char* argv[]) {
  ::testing::InitGoogleTest(&argc, argv);
  // Listing (ctest's test discovery) runs no test: skip Kokkos, whose
  // start-up warnings on stdout would be read as test names.
  if (::testing::GTEST_FLAG(list_tests)) return RUN_ALL_TESTS();
  poresph::compat::initialize(argc, argv);
  std::printf("poresph tests on %s\n", poresph::backend_description().c_str());
  const int result = RUN_ALL_TESTS();
  Kokkos::finalize();
  return result;
}

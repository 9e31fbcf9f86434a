find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per backend build, as in Cabana: the backend is the build's.
add_executable(poresph_tests
  main.cpp
  test_neighbors.cpp
  test_flows.cpp
  test_kernels.cpp
  test_conservation.cpp
)
target_link_libraries(poresph_tests PRIVATE poresph::poresph GTest::gtest)
target_compile_options(poresph_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(poresph_tests TEST_PREFIX "${POREPH_BACKEND}." DISCOVERY_TIMEOUT 60)

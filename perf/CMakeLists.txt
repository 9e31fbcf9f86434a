find_package(benchmark REQUIRED)

# The performance harness: neighbour binning, the fused force kernel, the
# wall kernel, a whole step, and the machine's limits (triad, FMA), all
# fenced and timed manually.
add_executable(poresph_bench bench_main.cpp bench_solver.cpp bench_machine.cpp)
target_link_libraries(poresph_bench PRIVATE poresph::poresph benchmark::benchmark)
target_compile_options(poresph_bench PRIVATE -Wall -Wextra)

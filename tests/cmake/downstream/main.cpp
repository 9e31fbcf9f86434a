// Loads a scene file and takes a few steps with the installed library:
//   downstream SCENE.toml
#include <cstdio>
#include <poresph/core/compat.hpp>
#include <poresph/scene/scene_file.hpp>
#include <poresph/solver/solver_impl.hpp>

int main(int argc, char* argv[]) {
  if (argc != 2) return 2;
  poresph::compat::initialize(argc, argv);
  int status = 1;
  {
    const poresph::Scene scene = poresph::load_scene(argv[1]);
    poresph::Solver<2, poresph::WendlandC2<2>> solver(scene);
    solver.advance(1e300, 20);
    std::printf("downstream: %d particles, %ld steps to t = %g s\n", solver.particles().n, solver.steps(),
                solver.time());
    status = solver.steps() == 20 ? 0 : 1;
  }
  Kokkos::finalize();
  return status;
}

#pragma once
#include <string>

#include "scene/scene.hpp"

namespace poresph {

struct RunOptions {
  std::string scene_file;
  std::string output;  // directory
  bool overwrite = false;
  bool quiet = false;
};

// Runs a scene to its end time, writing output; returns the exit status
// (0 done, 3 stopped unstable). Throws SceneError/OutputError on bad input.
int run_scene(const Scene& scene, const RunOptions& options);

}  // namespace poresph

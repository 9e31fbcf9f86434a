#pragma once
// Scene files (TOML): parsing with full validation, command-line overrides,
// and the key reference generated from the same schema the parser uses.
#include <nlohmann/json_fwd.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace poresph {

// A rejected scene: what() is one line naming the file, the key and what was expected.
struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Parses and validates `path`, applying each "key=value" override first
// (value in TOML syntax; a bare word is taken as a string).
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});

// The reference of every key, as a Markdown table (cases/README.md holds it).
std::string scene_key_reference();

// Checks the physical and geometric consistency of a scene; throws SceneError
// naming `origin` (the file) and the offending key.
void validate_scene(const Scene& scene, const std::string& origin);

// Rounds the cell to whole spacings of scene.dx (the lattice fills it) and
// moves the grains with it; throws SceneError naming `origin` and key
// resolution.per_diameter when that changes the solid fraction by over 1 %.
void round_cell_to_spacing(Scene& scene, const std::string& origin);

// fluid.sound_speed = "auto": the relative density variation it aims at, and
// Morris et al.'s c for it from the scene's forcing, cell and wall speeds [m/s].
constexpr double auto_density_variation = 1e-3;
double auto_sound_speed(const Scene& scene);

// The kernel's support radius 2 h (3 h for the quintic) [m].
double kernel_support(const Scene& scene);

// The scene as the schema reads it, table by table with the file's key
// names, every default filled in and the geometry resolved: the cell size,
// the spacing, every grain and wall, and the image's keys as given (result.json).
nlohmann::ordered_json scene_echo(const Scene& scene);
// The unit of every key that has one, by key ("fluid.density": "kg/m^3").
nlohmann::ordered_json scene_units();

}  // namespace poresph

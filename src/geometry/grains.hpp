#pragma once
// Grain packings as lists of circles (2D) or spheres (3D): read from a file of
// centres and diameters, or generated as the lattice arrays users compare
// against. Host only (no Kokkos).
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace poresph {

struct GrainError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Grain {
  std::array<double, 3> centre{0, 0, 0};  // [m]
  double diameter = 0.0;                  // [m]
};

// One grain per line: x, y[, z], diameter in metres, separated by commas or
// white space; blank lines, '#' comments and one header line of words are
// skipped. Throws GrainError naming the file and line.
std::vector<Grain> read_grain_file(const std::string& path, int dim);

// A regular array: the unit cell (side `constant` in metres; hexagonal:
// constant x constant sqrt 3 with the grains `constant` apart) repeated
// cells[d] times, its grains of `diameter`.
struct LatticePreset {
  std::string name;  // square, hexagonal (2D); sc, bcc, fcc (3D)
  int dim = 3;
  int per_cell = 1;                           // grains per unit cell
  std::array<double, 3> cell_shape{1, 1, 1};  // unit-cell sides over the lattice constant
  std::vector<std::array<double, 3>> sites;   // grain centres in units of the unit-cell sides
};

// The preset of that name and dimension; throws GrainError for another.
LatticePreset lattice_preset(const std::string& name, int dim);

// The lattice constant giving `solid_fraction` with grains of `diameter`;
// throws GrainError past the touching fraction.
double lattice_constant_for(const LatticePreset& preset, double diameter, double solid_fraction);

// The highest solid fraction (touching grains).
double touching_fraction(const LatticePreset& preset);

}  // namespace poresph

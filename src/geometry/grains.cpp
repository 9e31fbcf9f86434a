#include "geometry/grains.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/format.hpp"

namespace poresph {

std::vector<Grain> read_grain_file(const std::string& path, int dim) {
  std::ifstream in(path);
  if (!in) throw GrainError(path + ": cannot open the grain file");
  std::vector<Grain> grains;
  std::string line;
  int number = 0;
  bool header_allowed = true;
  while (std::getline(in, line)) {
    ++number;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    for (char& c : line)
      if (c == ',' || c == ';' || c == '\t' || c == '\r') c = ' ';
    std::istringstream fields(line);
    std::vector<double> values;
    std::string word;
    bool words = false;
    while (fields >> word) {
      char* end = nullptr;
      const double v = std::strtod(word.c_str(), &end);
      if (end == word.c_str() || *end != '\0') words = true;
      values.push_back(v);
    }
    if (values.empty()) continue;
    if (words && header_allowed) {
      header_allowed = false;
      continue;
    }
    header_allowed = false;
    const std::string where = path + ":" + std::to_string(number) + ": ";
    if (words || static_cast<int>(values.size()) != dim + 1)
      throw GrainError(where + "expected " + std::to_string(dim + 1) + " numbers (" + (dim == 3 ? "x, y, z" : "x, y") +
                       ", diameter in m), got '" + line + "'");
    Grain g;
    for (int d = 0; d < dim; ++d) g.centre[d] = values[d];
    g.diameter = values[dim];
    for (double v : values)
      if (!std::isfinite(v)) throw GrainError(where + "non-finite value");
    if (!(g.diameter > 0)) throw GrainError(where + "expected a positive diameter, got " + format_number(g.diameter));
    grains.push_back(g);
  }
  if (grains.empty()) throw GrainError(path + ": no grain in the file");
  return grains;
}

LatticePreset lattice_preset(const std::string& name, int dim) {
  LatticePreset p;
  p.name = name;
  p.dim = dim;
  // Sites at the cell's corner and centres: on lattice points or midway
  // between them for any whole number of spacings per cell, so every grain
  // has the lattice's symmetry.
  if (dim == 2 && name == "square") {
    p.sites = {{0.5, 0.5, 0}};
  } else if (dim == 2 && name == "hexagonal") {
    p.cell_shape = {1, std::sqrt(3.0), 1};
    p.sites = {{0, 0, 0}, {0.5, 0.5, 0}};
  } else if (dim == 3 && name == "sc") {
    p.sites = {{0.5, 0.5, 0.5}};
  } else if (dim == 3 && name == "bcc") {
    p.sites = {{0, 0, 0}, {0.5, 0.5, 0.5}};
  } else if (dim == 3 && name == "fcc") {
    p.sites = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  } else {
    throw GrainError(dim == 2 ? "expected square or hexagonal (2D), got '" + name + "'"
                              : "expected sc, bcc or fcc (3D), got '" + name + "'");
  }
  p.per_cell = static_cast<int>(p.sites.size());
  return p;
}

namespace {
double grain_measure(int dim, double diameter) {
  return dim == 3 ? M_PI / 6 * diameter * diameter * diameter : M_PI / 4 * diameter * diameter;
}
double cell_measure(const LatticePreset& p, double constant) {
  double v = 1;
  for (int d = 0; d < p.dim; ++d) v *= p.cell_shape[d] * constant;
  return v;
}
// Nearest-neighbour distance over the lattice constant.
double contact_ratio(const LatticePreset& p) {
  if (p.name == "bcc") return std::sqrt(3.0) / 2;
  if (p.name == "fcc") return std::sqrt(2.0) / 2;
  return 1.0;
}
}  // namespace

double touching_fraction(const LatticePreset& p) {
  return p.per_cell * grain_measure(p.dim, contact_ratio(p)) / cell_measure(p, 1.0);
}

double lattice_constant_for(const LatticePreset& p, double diameter, double solid_fraction) {
  const double c_max = touching_fraction(p);
  if (!(solid_fraction > 0) || solid_fraction > c_max * (1 + 1e-4))
    throw GrainError("expected a solid fraction in (0, " + format_number(c_max) + "] for the " + p.name +
                     " array (grains touch at the maximum), got " + format_number(solid_fraction));
  const double c = std::min(solid_fraction, c_max);
  return std::pow(p.per_cell * grain_measure(p.dim, diameter) / (c * cell_measure(p, 1.0)), 1.0 / p.dim);
}

}  // namespace poresph

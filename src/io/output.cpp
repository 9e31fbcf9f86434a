#include "io/output.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "core/format.hpp"
#include "io/hdf5_image.hpp"

namespace poresph {

namespace fs = std::filesystem;

namespace {

constexpr const char* marker = ".poresph";

std::string os_error() { return std::strerror(errno); }

}  // namespace

OutputDir::OutputDir(const std::string& path, bool overwrite, bool resume) : path_(path) {
  std::error_code ec;
  if (fs::exists(path, ec) && !fs::is_directory(path, ec)) throw OutputError(path + ": exists and is not a directory");
  if (!fs::exists(path, ec) && !fs::create_directories(path, ec))
    throw OutputError(path + ": cannot create output directory: " + ec.message());
  const std::string mark = file(marker);
  lock_ = ::open(mark.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  const bool had_marker = lock_ < 0 && errno == EEXIST;
  if (had_marker) lock_ = ::open(mark.c_str(), O_RDWR | O_CLOEXEC);
  // Fail now, not after hours of simulation, if nothing can be written here.
  if (lock_ < 0) throw OutputError(path + ": output directory is not writable: " + os_error());
  if (::flock(lock_, LOCK_EX | LOCK_NB) != 0) {
    ::close(lock_);
    lock_ = -1;
    throw OutputError(path + ": output directory is in use by another poresph run");
  }
  if (resume) {
    if (had_marker) return;
    std::remove(mark.c_str());
    ::close(lock_);
    lock_ = -1;
    throw OutputError(path + ": not a poresph output directory (no " + std::string(marker) + " file)");
  }
  // poresph's own: the marker, or (output of versions before it) a summary
  // that only poresph writes.
  bool ours = had_marker;
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(path, ec)) {
    const std::string name = e.path().filename().string();
    if (name == marker) continue;
    entries.push_back(e.path());
    for (const char* summary : {"result.json", "tensor.json", "permeability.json", "convergence.csv"})
      ours = ours || name == summary;
  }
  if (!entries.empty() && (!overwrite || !ours)) {
    if (!had_marker) std::remove(mark.c_str());
    ::close(lock_);
    lock_ = -1;
    throw OutputError(path + (overwrite ? ": not a poresph output directory (no " + std::string(marker) +
                                              " file), so --overwrite does not empty it"
                                        : ": output directory exists and is not empty (use --overwrite to replace "
                                          "its files)"));
  }
  for (const auto& e : entries)
    if (fs::remove_all(e, ec) == static_cast<std::uintmax_t>(-1) || ec)
      throw OutputError(e.string() + ": cannot remove the earlier output: " + ec.message());
}

OutputDir::~OutputDir() {
  if (lock_ >= 0) ::close(lock_);
}

void OutputDir::write_atomic(const std::string& name, const std::string& content) const {
  const std::string part = file(name + ".part");
  {
    std::ofstream out(part, std::ios::binary);
    out << content;
    out.close();
    if (!out) {
      const std::string why = os_error();
      std::remove(part.c_str());
      throw WriteError(part + ": write failed: " + why);
    }
  }
  std::error_code ec;
  fs::rename(part, file(name), ec);
  if (ec) throw WriteError(file(name) + ": rename failed: " + ec.message());
}

CsvWriter::CsvWriter(const OutputDir& dir, const std::string& name, const std::vector<std::string>& columns,
                     const std::string& resume_text)
    : final_(dir.file(name)), part_(dir.file(name + ".part")), out_(part_) {
  if (!out_) throw WriteError(part_ + ": cannot open for writing: " + os_error());
  if (!resume_text.empty()) {
    put(resume_text);
    return;
  }
  std::string header;
  for (std::size_t i = 0; i < columns.size(); ++i) header += (i ? "," : "") + columns[i];
  put(header + "\n");
}

void CsvWriter::put(const std::string& text) {
  out_ << text << std::flush;  // flushed: `tail -f` follows the run
  if (!out_) throw WriteError(part_ + ": write failed: " + os_error());
  text_ += text;
}

void CsvWriter::row(const std::vector<double>& values, const std::string& text_column) {
  std::ostringstream line;
  line.precision(10);
  for (std::size_t i = 0; i < values.size(); ++i) line << (i ? "," : "") << values[i];
  if (!text_column.empty()) line << "," << text_column;
  line << "\n";
  put(line.str());
}

void CsvWriter::close() {
  out_.close();
  if (!out_) throw WriteError(part_ + ": write failed: " + os_error());
  std::error_code ec;
  fs::rename(part_, final_, ec);
  if (ec) throw WriteError(final_ + ": rename failed: " + ec.message());
}

namespace {

std::string snapshot_name(int index) {
  char name[64];
  std::snprintf(name, sizeof name, "snapshot_%06d.h5", index);
  return name;
}

// XDMF DataItem of an HDF5 dataset.
std::string hdf_item(const std::string& file, const std::string& path, const std::string& dims, bool real) {
  return "<DataItem Dimensions=\"" + dims + "\" NumberType=\"" + (real ? "Float" : "Int") + "\" Precision=\"" +
         (real ? "8" : "4") + "\" Format=\"HDF\">" + file + ":/" + path + "</DataItem>";
}

// A constant of the run as an XDMF attribute over the whole grid (ParaView's
// field data), so ParaView shows it next to the arrays.
std::string grid_constant(const char* name, double value) {
  std::ostringstream s;
  s.precision(17);  // round trip
  s << "    <Attribute Name=\"" << name << "\" Center=\"Grid\"><DataItem Dimensions=\"1\" NumberType=\"Float\" "
    << "Precision=\"8\" Format=\"XML\">" << value << "</DataItem></Attribute>\n";
  return s.str();
}

}  // namespace

void SnapshotSeries::write(const SnapshotData& d) {
  const std::string name = snapshot_name(count());
  Hdf5Image image(dir_.file(name));
  const hid_t root = image.root();
  const hsize_t n = static_cast<hsize_t>(d.n);
  std::vector<int> connectivity(d.n);
  for (int i = 0; i < d.n; ++i) connectivity[i] = i;
  image.dataset(root, "position", H5T_NATIVE_DOUBLE, d.position.data(), {n, 3}, "m");
  image.dataset(root, "velocity", H5T_NATIVE_DOUBLE, d.velocity.data(), {n, 3}, "m/s");
  image.dataset(root, "density", H5T_NATIVE_DOUBLE, d.density.data(), {n}, "kg/m^3");
  image.dataset(root, "pressure", H5T_NATIVE_DOUBLE, d.pressure.data(), {n}, "Pa");
  image.dataset(root, "type", H5T_NATIVE_INT, d.type.data(), {n});
  image.dataset(root, "id", H5T_NATIVE_INT, d.id.data(), {n});
  image.dataset(root, "connectivity", H5T_NATIVE_INT, connectivity.data(), {n});
  image.attribute(root, "time", d.time);
  image.attribute(root, "step", d.step);
  image.attribute(root, "dimension", static_cast<long>(d.dimension));
  image.attribute(root, "spacing_m", d.spacing);
  image.attribute(root, "smoothing_length_m", d.smoothing_length);
  image.attribute(root, "kernel_support_m", d.support);
  image.attribute(root, "kernel", d.kernel);
  image.attribute(root, d.dimension == 2 ? "particle_mass_kg_per_m" : "particle_mass_kg", d.particle_mass);
  image.attribute(root, d.dimension == 2 ? "particle_volume_m2" : "particle_volume_m3",
                  std::pow(d.spacing, d.dimension));
  image.attribute(root, "type_meaning", std::string("0 fluid, 1 solid (grain or wall particle)"));
  image.attribute(root, "velocity_meaning",
                  std::string("fluid: particle velocity; solid: the solid's prescribed velocity"));
  if (d.has_grid) {
    const GridFields& g = d.grid;
    const hid_t grid = image.group(root, "grid");
    std::vector<hsize_t> dims;
    for (int e = g.dimension - 1; e >= 0; --e) dims.push_back(static_cast<hsize_t>(g.n[e]));
    std::vector<hsize_t> vector_dims = dims;
    vector_dims.push_back(3);
    image.dataset(grid, "velocity", H5T_NATIVE_DOUBLE, g.velocity.data(), vector_dims, "m/s");
    image.dataset(grid, "pressure", H5T_NATIVE_DOUBLE, g.pressure.data(), dims, "Pa");
    image.dataset(grid, "fluid", H5T_NATIVE_INT, g.fluid.data(), dims);
    image.attribute(grid, "spacing_m", g.dx);
    image.attribute(grid, "origin_m", 0.5 * g.dx);
    image.attribute(grid, "meaning",
                    std::string("the particle lattice's points (i + 1/2) dx, z slowest, x fastest; fluid 1, solid 0; "
                                "solid points: the solid's velocity, pressure NaN"));
  }
  dir_.write_atomic(name, image.bytes());
  meta_ = d;
  meta_.position.clear(), meta_.velocity.clear(), meta_.density.clear(), meta_.pressure.clear();
  meta_.type.clear(), meta_.id.clear(), meta_.grid.velocity.clear(), meta_.grid.pressure.clear();
  meta_.grid.fluid.clear();
  entries_.push_back({name, d.time, d.n, d.has_grid});
  write_index();
}

void SnapshotSeries::save(Archive& a) const {
  auto& t = a.reals["snapshots.time"];
  auto& n = a.integers["snapshots.n"];
  auto& grid = a.integers["snapshots.grid"];
  t.clear(), n.clear(), grid.clear();
  for (const auto& e : entries_) t.push_back(e.time), n.push_back(e.n), grid.push_back(e.grid);
  a.reals["snapshots.lengths"] = {meta_.spacing, meta_.smoothing_length, meta_.support, meta_.particle_mass,
                                  meta_.grid.dx};
  a.integers["snapshots.shape"] = {meta_.dimension, meta_.grid.dimension, meta_.grid.n[0], meta_.grid.n[1],
                                   meta_.grid.n[2]};
  a.texts["snapshots.kernel"] = meta_.kernel;
}

void SnapshotSeries::restore(const Archive& a) {
  const auto& t = a.real_array("snapshots.time");
  const auto& n = a.integer_array("snapshots.n");
  const auto& grid = a.integer_array("snapshots.grid");
  const auto& lengths = a.real_array("snapshots.lengths");
  const auto& shape = a.integer_array("snapshots.shape");
  if (t.size() != n.size() || grid.size() != n.size() || lengths.size() != 5 || shape.size() != 5)
    throw ArchiveError("'snapshots.*' is malformed");
  meta_.spacing = lengths[0], meta_.smoothing_length = lengths[1], meta_.support = lengths[2];
  meta_.particle_mass = lengths[3], meta_.grid.dx = lengths[4];
  meta_.dimension = static_cast<int>(shape[0]), meta_.grid.dimension = static_cast<int>(shape[1]);
  for (int d = 0; d < 3; ++d) meta_.grid.n[d] = static_cast<int>(shape[2 + d]);
  meta_.kernel = a.text("snapshots.kernel");
  entries_.clear();
  std::error_code ec;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const std::string name = snapshot_name(static_cast<int>(i));
    if (!fs::exists(dir_.file(name), ec))
      throw ArchiveError(dir_.file(name) + " is missing: the checkpoint's snapshots must stay in place");
    entries_.push_back({name, t[i], static_cast<int>(n[i]), grid[i] != 0});
  }
  // Snapshots after the checkpoint: the continued run writes its own.
  for (int i = count(); fs::exists(dir_.file(snapshot_name(i)), ec); ++i) fs::remove(dir_.file(snapshot_name(i)), ec);
  if (!entries_.empty()) write_index();
}

std::string SnapshotSeries::particle_grid(const Entry& e) const {
  const std::string n = std::to_string(e.n), n3 = n + " 3";
  std::ostringstream x;
  x.precision(12);
  x << "   <Grid Name=\"particles\" GridType=\"Uniform\">\n    <Time Value=\"" << e.time << "\"/>\n"
    << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\">"
    << hdf_item(e.file, "connectivity", n, false) << "</Topology>\n"
    << "    <Geometry GeometryType=\"XYZ\">" << hdf_item(e.file, "position", n3, true) << "</Geometry>\n"
    << "    <Attribute Name=\"velocity_m_per_s\" AttributeType=\"Vector\" Center=\"Node\">"
    << hdf_item(e.file, "velocity", n3, true) << "</Attribute>\n"
    << "    <Attribute Name=\"density_kg_per_m3\" Center=\"Node\">" << hdf_item(e.file, "density", n, true)
    << "</Attribute>\n"
    << "    <Attribute Name=\"pressure_Pa\" Center=\"Node\">" << hdf_item(e.file, "pressure", n, true)
    << "</Attribute>\n"
    << "    <Attribute Name=\"type\" Center=\"Node\">" << hdf_item(e.file, "type", n, false) << "</Attribute>\n"
    << "    <Attribute Name=\"id\" Center=\"Node\">" << hdf_item(e.file, "id", n, false) << "</Attribute>\n"
    << grid_constant("spacing_m", meta_.spacing) << grid_constant("smoothing_length_m", meta_.smoothing_length)
    << grid_constant("kernel_support_m", meta_.support)
    << grid_constant(meta_.dimension == 2 ? "particle_mass_kg_per_m" : "particle_mass_kg", meta_.particle_mass)
    << grid_constant(meta_.dimension == 2 ? "particle_volume_m2" : "particle_volume_m3",
                     std::pow(meta_.spacing, meta_.dimension))
    << "    <Information Name=\"type\" Value=\"0 fluid, 1 solid (grain or wall particle)\"/>\n"
    << "    <Information Name=\"kernel\" Value=\"" << meta_.kernel << "\"/>\n"
    << "   </Grid>\n";
  return x.str();
}

std::string SnapshotSeries::field_grid(const Entry& e) const {
  const GridFields& g = meta_.grid;
  // ParaView lays a 2DCoRectMesh in the y-z plane: a 2D grid is one layer
  // of a 3D one, at z = 0 like the particles.
  const std::string spacing = format_number(g.dx), origin = format_number(0.5 * g.dx);
  const std::string dims =
      std::to_string(g.dimension == 3 ? g.n[2] : 1) + " " + std::to_string(g.n[1]) + " " + std::to_string(g.n[0]);
  std::ostringstream x;
  x.precision(12);
  x << "   <Grid Name=\"fields\" GridType=\"Uniform\">\n    <Time Value=\"" << e.time << "\"/>\n"
    << "    <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"" << dims << "\"/>\n"
    << "    <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
    << "     <DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">"
    << (g.dimension == 3 ? origin : "0") << " " << origin << " " << origin << "</DataItem>\n"
    << "     <DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">" << spacing << " "
    << spacing << " " << spacing << "</DataItem>\n    </Geometry>\n"
    << "    <Attribute Name=\"velocity_m_per_s\" AttributeType=\"Vector\" Center=\"Node\">"
    << hdf_item(e.file, "grid/velocity", dims + " 3", true) << "</Attribute>\n"
    << "    <Attribute Name=\"pressure_Pa\" Center=\"Node\">" << hdf_item(e.file, "grid/pressure", dims, true)
    << "</Attribute>\n"
    << "    <Attribute Name=\"fluid\" Center=\"Node\">" << hdf_item(e.file, "grid/fluid", dims, false)
    << "</Attribute>\n"
    << grid_constant("spacing_m", g.dx) << "   </Grid>\n";
  return x.str();
}

void SnapshotSeries::write_index() const {
  // Every snapshot so far, as a temporal collection.
  auto index = [&](const char* file, const char* name, auto&& grid, bool fields) {
    std::string x = "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n  <Grid Name=\"" + std::string(name) +
                    "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const auto& e : entries_)
      if (!fields || e.grid) x += grid(e);
    x += "  </Grid>\n </Domain>\n</Xdmf>\n";
    dir_.write_atomic(file, x);
  };
  index(
      "snapshots.xmf", "particles", [&](const Entry& e) { return particle_grid(e); }, false);
  if (!entries_.empty() && entries_.back().grid)
    index(
        "fields.xmf", "fields", [&](const Entry& e) { return field_grid(e); }, true);
}

}  // namespace poresph

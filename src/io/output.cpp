#include "io/output.hpp"

#include <hdf5.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>

namespace poresph {

namespace fs = std::filesystem;

OutputDir::OutputDir(const std::string& path, bool overwrite) : path_(path) {
  std::error_code ec;
  if (fs::exists(path, ec)) {
    if (!fs::is_directory(path, ec)) throw OutputError(path + ": exists and is not a directory");
    if (!fs::is_empty(path, ec) && !overwrite)
      throw OutputError(path + ": output directory exists and is not empty (use --overwrite to replace its files)");
  } else if (!fs::create_directories(path, ec)) {
    throw OutputError(path + ": cannot create output directory: " + ec.message());
  }
  // Fail now, not after hours of simulation, if nothing can be written here.
  const std::string probe = file(".poresph-write-test");
  std::FILE* f = std::fopen(probe.c_str(), "w");
  if (!f) throw OutputError(path + ": output directory is not writable: " + std::strerror(errno));
  std::fclose(f);
  std::remove(probe.c_str());
}

void OutputDir::write_atomic(const std::string& name, const std::string& content) const {
  const std::string part = file(name + ".part");
  {
    std::ofstream out(part, std::ios::binary);
    out << content;
    if (!out) throw OutputError(part + ": write failed");
  }
  fs::rename(part, file(name));
}

CsvWriter::CsvWriter(const OutputDir& dir, const std::string& name, const std::vector<std::string>& columns)
    : final_(dir.file(name)), part_(dir.file(name + ".part")), out_(part_) {
  if (!out_) throw OutputError(part_ + ": cannot open for writing");
  for (std::size_t i = 0; i < columns.size(); ++i) out_ << (i ? "," : "") << columns[i];
  out_ << "\n";
  out_.precision(10);
}

void CsvWriter::row(const std::vector<double>& values, const std::string& text_column) {
  for (std::size_t i = 0; i < values.size(); ++i) out_ << (i ? "," : "") << values[i];
  if (!text_column.empty()) out_ << "," << text_column;
  out_ << "\n";
}

void CsvWriter::close() {
  out_.close();
  if (!out_) throw OutputError(part_ + ": write failed");
  fs::rename(part_, final_);
}

namespace {

void write_dataset(hid_t file, const char* name, hid_t type, const void* data, int n, int cols) {
  hsize_t dims[2] = {static_cast<hsize_t>(n), static_cast<hsize_t>(cols)};
  const hid_t space = H5Screate_simple(cols > 1 ? 2 : 1, dims, nullptr);
  const hid_t set = H5Dcreate2(file, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t status = H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  H5Dclose(set);
  H5Sclose(space);
  if (status < 0) throw OutputError(std::string("HDF5: cannot write dataset ") + name);
}

void write_attribute(hid_t file, const char* name, hid_t type, const void* value) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(file, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(attr, type, value);
  H5Aclose(attr);
  H5Sclose(space);
}

}  // namespace

void SnapshotSeries::write(const SnapshotData& d) {
  char name[64];
  std::snprintf(name, sizeof name, "snapshot_%06d.h5", count());
  const std::string part = dir_.file(std::string(name) + ".part");
  const hid_t file = H5Fcreate(part.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file < 0) throw OutputError(part + ": cannot create HDF5 file");
  write_dataset(file, "position", H5T_NATIVE_DOUBLE, d.position.data(), d.n, 3);
  write_dataset(file, "velocity", H5T_NATIVE_DOUBLE, d.velocity.data(), d.n, 3);
  write_dataset(file, "density", H5T_NATIVE_DOUBLE, d.density.data(), d.n, 1);
  write_dataset(file, "pressure", H5T_NATIVE_DOUBLE, d.pressure.data(), d.n, 1);
  write_dataset(file, "type", H5T_NATIVE_INT, d.type.data(), d.n, 1);
  write_dataset(file, "id", H5T_NATIVE_INT, d.id.data(), d.n, 1);
  write_attribute(file, "time", H5T_NATIVE_DOUBLE, &d.time);
  write_attribute(file, "step", H5T_NATIVE_LONG, &d.step);
  H5Fclose(file);
  fs::rename(part, dir_.file(name));
  entries_.push_back({name, d.time, d.n});

  // The XDMF index lists every snapshot so far: points with attributes.
  std::ostringstream x;
  x.precision(12);
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
    << "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& e : entries_) {
    auto item = [&](const char* path, const char* type, int cols) {
      std::ostringstream s;
      s << "<DataItem Dimensions=\"" << e.n << (cols > 1 ? " 3" : "") << "\" NumberType=\"" << type << "\" Precision=\""
        << (std::string(type) == "Float" ? 8 : 4) << "\" Format=\"HDF\">" << e.file << ":/" << path << "</DataItem>";
      return s.str();
    };
    x << "   <Grid Name=\"step\" GridType=\"Uniform\">\n    <Time Value=\"" << e.time << "\"/>\n"
      << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << e.n << "\"/>\n"
      << "    <Geometry GeometryType=\"XYZ\">" << item("position", "Float", 3) << "</Geometry>\n"
      << "    <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">" << item("velocity", "Float", 3)
      << "</Attribute>\n"
      << "    <Attribute Name=\"density\" Center=\"Node\">" << item("density", "Float", 1) << "</Attribute>\n"
      << "    <Attribute Name=\"pressure\" Center=\"Node\">" << item("pressure", "Float", 1) << "</Attribute>\n"
      << "    <Attribute Name=\"type\" Center=\"Node\">" << item("type", "Int", 1) << "</Attribute>\n"
      << "    <Attribute Name=\"id\" Center=\"Node\">" << item("id", "Int", 1) << "</Attribute>\n"
      << "   </Grid>\n";
  }
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  dir_.write_atomic("snapshots.xmf", x.str());
}

}  // namespace poresph

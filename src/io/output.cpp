#include "io/output.hpp"

#include <fcntl.h>
#include <hdf5.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>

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

// False when any HDF5 call failed.
bool write_dataset(hid_t file, const char* name, hid_t type, const void* data, int n, int cols) {
  hsize_t dims[2] = {static_cast<hsize_t>(n), static_cast<hsize_t>(cols)};
  const hid_t space = H5Screate_simple(cols > 1 ? 2 : 1, dims, nullptr);
  const hid_t set = H5Dcreate2(file, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const bool ok = space >= 0 && set >= 0 && H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0;
  return (set < 0 || H5Dclose(set) >= 0) && (space < 0 || H5Sclose(space) >= 0) && ok;
}

std::string snapshot_name(int index) {
  char name[64];
  std::snprintf(name, sizeof name, "snapshot_%06d.h5", index);
  return name;
}

bool write_attribute(hid_t file, const char* name, hid_t type, const void* value) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(file, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  const bool ok = space >= 0 && attr >= 0 && H5Awrite(attr, type, value) >= 0;
  return (attr < 0 || H5Aclose(attr) >= 0) && (space < 0 || H5Sclose(space) >= 0) && ok;
}

}  // namespace

void SnapshotSeries::write(const SnapshotData& d) {
  const std::string name = snapshot_name(count());
  // The file is built in memory (HDF5's core driver, no backing store) and
  // written by write_atomic: HDF5 never meets a failing disk (after a failed
  // close it crashed at exit), and a write error is one checked line.
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // no HDF5 error stack on stderr
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fapl_core(fapl, 1 << 20, 0);
  const hid_t file = H5Fcreate(name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  H5Pclose(fapl);
  if (file < 0) throw WriteError(dir_.file(name) + ": HDF5 cannot create the snapshot in memory");
  bool ok = write_dataset(file, "position", H5T_NATIVE_DOUBLE, d.position.data(), d.n, 3);
  ok = write_dataset(file, "velocity", H5T_NATIVE_DOUBLE, d.velocity.data(), d.n, 3) && ok;
  ok = write_dataset(file, "density", H5T_NATIVE_DOUBLE, d.density.data(), d.n, 1) && ok;
  ok = write_dataset(file, "pressure", H5T_NATIVE_DOUBLE, d.pressure.data(), d.n, 1) && ok;
  ok = write_dataset(file, "type", H5T_NATIVE_INT, d.type.data(), d.n, 1) && ok;
  ok = write_dataset(file, "id", H5T_NATIVE_INT, d.id.data(), d.n, 1) && ok;
  ok = write_attribute(file, "time", H5T_NATIVE_DOUBLE, &d.time) && ok;
  ok = write_attribute(file, "step", H5T_NATIVE_LONG, &d.step) && ok;
  ok = H5Fflush(file, H5F_SCOPE_LOCAL) >= 0 && ok;
  const ssize_t size = ok ? H5Fget_file_image(file, nullptr, 0) : -1;
  std::string image(size > 0 ? size : 0, '\0');
  ok = size > 0 && H5Fget_file_image(file, image.data(), image.size()) == size && ok;
  ok = H5Fclose(file) >= 0 && ok;
  if (!ok) throw WriteError(dir_.file(name) + ": HDF5 failed to build the snapshot");
  dir_.write_atomic(name, image);
  entries_.push_back({name, d.time, d.n});
  write_index();
}

void SnapshotSeries::save(Archive& a) const {
  auto& t = a.reals["snapshots.time"];
  auto& n = a.integers["snapshots.n"];
  t.clear(), n.clear();
  for (const auto& e : entries_) t.push_back(e.time), n.push_back(e.n);
}

void SnapshotSeries::restore(const Archive& a) {
  const auto& t = a.real_array("snapshots.time");
  const auto& n = a.integer_array("snapshots.n");
  if (t.size() != n.size()) throw ArchiveError("'snapshots.*' is malformed");
  entries_.clear();
  std::error_code ec;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const std::string name = snapshot_name(static_cast<int>(i));
    if (!fs::exists(dir_.file(name), ec))
      throw ArchiveError(dir_.file(name) + " is missing: the checkpoint's snapshots must stay in place");
    entries_.push_back({name, t[i], static_cast<int>(n[i])});
  }
  // Snapshots after the checkpoint: the continued run writes its own.
  for (int i = count(); fs::exists(dir_.file(snapshot_name(i)), ec); ++i) fs::remove(dir_.file(snapshot_name(i)), ec);
  if (!entries_.empty()) write_index();
}

void SnapshotSeries::write_index() const {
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

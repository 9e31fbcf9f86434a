#include "io/checkpoint.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <regex>

namespace poresph {

namespace fs = std::filesystem;

namespace {

// Checkpoint numbers in `dir`, ascending.
std::vector<int> checkpoint_numbers(const std::string& dir) {
  static const std::regex name("checkpoint_([0-9]{6})\\.h5");
  std::vector<int> numbers;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    std::smatch m;
    const std::string file = e.path().filename().string();
    if (std::regex_match(file, m, name)) numbers.push_back(std::stoi(m[1]));
  }
  std::sort(numbers.begin(), numbers.end());
  return numbers;
}

std::string checkpoint_name(int number) {
  char name[32];
  std::snprintf(name, sizeof name, "checkpoint_%06d.h5", number);
  return name;
}

bool write_array(hid_t group, const std::string& name, hid_t type, const void* data, std::size_t n) {
  const hsize_t dims[1] = {static_cast<hsize_t>(n)};
  const hid_t space = H5Screate_simple(1, dims, nullptr);
  const hid_t set = H5Dcreate2(group, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const bool ok = space >= 0 && set >= 0 && (n == 0 || H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0);
  return (set < 0 || H5Dclose(set) >= 0) && (space < 0 || H5Sclose(space) >= 0) && ok;
}

template <class T>
bool read_array(hid_t group, const char* name, hid_t type, std::vector<T>& out) {
  const hid_t set = H5Dopen2(group, name, H5P_DEFAULT);
  if (set < 0) return false;
  const hid_t space = H5Dget_space(set);
  const hssize_t n = space >= 0 ? H5Sget_simple_extent_npoints(space) : -1;
  out.resize(n > 0 ? n : 0);
  const bool ok = n >= 0 && (n == 0 || H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) >= 0);
  if (space >= 0) H5Sclose(space);
  H5Dclose(set);
  return ok;
}

struct Reading {
  Archive* archive;
  const char* group;
  bool ok = true;
};

herr_t read_member(hid_t group, const char* name, const H5L_info_t*, void* data) {
  Reading& r = *static_cast<Reading*>(data);
  const std::string g = r.group;
  if (g == "real") {
    r.ok = read_array(group, name, H5T_NATIVE_DOUBLE, r.archive->reals[name]) && r.ok;
  } else if (g == "integer") {
    r.ok = read_array(group, name, H5T_NATIVE_LLONG, r.archive->integers[name]) && r.ok;
  } else {
    std::vector<char> chars;
    r.ok = read_array(group, name, H5T_NATIVE_CHAR, chars) && r.ok;
    r.archive->texts[name] = std::string(chars.begin(), chars.end());
  }
  return r.ok ? 0 : -1;
}

bool read_file(const std::string& path, Archive& a) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) return false;
  bool ok = true;
  for (const char* g : {"real", "integer", "text"}) {
    const hid_t group = H5Gopen2(file, g, H5P_DEFAULT);
    if (group < 0) {
      ok = false;
      break;
    }
    Reading r{&a, g};
    ok = H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, nullptr, read_member, &r) >= 0 && r.ok && ok;
    H5Gclose(group);
  }
  return H5Fclose(file) >= 0 && ok;
}

}  // namespace

CheckpointSeries::CheckpointSeries(const OutputDir& dir) : dir_(dir) {
  const std::vector<int> existing = checkpoint_numbers(dir.path());
  next_ = existing.empty() ? 0 : existing.back() + 1;
}

void CheckpointSeries::write(const Archive& a) {
  const std::string name = checkpoint_name(next_);
  // Built in memory and written by write_atomic, as the snapshots are.
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fapl_core(fapl, 1 << 20, 0);
  const hid_t file = H5Fcreate(name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  H5Pclose(fapl);
  if (file < 0) throw WriteError(dir_.file(name) + ": HDF5 cannot create the checkpoint in memory");
  bool ok = true;
  auto group = [&](const char* g, auto&& each) {
    const hid_t id = H5Gcreate2(file, g, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    ok = id >= 0 && ok;
    if (id >= 0) each(id), ok = H5Gclose(id) >= 0 && ok;
  };
  group("real", [&](hid_t g) {
    for (const auto& [k, v] : a.reals) ok = write_array(g, k, H5T_NATIVE_DOUBLE, v.data(), v.size()) && ok;
  });
  group("integer", [&](hid_t g) {
    for (const auto& [k, v] : a.integers) ok = write_array(g, k, H5T_NATIVE_LLONG, v.data(), v.size()) && ok;
  });
  group("text", [&](hid_t g) {
    for (const auto& [k, v] : a.texts) ok = write_array(g, k, H5T_NATIVE_CHAR, v.data(), v.size()) && ok;
  });
  ok = H5Fflush(file, H5F_SCOPE_LOCAL) >= 0 && ok;
  const ssize_t size = ok ? H5Fget_file_image(file, nullptr, 0) : -1;
  std::string image(size > 0 ? size : 0, '\0');
  ok = size > 0 && H5Fget_file_image(file, image.data(), image.size()) == size && ok;
  ok = H5Fclose(file) >= 0 && ok;
  if (!ok) throw WriteError(dir_.file(name) + ": HDF5 failed to build the checkpoint");
  dir_.write_atomic(name, image);
  ++next_;
  for (int old : checkpoint_numbers(dir_.path()))
    if (old < next_ - 2) std::remove(dir_.file(checkpoint_name(old)).c_str());
}

Archive read_checkpoint(const std::string& dir, std::string& file) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw ArchiveError(dir + ": no such output directory");
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  std::vector<int> numbers = checkpoint_numbers(dir);
  for (auto it = numbers.rbegin(); it != numbers.rend(); ++it) {
    Archive a;
    file = dir + "/" + checkpoint_name(*it);
    if (read_file(file, a)) return a;
    std::fprintf(stderr, "poresph: warning: %s is unreadable; trying the one before\n", file.c_str());
  }
  throw ArchiveError(dir + ": no readable checkpoint (checkpoint_NNNNNN.h5) to restart from");
}

}  // namespace poresph

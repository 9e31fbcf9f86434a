#include "io/checkpoint.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <regex>

#include "io/hdf5_image.hpp"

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
  Hdf5Image image(dir_.file(name));
  auto array = [&](hid_t group, const std::string& key, hid_t type, const void* data, std::size_t n) {
    image.dataset(group, key, type, data, {static_cast<hsize_t>(n)});
  };
  const hid_t real = image.group(image.root(), "real");
  for (const auto& [k, v] : a.reals) array(real, k, H5T_NATIVE_DOUBLE, v.data(), v.size());
  const hid_t integer = image.group(image.root(), "integer");
  for (const auto& [k, v] : a.integers) array(integer, k, H5T_NATIVE_LLONG, v.data(), v.size());
  const hid_t text = image.group(image.root(), "text");
  for (const auto& [k, v] : a.texts) array(text, k, H5T_NATIVE_CHAR, v.data(), v.size());
  dir_.write_atomic(name, image.bytes());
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

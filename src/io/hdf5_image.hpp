#pragma once
// An HDF5 file built in memory (HDF5's core driver, no backing store) and
// then written whole by OutputDir::write_atomic: HDF5 never meets a failing
// disk (after a failed close it crashed at exit), and a write error is one
// checked line. Any failed HDF5 call makes bytes() throw WriteError.
#include <hdf5.h>

#include <string>
#include <vector>

namespace poresph {

class Hdf5Image {
 public:
  // `path` names the file in messages.
  explicit Hdf5Image(const std::string& path);
  ~Hdf5Image();
  Hdf5Image(const Hdf5Image&) = delete;
  Hdf5Image& operator=(const Hdf5Image&) = delete;

  hid_t root() const { return file_; }
  // A group of `parent`, closed with the image.
  hid_t group(hid_t parent, const std::string& name);
  // A dataset of the given dimensions (slowest first), with a "units"
  // attribute unless `units` is empty.
  void dataset(hid_t where, const std::string& name, hid_t type, const void* data, const std::vector<hsize_t>& dims,
               const std::string& units = "");
  void attribute(hid_t where, const std::string& name, double value);
  void attribute(hid_t where, const std::string& name, long value);
  void attribute(hid_t where, const std::string& name, const std::string& value);
  // The file's bytes.
  std::string bytes();

 private:
  void scalar_attribute(hid_t where, const std::string& name, hid_t type, const void* value);
  std::string path_;
  hid_t file_ = -1;
  std::vector<hid_t> groups_;
  bool ok_ = true;
};

}  // namespace poresph

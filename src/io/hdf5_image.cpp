#include "io/hdf5_image.hpp"

#include "io/output.hpp"

namespace poresph {

Hdf5Image::Hdf5Image(const std::string& path) : path_(path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // no HDF5 error stack on stderr
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fapl_core(fapl, 1 << 20, 0);
  file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  H5Pclose(fapl);
  if (file_ < 0) throw WriteError(path + ": HDF5 cannot create the file in memory");
}

Hdf5Image::~Hdf5Image() {
  for (hid_t g : groups_) H5Gclose(g);
  if (file_ >= 0) H5Fclose(file_);
}

hid_t Hdf5Image::group(hid_t parent, const std::string& name) {
  const hid_t g = H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  ok_ = g >= 0 && ok_;
  if (g >= 0) groups_.push_back(g);
  return g;
}

void Hdf5Image::dataset(hid_t where, const std::string& name, hid_t type, const void* data,
                        const std::vector<hsize_t>& dims, const std::string& units) {
  hsize_t n = 1;
  for (hsize_t d : dims) n *= d;
  const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  const hid_t set = H5Dcreate2(where, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  ok_ = space >= 0 && set >= 0 && (n == 0 || H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0) && ok_;
  if (set >= 0 && !units.empty()) attribute(set, "units", units);
  ok_ = (set < 0 || H5Dclose(set) >= 0) && (space < 0 || H5Sclose(space) >= 0) && ok_;
}

void Hdf5Image::scalar_attribute(hid_t where, const std::string& name, hid_t type, const void* value) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(where, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  ok_ = space >= 0 && attr >= 0 && H5Awrite(attr, type, value) >= 0 && ok_;
  ok_ = (attr < 0 || H5Aclose(attr) >= 0) && (space < 0 || H5Sclose(space) >= 0) && ok_;
}

void Hdf5Image::attribute(hid_t where, const std::string& name, double value) {
  scalar_attribute(where, name, H5T_NATIVE_DOUBLE, &value);
}

void Hdf5Image::attribute(hid_t where, const std::string& name, long value) {
  scalar_attribute(where, name, H5T_NATIVE_LONG, &value);
}

void Hdf5Image::attribute(hid_t where, const std::string& name, const std::string& value) {
  // A fixed-length string, which h5py reads as bytes and ParaView as text.
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.empty() ? 1 : value.size());
  scalar_attribute(where, name, type, value.c_str());
  H5Tclose(type);
}

std::string Hdf5Image::bytes() {
  for (hid_t g : groups_) ok_ = H5Gclose(g) >= 0 && ok_;
  groups_.clear();
  ok_ = H5Fflush(file_, H5F_SCOPE_LOCAL) >= 0 && ok_;
  const ssize_t size = ok_ ? H5Fget_file_image(file_, nullptr, 0) : -1;
  std::string image(size > 0 ? size : 0, '\0');
  ok_ = size > 0 && H5Fget_file_image(file_, image.data(), image.size()) == size && ok_;
  ok_ = H5Fclose(file_) >= 0 && ok_;
  file_ = -1;
  if (!ok_) throw WriteError(path_ + ": HDF5 failed to build the file");
  return image;
}

}  // namespace poresph

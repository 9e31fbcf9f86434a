#include "geometry/image.hpp"

#include <hdf5.h>
#include <tiffio.h>

#include <fstream>
#include <memory>
#include <sstream>

namespace poresph {

namespace {

[[noreturn]] void fail(const ImageSource& s, const std::string& why) { throw ImageError(s.file + ": " + why); }

// Labels in file order (fastest index first) -> mask with x fastest. The file
// runs x fastest, or (x_fastest false) the reverse: z (3D) or y (2D) fastest.
VoxelImage segment(const ImageSource& s, const std::array<int, 3>& n, const std::vector<std::uint16_t>& labels,
                   bool x_fastest) {
  VoxelImage image;
  image.dim = s.dim;
  image.n = n;
  image.solid.resize(image.size());
  const int D = s.dim;
  std::array<int, 3> file_n = n;
  if (!x_fastest) std::swap(file_n[0], file_n[D - 1]);
  long f = 0;
  for (int c = 0; c < file_n[2]; ++c)
    for (int b = 0; b < file_n[1]; ++b)
      for (int a = 0; a < file_n[0]; ++a, ++f) {
        std::array<int, 3> x{a, b, c};
        if (!x_fastest) std::swap(x[0], x[D - 1]);
        const bool listed = s.labels.count(labels[f]) > 0;
        image.solid[x[0] + long(n[0]) * (x[1] + long(n[1]) * x[2])] = listed != s.labels_are_pore;
      }
  return image;
}

VoxelImage read_raw(const ImageSource& s) {
  std::ifstream in(s.file, std::ios::binary);
  if (!in) fail(s, "cannot open the file");
  in.seekg(0, std::ios::end);
  const long found = static_cast<long>(in.tellg());
  long voxels = 1;
  for (int d = 0; d < s.dim; ++d) voxels *= s.size[d];
  const long expected = s.header_bytes + voxels * s.bytes;
  if (found != expected)
    fail(s, "holds " + std::to_string(found) + " bytes, but image.size, image.data_type and image.header_bytes give " +
                std::to_string(expected));
  std::vector<unsigned char> raw(voxels * s.bytes);
  in.seekg(s.header_bytes);
  in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(raw.size()));
  if (!in) fail(s, "read error");
  std::vector<std::uint16_t> labels(voxels);
  for (long i = 0; i < voxels; ++i) {
    if (s.bytes == 1)
      labels[i] = raw[i];
    else
      labels[i] = s.big_endian ? std::uint16_t(raw[2 * i] << 8 | raw[2 * i + 1])
                               : std::uint16_t(raw[2 * i + 1] << 8 | raw[2 * i]);
  }
  return segment(s, s.size, labels, s.x_fastest);
}

// NRRD (teem.sourceforge.net/nrrd/format.html): a text header of
// "field: value" lines ending in a blank line, then the voxels (or a
// detached "data file"); raw encoding, unsigned 8- or 16-bit, first axis
// fastest.
VoxelImage read_nrrd(const ImageSource& s) {
  std::ifstream in(s.file, std::ios::binary);
  if (!in) fail(s, "cannot open the file");
  std::string line;
  if (!std::getline(in, line) || line.rfind("NRRD", 0) != 0) fail(s, "not a NRRD file (no NRRD magic line)");
  ImageSource raw = s;
  raw.x_fastest = true;
  std::string type, encoding = "raw", data_file;
  int dimension = 0;
  bool sizes = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) break;
    if (line[0] == '#') continue;
    const auto colon = line.find(": ");
    if (colon == std::string::npos) continue;  // key:=value pairs
    const std::string key = line.substr(0, colon), value = line.substr(colon + 2);
    std::istringstream v(value);
    if (key == "type") {
      type = value;
    } else if (key == "dimension") {
      v >> dimension;
    } else if (key == "sizes") {
      for (int d = 0; d < 3 && v >> raw.size[d];) ++d;
      sizes = true;
    } else if (key == "encoding") {
      encoding = value;
    } else if (key == "endian") {
      raw.big_endian = value == "big";
    } else if (key == "data file" || key == "datafile") {
      data_file = value;
    }
  }
  if (dimension != s.dim || !sizes)
    fail(s, "header gives dimension " + std::to_string(dimension) + ", the scene " + std::to_string(s.dim));
  if (type == "uchar" || type == "unsigned char" || type == "uint8" || type == "uint8_t")
    raw.bytes = 1;
  else if (type == "ushort" || type == "unsigned short" || type == "uint16" || type == "uint16_t")
    raw.bytes = 2;
  else
    fail(s, "type '" + type + "': expected unsigned 8- or 16-bit labels");
  if (encoding != "raw") fail(s, "encoding '" + encoding + "': only raw is read");
  if (data_file.empty()) {
    raw.header_bytes = static_cast<long>(in.tellg());
  } else {
    const auto slash = s.file.find_last_of('/');
    raw.file = data_file[0] == '/' || slash == std::string::npos ? data_file : s.file.substr(0, slash + 1) + data_file;
    raw.header_bytes = 0;
  }
  return read_raw(raw);
}

void silent(const char*, const char*, va_list) {}

VoxelImage read_tiff(const ImageSource& s) {
  TIFFSetErrorHandler(silent);
  TIFFSetWarningHandler(silent);
  std::unique_ptr<TIFF, void (*)(TIFF*)> tif(TIFFOpen(s.file.c_str(), "r"), TIFFClose);
  if (!tif) fail(s, "not a readable TIFF file");
  std::array<int, 3> n{0, 0, 0};
  std::vector<std::uint16_t> labels;
  int pages = 0;
  do {
    std::uint32_t width = 0, height = 0;
    std::uint16_t bits = 0, samples = 1, format = SAMPLEFORMAT_UINT;
    TIFFGetField(tif.get(), TIFFTAG_IMAGEWIDTH, &width);
    TIFFGetField(tif.get(), TIFFTAG_IMAGELENGTH, &height);
    TIFFGetFieldDefaulted(tif.get(), TIFFTAG_BITSPERSAMPLE, &bits);
    TIFFGetFieldDefaulted(tif.get(), TIFFTAG_SAMPLESPERPIXEL, &samples);
    TIFFGetFieldDefaulted(tif.get(), TIFFTAG_SAMPLEFORMAT, &format);
    const std::string page = "page " + std::to_string(pages);
    if ((bits != 8 && bits != 16) || samples != 1 || format != SAMPLEFORMAT_UINT)
      fail(s, page + ": expected one unsigned 8- or 16-bit sample per pixel, got " + std::to_string(samples) + " x " +
                  std::to_string(bits) + " bits");
    if (TIFFIsTiled(tif.get())) fail(s, page + ": tiled TIFF is not supported (save it as strips)");
    if (pages == 0) n = {int(width), int(height), 1};
    if (int(width) != n[0] || int(height) != n[1])
      fail(s, page + " is " + std::to_string(width) + " x " + std::to_string(height) + ", page 0 " +
                  std::to_string(n[0]) + " x " + std::to_string(n[1]));
    std::vector<unsigned char> row(TIFFScanlineSize(tif.get()));
    for (std::uint32_t r = 0; r < height; ++r) {
      if (TIFFReadScanline(tif.get(), row.data(), r) < 0) fail(s, page + ": unreadable row " + std::to_string(r));
      for (std::uint32_t c = 0; c < width; ++c)
        labels.push_back(bits == 8 ? row[c] : reinterpret_cast<const std::uint16_t*>(row.data())[c]);
    }
    ++pages;
  } while (TIFFReadDirectory(tif.get()));
  if (s.dim == 2 && pages != 1) fail(s, "a 2D scene needs a single-page TIFF, this one has " + std::to_string(pages));
  n[2] = s.dim == 3 ? pages : 1;
  return segment(s, n, labels, true);
}

VoxelImage read_hdf5(const ImageSource& s) {
  H5Eset_auto(H5E_DEFAULT, nullptr, nullptr);
  const hid_t file = H5Fopen(s.file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) fail(s, "not a readable HDF5 file");
  struct Closer {
    hid_t id;
    herr_t (*close)(hid_t);
    ~Closer() {
      if (id >= 0) close(id);
    }
  } file_closer{file, H5Fclose};
  std::string path = s.dataset;
  if (path.empty()) {
    // The only dataset at the root.
    std::vector<std::string> names;
    H5Literate(
        file, H5_INDEX_NAME, H5_ITER_NATIVE, nullptr,
        [](hid_t group, const char* name, const H5L_info_t*, void* out) -> herr_t {
          H5O_info_t info;
          if (H5Oget_info_by_name(group, name, &info, H5P_DEFAULT) >= 0 && info.type == H5O_TYPE_DATASET)
            static_cast<std::vector<std::string>*>(out)->push_back(name);
          return 0;
        },
        &names);
    if (names.size() != 1)
      fail(s, "holds " + std::to_string(names.size()) + " datasets at its root; name one with image.dataset");
    path = names[0];
  }
  const hid_t data = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  if (data < 0) fail(s, "has no dataset '" + path + "'");
  Closer data_closer{data, H5Dclose};
  Closer space{H5Dget_space(data), H5Sclose};
  Closer type{H5Dget_type(data), H5Tclose};
  const int rank = H5Sget_simple_extent_ndims(space.id);
  if (rank != s.dim)
    fail(s, "dataset '" + path + "' has " + std::to_string(rank) + " dimensions, the scene " + std::to_string(s.dim));
  if (H5Tget_class(type.id) != H5T_INTEGER && H5Tget_class(type.id) != H5T_ENUM)
    fail(s, "dataset '" + path + "' does not hold integer labels");
  hsize_t dims[3] = {1, 1, 1};
  H5Sget_simple_extent_dims(space.id, dims, nullptr);
  // HDF5 stores C order: the last dimension varies fastest.
  std::array<int, 3> n{1, 1, 1};
  const bool x_fastest = s.x_fastest;
  for (int d = 0; d < rank; ++d) n[d] = int(x_fastest ? dims[rank - 1 - d] : dims[d]);
  std::vector<std::uint16_t> labels(long(n[0]) * n[1] * n[2]);
  if (H5Dread(data, H5T_NATIVE_UINT16, H5S_ALL, H5S_ALL, H5P_DEFAULT, labels.data()) < 0)
    fail(s, "dataset '" + path + "': its labels do not convert to 16-bit unsigned integers");
  return segment(s, n, labels, x_fastest);
}

}  // namespace

double VoxelImage::porosity() const {
  long pore = 0;
  for (auto v : solid) pore += v == 0;
  return double(pore) / double(size());
}

VoxelImage read_image(const ImageSource& source) {
  switch (source.format) {
    case ImageFormat::Raw:
      return read_raw(source);
    case ImageFormat::Nrrd:
      return read_nrrd(source);
    case ImageFormat::Tiff:
      return read_tiff(source);
    case ImageFormat::Hdf5:
      return read_hdf5(source);
  }
  return {};
}

VoxelImage crop(const VoxelImage& image, const std::array<int, 3>& origin, const std::array<int, 3>& size) {
  VoxelImage out;
  out.dim = image.dim;
  for (int d = 0; d < image.dim; ++d)
    if (origin[d] < 0 || size[d] < 1 || origin[d] + size[d] > image.n[d])
      throw ImageError("the crop [" + std::to_string(origin[d]) + ", " + std::to_string(origin[d] + size[d]) +
                       ") along axis " + "xyz"[d] + " leaves the image of " + std::to_string(image.n[d]) + " voxels");
  out.n = image.dim == 2 ? std::array<int, 3>{size[0], size[1], 1} : size;
  out.solid.resize(out.size());
  long i = 0;
  for (int k = 0; k < out.n[2]; ++k)
    for (int j = 0; j < out.n[1]; ++j)
      for (int a = 0; a < out.n[0]; ++a, ++i)
        out.solid[i] =
            image.solid[(a + origin[0]) + long(image.n[0]) * ((j + origin[1]) + long(image.n[1]) * (k + origin[2]))];
  return out;
}

VoxelImage coarsen(const VoxelImage& image, int f) {
  VoxelImage out;
  out.dim = image.dim;
  for (int d = 0; d < 3; ++d) {
    if (d < image.dim && image.n[d] % f != 0)
      throw ImageError("the image side of " + std::to_string(image.n[d]) + " voxels along " + "xyz"[d] +
                       " is not a multiple of the coarsening factor " + std::to_string(f));
    out.n[d] = d < image.dim ? image.n[d] / f : 1;
  }
  std::vector<int> count(out.size(), 0);
  for (int k = 0; k < image.n[2]; ++k)
    for (int j = 0; j < image.n[1]; ++j)
      for (int i = 0; i < image.n[0]; ++i)
        count[i / f + long(out.n[0]) * (j / f + long(out.n[1]) * (image.dim == 3 ? k / f : 0))] +=
            image.solid[i + long(image.n[0]) * (j + long(image.n[1]) * k)];
  const int block = image.dim == 3 ? f * f * f : f * f;
  out.solid.resize(out.size());
  for (long i = 0; i < out.size(); ++i) out.solid[i] = 2 * count[i] > block;
  return out;
}

VoxelImage mirror(const VoxelImage& image, int axis) {
  VoxelImage out = image;
  out.n[axis] *= 2;
  out.solid.resize(out.size());
  long i = 0;
  for (int k = 0; k < out.n[2]; ++k)
    for (int j = 0; j < out.n[1]; ++j)
      for (int a = 0; a < out.n[0]; ++a, ++i) {
        std::array<int, 3> idx{a, j, k};
        if (idx[axis] >= image.n[axis]) idx[axis] = out.n[axis] - 1 - idx[axis];
        out.solid[i] = image.solid[idx[0] + long(image.n[0]) * (idx[1] + long(image.n[1]) * idx[2])];
      }
  return out;
}

VoxelImage close_sides(const VoxelImage& image, int axis, int layers) {
  VoxelImage out = image;
  for (int d = 0; d < image.dim; ++d)
    if (d != axis) out.n[d] += layers;
  out.solid.assign(out.size(), 1);
  for (int k = 0; k < image.n[2]; ++k)
    for (int j = 0; j < image.n[1]; ++j)
      for (int i = 0; i < image.n[0]; ++i)
        out.solid[i + long(out.n[0]) * (j + long(out.n[1]) * k)] =
            image.solid[i + long(image.n[0]) * (j + long(image.n[1]) * k)];
  return out;
}

}  // namespace poresph

#pragma once
// Segmented voxel images (raw binary, NRRD, TIFF stacks, HDF5 datasets) read into a
// solid/pore mask, with the crop, coarsening and boundary treatment a scene
// asks for. Host only (no Kokkos). Axis convention: x is the fastest-varying
// index of the mask, z the slowest (cases/README.md, "Images").
#include <array>
#include <cstdint>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace poresph {

// A file that cannot be read as the image the scene describes: what() names
// the file and the reason.
struct ImageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class ImageFormat { Raw, Nrrd, Tiff, Hdf5 };

// How to read one image file and which labels are solid.
struct ImageSource {
  std::string file;
  ImageFormat format = ImageFormat::Raw;
  int dim = 3;
  std::array<int, 3> size{1, 1, 1};  // raw: voxels along x, y, z
  int bytes = 1;                     // raw: 1 (uint8) or 2 (uint16)
  bool big_endian = false;           // raw
  bool x_fastest = true;             // raw, hdf5: "xyz" (x fastest) or "zyx" (z fastest)
  long header_bytes = 0;             // raw: bytes skipped at the start
  std::string dataset;               // hdf5: path; empty: the only dataset of the file
  std::set<int> labels;              // solid labels, or the pore labels when labels_are_pore
  bool labels_are_pore = false;
};

// A solid/pore mask: solid[i + n0 (j + n1 k)] is 1 for solid, 0 for pore.
struct VoxelImage {
  int dim = 3;
  std::array<int, 3> n{1, 1, 1};
  std::vector<std::uint8_t> solid;
  long size() const { return long(n[0]) * n[1] * n[2]; }
  double porosity() const;
};

// Reads and segments the file; throws ImageError.
VoxelImage read_image(const ImageSource& source);

// The sub-volume [origin, origin + size); throws ImageError outside the image.
VoxelImage crop(const VoxelImage& image, const std::array<int, 3>& origin, const std::array<int, 3>& size);

// Blocks of f^D voxels become one: solid where more than half is solid.
// The sides must be multiples of f.
VoxelImage coarsen(const VoxelImage& image, int f);

// The image followed by its mirror image along `axis` (twice as long): a
// sample that is not periodic along the flow becomes periodic there.
VoxelImage mirror(const VoxelImage& image, int axis);

// `layers` solid layers appended on the high side of every axis but `axis`:
// with the periodic wrap, one solid wall closes both faces parallel to the flow.
VoxelImage close_sides(const VoxelImage& image, int axis, int layers);

}  // namespace poresph

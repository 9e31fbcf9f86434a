#pragma once
// Run output: a directory that is never silently overwritten, files written
// under a temporary name and renamed when complete, HDF5 snapshots with an
// XDMF index for ParaView, a CSV time series and a JSON summary.
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/grid_fields.hpp"
#include "core/archive.hpp"

namespace poresph {

// An output directory that cannot be used (exit 2 before any work).
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A write that failed during a run (a full disk): the run stops (exit 4);
// the file stays under its .part name or is removed, never renamed.
struct WriteError : OutputError {
  using OutputError::OutputError;
};

// A run's output directory, held for the object's lifetime by an exclusive
// lock on its marker file `.poresph` (a second run into it is refused).
// Refuses an existing non-empty directory unless `overwrite`, which then
// removes everything in it first; a directory that is not poresph's (no
// marker and no result.json, tensor.json, permeability.json or
// convergence.csv) is never emptied. `resume` (a restart) takes an existing
// poresph directory as it is.
class OutputDir {
 public:
  OutputDir(const std::string& path, bool overwrite, bool resume = false);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  // Writes `content` to name.part, then renames it to name.
  void write_atomic(const std::string& name, const std::string& content) const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int lock_ = -1;  // file descriptor of the locked marker
};

// A CSV file written row by row to name.part, flushed at each row, and
// renamed by close(). A restarted run starts from the text() its
// checkpoint saved (header included) instead of the header.
class CsvWriter {
 public:
  CsvWriter(const OutputDir& dir, const std::string& name, const std::vector<std::string>& columns,
            const std::string& resume_text = "");
  void row(const std::vector<double>& values, const std::string& text_column = "");
  void close();
  // Everything written so far.
  const std::string& text() const { return text_; }

 private:
  void put(const std::string& line);
  std::string final_, part_, text_;
  std::ofstream out_;
};

// Particle fields of one snapshot, on the host, positions padded to 3D, and
// what ParaView or h5py need to interpret them.
struct SnapshotData {
  double time = 0.0;  // [s]
  long step = 0;
  int n = 0;
  std::vector<double> position, velocity;  // n x 3 [m], [m/s]; solids: their prescribed velocity
  std::vector<double> density, pressure;   // n [kg/m^3], [Pa]
  std::vector<int> type, id;               // n; type 0 fluid, 1 solid
  int dimension = 3;
  double spacing = 0.0;           // [m]
  double smoothing_length = 0.0;  // h [m]
  double support = 0.0;           // kernel support radius [m]
  double particle_mass = 0.0;     // [kg] (2D: per metre of depth, kg/m)
  std::string kernel;
  bool has_grid = false;
  GridFields grid;  // with has_grid
};

// snapshot_NNNNNN.h5 files plus the XDMF indexes ParaView opens:
// snapshots.xmf (the particles) and, with grid fields, fields.xmf.
class SnapshotSeries {
 public:
  explicit SnapshotSeries(const OutputDir& dir) : dir_(dir) {}
  void write(const SnapshotData& data);
  int count() const { return static_cast<int>(entries_.size()); }
  // The snapshots so far, for a checkpoint; restore() takes them back,
  // checks their files are there, removes later ones and rewrites the index.
  void save(Archive& a) const;
  void restore(const Archive& a);

 private:
  void write_index() const;
  struct Entry {
    std::string file;
    double time;
    int n;
    bool grid;
  };
  std::string particle_grid(const Entry& e) const;
  std::string field_grid(const Entry& e) const;
  SnapshotData meta_;  // of the last snapshot written: dimension, spacing, grid size
  const OutputDir& dir_;
  std::vector<Entry> entries_;
};

}  // namespace poresph

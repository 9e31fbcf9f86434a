#pragma once
// Run output: a directory that is never silently overwritten, files written
// under a temporary name and renamed when complete, HDF5 snapshots with an
// XDMF index for ParaView, a CSV time series and a JSON summary.
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace poresph {

struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class OutputDir {
 public:
  // Creates `path`; refuses an existing non-empty directory unless overwrite.
  OutputDir(const std::string& path, bool overwrite);
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  // Writes `content` to name.part, then renames it to name.
  void write_atomic(const std::string& name, const std::string& content) const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// A CSV file written row by row to name.part and renamed by close().
class CsvWriter {
 public:
  CsvWriter(const OutputDir& dir, const std::string& name, const std::vector<std::string>& columns);
  void row(const std::vector<double>& values, const std::string& text_column = "");
  void close();

 private:
  std::string final_, part_;
  std::ofstream out_;
};

// Particle fields of one snapshot, on the host, positions padded to 3D.
struct SnapshotData {
  double time = 0.0;
  long step = 0;
  int n = 0;
  std::vector<double> position, velocity;  // n x 3
  std::vector<double> density, pressure;   // n
  std::vector<int> type, id;               // n
};

// snapshot_NNNNNN.h5 files plus snapshots.xmf that lists them all.
class SnapshotSeries {
 public:
  explicit SnapshotSeries(const OutputDir& dir) : dir_(dir) {}
  void write(const SnapshotData& data);
  int count() const { return static_cast<int>(entries_.size()); }

 private:
  struct Entry {
    std::string file;
    double time;
    int n;
  };
  const OutputDir& dir_;
  std::vector<Entry> entries_;
};

}  // namespace poresph

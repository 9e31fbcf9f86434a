#pragma once
// Checkpoints: a run's Archive as checkpoint_NNNNNN.h5 in its output
// directory, built in memory and written atomically; the last two are kept,
// so a fault while writing one leaves the one before intact.
#include <string>

#include "core/archive.hpp"
#include "io/output.hpp"

namespace poresph {

class CheckpointSeries {
 public:
  // Numbering continues after the newest checkpoint already in `dir`.
  explicit CheckpointSeries(const OutputDir& dir);
  // Writes the next checkpoint and removes all but the last two.
  void write(const Archive& state);
  int count() const { return next_; }

 private:
  const OutputDir& dir_;
  int next_ = 0;
};

// The newest readable checkpoint in directory `dir` (an older one when the
// newest is unreadable); `file` gets its path. Throws ArchiveError when there
// is none.
Archive read_checkpoint(const std::string& dir, std::string& file);

}  // namespace poresph

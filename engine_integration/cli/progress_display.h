// One progress line per call on a terminal: files, meshes, levels, the phase of the file last heard
// from, time left. Drawn on stderr only when it is a TTY; nothing at all otherwise (logs, pipes, CI).
//
// Each file weighs its input's bytes; a file is 5 % read, 90 % built (the mean of its meshes' fractions,
// which the pipeline reports per level), 5 % written. The shown fraction never goes back and never
// exceeds 100 %; time left is the elapsed time scaled by what remains.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

namespace lodkit_cli {

enum class Phase { Waiting, Checking, Reading, Building, Writing, Done };

class ProgressDisplay {
 public:
  // `names`: the files' display names; `weights`: their relative sizes (0 counts as 1).
  ProgressDisplay(bool enabled, std::vector<std::string> names, const std::vector<uint64_t>& weights);
  bool enabled() const { return enabled_; }
  // Thread-safe, cheap when disabled; draws at most every 100 ms (and on every file done).
  void setPhase(size_t file, Phase phase, size_t levelCount = 0);
  void setMeshFraction(size_t file, size_t mesh, size_t meshCount, double fraction);
  // Erases the line, before the report goes to stdout.
  void clear();

 private:
  struct FileState {
    Phase phase = Phase::Waiting;
    double weight = 1.0;
    size_t levelCount = 0;
    std::vector<double> meshFractions;
  };
  double fileFraction(const FileState& file) const;
  void draw(bool now);  // with mutex_ held
  std::string line() const;

  bool enabled_;
  std::vector<std::string> names_;
  std::vector<FileState> files_;
  double totalWeight_ = 0.0;
  double shown_ = 0.0;  // the fraction last drawn: the bar only moves forward
  size_t current_ = 0;  // the file last heard from
  std::chrono::steady_clock::time_point start_, lastDraw_;
  bool drawn_ = false;
  std::mutex mutex_;
};

}  // namespace lodkit_cli

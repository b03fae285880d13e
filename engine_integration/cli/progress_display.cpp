#include "progress_display.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lodkit_cli {

namespace {

const char* phaseName(Phase phase) {
  switch (phase) {
    case Phase::Waiting:
      return "waiting";
    case Phase::Checking:
      return "checking";
    case Phase::Reading:
      return "reading";
    case Phase::Building:
      return "building";
    case Phase::Writing:
      return "writing";
    case Phase::Done:
      break;
  }
  return "done";
}

size_t terminalColumns() {
  struct winsize size {};
  return ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 0 ? size.ws_col : 80;
}

std::string durationText(double seconds) {
  char text[32];
  if (seconds < 60)
    std::snprintf(text, sizeof text, "%.0f s", std::ceil(seconds));
  else
    std::snprintf(text, sizeof text, "%.0f min %02.0f s", std::floor(seconds / 60),
                  std::fmod(std::floor(seconds), 60));
  return text;
}

}  // namespace

ProgressDisplay::ProgressDisplay(bool enabled, std::vector<std::string> names,
                                 const std::vector<uint64_t>& weights)
    : enabled_(enabled), names_(std::move(names)), files_(weights.size()) {
  for (size_t i = 0; i < weights.size(); ++i) {
    files_[i].weight = double(std::max<uint64_t>(weights[i], 1));
    totalWeight_ += files_[i].weight;
  }
  start_ = lastDraw_ = std::chrono::steady_clock::now();
}

void ProgressDisplay::setPhase(size_t file, Phase phase, size_t levelCount) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  files_[file].phase = phase;
  if (levelCount) files_[file].levelCount = levelCount;
  current_ = file;
  draw(phase == Phase::Done);
}

void ProgressDisplay::setMeshFraction(size_t file, size_t mesh, size_t meshCount, double fraction) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<double>& fractions = files_[file].meshFractions;
  if (fractions.size() < meshCount) fractions.resize(meshCount, 0.0);
  if (mesh < fractions.size())
    fractions[mesh] = std::max(fractions[mesh], std::min(std::max(fraction, 0.0), 1.0));
  current_ = file;
  draw(false);
}

void ProgressDisplay::clear() {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (drawn_) std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  drawn_ = false;
}

double ProgressDisplay::fileFraction(const FileState& file) const {
  switch (file.phase) {
    case Phase::Waiting:
    case Phase::Checking:
      return 0.0;
    case Phase::Reading:
      return 0.02;
    case Phase::Building:
      break;
    case Phase::Writing:
      return 0.95;
    case Phase::Done:
      return 1.0;
  }
  double sum = 0.0;
  for (double fraction : file.meshFractions) sum += fraction;
  return 0.05 + 0.9 * (file.meshFractions.empty() ? 0.0 : sum / double(file.meshFractions.size()));
}

std::string ProgressDisplay::line() const {
  size_t filesDone = 0, meshes = 0, meshesDone = 0, levels = 0, levelsDone = 0;
  for (const FileState& file : files_) {
    filesDone += file.phase == Phase::Done;
    meshes += file.meshFractions.size();
    levels += file.meshFractions.size() * file.levelCount;
    for (double fraction : file.meshFractions) {
      meshesDone += fraction >= 1.0 || file.phase >= Phase::Writing;
      levelsDone += file.phase >= Phase::Writing
                        ? file.levelCount
                        : std::min(file.levelCount, size_t(fraction * double(file.levelCount)));
    }
  }
  const int percent = int(std::floor(shown_ * 100.0));
  const int filled = int(shown_ * 20.0);
  std::string text = "[" + std::string(size_t(filled), '#') + std::string(size_t(20 - filled), '-') + "] ";
  char figures[160];
  std::snprintf(figures, sizeof figures, "%3d %%  files %zu/%zu  meshes %zu/%zu  levels %zu/%zu", percent,
                filesDone, files_.size(), meshesDone, meshes, levelsDone, levels);
  text += figures;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (shown_ >= 0.01 && shown_ < 1.0)
    text += "  " + durationText(elapsed * (1.0 - shown_) / shown_) + " left";
  // Last, as the terminal's width may cut it: what the file last heard from is doing.
  const FileState& current = files_[current_];
  if (current.phase != Phase::Done) {
    text += "  " + names_[current_] + ": " + phaseName(current.phase);
    if (current.phase == Phase::Building && current.levelCount && !current.meshFractions.empty()) {
      size_t active = 0;  // the first unfinished mesh, and its level
      while (active + 1 < current.meshFractions.size() && current.meshFractions[active] >= 1.0) ++active;
      const size_t level = std::min(current.levelCount,
                                    size_t(current.meshFractions[active] * double(current.levelCount)) + 1);
      text += " mesh " + std::to_string(active + 1) + "/" + std::to_string(current.meshFractions.size()) +
              " level " + std::to_string(level) + "/" + std::to_string(current.levelCount);
    }
  }
  return text;
}

void ProgressDisplay::draw(bool now) {
  const auto time = std::chrono::steady_clock::now();
  if (!now && drawn_ && time - lastDraw_ < std::chrono::milliseconds(100)) return;
  double done = 0.0;
  for (const FileState& file : files_) done += file.weight * fileFraction(file);
  shown_ = std::min(1.0, std::max(shown_, totalWeight_ > 0 ? done / totalWeight_ : 1.0));
  std::string text = line();
  const size_t columns = terminalColumns();
  if (text.size() >= columns) text.resize(columns - 1);  // a wrapped line could not be redrawn in place
  std::fprintf(stderr, "\r%s\033[K", text.c_str());
  std::fflush(stderr);
  lastDraw_ = time;
  drawn_ = true;
}

}  // namespace lodkit_cli

// What a SimplifyResult says about why a run stopped, in the words reports use (simplify.h).
#include <string>

#include "lodkit/simplify.h"

namespace lodkit {
namespace {

// 1234567 → "1,234,567".
std::string grouped(size_t n) {
  std::string digits = std::to_string(n), out;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

// The veto kinds as a sentence reads them, in namedRejections order.
constexpr const char* kVetoPhrases[kVetoKinds] = {
    "link condition", "fold-over", "degenerate face", "tetrahedron", "component's last faces",
    "locked",         "non-manifold input", "seam", "high valence", "non-finite cost"};

}  // namespace

const char* stopReasonName(StopReason reason) {
  switch (reason) {
    case StopReason::TargetReached: return "targetReached";
    case StopReason::ErrorBound: return "errorBound";
    case StopReason::NoValidCollapse: return "noValidCollapse";
    case StopReason::Cancelled: return "cancelled";
    case StopReason::TopologyLimit: return "topologyLimit";
  }
  return "unknown";
}

std::array<NamedCount, kVetoKinds> namedRejections(const RejectionCounts& r) {
  return {{{"linkCondition", r.linkCondition},
           {"foldOver", r.foldOver},
           {"degenerateFace", r.degenerateFace},
           {"tetrahedron", r.tetrahedron},
           {"componentRemoval", r.componentRemoval},
           {"locked", r.locked},
           {"nonManifold", r.nonManifold},
           {"seam", r.seam},
           {"highValence", r.highValence},
           {"nonFinite", r.nonFinite}}};
}

bool missedTarget(const SimplifyResult& result) {
  return result.targetFaces > 0 && double(result.finalFaces) > 1.05 * double(result.targetFaces);
}

std::string describeStop(const SimplifyResult& result) {
  SimplifyResult greedy = result;
  if (result.clustered) greedy.finalFaces = result.greedyFaces;
  if (!missedTarget(greedy)) return {};
  std::string text = std::string(result.clustered ? "collapses stopped at " : "stopped at ") +
                     grouped(greedy.finalFaces) + " faces for a target of " + grouped(result.targetFaces) + ": ";
  switch (result.stopReason) {
    case StopReason::ErrorBound: text += "every remaining collapse would exceed the error bound"; break;
    case StopReason::Cancelled: text += "cancelled"; break;
    case StopReason::TargetReached:  // a region pass gave up early; the last pass's vetoes tell why
    case StopReason::NoValidCollapse: text += "every remaining collapse was vetoed"; break;
    case StopReason::TopologyLimit: text += "every remaining collapse would change the surface's topology"; break;
  }
  const RejectionCounts& vetoes = result.blocking.total() > 0 ? result.blocking : result.rejected;
  const std::array<NamedCount, kVetoKinds> counts = namedRejections(vetoes);
  std::string list;
  for (size_t k = 0; k < kVetoKinds; ++k) {
    if (counts[k].count == 0) continue;
    list += (list.empty() ? "" : ", ") + grouped(counts[k].count) + " " + kVetoPhrases[k];
  }
  if (!list.empty()) text += " (" + list + ")";
  if (result.clustered) text += "; vertex clustering finished at " + grouped(result.finalFaces);
  return text;
}

}  // namespace lodkit

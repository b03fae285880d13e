// lodkit/report_json.h — the JSON form of a level's report and the chain's warnings, shared by the
// `lodkit` CLI's --json output and the WASM module's report so both describe a chain with the same keys.
#pragma once

#include <cstddef>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>

#include "lodkit/pipeline.h"

namespace lodkit {

// The vetoes by kind: {"linkCondition": n, "foldOver": n, …} (namedRejections, simplify.h).
inline nlohmann::json rejectionsJson(const RejectionCounts& rejected) {
  nlohmann::json counts = nlohmann::json::object();
  for (const NamedCount& count : namedRejections(rejected)) counts[count.name] = count.count;
  return counts;
}

// {"level", "triangles", "vertices", "targetRatio", "errorBound", "simplifierError", "rmsError",
//  "maxError", "relativeRmsError", "rmsUncertainty", "acmrBefore", "acmrAfter", "seconds",
//  "simplifySeconds", "attributesFitted", "fitSeconds", "screenCoverage", "targetTriangles", "stopReason",
//  "stopNote", "rejected", "clustered"}: the fields of
// LevelReport (lodkit/pipeline.h) under their own names (the stop reason by stopReasonName), plus the
// level's number.
inline nlohmann::json levelReportJson(const LevelReport& report, size_t level) {
  return {{"level", level},
          {"targetTriangles", report.targetTriangles},
          {"stopReason", stopReasonName(report.stopReason)},
          {"stopNote", report.stopNote},
          {"rejected", rejectionsJson(report.rejected)},
          {"clustered", report.clustered},
          {"triangles", report.triangles},
          {"vertices", report.vertices},
          {"targetRatio", report.targetRatio},
          {"errorBound", report.errorBound},
          {"simplifierError", report.simplifierError},
          {"rmsError", report.rmsError},
          {"maxError", report.maxError},
          {"relativeRmsError", report.relativeRmsError},
          {"rmsUncertainty", report.rmsUncertainty},
          {"acmrBefore", report.acmrBefore},
          {"acmrAfter", report.acmrAfter},
          {"seconds", report.seconds},
          {"simplifySeconds", report.simplifySeconds},
          {"attributesFitted", report.attributesFitted},
          {"fitSeconds", report.fitSeconds},
          {"screenCoverage", report.screenCoverage}};
}

// One warning per level that missed its target by more than 5 %, naming mesh, level and why
// ("mesh 0 'hull' level 3: stopped at 2,942 faces for a target of 1,545: …"), in mesh then level order.
// A level with as many triangles as the last one written repeats it: the writer leaves it out
// (gltf_writer.cpp), and its warning says so ("…: repeats level 2 (4 triangles), not written as a level
// of its own").
inline std::vector<std::string> levelWarnings(const Asset& asset, const std::vector<MeshLods>& lods) {
  std::vector<std::string> warnings;
  for (const MeshLods& chain : lods) {
    size_t written = 0;
    for (size_t level = 0; level < chain.reports.size(); ++level) {
      std::string text = chain.reports[level].stopNote;
      if (level > 0 && chain.reports[level].triangles == chain.reports[written].triangles) {
        text += (text.empty() ? "" : "; ") + std::string("repeats level ") + std::to_string(written) + " (" +
                std::to_string(chain.reports[level].triangles) + " triangles), not written as a level of its own";
      } else {
        written = level;
      }
      if (text.empty()) continue;
      const std::string name =
          chain.mesh >= 0 && size_t(chain.mesh) < asset.meshes.size() ? asset.meshes[size_t(chain.mesh)].name : "";
      warnings.push_back("mesh " + std::to_string(chain.mesh) + (name.empty() ? "" : " '" + name + "'") +
                         " level " + std::to_string(level) + ": " + text);
    }
  }
  return warnings;
}

}  // namespace lodkit

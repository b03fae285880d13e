// lodkit/report_json.h — the JSON form of a level's report, shared by the `lodkit` CLI's --json output
// and the WASM module's report so both describe a chain with the same keys.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>

#include "lodkit/pipeline.h"

namespace lodkit {

// {"level", "triangles", "vertices", "targetRatio", "errorBound", "simplifierError", "rmsError",
//  "maxError", "relativeRmsError", "rmsUncertainty", "acmrBefore", "acmrAfter", "seconds",
//  "screenCoverage"}: the fields of
// LevelReport (lodkit/pipeline.h) under their own names, plus the level's number.
inline nlohmann::json levelReportJson(const LevelReport& report, size_t level) {
  return {{"level", level},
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
          {"screenCoverage", report.screenCoverage}};
}

}  // namespace lodkit

#include "lodkit/attributes.h"

#include <algorithm>
#include <cmath>

namespace lodkit {

uint32_t AttributeSchema::totalWidth() const {
  uint32_t width = 0;
  for (const AttributeGroup& group : groups) width += group.width;
  return width;
}

uint32_t AttributeSchema::offsetOf(size_t group) const {
  uint32_t offset = 0;
  for (size_t i = 0; i < group && i < groups.size(); ++i) offset += groups[i].width;
  return offset;
}

void constrainAttributeValues(const std::vector<AttributeGroup>& groups, double* values) {
  for (const AttributeGroup& group : groups) {
    for (uint32_t k = 0; k < group.width; ++k)
      values[k] = std::clamp(values[k], double(group.lowerBound), double(group.upperBound));
    if ((group.kind == AttributeKind::Normal || group.kind == AttributeKind::Tangent) && group.width >= 3) {
      const double length = std::sqrt(values[0] * values[0] + values[1] * values[1] + values[2] * values[2]);
      if (length > 0.0)
        for (int k = 0; k < 3; ++k) values[k] /= length;
      if (group.kind == AttributeKind::Tangent && group.width == 4) values[3] = values[3] < 0.0 ? -1.0 : 1.0;
    } else if (group.kind == AttributeKind::Weight) {
      double sum = 0.0;
      for (uint32_t k = 0; k < group.width; ++k) sum += values[k];
      if (sum > 0.0)
        for (uint32_t k = 0; k < group.width; ++k) values[k] /= sum;
    }
    values += group.width;
  }
}

AttributeGroup makeAttributeGroup(AttributeKind kind, uint32_t width) {
  AttributeGroup group;
  group.kind = kind;
  group.width = width;
  if (kind == AttributeKind::Color || kind == AttributeKind::Weight) {
    group.lowerBound = 0.0f;
    group.upperBound = 1.0f;
  }
  return group;
}

float defaultAttributeWeight(AttributeKind kind) {
  // Hoppe 1999, section 7, starts from colour 0.1–1 and normals 0.02. Measured against meshoptimizer with
  // our section-7 measure (bench/README.md, "defaults"): normals 0.01 improve fandisk and pirate in every
  // figure and the bunny's geometry by 22 % (its normals lose 26 %); colour 0.03 cuts the coloured bunny's
  // geometric error by 46 % for 2 % more colour error; UV error is flat from 0.005 to 1, so 0.1 stays.
  switch (kind) {
    case AttributeKind::Normal: return 0.01f;
    case AttributeKind::Color: return 0.03f;
    case AttributeKind::Texcoord: return 0.1f;
    case AttributeKind::Tangent: return 0.01f;
    case AttributeKind::Weight: return 0.05f;
    case AttributeKind::Generic: return 0.05f;
  }
  return 0.05f;
}

const char* attributeKindName(AttributeKind kind) {
  switch (kind) {
    case AttributeKind::Normal: return "normal";
    case AttributeKind::Color: return "color";
    case AttributeKind::Texcoord: return "texcoord";
    case AttributeKind::Tangent: return "tangent";
    case AttributeKind::Weight: return "weight";
    case AttributeKind::Generic: return "generic";
  }
  return "generic";
}

}  // namespace lodkit

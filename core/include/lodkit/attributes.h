// lodkit/attributes.h — the attribute schema: which floats a wedge carries and what they mean.
//
// A wedge's attribute vector is the concatenation of its channel groups in schema order, so a mesh with
// normals and colours has m = 3 + 3 (or 4 for RGBA) floats per wedge. The kind decides how values are
// constrained after placement (Hoppe 1999, end of section 4): colours are clamped to their bounds, normals
// (and tangent xyz) are renormalized. The weight α of each group is an option of the simplifier, not part
// of the data: see SimplifyOptions::attributeWeights.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace lodkit {

enum class AttributeKind : uint8_t {
  Normal,    // unit vector (width 3); renormalized after placement
  Color,     // RGB or RGBA in [0, 1] by default; clamped after placement
  Texcoord,  // UV; unbounded
  Tangent,   // xyz unit vector (+ w handedness sign, which is kept per wedge); xyz renormalized
  Weight,    // skin weights; clamped to [0, 1] and renormalized to sum 1
  Generic,   // anything else (morph deltas, custom data); unbounded, unconstrained
};

struct AttributeGroup {
  AttributeKind kind = AttributeKind::Generic;
  uint32_t width = 0;  // floats in this group (1..16)
  float lowerBound = -std::numeric_limits<float>::infinity();  // applied per float after placement
  float upperBound = std::numeric_limits<float>::infinity();
};

struct AttributeSchema {
  std::vector<AttributeGroup> groups;

  uint32_t totalWidth() const;  // m, the floats per wedge
  uint32_t offsetOf(size_t group) const;  // first float of a group within the attribute vector
};

// Section 4's constraints on one attribute vector of `groups` (unscaled values, in place): every float
// clamped to its group's bounds; normals and tangent xyz renormalized (a tangent's w back to ±1); skin
// weights renormalized to sum 1.
void constrainAttributeValues(const std::vector<AttributeGroup>& groups, double* values);

// A group of the given kind and width with that kind's default bounds (colour and weight [0, 1]).
AttributeGroup makeAttributeGroup(AttributeKind kind, uint32_t width);

// The default α for a kind, chosen by measurement (README, "Attribute weights"); applied to values
// after the mesh has been scaled to fit the unit cube.
float defaultAttributeWeight(AttributeKind kind);

const char* attributeKindName(AttributeKind kind);

}  // namespace lodkit

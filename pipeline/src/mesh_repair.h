// mesh_repair.h — making imported vertex data valid for glTF before it is simplified (internal).
#pragma once

#include <string>
#include <vector>

#include "lodkit/asset.h"

namespace lodkit {

// NORMAL: zero-length normals are replaced by the area-weighted normal of the vertex's triangles, other
// non-unit normals renormalized. TANGENT: xyz renormalized, w snapped to ±1. WEIGHTS_n: renormalized to
// sum 1 (a vertex weighing nothing gets its first joint at weight 1). Each repair kind adds one warning
// line "<context>: <what> (<count> vertices)".
void repairPrimitive(const std::string& context, Primitive* primitive, std::vector<std::string>* warnings);

}  // namespace lodkit

#include "core_convert.h"

#include <algorithm>
#include <cmath>

namespace lodkit {
namespace {

bool startsWith(const std::string& text, const char* prefix) {
  return text.rfind(prefix, 0) == 0;
}

AttributeKind kindOf(const std::string& semantic, int target) {
  if (target >= 0) return AttributeKind::Generic;
  if (semantic == "NORMAL") return AttributeKind::Normal;
  if (semantic == "TANGENT") return AttributeKind::Tangent;
  if (startsWith(semantic, "TEXCOORD_")) return AttributeKind::Texcoord;
  if (startsWith(semantic, "COLOR_")) return AttributeKind::Color;
  if (startsWith(semantic, "WEIGHTS_")) return AttributeKind::Weight;
  return AttributeKind::Generic;
}

float weightOf(AttributeKind kind, const AttributeWeights& weights) {
  float chosen = -1.0f;
  switch (kind) {
    case AttributeKind::Normal:
      chosen = weights.normal;
      break;
    case AttributeKind::Color:
      chosen = weights.color;
      break;
    case AttributeKind::Texcoord:
      chosen = weights.texcoord;
      break;
    case AttributeKind::Tangent:
      chosen = weights.tangent;
      break;
    case AttributeKind::Weight:
      chosen = weights.weight;
      break;
    case AttributeKind::Generic:
      chosen = weights.morph;
      break;
  }
  return chosen >= 0.0f ? chosen : defaultAttributeWeight(kind);
}

const VertexStream* findDelta(const Primitive& primitive, int target, const std::string& semantic) {
  if (target < 0 || size_t(target) >= primitive.targets.size()) return nullptr;
  for (const VertexStream& delta : primitive.targets[size_t(target)].deltas) {
    if (delta.semantic == semantic) return &delta;
  }
  return nullptr;
}

const JointStream* findJoints(const Primitive& primitive, const std::string& semantic) {
  for (const JointStream& joints : primitive.joints)
    if (joints.semantic == semantic) return &joints;
  return nullptr;
}

// Adds (or widens) a group; groups keep first-seen order, which follows the file and is deterministic.
void addGroup(CoreLayout* layout, const LayoutGroup& group, AttributeKind kind, uint32_t width) {
  for (size_t g = 0; g < layout->groups.size(); ++g) {
    const LayoutGroup& existing = layout->groups[g];
    if (existing.semantic == group.semantic && existing.target == group.target &&
        existing.joints == group.joints) {
      layout->schema.groups[g].width = std::max(layout->schema.groups[g].width, width);
      return;
    }
  }
  layout->groups.push_back(group);
  layout->schema.groups.push_back(makeAttributeGroup(kind, width));
}

void neutralValue(AttributeKind kind, uint32_t width, float* out) {
  std::fill(out, out + width, 0.0f);
  if (kind == AttributeKind::Normal) out[2] = 1.0f;
  if (kind == AttributeKind::Tangent) out[0] = 1.0f, out[3] = 1.0f;
  if (kind == AttributeKind::Color) std::fill(out, out + width, 1.0f);
  if (kind == AttributeKind::Weight) out[0] = 1.0f;
}

}  // namespace

CoreLayout makeCoreLayout(const Mesh& mesh, const AttributeWeights& weights) {
  CoreLayout layout;
  for (const Primitive& primitive : mesh.primitives) {
    if (primitive.kind != PrimitiveKind::Triangles) continue;
    for (const VertexStream& stream : primitive.streams) {
      addGroup(&layout, {stream.semantic, -1, false}, kindOf(stream.semantic, -1), stream.width);
    }
    for (const JointStream& joints : primitive.joints)
      addGroup(&layout, {joints.semantic, -1, true}, AttributeKind::Generic, 4);
    for (size_t t = 0; t < primitive.targets.size(); ++t) {
      for (const VertexStream& delta : primitive.targets[t].deltas) {
        addGroup(&layout, {delta.semantic, int(t), false}, AttributeKind::Generic, 3);
      }
    }
  }
  for (size_t g = 0; g < layout.groups.size(); ++g) {
    layout.weights.push_back(layout.groups[g].joints ? 0.0f
                                                     : weightOf(layout.schema.groups[g].kind, weights));
  }
  return layout;
}

void packMesh(const Mesh& mesh, const CoreLayout& layout, IndexedMesh* packed,
              std::vector<VertexOrigin>* origins) {
  *packed = IndexedMesh();
  packed->schema = layout.schema;
  origins->clear();
  uint32_t width = layout.schema.totalWidth();
  for (size_t p = 0; p < mesh.primitives.size(); ++p) {
    const Primitive& primitive = mesh.primitives[p];
    if (primitive.kind != PrimitiveKind::Triangles || primitive.indices.empty()) continue;
    uint32_t base = uint32_t(packed->vertexCount());
    size_t vertexCount = primitive.vertexCount();
    packed->positions.insert(packed->positions.end(), primitive.positions.begin(), primitive.positions.end());
    size_t attributeStart = packed->attributes.size();
    packed->attributes.resize(attributeStart + vertexCount * width);
    for (size_t g = 0; g < layout.groups.size(); ++g) {
      const LayoutGroup& group = layout.groups[g];
      const AttributeGroup& schemaGroup = layout.schema.groups[g];
      uint32_t offset = layout.schema.offsetOf(g);
      const VertexStream* stream = group.joints        ? nullptr
                                   : group.target >= 0 ? findDelta(primitive, group.target, group.semantic)
                                                       : primitive.findStream(group.semantic);
      const JointStream* joints = group.joints ? findJoints(primitive, group.semantic) : nullptr;
      for (size_t v = 0; v < vertexCount; ++v) {
        float* out = &packed->attributes[attributeStart + v * width + offset];
        neutralValue(schemaGroup.kind, schemaGroup.width, out);
        if (stream) {
          for (uint32_t k = 0; k < stream->width; ++k) out[k] = stream->values[v * stream->width + k];
        } else if (joints) {
          for (uint32_t k = 0; k < 4; ++k) out[k] = float(joints->values[v * 4 + k]);
        }
      }
    }
    for (size_t v = 0; v < vertexCount; ++v) origins->push_back({uint32_t(p), uint32_t(v)});
    for (uint32_t index : primitive.indices) packed->indices.push_back(base + index);
    packed->faceMaterials.insert(packed->faceMaterials.end(), primitive.triangleCount(), uint32_t(p));
  }
  packed->sourceVertex.resize(packed->vertexCount());
  for (size_t v = 0; v < packed->sourceVertex.size(); ++v) packed->sourceVertex[v] = uint32_t(v);
}

void unpackMesh(const Mesh& input, const std::vector<VertexOrigin>& origins, const CoreLayout& layout,
                const IndexedMesh& simplified, Mesh* output) {
  output->name = input.name;
  output->sourceMesh = input.sourceMesh;
  output->primitives.clear();
  uint32_t width = layout.schema.totalWidth();
  // Output vertex → (primitive, local index); a wedge belongs to one material, so to one primitive.
  std::vector<uint32_t> localIndex(simplified.vertexCount(), UINT32_MAX);
  std::vector<std::vector<uint32_t>> members(input.primitives.size());
  for (size_t f = 0; f < simplified.faceMaterials.size(); ++f) {
    uint32_t p = simplified.faceMaterials[f];
    for (int c = 0; c < 3; ++c) {
      uint32_t v = simplified.indices[3 * f + c];
      if (localIndex[v] == UINT32_MAX) {
        localIndex[v] = uint32_t(members[p].size());
        members[p].push_back(v);
      }
    }
  }
  for (size_t p = 0; p < input.primitives.size(); ++p) {
    const Primitive& source = input.primitives[p];
    Primitive out;
    out.kind = source.kind;
    out.material = source.material;
    out.sourcePrimitive = source.sourcePrimitive;
    if (source.kind != PrimitiveKind::Triangles) {
      output->primitives.push_back(source);
      continue;
    }
    const std::vector<uint32_t>& vertices = members[p];
    for (uint32_t v : vertices)
      out.positions.insert(out.positions.end(), simplified.positions.data() + 3 * size_t(v),
                           simplified.positions.data() + 3 * size_t(v) + 3);
    for (size_t f = 0; f < simplified.faceMaterials.size(); ++f) {
      if (simplified.faceMaterials[f] != p) continue;
      for (int c = 0; c < 3; ++c) out.indices.push_back(localIndex[simplified.indices[3 * f + c]]);
    }
    out.targets.resize(source.targets.size());
    for (size_t g = 0; g < layout.groups.size(); ++g) {
      const LayoutGroup& group = layout.groups[g];
      uint32_t offset = layout.schema.offsetOf(g);
      bool skinned =
          startsWith(group.semantic, "WEIGHTS_") && findJoints(source, "JOINTS_" + group.semantic.substr(8));
      if (group.joints || skinned) continue;  // copied from the source below
      const VertexStream* original = group.target >= 0 ? findDelta(source, group.target, group.semantic)
                                                       : source.findStream(group.semantic);
      if (!original) continue;
      VertexStream stream{original->semantic, original->width, {}};
      stream.values.reserve(vertices.size() * stream.width);
      for (uint32_t v : vertices) {
        const float* values = &simplified.attributes[size_t(v) * width + offset];
        for (uint32_t k = 0; k < stream.width; ++k) stream.values.push_back(values[k]);
        if (group.semantic == "TANGENT" && group.target < 0) {
          float& w = stream.values.back();
          w = w < 0.0f ? -1.0f : 1.0f;
        }
      }
      if (group.target >= 0)
        out.targets[size_t(group.target)].deltas.push_back(std::move(stream));
      else
        out.streams.push_back(std::move(stream));
    }
    // Skin data from the source vertex (see lodkit/pipeline.h): valid joints with weights summing to 1.
    for (const JointStream& joints : source.joints) {
      std::string weightsName = "WEIGHTS_" + joints.semantic.substr(7);
      const VertexStream* ownWeights = source.findStream(weightsName);
      size_t jointGroup = 0, weightGroup = 0;
      for (size_t g = 0; g < layout.groups.size(); ++g) {
        if (layout.groups[g].joints && layout.groups[g].semantic == joints.semantic) jointGroup = g;
        if (!layout.groups[g].joints && layout.groups[g].target < 0 &&
            layout.groups[g].semantic == weightsName)
          weightGroup = g;
      }
      JointStream jointStream{joints.semantic, {}};
      VertexStream weightStream{weightsName, 4, {}};
      for (uint32_t v : vertices) {
        const VertexOrigin& origin = origins[simplified.sourceVertex[v]];
        const Primitive& lender = input.primitives[origin.primitive];
        const JointStream* fromJoints = findJoints(lender, joints.semantic);
        const VertexStream* fromWeights = lender.findStream(weightsName);
        if (origin.primitive == p && fromJoints && (fromWeights || !ownWeights)) {
          jointStream.values.insert(jointStream.values.end(), fromJoints->values.data() + 4 * origin.vertex,
                                    fromJoints->values.data() + 4 * origin.vertex + 4);
          if (ownWeights)
            weightStream.values.insert(weightStream.values.end(), fromWeights->values.data() + 4 * origin.vertex,
                                       fromWeights->values.data() + 4 * origin.vertex + 4);
          continue;
        }
        const float* packedJoints =
            &simplified.attributes[size_t(v) * width + layout.schema.offsetOf(jointGroup)];
        const float* packedWeights =
            &simplified.attributes[size_t(v) * width + layout.schema.offsetOf(weightGroup)];
        double sum = 0.0;
        for (int k = 0; k < 4; ++k) {
          jointStream.values.push_back(
              uint16_t(std::min(std::max(std::lround(packedJoints[k]), 0L), 65535L)));
          sum += ownWeights ? std::max(packedWeights[k], 0.0f) : 0.0;
        }
        if (!ownWeights) continue;
        for (int k = 0; k < 4; ++k) {
          weightStream.values.push_back(sum > 0.0 ? float(std::max(packedWeights[k], 0.0f) / sum)
                                                  : (k == 0 ? 1.0f : 0.0f));
        }
      }
      out.joints.push_back(std::move(jointStream));
      if (ownWeights) out.streams.push_back(std::move(weightStream));
    }
    output->primitives.push_back(std::move(out));
  }
}

}  // namespace lodkit

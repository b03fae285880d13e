// Flattening an asset's scene into one world-space mesh, and measuring two assets against each other.
#include <array>
#include <cmath>

#include "core_convert.h"
#include "gltf_source.h"
#include "lodkit/pipeline.h"

namespace lodkit {
namespace {

using Matrix = std::array<double, 16>;  // column-major, as glTF stores it

Matrix identity() {
  return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
}

Matrix multiply(const Matrix& a, const Matrix& b) {
  Matrix c{};
  for (int col = 0; col < 4; ++col) {
    for (int row = 0; row < 4; ++row) {
      double sum = 0.0;
      for (int k = 0; k < 4; ++k) sum += a[k * 4 + row] * b[col * 4 + k];
      c[col * 4 + row] = sum;
    }
  }
  return c;
}

double numberAt(const Json& array, size_t i, double fallback) {
  return array.is_array() && i < array.size() && array[i].is_number() ? array[i].get<double>() : fallback;
}

// A node's local matrix: "matrix", or T · R · S (glTF 2.0, section 3.5.3).
Matrix localMatrix(const Json& node) {
  if (node.contains("matrix")) {
    Matrix m = identity();
    for (size_t i = 0; i < 16; ++i) m[i] = numberAt(node["matrix"], i, m[i]);
    return m;
  }
  const Json empty;
  const Json& t = node.contains("translation") ? node["translation"] : empty;
  const Json& r = node.contains("rotation") ? node["rotation"] : empty;
  const Json& s = node.contains("scale") ? node["scale"] : empty;
  double x = numberAt(r, 0, 0), y = numberAt(r, 1, 0), z = numberAt(r, 2, 0), w = numberAt(r, 3, 1);
  double sx = numberAt(s, 0, 1), sy = numberAt(s, 1, 1), sz = numberAt(s, 2, 1);
  Matrix m = {(1 - 2 * (y * y + z * z)) * sx,
              (2 * (x * y + z * w)) * sx,
              (2 * (x * z - y * w)) * sx,
              0,
              (2 * (x * y - z * w)) * sy,
              (1 - 2 * (x * x + z * z)) * sy,
              (2 * (y * z + x * w)) * sy,
              0,
              (2 * (x * z + y * w)) * sz,
              (2 * (y * z - x * w)) * sz,
              (1 - 2 * (x * x + y * y)) * sz,
              0,
              numberAt(t, 0, 0),
              numberAt(t, 1, 0),
              numberAt(t, 2, 0),
              1};
  return m;
}

void appendInstance(const Mesh& mesh, const Matrix& m, Mesh* out) {
  // Normals transform by the inverse transpose of the upper 3×3 (its cofactor matrix, up to scale).
  double a[9] = {m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]};  // columns
  double cof[9] = {a[4] * a[8] - a[5] * a[7], a[5] * a[6] - a[3] * a[8], a[3] * a[7] - a[4] * a[6],
                   a[2] * a[7] - a[1] * a[8], a[0] * a[8] - a[2] * a[6], a[1] * a[6] - a[0] * a[7],
                   a[1] * a[5] - a[2] * a[4], a[2] * a[3] - a[0] * a[5], a[0] * a[4] - a[1] * a[3]};
  for (const Primitive& source : mesh.primitives) {
    if (source.kind != PrimitiveKind::Triangles || source.indices.empty()) continue;
    Primitive primitive = source;
    primitive.targets.clear();
    for (size_t v = 0; v < primitive.vertexCount(); ++v) {
      const float* p = &source.positions[3 * v];
      for (int k = 0; k < 3; ++k)
        primitive.positions[3 * v + k] = float(m[k] * p[0] + m[4 + k] * p[1] + m[8 + k] * p[2] + m[12 + k]);
    }
    for (VertexStream& stream : primitive.streams) {
      if (stream.semantic != "NORMAL") continue;
      for (size_t v = 0; v < primitive.vertexCount(); ++v) {
        float* n = &stream.values[3 * v];
        double r[3];
        for (int k = 0; k < 3; ++k) r[k] = cof[k] * n[0] + cof[3 + k] * n[1] + cof[6 + k] * n[2];
        double length = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
        if (length > 0)
          for (int k = 0; k < 3; ++k) n[k] = float(r[k] / length);
      }
    }
    primitive.material = int(out->primitives.size());
    out->primitives.push_back(std::move(primitive));
  }
}

void visit(const Asset& asset, const Json& nodes, int64_t index, const Matrix& parent, int depth, Mesh* out) {
  if (index < 0 || size_t(index) >= nodes.size() || depth > 64 || !nodes[size_t(index)].is_object()) return;
  const Json& node = nodes[size_t(index)];
  Matrix world = multiply(parent, localMatrix(node));
  if (node.contains("mesh") && node["mesh"].is_number_integer()) {
    int64_t mesh = node["mesh"].get<int64_t>();
    if (mesh >= 0 && size_t(mesh) < asset.meshes.size())
      appendInstance(asset.meshes[size_t(mesh)], world, out);
  }
  if (node.contains("children") && node["children"].is_array()) {
    for (const Json& child : node["children"]) {
      if (child.is_number_integer()) visit(asset, nodes, child.get<int64_t>(), world, depth + 1, out);
    }
  }
}

}  // namespace

Mesh flattenScene(const Asset& asset) {
  Mesh out;
  out.name = "scene";
  if (!asset.gltf || !asset.gltf->document.contains("nodes") || !asset.gltf->document["nodes"].is_array()) {
    for (const Mesh& mesh : asset.meshes) appendInstance(mesh, identity(), &out);
    return out;
  }
  const Json& document = asset.gltf->document;
  const Json& nodes = document["nodes"];
  std::vector<int64_t> roots;
  int64_t scene = document.contains("scene") && document["scene"].is_number_integer()
                      ? document["scene"].get<int64_t>()
                      : 0;
  if (document.contains("scenes") && document["scenes"].is_array() && scene >= 0 &&
      size_t(scene) < document["scenes"].size() && document["scenes"][size_t(scene)].contains("nodes")) {
    for (const Json& root : document["scenes"][size_t(scene)]["nodes"])
      if (root.is_number_integer()) roots.push_back(root.get<int64_t>());
  } else {
    std::vector<bool> isChild(nodes.size(), false);
    for (const Json& node : nodes) {
      if (!node.is_object() || !node.contains("children") || !node["children"].is_array()) continue;
      for (const Json& child : node["children"]) {
        if (child.is_number_integer() && child.get<int64_t>() >= 0 &&
            size_t(child.get<int64_t>()) < nodes.size())
          isChild[size_t(child.get<int64_t>())] = true;
      }
    }
    for (size_t n = 0; n < nodes.size(); ++n)
      if (!isChild[n]) roots.push_back(int64_t(n));
  }
  for (int64_t root : roots) visit(asset, nodes, root, identity(), 0, &out);
  return out;
}

Status countWedges(const Mesh& mesh, size_t* vertices, size_t* wedges) {
  CoreLayout layout = makeCoreLayout(mesh, AttributeWeights());
  IndexedMesh packed;
  std::vector<VertexOrigin> origins;
  packMesh(mesh, layout, &packed, &origins);
  *vertices = *wedges = 0;
  if (packed.indices.empty()) return Status::success();
  IndexedMeshView view = viewOf(packed);
  WedgeMesh wedgeMesh;
  BuildReport report;
  Status status = buildWedgeMesh(view, WeldOptions(), &wedgeMesh, &report);
  *vertices = report.vertices;
  *wedges = report.wedges;
  return status;
}

MeasureResult measureAssets(const Asset& original, const Asset& simplified, const MeasureOptions& options,
                            std::vector<std::string>* layoutSemantics) {
  Mesh a = flattenScene(original), b = flattenScene(simplified);
  CoreLayout layout = makeCoreLayout(a, AttributeWeights());
  layoutSemantics->clear();
  for (const LayoutGroup& group : layout.groups) {
    layoutSemantics->push_back(
        group.target >= 0 ? "target" + std::to_string(group.target) + "/" + group.semantic : group.semantic);
  }
  IndexedMesh packedA, packedB;
  std::vector<VertexOrigin> origins;
  packMesh(a, layout, &packedA, &origins);
  packMesh(b, layout, &packedB, &origins);
  MeasureResult result = measureDeviation(packedA, packedB, options);
  if (!result.status.ok()) {
    result.status.message =
        original.sourceName + " vs " + simplified.sourceName + ": " + result.status.message;
  }
  return result;
}

}  // namespace lodkit

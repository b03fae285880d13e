// OBJ output and the writer entry point (lodkit/writers.h).
#include <cstdio>
#include <cstring>

#include "lodkit/writers.h"

namespace lodkit {

// gltf_writer.cpp; `sideFiles` false is the one-file form (lodkit/writers.h).
Status writeGltfAsset(const Asset& asset, const std::vector<MeshLods>& lods, LodLayout layout, bool binary,
                      bool sideFiles, const std::string& outputName, WrittenAsset* written);

namespace {

void append(std::string* text, const char* format, double a, double b, double c) {
  char line[128];
  std::snprintf(line, sizeof(line), format, a, b, c);
  *text += line;
}

// %.9g keeps every float exactly (9 significant digits round-trip an IEEE single).
void writeObjMesh(const Mesh& mesh, const std::string& name, const std::vector<std::string>& materials,
                  size_t* positionBase, size_t* texcoordBase, size_t* normalBase, std::string* text) {
  *text += "o " + name + "\n";
  for (const Primitive& primitive : mesh.primitives) {
    if (primitive.kind != PrimitiveKind::Triangles || primitive.indices.empty()) continue;
    const VertexStream* normal = primitive.findStream("NORMAL");
    const VertexStream* texcoord = primitive.findStream("TEXCOORD_0");
    const VertexStream* color = primitive.findStream("COLOR_0");
    for (size_t v = 0; v < primitive.vertexCount(); ++v) {
      const float* p = &primitive.positions[3 * v];
      append(text, "v %.9g %.9g %.9g", p[0], p[1], p[2]);
      if (color)
        append(text, " %.9g %.9g %.9g", color->values[v * color->width], color->values[v * color->width + 1],
               color->values[v * color->width + 2]);
      *text += "\n";
    }
    if (texcoord) {
      for (size_t v = 0; v < primitive.vertexCount(); ++v) {
        append(text, "vt %.9g %.9g\n", texcoord->values[2 * v], 1.0 - double(texcoord->values[2 * v + 1]),
               0.0);
      }
    }
    if (normal) {
      for (size_t v = 0; v < primitive.vertexCount(); ++v) {
        append(text, "vn %.9g %.9g %.9g\n", normal->values[3 * v], normal->values[3 * v + 1],
               normal->values[3 * v + 2]);
      }
    }
    std::string material = primitive.material >= 0 && size_t(primitive.material) < materials.size()
                               ? materials[size_t(primitive.material)]
                               : "default";
    *text += "usemtl " + material + "\n";
    for (size_t t = 0; t < primitive.triangleCount(); ++t) {
      *text += "f";
      for (int c = 0; c < 3; ++c) {
        size_t index = primitive.indices[3 * t + c];
        std::string corner = std::to_string(*positionBase + index + 1);
        if (texcoord || normal)
          corner += "/" + (texcoord ? std::to_string(*texcoordBase + index + 1) : std::string());
        if (normal) corner += "/" + std::to_string(*normalBase + index + 1);
        *text += " " + corner;
      }
      *text += "\n";
    }
    *positionBase += primitive.vertexCount();
    if (texcoord) *texcoordBase += primitive.vertexCount();
    if (normal) *normalBase += primitive.vertexCount();
  }
}

}  // namespace

bool outputFormatFromPath(const std::string& path, OutputFormat* format) {
  size_t dot = path.rfind('.');
  if (dot == std::string::npos) return false;
  std::string extension = path.substr(dot);
  for (char& c : extension) c = char(std::tolower(uint8_t(c)));
  if (extension == ".gltf")
    *format = OutputFormat::Gltf;
  else if (extension == ".glb")
    *format = OutputFormat::Glb;
  else if (extension == ".obj")
    *format = OutputFormat::Obj;
  else
    return false;
  return true;
}

Status writeAsset(const Asset& asset, const std::vector<MeshLods>& lods, LodLayout layout,
                  OutputFormat format, std::vector<uint8_t>* out) {
  if (format != OutputFormat::Obj) {
    WrittenAsset written;
    Status status = writeGltfAsset(asset, lods, layout, format == OutputFormat::Glb, false, "", &written);
    *out = std::move(written.bytes);
    return status;
  }
  std::string text = "# written by lodkit\n";
  size_t positionBase = 0, texcoordBase = 0, normalBase = 0;
  for (size_t m = 0; m < asset.meshes.size(); ++m) {
    const MeshLods* chain = nullptr;
    for (const MeshLods& candidate : lods)
      if (candidate.mesh == int(m)) chain = &candidate;
    std::string name = asset.meshes[m].name.empty() ? "mesh" + std::to_string(m) : asset.meshes[m].name;
    if (!chain) {
      writeObjMesh(asset.meshes[m], name, asset.materialNames, &positionBase, &texcoordBase, &normalBase,
                   &text);
      continue;
    }
    for (size_t level = 0; level < chain->levels.size(); ++level) {
      writeObjMesh(chain->levels[level], level == 0 ? name : name + "_LOD" + std::to_string(level),
                   asset.materialNames, &positionBase, &texcoordBase, &normalBase, &text);
    }
  }
  out->assign(text.begin(), text.end());
  return Status::success();
}

Status writeAssetFiles(const Asset& asset, const std::vector<MeshLods>& lods, LodLayout layout,
                       OutputFormat format, const std::string& outputName, WrittenAsset* out) {
  if (format != OutputFormat::Obj)
    return writeGltfAsset(asset, lods, layout, format == OutputFormat::Glb, true, outputName, out);
  *out = WrittenAsset();
  return writeAsset(asset, lods, layout, format, &out->bytes);
}

}  // namespace lodkit

// lodkit/asset.h — the neutral asset model every reader fills and every writer reads.
//
// An Asset is a list of meshes; a mesh is a list of primitives (one material each) whose vertex data is
// decoded to plain floats: dequantized (KHR_mesh_quantization), decompressed (EXT_meshopt_compression),
// with sparse accessors applied and strips/fans turned into triangle lists. Whatever the model does not
// describe (materials, textures, nodes, animations, skins, extras of a glTF) stays in the source document
// the asset keeps, and the glTF writer carries it over unchanged.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lodkit/resources.h"
#include "lodkit/status.h"

namespace lodkit {

// One per-vertex float stream, named by its glTF semantic: "NORMAL" (width 3), "TANGENT" (4),
// "TEXCOORD_n" (2), "COLOR_n" (3 or 4), "WEIGHTS_n" (4), or an application-specific "_NAME" (1..4).
struct VertexStream {
  std::string semantic;
  uint32_t width = 0;
  std::vector<float> values;  // vertexCount × width
};

// JOINTS_n: the four joint indices (into the node's skin) that WEIGHTS_n weighs.
struct JointStream {
  std::string semantic;          // "JOINTS_n"
  std::vector<uint16_t> values;  // vertexCount × 4
};

// A morph target: per-vertex deltas named "POSITION", "NORMAL", "TANGENT" (each width 3).
struct MorphTarget {
  std::vector<VertexStream> deltas;
};

enum class PrimitiveKind : uint8_t {
  Triangles,    // simplified; strips and fans are converted to lists on import
  PassThrough,  // points and lines: copied to the output untouched
};

struct Primitive {
  PrimitiveKind kind = PrimitiveKind::Triangles;
  int material = -1;             // index into Asset::materialNames (and the glTF's materials), -1 = none
  int sourcePrimitive = -1;      // index among the source glTF mesh's primitives (-1 for OBJ/OFF)
  std::vector<float> positions;  // vertexCount × 3
  std::vector<VertexStream> streams;
  std::vector<JointStream> joints;
  std::vector<MorphTarget> targets;
  std::vector<uint32_t> indices;  // 3 per triangle (Triangles only)

  size_t vertexCount() const { return positions.size() / 3; }
  size_t triangleCount() const { return indices.size() / 3; }
  const VertexStream* findStream(const std::string& semantic) const;
};

struct Mesh {
  std::string name;
  int sourceMesh = -1;  // index among the source glTF's meshes (-1 for OBJ/OFF)
  std::vector<Primitive> primitives;
  size_t triangleCount() const;
};

enum class AssetFormat : uint8_t { Gltf, Glb, Obj, Off };

struct GltfSource;  // the parsed glTF document and its decoded buffers (pipeline/src/gltf_source.h)

struct Asset {
  AssetFormat format = AssetFormat::Obj;
  std::string sourceName;  // file name for messages
  std::vector<Mesh> meshes;
  std::vector<std::string> materialNames;  // one per material id
  std::vector<std::string> warnings;       // what a recoverable load dropped or repaired, one line each
  std::shared_ptr<const GltfSource> gltf;  // set for glTF input; the writer keeps everything else from it
};

// Bounds on what reading may cost, so a small crafted file cannot make the reader decode gigabytes
// (an accessor of 89 M elements needs no bufferView; one primitive can be referenced 300 times).
struct ReadLimits {
  // Bytes all accessors and compressed views of a glTF may decode to, each decoding counted (a shared
  // accessor as often as it is read). 0 = the default: 64 × the file's bytes (with its buffers), at least
  // 64 MiB and at most kMaxDecodedBytes.
  uint64_t maxDecodedBytes = 0;
};
constexpr uint64_t kMaxDecodedBytes = uint64_t(4) << 30;

// Reads an asset from bytes. `name` is used for messages and to pick the format by extension
// (.gltf, .glb, .obj, .off; a .gltf or .glb is also recognised by content). Side files come from
// `resources` (may be null: then any external URI is an error). On failure *asset is left empty and the
// status message reads "<name>: <JSON pointer or line>: <what>".
Status readAsset(const std::string& name, const std::vector<uint8_t>& bytes,
                 const ResourceProvider* resources, Asset* asset, const ReadLimits& limits = {});

// Reads an asset from a file; side files come from the file's own folder only.
Status readAssetFile(const std::string& path, Asset* asset, const ReadLimits& limits = {});

}  // namespace lodkit

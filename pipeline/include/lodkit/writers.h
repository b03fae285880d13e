// lodkit/writers.h — writing simplified meshes and LOD chains as glTF/GLB or OBJ.
//
// glTF output starts from the input document and keeps everything the pipeline did not change
// (materials, textures, images, samplers, nodes, animations, skins, cameras, extras, unknown
// extensions). All binary data is repacked into one buffer (the GLB's BIN chunk, or a data: URI in a
// .gltf): images are embedded or become side files as pipeline/README.md ("Images") says, accessors
// that meshes do not own (animation, skin, points and lines) are copied densely (sparse substitution applied,
// EXT_meshopt_compression decoded), mesh data is written as floats (positions, normals, tangents, texcoords,
// colours, weights, morph deltas), 16-bit joints and 16/32-bit indices. EXT_meshopt_compression and
// KHR_draco_mesh_compression are removed from the extension lists, KHR_mesh_quantization is kept only when
// copied accessors still need it. Accessors referenced only from unknown extensions are not preserved. A
// morph-weight animation channel on a host node is repeated onto each of its LOD nodes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lodkit/asset.h"
#include "lodkit/pipeline.h"
#include "lodkit/status.h"

namespace lodkit {

enum class OutputFormat : uint8_t { Gltf, Glb, Obj };

// The format an output path's extension asks for; false when it is none of .gltf, .glb, .obj.
bool outputFormatFromPath(const std::string& path, OutputFormat* format);

// A file an output names by a relative URI: an image copied or converted beside a .gltf or .glb.
struct SideFileOutput {
  std::string uri;   // as written in the document: '/' separators, percent-encoded, never ".." or absolute
  std::string path;  // the same, decoded: where to write it, relative to the output's folder
  std::vector<uint8_t> bytes;
};

// Everything one output consists of.
struct WrittenAsset {
  std::vector<uint8_t> bytes;             // the .gltf, .glb or .obj
  std::vector<SideFileOutput> sideFiles;  // to be written beside it (glTF output only)
  std::vector<std::string> warnings;      // images converted, kept as side files or left out; one line each
};

// Writes the asset as writeAsset below does, with the images of a glTF input placed so the output is
// self-contained wherever its folder is copied (the rules: pipeline/README.md, "Images"): a .glb embeds
// every PNG/JPEG/WebP/KTX2 image, a .gltf keeps external images external and lists them as side files;
// a TGA, BMP, GIF or PSD is converted to PNG; an image that can be neither embedded nor converted
// becomes a side file; a missing image is left out with the textures that use it. `outputName` is the
// output's file name (without folder), which names side files of images the input embedded.
// The caller writes out->sideFiles (each at <output folder>/<path>) and out->bytes; nothing touches
// the disk here.
Status writeAssetFiles(const Asset& asset, const std::vector<MeshLods>& lods, LodLayout layout,
                       OutputFormat format, const std::string& outputName, WrittenAsset* out);

// Writes the asset with each chained mesh replaced by its levels. One level per chain: the mesh is
// simply replaced. Several: level 0 replaces the mesh and the others are linked per `layout`
// (lodkit/pipeline.h); a level with as many triangles as the level before it (nothing removed) or with
// none left is not written. OBJ output writes every level of every mesh as its own object "<mesh>_LOD<i>"
// (level 0 keeps the mesh's name) with usemtl per primitive; texture coordinates are flipped back to
// OBJ's convention. Output bytes go to *out; nothing is written to disk here. This is the one-file form:
// every image glTF allows (or stb converts to PNG) is embedded, an image that can only be a side file
// is left out with the textures that use it.
Status writeAsset(const Asset& asset, const std::vector<MeshLods>& lods, LodLayout layout,
                  OutputFormat format, std::vector<uint8_t>* out);

}  // namespace lodkit

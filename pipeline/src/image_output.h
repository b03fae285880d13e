// image_output.h — where each image of a glTF goes in an output, and the document edits that follow
// (internal to lodkit_pipeline; the glTF writer uses it).
//
// The rules (pipeline/README.md, "Images"), per image with bytes:
//   PNG, JPEG, WebP, KTX2 (by magic bytes; WebP and KTX2 stay as their extensions use them):
//     .glb, or a one-file .gltf  → embedded as a bufferView with its mimeType;
//     .gltf with side files      → a side file at the input's relative path when the input had one,
//                                  embedded when the input embedded it.
//   another format stb decodes (TGA, BMP, GIF, PSD, HDR, PIC, PNM) → converted to PNG, then as above
//     (a side file's name gets the extension .png);
//   a format nothing here decodes (DDS, ...) → a side file with its bytes, never embedded (a warning);
//     in one-file output, where no side file can go, it is left out.
// An image without bytes (its file missing or refused, the reader warned) is left out: the textures
// naming it and the material slots naming those textures are removed, the rest renumbered.
#pragma once

#include <string>
#include <vector>

#include "gltf_source.h"
#include "lodkit/writers.h"

namespace lodkit {

enum class ImageDestination : uint8_t { Embedded, SideFile, Dropped };

struct ImageOutput {
  ImageDestination destination = ImageDestination::Dropped;
  std::vector<uint8_t> bytes;  // what is embedded or written (the PNG after a conversion)
  std::string mimeType;        // set when embedded; for a side file only when glTF allows its format
  std::string uri;             // a side file's URI ('/' separators, percent-encoded), relative to the output
};

// Where the output can put images.
enum class ImageContainer : uint8_t {
  Glb,                // one .glb, side files beside it allowed
  GltfWithSideFiles,  // a .gltf whose external images are copied beside it
  OneFile,            // a .gltf or .glb that must stand alone (writeAsset's one-file form)
};

struct ImageOutputPlan {
  std::vector<ImageOutput> images;        // one per source image
  std::vector<SideFileOutput> sideFiles;  // one per distinct URI, in image order
  std::vector<std::string> warnings;      // "<file>: /images/<i>: <what happened>"
};

// Plans every image of `source`. `outputName` (the output's file name, without folder) names the side
// file of an embedded image that cannot be embedded again: "<stem>_image<i>.<ext>".
ImageOutputPlan planImageOutputs(const GltfSource& source, ImageContainer container,
                                 const std::string& outputName);

// Applies the plan's Dropped entries to `document`: removes those images, the textures naming one (as
// `source` or in an extension's `source`) and every texture reference (an object with an "index" under
// a key ending in "Texture", in materials and their extensions) naming a removed texture; renumbers the
// images and textures that remain.
void removeDroppedImages(const std::vector<ImageOutput>& images, Json* document);

}  // namespace lodkit

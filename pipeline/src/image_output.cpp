// Where each image of a glTF goes in an output (rules in image_output.h), and removing the images that
// cannot go anywhere.
#include "image_output.h"

#include <map>

#include "image_convert.h"

namespace lodkit {
namespace {

// RFC 3986: a path keeps unreserved characters and '/'; everything else (space, '%', '#', '?', UTF-8
// bytes) is percent-encoded, so the validator and every loader read the URI as the file's name.
std::string encodeUriPath(const std::string& path) {
  static const char kHex[] = "0123456789ABCDEF";
  std::string uri;
  for (unsigned char c : path) {
    const bool unreserved = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                            c == '-' || c == '.' || c == '_' || c == '~' || c == '/';
    if (unreserved) {
      uri.push_back(char(c));
    } else {
      uri.push_back('%');
      uri.push_back(kHex[c >> 4]);
      uri.push_back(kHex[c & 15]);
    }
  }
  return uri;
}

// Where the file name's extension starts (its '.'), or the path's end when it has none.
size_t extensionStart(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  const bool hasExtension = dot != std::string::npos && (slash == std::string::npos || dot > slash + 1);
  return hasExtension ? dot : path.size();
}

std::string stemOf(const std::string& fileName) {
  const size_t dot = fileName.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? fileName : fileName.substr(0, dot);
}

// What one image's bytes become: the bytes to place, their glTF mimeType ("" when glTF cannot embed
// them), and for the warning what was done.
struct PreparedImage {
  std::vector<uint8_t> bytes;
  std::string mimeType;
  std::string extension;   // of a side file holding these bytes
  std::string conversion;  // "" when the bytes are the input's; else the warning's text
};

PreparedImage prepareImage(const std::vector<uint8_t>& input) {
  const ImageFormat format = imageFormatOf(input);
  PreparedImage prepared{input, embeddableMimeType(format), imageFileExtension(format, false), ""};
  if (!prepared.mimeType.empty()) return prepared;
  std::vector<uint8_t> png;
  std::string problem;
  if (convertImageToPng(input, &png, &problem)) {
    prepared.conversion =
        imageFormatName(format, true) + " image converted to PNG (glTF allows PNG and JPEG)";
    prepared.bytes = std::move(png);
    prepared.mimeType = "image/png";
    prepared.extension = "png";
    return prepared;
  }
  prepared.conversion = imageFormatName(format, false) + " image, which glTF does not allow and " + problem;
  return prepared;
}

// Side files by path: a second image at a taken path with other bytes gets "_<image index>" added
// (and "-<n>" after that, should that be taken too), so no URI ever names another image's bytes.
class SideFileNames {
 public:
  explicit SideFileNames(std::vector<SideFileOutput>* files) : files_(files) {}
  std::string claim(const std::string& path, size_t image, const std::vector<uint8_t>& bytes) {
    const size_t dot = extensionStart(path);
    std::string chosen = path;
    for (int attempt = 0;; ++attempt) {
      auto taken = byPath_.find(chosen);
      if (taken == byPath_.end()) break;
      if ((*files_)[taken->second].bytes == bytes) return (*files_)[taken->second].uri;
      chosen = path.substr(0, dot) + "_" + std::to_string(image) +
               (attempt == 0 ? "" : "-" + std::to_string(attempt)) + path.substr(dot);
    }
    byPath_[chosen] = files_->size();
    files_->push_back({encodeUriPath(chosen), chosen, bytes});
    return files_->back().uri;
  }

 private:
  std::vector<SideFileOutput>* files_;
  std::map<std::string, size_t> byPath_;
};

// One image with bytes: where it goes (the rules in image_output.h), and a warning line when it was
// converted or cannot be embedded.
ImageOutput placeImage(const GltfSource& source, size_t i, ImageContainer container,
                       const std::string& outputName, SideFileNames* names,
                       std::vector<std::string>* warnings) {
  PreparedImage prepared = prepareImage(source.imageBytes[i]);
  const std::string& inputFile = source.imageFiles[i];
  const bool embeddable = !prepared.mimeType.empty();
  const bool sideFileWanted = container == ImageContainer::GltfWithSideFiles && !inputFile.empty();
  ImageOutput image;
  std::string outcome;
  if (embeddable && !sideFileWanted) {
    image.destination = ImageDestination::Embedded;
    outcome = "embedded";
  } else if (container == ImageContainer::OneFile) {
    image.destination = ImageDestination::Dropped;
    outcome = "left out, with the textures that use it (this output cannot have side files)";
  } else {
    const bool converted = embeddable && !prepared.conversion.empty();
    const std::string path =
        inputFile.empty() ? stemOf(outputName) + "_image" + std::to_string(i) + "." + prepared.extension
        : converted       ? inputFile.substr(0, extensionStart(inputFile)) + "." + prepared.extension
                          : inputFile;
    image.destination = ImageDestination::SideFile;
    image.uri = names->claim(path, i, prepared.bytes);
    outcome = "written as the side file '" + image.uri + "'";
  }
  if (!prepared.conversion.empty()) {
    const std::string origin = inputFile.empty() ? "" : " ('" + inputFile + "')";
    warnings->push_back(source.name + ": /images/" + std::to_string(i) + origin + ": " + prepared.conversion +
                        (embeddable ? "; " : ": not embedded; ") + outcome);
  }
  image.bytes = std::move(prepared.bytes);
  image.mimeType = std::move(prepared.mimeType);
  return image;
}

}  // namespace

ImageOutputPlan planImageOutputs(const GltfSource& source, ImageContainer container,
                                 const std::string& outputName) {
  ImageOutputPlan plan;
  SideFileNames names(&plan.sideFiles);
  for (size_t i = 0; i < source.imageBytes.size(); ++i) {
    // An image without bytes (the reader warned) stays Dropped.
    plan.images.push_back(source.imageBytes[i].empty()
                              ? ImageOutput()
                              : placeImage(source, i, container, outputName, &names, &plan.warnings));
  }
  return plan;
}

namespace {

// Renumbers `object[key]` through `remap` (old index → new, -1 = removed); false when it was removed.
bool renumber(Json* object, const char* key, const std::vector<int64_t>& remap) {
  if (!object->is_object() || !object->contains(key) || !(*object)[key].is_number_integer()) return true;
  const int64_t old = (*object)[key].get<int64_t>();
  if (old < 0 || size_t(old) >= remap.size() || remap[size_t(old)] < 0) return false;
  (*object)[key] = remap[size_t(old)];
  return true;
}

// The texture references in a material (textureInfo objects: baseColorTexture, normalTexture, any
// extension's ...Texture), renumbered; those naming a removed texture are erased.
void renumberTextureReferences(Json* value, const std::vector<int64_t>& textureRemap) {
  if (value->is_array()) {
    for (Json& element : *value) renumberTextureReferences(&element, textureRemap);
    return;
  }
  if (!value->is_object()) return;
  std::vector<std::string> removed;
  for (auto it = value->begin(); it != value->end(); ++it) {
    const std::string& key = it.key();
    const bool textureInfo = key.size() >= 7 && key.compare(key.size() - 7, 7, "Texture") == 0 &&
                             it.value().is_object() && it.value().contains("index");
    if (textureInfo) {
      if (!renumber(&it.value(), "index", textureRemap)) removed.push_back(key);
    } else {
      renumberTextureReferences(&it.value(), textureRemap);
    }
  }
  for (const std::string& key : removed) value->erase(key);
}

// Old → new indices after removing the marked entries.
std::vector<int64_t> compaction(const std::vector<bool>& removed) {
  std::vector<int64_t> remap(removed.size(), -1);
  int64_t next = 0;
  for (size_t i = 0; i < removed.size(); ++i)
    if (!removed[i]) remap[i] = next++;
  return remap;
}

void eraseMarked(Json* array, const std::vector<bool>& removed) {
  Json kept = Json::array();
  for (size_t i = 0; i < array->size(); ++i)
    if (i >= removed.size() || !removed[i]) kept.push_back((*array)[i]);
  *array = std::move(kept);
}

}  // namespace

void removeDroppedImages(const std::vector<ImageOutput>& images, Json* document) {
  std::vector<bool> imageRemoved(images.size());
  bool any = false;
  for (size_t i = 0; i < images.size(); ++i)
    any |= imageRemoved[i] = images[i].destination == ImageDestination::Dropped;
  if (!any || !document->contains("images")) return;
  const std::vector<int64_t> imageRemap = compaction(imageRemoved);
  Json& textures = (*document)["textures"];
  std::vector<bool> textureRemoved(textures.is_array() ? textures.size() : 0);
  for (size_t t = 0; t < textureRemoved.size(); ++t) {
    Json& texture = textures[t];
    bool kept = renumber(&texture, "source", imageRemap);
    if (texture.is_object() && texture.contains("extensions") && texture["extensions"].is_object()) {
      for (auto it = texture["extensions"].begin(); it != texture["extensions"].end(); ++it)
        kept = renumber(&it.value(), "source", imageRemap) && kept;
    }
    textureRemoved[t] = !kept;
  }
  eraseMarked(&(*document)["images"], imageRemoved);
  if ((*document)["images"].empty()) document->erase("images");
  if (textureRemoved.empty()) {
    if (textures.is_null()) document->erase("textures");
    return;
  }
  const std::vector<int64_t> textureRemap = compaction(textureRemoved);
  eraseMarked(&textures, textureRemoved);
  if (textures.empty()) document->erase("textures");
  if (document->contains("materials")) renumberTextureReferences(&(*document)["materials"], textureRemap);
}

}  // namespace lodkit

// Image formats by magic number, and conversion to PNG through Debian's stb (header-only; its
// implementation is compiled here with static linkage, so no other copy of stb in a program clashes).
#include "image_convert.h"

#include <cstdlib>
#include <initializer_list>

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_NO_STDIO
#define STBI_NO_LINEAR
#define STBI_MAX_DIMENSIONS lodkit::kMaxConvertedImageSide
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

namespace lodkit {

ImageFormat imageFormatOf(const std::vector<uint8_t>& bytes) {
  auto startsWith = [&](std::initializer_list<uint8_t> magic, size_t at = 0) {
    if (bytes.size() < at + magic.size()) return false;
    size_t k = at;
    for (uint8_t byte : magic)
      if (bytes[k++] != byte) return false;
    return true;
  };
  if (startsWith({0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A})) return ImageFormat::Png;
  if (startsWith({0xFF, 0xD8, 0xFF})) return ImageFormat::Jpeg;
  if (startsWith({'R', 'I', 'F', 'F'}) && startsWith({'W', 'E', 'B', 'P'}, 8)) return ImageFormat::Webp;
  if (startsWith({0xAB, 'K', 'T', 'X', ' ', '2', '0', 0xBB, 0x0D, 0x0A, 0x1A, 0x0A}))
    return ImageFormat::Ktx2;
  if (startsWith({'B', 'M'})) return ImageFormat::Bmp;
  if (startsWith({'G', 'I', 'F', '8'})) return ImageFormat::Gif;
  if (startsWith({'8', 'B', 'P', 'S'})) return ImageFormat::Psd;
  if (startsWith({'#', '?', 'R', 'A', 'D', 'I', 'A', 'N', 'C', 'E'}) ||
      startsWith({'#', '?', 'R', 'G', 'B', 'E'}))
    return ImageFormat::Hdr;
  if (startsWith({0x53, 0x80, 0xF6, 0x34})) return ImageFormat::Pic;
  if (startsWith({'P', '5'}) || startsWith({'P', '6'})) return ImageFormat::Pnm;
  if (startsWith({'D', 'D', 'S', ' '})) return ImageFormat::Dds;
  return ImageFormat::Unknown;
}

std::string embeddableMimeType(ImageFormat format) {
  switch (format) {
    case ImageFormat::Png:
      return "image/png";
    case ImageFormat::Jpeg:
      return "image/jpeg";
    case ImageFormat::Webp:
      return "image/webp";
    case ImageFormat::Ktx2:
      return "image/ktx2";
    default:
      return "";
  }
}

namespace {

struct FormatNames {
  const char* name;
  const char* extension;
};

FormatNames namesOf(ImageFormat format, bool decodable) {
  switch (format) {
    case ImageFormat::Png:
      return {"PNG", "png"};
    case ImageFormat::Jpeg:
      return {"JPEG", "jpg"};
    case ImageFormat::Webp:
      return {"WebP", "webp"};
    case ImageFormat::Ktx2:
      return {"KTX2", "ktx2"};
    case ImageFormat::Bmp:
      return {"BMP", "bmp"};
    case ImageFormat::Gif:
      return {"GIF", "gif"};
    case ImageFormat::Psd:
      return {"PSD", "psd"};
    case ImageFormat::Hdr:
      return {"HDR", "hdr"};
    case ImageFormat::Pic:
      return {"PIC", "pic"};
    case ImageFormat::Pnm:
      return {"PNM", "pnm"};
    case ImageFormat::Dds:
      return {"DDS", "dds"};
    case ImageFormat::Unknown:
      break;
  }
  return decodable ? FormatNames{"TGA", "tga"} : FormatNames{"unrecognised", "bin"};
}

void appendBytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<uint8_t>*>(context);
  const auto* bytes = static_cast<const uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

std::string imageFormatName(ImageFormat format, bool decodable) {
  return namesOf(format, decodable).name;
}

std::string imageFileExtension(ImageFormat format, bool decodable) {
  return namesOf(format, decodable).extension;
}

bool convertImageToPng(const std::vector<uint8_t>& bytes, std::vector<uint8_t>* png, std::string* problem) {
  png->clear();
  if (bytes.empty() || bytes.size() > size_t(INT32_MAX)) {
    *problem = "no bytes stb can read";
    return false;
  }
  const int size = int(bytes.size());
  int width = 0, height = 0, channels = 0;
  if (!stbi_info_from_memory(bytes.data(), size, &width, &height, &channels)) {
    *problem = std::string("stb cannot read it (") + stbi_failure_reason() + ")";
    return false;
  }
  if (width > kMaxConvertedImageSide || height > kMaxConvertedImageSide) {
    *problem = std::to_string(width) + "x" + std::to_string(height) + " pixels, more than " +
               std::to_string(kMaxConvertedImageSide) + " on a side";
    return false;
  }
  stbi_uc* pixels = stbi_load_from_memory(bytes.data(), size, &width, &height, &channels, 0);
  if (!pixels) {
    *problem = std::string("stb cannot decode it (") + stbi_failure_reason() + ")";
    return false;
  }
  // stb's compression level (8) and filter choice (per row, by heuristic) are its defaults and never
  // changed here (they are globals, and writers run in parallel): the same pixels give the same PNG.
  const int written =
      stbi_write_png_to_func(appendBytes, png, width, height, channels, pixels, width * channels);
  stbi_image_free(pixels);
  if (!written) {
    png->clear();
    *problem = "stb could not encode it as PNG";
    return false;
  }
  return true;
}

}  // namespace lodkit

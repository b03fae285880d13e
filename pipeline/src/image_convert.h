// image_convert.h — what an encoded image is, by its bytes, and turning images glTF does not allow into
// PNG (internal to lodkit_pipeline; the glTF reader names formats, the glTF writer converts).
//
// glTF 2.0 (section 3.8.3) allows PNG and JPEG; EXT_texture_webp and KHR_texture_basisu add WebP and
// KTX2, which are kept as they are. Anything else Debian's stb_image decodes (TGA, BMP, GIF, PSD, HDR,
// PIC, PNM) is re-encoded as PNG by stb_image_write; formats stb cannot read (DDS, EXR, ...) are not.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace lodkit {

enum class ImageFormat : uint8_t { Png, Jpeg, Webp, Ktx2, Bmp, Gif, Psd, Hdr, Pic, Pnm, Dds, Unknown };

// The format the first bytes name (magic numbers; TGA has none, so it is Unknown here).
ImageFormat imageFormatOf(const std::vector<uint8_t>& bytes);

// "image/png", "image/jpeg", "image/webp", "image/ktx2" for the formats a glTF may embed, else "".
std::string embeddableMimeType(ImageFormat format);

// A short name for messages and side-file extensions: "PNG", "TGA", "DDS", ...; `decodable` says
// whether stb read an Unknown image (then it is a TGA, the one stb format without a magic number).
std::string imageFormatName(ImageFormat format, bool decodable);
std::string imageFileExtension(ImageFormat format, bool decodable);  // "png", "tga", ..., "bin"

// Images larger than this on a side are refused before decoding (a 16384² RGBA image is 1 GiB).
constexpr int kMaxConvertedImageSide = 16384;

// Decodes an image stb reads and re-encodes it as PNG with the same channels (grey, grey + alpha, RGB,
// RGBA; 8 bits each, HDR tone-mapped by stb), deterministically. Returns false, with *problem naming
// why, when stb cannot read the bytes or the image exceeds kMaxConvertedImageSide.
bool convertImageToPng(const std::vector<uint8_t>& bytes, std::vector<uint8_t>* png, std::string* problem);

}  // namespace lodkit

// Build records: the content hash (XXH64's published values), a record's round trip, and records that
// are damaged or not records at all being refused without a crash.
#include "build_record.h"

#include <doctest/doctest.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

using lodkit_cli::BuildRecord;
using lodkit_cli::contentHash;

namespace {

uint64_t hashOf(const char* text) {
  return contentHash(reinterpret_cast<const uint8_t*>(text), std::strlen(text));
}

std::string temporaryPath(const char* name) {
  return (std::filesystem::temp_directory_path() / (std::string(name) + "-" + std::to_string(::getpid())))
      .string();
}

}  // namespace

TEST_CASE("contentHash is XXH64: its published values, and every length's tail changes it") {
  CHECK(hashOf("") == 0xEF46DB3751D8E999ull);
  CHECK(hashOf("a") == 0xD24EC4F1A98C6E5Bull);
  CHECK(hashOf("abc") == 0x44BC2CF5AD770999ull);
  // Lengths 0..99 cover the 32-byte lanes, the 8-, 4- and 1-byte tails: flipping any one bit changes the
  // hash.
  std::vector<uint8_t> bytes(100);
  for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = uint8_t(i * 37 + 11);
  for (size_t size = 1; size < bytes.size(); ++size) {
    const uint64_t hash = contentHash(bytes.data(), size);
    for (size_t at = 0; at < size; ++at) {
      bytes[at] ^= 1;
      CHECK_MESSAGE(contentHash(bytes.data(), size) != hash, "size ", size, " byte ", at);
      bytes[at] ^= 1;
    }
  }
  CHECK(lodkit_cli::hashText(0xEF46DB3751D8E999ull) == "ef46db3751d8e999");
}

TEST_CASE("a record reads back as written") {
  const std::string path = temporaryPath("lodkit-record");
  BuildRecord record{"tool",
                     {{"command", "lods"}, {"--levels", "1,0.5"}},
                     "input",
                     {{"a.bin", "h1"}, {"t.png", "h2"}},
                     "output"};
  REQUIRE(lodkit_cli::writeRecord(path, record).ok());
  BuildRecord read;
  REQUIRE(lodkit_cli::readRecord(path, &read));
  CHECK(read.tool == "tool");
  CHECK(read.options == record.options);
  CHECK(read.input == "input");
  REQUIRE(read.sideFiles.size() == 2);
  CHECK(read.sideFiles[1].uri == "t.png");
  CHECK(read.sideFiles[1].hash == "h2");
  CHECK(read.output == "output");
  std::remove(path.c_str());
}

TEST_CASE("what is not a record is refused, never trusted") {
  const std::string path = temporaryPath("lodkit-not-a-record");
  BuildRecord read;
  CHECK(!lodkit_cli::readRecord(path, &read));  // absent
  for (const char* text :
       {"", "not json", "[]", "{}", "{\"format\": 2}",
        "{\"format\": 1, \"tool\": 5, \"options\": {}, \"input\": \"i\", \"sideFiles\": [], \"output\": "
        "\"o\"}",
        "{\"format\": 1, \"tool\": \"t\", \"options\": [], \"input\": \"i\", \"sideFiles\": [], \"output\": "
        "\"o\"}",
        "{\"format\": 1, \"tool\": \"t\", \"options\": {}, \"input\": \"i\", \"sideFiles\": [7], \"output\": "
        "\"o\"}",
        "{\"format\": 1, \"tool\": \"t\", \"options\": {}, \"input\": \"i\", \"sideFiles\": [{\"uri\": 1}], "
        "\"output\": \"o\"}",
        "{\"format\": 1, \"tool\": \"t\", \"options\": {}, \"input\": \"i\", \"sideFiles\": []}"}) {
    std::ofstream(path) << text;
    CHECK_MESSAGE(!lodkit_cli::readRecord(path, &read), text);
  }
  std::remove(path.c_str());
}

// drop_in_tool.cpp — the native side of drop_in_attributes.test.mjs, which compares
// lodkit_simplifyWithAttributes with npm meshoptimizer 1.x's simplifyWithAttributes (Debian's 0.18 has
// none). Node cannot call liblodkit directly, so it runs this program:
//   capi_drop_in_tool export <mesh> <dir>     writes dir/positions.f32, normals.f32, indices.u32
//   capi_drop_in_tool simplify <mesh> <target index count> <target error> <normal weight> <out.u32> [options]
//                                             runs lodkit_simplifyWithAttributes with the normals (and the
//                                             option bits, default 0), writes the indices, prints
//                                             {"indices": n, "resultError": e}
//   capi_drop_in_tool measure <mesh> <indices.u32> [samples]
//                                             prints the deviation of that index buffer over the mesh's
//                                             vertices from the mesh, as JSON
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "lodkit.h"
#include "lodkit/measure.h"
#include "parity_support.h"

namespace {

template <typename T>
bool writeArray(const std::string& path, const std::vector<T>& values) {
  FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) return false;
  size_t written = std::fwrite(values.data(), sizeof(T), values.size(), file);
  return std::fclose(file) == 0 && written == values.size();
}

bool readIndices(const std::string& path, std::vector<unsigned int>* values) {
  FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) return false;
  unsigned int value;
  while (std::fread(&value, sizeof(value), 1, file) == 1) values->push_back(value);
  std::fclose(file);
  return true;
}

int fail(const std::string& message) {
  std::fprintf(stderr, "capi_drop_in_tool: %s\n", message.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return fail("usage: export|simplify|measure <mesh> ...");
  std::string command = argv[1];
  lodkit::test::CallerMesh mesh;
  std::string error;
  if (!lodkit::test::loadCallerMesh(argv[2], &mesh, &error)) return fail(error);

  if (command == "export" && argc == 4) {
    std::string dir = argv[3];
    bool ok = writeArray(dir + "/positions.f32", mesh.positions) &&
              writeArray(dir + "/normals.f32", mesh.normals) &&
              writeArray(dir + "/indices.u32", mesh.indices);
    return ok ? 0 : fail("cannot write into " + dir);
  }
  if (command == "simplify" && (argc == 7 || argc == 8)) {
    const unsigned options = argc == 8 ? unsigned(std::strtoul(argv[7], nullptr, 10)) : 0u;
    size_t target = std::strtoul(argv[3], nullptr, 10);
    float targetError = std::strtof(argv[4], nullptr);
    float weight = std::strtof(argv[5], nullptr);
    const float weights[3] = {weight, weight, weight};
    std::vector<unsigned int> destination(mesh.indices.size());
    float resultError = 0.0f;
    size_t count =
        lodkit_simplifyWithAttributes(destination.data(), mesh.indices.data(), mesh.indices.size(),
                                      mesh.positions.data(), mesh.vertexCount(), 12, mesh.normals.data(), 12,
                                      weights, 3, nullptr, target, targetError, options, &resultError);
    if (count == 0 && std::strlen(lodkit_simplify_last_error()) > 0)
      return fail(lodkit_simplify_last_error());
    destination.resize(count);
    if (!writeArray(argv[6], destination)) return fail(std::string("cannot write ") + argv[6]);
    std::printf("{\"indices\": %zu, \"resultError\": %.9g}\n", count, double(resultError));
    return 0;
  }
  if (command == "measure" && (argc == 4 || argc == 5)) {
    std::vector<unsigned int> indices;
    if (!readIndices(argv[3], &indices)) return fail(std::string("cannot read ") + argv[3]);
    bool valid = indices.size() % 3 == 0 && !indices.empty();
    for (size_t i = 0; valid && i < indices.size(); ++i) valid = indices[i] < mesh.vertexCount();
    if (!valid) {
      std::printf("{\"valid\": false, \"indices\": %zu}\n", indices.size());
      return 0;
    }
    lodkit::IndexedMesh original;
    original.schema.groups.push_back(lodkit::makeAttributeGroup(lodkit::AttributeKind::Normal, 3));
    original.positions = mesh.positions;
    original.attributes = mesh.normals;
    original.indices.assign(mesh.indices.begin(), mesh.indices.end());
    lodkit::IndexedMesh simplified = original;
    simplified.indices.assign(indices.begin(), indices.end());
    lodkit::MeasureOptions options;
    if (argc == 5) options.samples = std::strtoul(argv[4], nullptr, 10);
    lodkit::MeasureResult measured = lodkit::measureDeviation(original, simplified, options);
    if (!measured.status.ok()) return fail(measured.status.message);
    const lodkit::AttributeDeviation& normal = measured.attributes[0];
    std::printf(
        "{\"valid\": true, \"indices\": %zu, \"rmsDistance\": %.9g, \"maxDistance\": %.9g, \"normalRms\": "
        "%.9g, "
        "\"normalMeanAngleDegrees\": %.9g}\n",
        indices.size(), measured.relativeRmsDistance, measured.relativeMaxDistance, normal.rms,
        normal.meanAngleDegrees);
    return 0;
  }
  return fail("unknown command or wrong argument count: " + command);
}

#include "inspect_commands.h"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lodkit/asset.h"
#include "lodkit/measure.h"
#include "lodkit/pipeline.h"
#include "lodkit/wedge_mesh.h"

namespace lodkit_cli {

namespace {

using Json = nlohmann::json;
using namespace lodkit;

// Reads an input; --max-decoded-mb N bounds what its accessors may decode to (ReadLimits).
int readInput(const Arguments& arguments, const std::string& path, Asset* asset) {
  ReadLimits limits;
  const std::string problem = parseReadLimits(arguments, &limits);
  if (!problem.empty()) return fail(arguments, kUsage, problem);
  Status status = readAssetFile(path, asset, limits);
  if (!status.ok()) return fail(arguments, kInput, status.message);
  return kOk;
}

}  // namespace

int fail(const Arguments& arguments, int code, const std::string& message) {
  std::fprintf(stderr, "lodkit: %s\n", message.c_str());
  if (arguments.has("--json")) {
    const Json report = {{"error", message}, {"exitCode", code}};
    std::printf("%s\n", report.dump(2, ' ', false, Json::error_handler_t::replace).c_str());
  }
  return code;
}

int runMeasure(const Arguments& arguments) {
  if (arguments.positional.size() != 2)
    return fail(arguments, kUsage, "expected ORIGINAL and SIMPLIFIED (see lodkit measure --help)");
  MeasureOptions options;
  if (!parseThreads(arguments, &options.threads))
    return fail(arguments, kUsage, "--threads must be a whole number >= 0");
  if (arguments.has("--samples")) {
    double samples;
    if (!parseNumber(arguments.value("--samples"), &samples) || samples < 1)
      return fail(arguments, kUsage, "--samples must be a positive number");
    options.samples = size_t(samples);
  }
  Asset a, b;
  int code = readInput(arguments, arguments.positional[0], &a);
  if (code == kOk) code = readInput(arguments, arguments.positional[1], &b);
  if (code != kOk) return code;
  std::vector<std::string> semantics;
  MeasureResult result = measureAssets(a, b, options, &semantics);
  if (!result.status.ok()) return fail(arguments, kProcessing, result.status.message);
  Json attributes = Json::array();
  for (size_t g = 0; g < result.attributes.size(); ++g) {
    const AttributeDeviation& deviation = result.attributes[g];
    Json entry = {{"semantic", g < semantics.size() ? semantics[g] : ""},
                  {"kind", attributeKindName(deviation.kind)},
                  {"rms", deviation.rms},
                  {"max", deviation.max}};
    if (deviation.kind == AttributeKind::Normal || deviation.kind == AttributeKind::Tangent) {
      entry["meanAngleDegrees"] = deviation.meanAngleDegrees;
      entry["maxAngleDegrees"] = deviation.maxAngleDegrees;
    }
    attributes.push_back(entry);
  }
  if (arguments.has("--json")) {
    Json report = {{"original", arguments.positional[0]},
                   {"simplified", arguments.positional[1]},
                   {"samples", options.samples},
                   {"rmsDistance", result.rmsDistance},
                   {"maxDistance", result.maxDistance},
                   {"relativeRmsDistance", result.relativeRmsDistance},
                   {"relativeMaxDistance", result.relativeMaxDistance},
                   {"hausdorffDistance", result.hausdorffDistance},
                   {"diagonal", result.diagonal},
                   {"originalToSimplified",
                    {{"rms", result.originalToSimplified.rms}, {"max", result.originalToSimplified.max}}},
                   {"simplifiedToOriginal",
                    {{"rms", result.simplifiedToOriginal.rms}, {"max", result.simplifiedToOriginal.max}}},
                   {"attributes", attributes}};
    std::printf("%s\n", report.dump(2, ' ', false, Json::error_handler_t::replace).c_str());
    return kOk;
  }
  std::printf(
      "geometry: rms %.6g, max %.6g (relative to diagonal %.6g: rms %.4g, max %.4g), Hausdorff %.6g\n",
      result.rmsDistance, result.maxDistance, result.diagonal, result.relativeRmsDistance,
      result.relativeMaxDistance, result.hausdorffDistance);
  for (const Json& entry : attributes) {
    std::printf("%-12s %-9s rms %.6g  max %.6g", entry["semantic"].get<std::string>().c_str(),
                entry["kind"].get<std::string>().c_str(), entry["rms"].get<double>(),
                entry["max"].get<double>());
    if (entry.contains("meanAngleDegrees"))
      std::printf("  mean angle %.3g°", entry["meanAngleDegrees"].get<double>());
    std::printf("\n");
  }
  return kOk;
}

int runInfo(const Arguments& arguments) {
  if (arguments.positional.size() != 1)
    return fail(arguments, kUsage, "expected one input (see lodkit info --help)");
  Asset asset;
  int code = readInput(arguments, arguments.positional[0], &asset);
  if (code != kOk) return code;
  Json meshes = Json::array();
  for (const Mesh& mesh : asset.meshes) {
    Json primitives = Json::array();
    for (const Primitive& primitive : mesh.primitives) {
      Json attributes = Json::array({"POSITION"});
      for (const VertexStream& stream : primitive.streams) attributes.push_back(stream.semantic);
      for (const JointStream& joints : primitive.joints) attributes.push_back(joints.semantic);
      primitives.push_back(
          {{"kind", primitive.kind == PrimitiveKind::Triangles ? "triangles" : "points/lines"},
           {"material", primitive.material},
           {"vertices", primitive.vertexCount()},
           {"triangles", primitive.triangleCount()},
           {"attributes", attributes},
           {"morphTargets", primitive.targets.size()}});
    }
    // Wedges per vertex: how many attribute variants share a position (1 = no seams at all).
    double wedgesPerVertex = 0.0;
    size_t vertices = 0, wedges = 0;
    if (countWedges(mesh, &vertices, &wedges).ok() && vertices)
      wedgesPerVertex = double(wedges) / double(vertices);
    meshes.push_back({{"name", mesh.name},
                      {"triangles", mesh.triangleCount()},
                      {"vertices", vertices},
                      {"wedges", wedges},
                      {"wedgesPerVertex", wedgesPerVertex},
                      {"primitives", primitives}});
  }
  if (arguments.has("--json")) {
    Json report = {{"input", arguments.positional[0]},
                   {"meshes", meshes},
                   {"materials", asset.materialNames},
                   {"warnings", asset.warnings}};
    std::printf("%s\n", report.dump(2, ' ', false, Json::error_handler_t::replace).c_str());
    return kOk;
  }
  for (const std::string& warning : asset.warnings)
    std::fprintf(stderr, "lodkit: warning: %s\n", warning.c_str());
  std::printf("%s: %zu meshes, %zu materials\n", arguments.positional[0].c_str(), asset.meshes.size(),
              asset.materialNames.size());
  for (size_t m = 0; m < meshes.size(); ++m) {
    const Json& mesh = meshes[m];
    std::printf("mesh %zu '%s': %zu triangles, %zu vertices, %.3f wedges per vertex\n", m,
                mesh["name"].get<std::string>().c_str(), mesh["triangles"].get<size_t>(),
                mesh["vertices"].get<size_t>(), mesh["wedgesPerVertex"].get<double>());
    for (size_t p = 0; p < mesh["primitives"].size(); ++p) {
      const Json& primitive = mesh["primitives"][p];
      std::string attributes;
      for (const Json& name : primitive["attributes"])
        attributes += (attributes.empty() ? "" : " ") + name.get<std::string>();
      std::printf(
          "  primitive %zu: %s, material %d, %zu vertices, %zu triangles, %s%s\n", p,
          primitive["kind"].get<std::string>().c_str(), primitive["material"].get<int>(),
          primitive["vertices"].get<size_t>(), primitive["triangles"].get<size_t>(), attributes.c_str(),
          primitive["morphTargets"].get<size_t>()
              ? (", " + std::to_string(primitive["morphTargets"].get<size_t>()) + " morph targets").c_str()
              : "");
    }
  }
  return kOk;
}

}  // namespace lodkit_cli

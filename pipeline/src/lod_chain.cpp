// LOD chains: each level simplified from the previous one, measured against the original, optimized.
//
// Screen coverage (MSFT_screencoverage). Let r be the radius of the mesh's bounding sphere and c the
// fraction of the screen height its projection covers, on a screen H pixels tall. An error e in object
// space then spans about (e / 2r) · c · H pixels. Level i, with measured (Hausdorff) error e_i, is good
// enough while that is at most p pixels (LodOptions::pixelTolerance):
//     c ≤ a_i = 2 r p / (e_i H).
// The renderer picks the coarsest good-enough level, so level i is shown for coverages in (a_{i+1}, a_i]:
// its MSFT_screencoverage threshold is a_{i+1} (clamped to [0, 1]; errors are made non-decreasing along
// the chain first, so thresholds decrease). The last level's threshold is 0: never culled.
#include <chrono>
#include <cmath>

#include "core_convert.h"
#include "lodkit/measure.h"
#include "optimize.h"

namespace lodkit {
namespace {

struct Bounds {
  double diagonal = 0.0;
  double radius = 0.0;
};

Bounds boundsOf(const Mesh& mesh) {
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (const Primitive& primitive : mesh.primitives) {
    for (size_t i = 0; i < primitive.positions.size(); ++i) {
      lo[i % 3] = std::min(lo[i % 3], double(primitive.positions[i]));
      hi[i % 3] = std::max(hi[i % 3], double(primitive.positions[i]));
    }
  }
  Bounds bounds;
  if (lo[0] > hi[0]) return bounds;
  double centre[3] = {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
  bounds.diagonal = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                              (hi[2] - lo[2]) * (hi[2] - lo[2]));
  for (const Primitive& primitive : mesh.primitives) {
    for (size_t v = 0; v < primitive.vertexCount(); ++v) {
      double d2 = 0.0;
      for (int k = 0; k < 3; ++k) d2 += (primitive.positions[3 * v + k] - centre[k]) * (primitive.positions[3 * v + k] - centre[k]);
      bounds.radius = std::max(bounds.radius, std::sqrt(d2));
    }
  }
  return bounds;
}

size_t defaultSamples(size_t faces) {
  return std::max<size_t>(10'000, std::min<size_t>(1'000'000, 20 * faces));
}

struct ProgressRelay {
  PipelineProgress progress;
  void* user;
  size_t mesh, meshCount, level, levelCount;
};

Status buildMeshLods(const Mesh& original, int meshIndex, const LodOptions& options, const ProgressRelay& relay,
                     MeshLods* lods) {
  using Clock = std::chrono::steady_clock;
  lods->mesh = meshIndex;
  CoreLayout layout = makeCoreLayout(original, options.weights);
  IndexedMesh originalPacked;
  std::vector<VertexOrigin> originalOrigins;
  packMesh(original, layout, &originalPacked, &originalOrigins);
  size_t originalFaces = originalPacked.indices.size() / 3;
  Bounds bounds = boundsOf(original);
  lods->boundingRadius = bounds.radius;
  lods->diagonal = bounds.diagonal;
  bool byError = !options.errors.empty();
  size_t levelCount = byError ? options.errors.size() + 1 : options.ratios.size();
  // Per level and primitive: level-0 vertex of each vertex (the shared-vertices layout needs it).
  std::vector<std::vector<std::vector<uint32_t>>> toOriginal(levelCount);
  Mesh previous = original;
  for (size_t level = 0; level < levelCount; ++level) {
    Clock::time_point start = Clock::now();
    LevelReport report;
    double ratio = byError ? (level == 0 ? 1.0 : 0.0) : options.ratios[level];
    Mesh current;
    IndexedMesh simplifiedPacked;
    bool simplified = byError ? level > 0 : ratio < 1.0;
    if (simplified) {
      IndexedMesh packed;
      std::vector<VertexOrigin> origins;
      packMesh(previous, layout, &packed, &origins);
      IndexedMeshView view;
      view.positions = packed.positions.data();
      view.attributes = packed.attributes.empty() ? nullptr : packed.attributes.data();
      view.vertexCount = packed.vertexCount();
      view.indices = packed.indices.data();
      view.indexCount = packed.indices.size();
      view.faceMaterials = packed.faceMaterials.data();
      view.schema = packed.schema;
      WedgeMesh wedges;
      Status status = buildWedgeMesh(view, WeldOptions(), &wedges, nullptr);
      if (!status.ok()) return Status::failure(status.code, "mesh " + std::to_string(meshIndex) + ": " + status.message);
      SimplifyOptions simplifyOptions = options.simplify;
      simplifyOptions.attributeWeights = layout.weights;
      simplifyOptions.targetRatio = 0.0;
      if (byError) {
        simplifyOptions.maxError = options.errors[level - 1];
        simplifyOptions.targetFaces = 0;
        report.errorBound = simplifyOptions.maxError;
      } else {
        simplifyOptions.targetFaces = std::max<size_t>(1, size_t(std::llround(ratio * double(originalFaces))));
      }
      if (relay.progress) {
        simplifyOptions.progress = [&relay, level](double fraction) {
          return relay.progress(relay.mesh, relay.meshCount, (double(level) + fraction) / double(relay.levelCount),
                                relay.user);
        };
      }
      SimplifyResult result;
      if (wedges.faceCount() > simplifyOptions.targetFaces || byError) result = simplify(&wedges, simplifyOptions);
      if (!result.status.ok()) {
        return Status::failure(result.status.code, "mesh " + std::to_string(meshIndex) + ": " + result.status.message);
      }
      report.simplifierError = result.maxError;
      toIndexedMesh(wedges, &simplifiedPacked);
      std::vector<std::vector<uint32_t>> sources;
      unpackMesh(previous, origins, layout, simplifiedPacked, &current, &sources);
      toOriginal[level].resize(sources.size());
      for (size_t p = 0; p < sources.size(); ++p) {
        for (uint32_t v : sources[p]) toOriginal[level][p].push_back(level == 0 ? v : toOriginal[level - 1][p][v]);
      }
      MeasureOptions measure;
      measure.samples = options.measureSamples ? options.measureSamples : defaultSamples(originalFaces);
      if (!simplifiedPacked.indices.empty()) {
        MeasureResult deviation = measureDeviation(originalPacked, simplifiedPacked, measure);
        if (!deviation.status.ok()) {
          return Status::failure(deviation.status.code, "mesh " + std::to_string(meshIndex) + ": measuring level " +
                                                            std::to_string(level) + ": " + deviation.status.message);
        }
        report.rmsError = deviation.rmsDistance;
        report.maxError = deviation.maxDistance;
        report.relativeRmsError = deviation.relativeRmsDistance;
      }
    } else {
      current = previous;
      toOriginal[level].resize(current.primitives.size());
      for (size_t p = 0; p < current.primitives.size(); ++p) {
        for (uint32_t v = 0; v < current.primitives[p].vertexCount(); ++v) {
          toOriginal[level][p].push_back(level == 0 ? v : toOriginal[level - 1][p][v]);
        }
      }
    }
    for (const Primitive& primitive : current.primitives) {
      if (primitive.kind != PrimitiveKind::Triangles) continue;
      report.triangles += primitive.triangleCount();
      report.vertices += primitive.vertexCount();
    }
    report.targetRatio = byError ? double(report.triangles) / double(std::max<size_t>(originalFaces, 1)) : ratio;
    previous = current;
    report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    lods->levels.push_back(std::move(current));
    lods->reports.push_back(report);
  }
  // Optimization and ACMR, after the chain so that each level was simplified from the unreordered
  // previous level (the vertex order does not change the simplification, but it keeps maps simple).
  for (size_t level = 0; level < levelCount; ++level) {
    Clock::time_point start = Clock::now();
    LevelReport& report = lods->reports[level];
    Mesh& mesh = lods->levels[level];
    double missesBefore = 0.0;
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      Primitive& primitive = mesh.primitives[p];
      if (primitive.kind != PrimitiveKind::Triangles) continue;
      missesBefore += averageCacheMissRatio(primitive.indices, primitive.vertexCount()) * double(primitive.triangleCount());
      if (options.layout != LodLayout::SharedVertices) optimizePrimitive(&primitive, options.optimizeOverdraw);
    }
    if (options.layout == LodLayout::SharedVertices && level == levelCount - 1) {
      for (size_t p = 0; p < original.primitives.size(); ++p) {
        if (original.primitives[p].kind != PrimitiveKind::Triangles) continue;
        std::vector<std::vector<uint32_t>> indexLists(levelCount);
        for (size_t l = 0; l < levelCount; ++l) {
          for (uint32_t index : lods->levels[l].primitives[p].indices) indexLists[l].push_back(toOriginal[l][p][index]);
        }
        Primitive shared = original.primitives[p];
        optimizeSharedPrimitive(&shared, &indexLists, options.optimizeOverdraw);
        for (size_t l = 0; l < levelCount; ++l) {
          Primitive& primitive = lods->levels[l].primitives[p];
          primitive = shared;
          primitive.indices = indexLists[l];
        }
      }
    }
    if (options.layout != LodLayout::SharedVertices || level == levelCount - 1) {
      for (size_t l = options.layout == LodLayout::SharedVertices ? 0 : level; l <= level; ++l) {
        double misses = 0.0;
        for (const Primitive& primitive : lods->levels[l].primitives) {
          if (primitive.kind != PrimitiveKind::Triangles) continue;
          misses += averageCacheMissRatio(primitive.indices, primitive.vertexCount()) * double(primitive.triangleCount());
        }
        lods->reports[l].acmrAfter = lods->reports[l].triangles ? misses / double(lods->reports[l].triangles) : 0.0;
      }
    }
    report.acmrBefore = report.triangles ? missesBefore / double(report.triangles) : 0.0;
    report.seconds += std::chrono::duration<double>(Clock::now() - start).count();
  }
  double worst = 0.0;
  for (size_t level = 0; level < levelCount; ++level) {
    double next = level + 1 < levelCount ? lods->reports[level + 1].maxError : -1.0;
    worst = std::max(worst, next);
    double threshold = 0.0;
    if (next >= 0.0) {
      threshold = worst > 0.0 ? 2.0 * bounds.radius * options.pixelTolerance / (worst * options.screenHeightPixels) : 1.0;
      threshold = std::min(threshold, 1.0);
    }
    lods->reports[level].screenCoverage = threshold;
  }
  return Status::success();
}

}  // namespace

Status buildLods(const Asset& asset, const LodOptions& options, std::vector<MeshLods>* lods,
                 PipelineProgress progress, void* progressUser) {
  lods->clear();
  if (options.errors.empty() && options.ratios.empty()) return Status::failure(StatusCode::InvalidArgument, "no levels asked for");
  for (size_t i = 0; i < options.ratios.size(); ++i) {
    if (!(options.ratios[i] > 0.0 && options.ratios[i] <= 1.0) || (i > 0 && options.ratios[i] > options.ratios[i - 1])) {
      return Status::failure(StatusCode::InvalidArgument, "--levels must be descending ratios in (0, 1]");
    }
  }
  for (size_t i = 0; i < options.errors.size(); ++i) {
    if (!(options.errors[i] >= 0.0) || (i > 0 && options.errors[i] < options.errors[i - 1])) {
      return Status::failure(StatusCode::InvalidArgument, "--errors must be ascending non-negative bounds");
    }
  }
  if (options.layout == LodLayout::SharedVertices && options.simplify.placement != Placement::Endpoints) {
    return Status::failure(StatusCode::InvalidArgument, "the shared-vertices layout needs endpoint placement");
  }
  size_t meshCount = 0;
  for (const Mesh& mesh : asset.meshes) meshCount += mesh.triangleCount() > 0;
  if (meshCount == 0) return Status::failure(StatusCode::EmptyMesh, asset.sourceName + ": no triangle meshes to simplify");
  size_t levelCount = options.errors.empty() ? options.ratios.size() : options.errors.size() + 1;
  size_t done = 0;
  for (size_t m = 0; m < asset.meshes.size(); ++m) {
    if (asset.meshes[m].triangleCount() == 0) continue;
    MeshLods chain;
    ProgressRelay relay{progress, progressUser, done, meshCount, 0, levelCount};
    Status status = buildMeshLods(asset.meshes[m], int(m), options, relay, &chain);
    if (!status.ok()) return Status::failure(status.code, asset.sourceName + ": " + status.message);
    lods->push_back(std::move(chain));
    ++done;
    if (progress && !progress(done, meshCount, 1.0, progressUser)) {
      return Status::failure(StatusCode::Cancelled, "cancelled");
    }
  }
  return Status::success();
}

}  // namespace lodkit

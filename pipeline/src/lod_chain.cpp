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
#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <map>
#include <mutex>

#include "core_convert.h"
#include "lodkit/attribute_fit.h"
#include "lodkit/measure.h"
#include "lodkit/parallel.h"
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
      for (int k = 0; k < 3; ++k)
        d2 += (primitive.positions[3 * v + k] - centre[k]) * (primitive.positions[3 * v + k] - centre[k]);
      bounds.radius = std::max(bounds.radius, std::sqrt(d2));
    }
  }
  return bounds;
}

struct ProgressRelay {
  PipelineProgress progress;
  void* user;
  size_t mesh, meshCount, level, levelCount;
  std::mutex* serialize;  // meshes built in parallel report one at a time
  bool report(double fraction) const {
    std::lock_guard<std::mutex> lock(*serialize);
    return progress(mesh, meshCount, fraction, user);
  }
};

// The original vertex each vertex of a level stands for, per primitive (the shared-vertices layout).
// With endpoint placement a vertex is an input vertex: found by its exact position and attributes in
// the same primitive (exact equality: no tolerance is needed when nothing moved).
Status mapToOriginal(const IndexedMesh& original, const std::vector<VertexOrigin>& origins,
                     const IndexedMesh& level, const Mesh& levelMesh,
                     std::vector<std::vector<uint32_t>>* toOriginal) {
  uint32_t width = original.schema.totalWidth();
  auto keyOf = [width](const IndexedMesh& mesh, uint32_t primitive, size_t v) {
    std::vector<float> key = {float(primitive)};
    key.insert(key.end(), mesh.positions.data() + 3 * v, mesh.positions.data() + 3 * v + 3);
    key.insert(key.end(), mesh.attributes.begin() + long(v * width),
               mesh.attributes.begin() + long((v + 1) * width));
    return key;
  };
  std::map<std::vector<float>, uint32_t> originalVertex;
  for (size_t v = 0; v < original.vertexCount(); ++v)
    originalVertex.emplace(keyOf(original, origins[v].primitive, v), origins[v].vertex);
  // Packed level vertex of each (primitive, local vertex), in unpackMesh's first-use order.
  toOriginal->assign(levelMesh.primitives.size(), {});
  std::vector<std::vector<uint32_t>> packedOf(levelMesh.primitives.size());
  std::vector<uint8_t> seen(level.vertexCount(), 0);
  for (size_t f = 0; f < level.faceMaterials.size(); ++f) {
    for (int c = 0; c < 3; ++c) {
      uint32_t v = level.indices[3 * f + c];
      if (!seen[v]) seen[v] = 1, packedOf[level.faceMaterials[f]].push_back(v);
    }
  }
  for (size_t p = 0; p < packedOf.size(); ++p) {
    for (size_t k = 0; k < packedOf[p].size(); ++k) {
      auto found = originalVertex.find(keyOf(level, uint32_t(p), packedOf[p][k]));
      if (found == originalVertex.end()) {
        return Status::failure(StatusCode::InvalidArgument,
                               "shared-vertices: a simplified vertex is not an input vertex (primitive " +
                                   std::to_string(p) + ")");
      }
      (*toOriginal)[p].push_back(found->second);
    }
  }
  return Status::success();
}

// Level `level` of a chain: the original (level 0, or ratio 1), or `wedges` simplified further to the
// level's target; its mesh and report go to lods->levels / lods->reports[level], its packed form (what
// is measured) to *packed, the original vertex of each of its vertices to *toOriginal (shared vertices).
Status makeLevel(const Mesh& original, const IndexedMesh& originalPacked,
                 const std::vector<VertexOrigin>& origins, const CoreLayout& layout,
                 const LodOptions& options, unsigned threads, const ProgressRelay& relay, size_t level,
                 WedgeMesh* wedges, MeshLods* lods, IndexedMesh* packed,
                 std::vector<std::vector<uint32_t>>* toOriginal) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  const bool byError = !options.errors.empty();
  const size_t originalFaces = originalPacked.indices.size() / 3;
  LevelReport report;
  const double ratio = byError ? (level == 0 ? 1.0 : 0.0) : options.ratios[level];
  const bool simplified = byError ? level > 0 : ratio < 1.0;
  Mesh current;
  if (!simplified) {
    current = original;
    for (const Primitive& primitive : current.primitives) {
      std::vector<uint32_t> identity(primitive.vertexCount());
      for (size_t v = 0; v < identity.size(); ++v) identity[v] = uint32_t(v);
      toOriginal->push_back(std::move(identity));
    }
  } else {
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
    simplifyOptions.threads = threads;
    if (relay.progress) {
      simplifyOptions.progress = [&relay, level](double fraction) {
        return relay.report((double(level) + fraction) / double(relay.levelCount));
      };
    }
    SimplifyResult result;
    if (byError || wedges->faceCount() > simplifyOptions.targetFaces) {
      const Clock::time_point simplifyStart = Clock::now();
      result = simplify(wedges, simplifyOptions);
      report.simplifySeconds = std::chrono::duration<double>(Clock::now() - simplifyStart).count();
    }
    if (!result.status.ok()) return result.status;
    report.simplifierError = result.maxError;
    if (!byError) report.targetTriangles = simplifyOptions.targetFaces;
    if (result.initialFaces > 0) {  // simplify() ran
      report.stopReason = result.stopReason;
      report.rejected = result.rejected;
      report.stopNote = describeStop(result);
      report.clustered = result.clustered;
    }
    toIndexedMesh(*wedges, packed);
    unpackMesh(original, origins, layout, *packed, &current);
    if (options.layout == LodLayout::SharedVertices) {
      Status status = mapToOriginal(originalPacked, origins, *packed, current, toOriginal);
      if (!status.ok()) return status;
    }
  }
  for (const Primitive& primitive : current.primitives) {
    if (primitive.kind != PrimitiveKind::Triangles) continue;
    report.triangles += primitive.triangleCount();
    report.vertices += primitive.vertexCount();
  }
  report.targetRatio =
      byError ? double(report.triangles) / double(std::max<size_t>(originalFaces, 1)) : ratio;
  report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  lods->levels[level] = std::move(current);
  lods->reports[level] = report;
  return Status::success();
}

// A simplified level measured against the chain's original, into its report (on one thread: the other
// is making the next level).
Status measureLevel(const MeasureReference& original, const LodOptions& options, size_t originalFaces,
                    const IndexedMesh& packed, LevelReport* report) {
  const auto start = std::chrono::steady_clock::now();
  MeasureOptions measure;
  measure.samples = options.measureSamples ? options.measureSamples : defaultMeasureSamples(originalFaces);
  measure.threads = 1;
  MeasureResult deviation = measureDeviation(original, packed, measure);
  if (!deviation.status.ok()) return deviation.status;
  report->rmsError = deviation.rmsDistance;
  report->maxError = deviation.maxDistance;
  report->relativeRmsError = deviation.relativeRmsDistance;
  report->rmsUncertainty = deviation.rmsRelativeStandardError;
  report->seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return Status::success();
}

// Skin joints and weights follow each vertex's source (unpackMesh), so they are never refitted.
bool fitsGroup(const LayoutGroup& group, const CoreLayout& layout, size_t g) {
  return !group.joints && layout.schema.groups[g].kind != AttributeKind::Weight;
}

// Whether a chain refits its levels' attributes: asked for, with optimal placement (endpoint placement
// keeps input vertices, which the shared-vertices layout relies on) and something to refit.
bool fitsAttributes(const LodOptions& options, const CoreLayout& layout) {
  if (!options.attributeFit || options.simplify.placement != Placement::Optimal) return false;
  for (size_t g = 0; g < layout.groups.size(); ++g)
    if (fitsGroup(layout.groups[g], layout, g)) return true;
  return false;
}

Status buildMeshLods(const Mesh& original, int meshIndex, const LodOptions& options, unsigned threads,
                     const ProgressRelay& relay, MeshLods* lods) {
  using Clock = std::chrono::steady_clock;
  lods->mesh = meshIndex;
  std::string name = "mesh " + std::to_string(meshIndex);
  CoreLayout layout = makeCoreLayout(original, options.weights);
  IndexedMesh originalPacked;
  std::vector<VertexOrigin> origins;
  packMesh(original, layout, &originalPacked, &origins);
  size_t originalFaces = originalPacked.indices.size() / 3;
  Bounds bounds = boundsOf(original);
  lods->boundingRadius = bounds.radius;
  lods->diagonal = bounds.diagonal;
  bool byError = !options.errors.empty();
  size_t levelCount = byError ? options.errors.size() + 1 : options.ratios.size();
  // One wedge mesh for the whole chain: each level continues simplifying the previous one, and wedge
  // sources keep pointing at the original's vertices (no re-welding between levels).
  IndexedMeshView view = viewOf(originalPacked);
  WedgeMesh wedges;
  Status status = buildWedgeMesh(view, WeldOptions(), &wedges, nullptr);
  if (!status.ok()) return Status::failure(status.code, name + ": " + status.message);
  // Per level and primitive: the original vertex of each vertex (the shared-vertices layout needs it).
  std::vector<std::vector<std::vector<uint32_t>>> toOriginal(levelCount);
  std::vector<IndexedMesh> packedLevels(levelCount);  // each simplified level, until it is measured
  lods->levels.resize(levelCount);
  lods->reports.resize(levelCount);
  // Levels are made in order (each continues the previous one) by one task while a second measures each
  // finished level against the original: on two threads the measure hides behind the simplification, on
  // one it follows it. Each level's figures go to its own report: the same on any number of threads.
  // The attribute fit of a simplified level (lodkit/attribute_fit.h) runs in the measuring task, just
  // before the level is measured: on two threads it overlaps the next level's simplification. The wedge
  // mesh goes on to the next level unfitted, so the fit changes only this level's output, which is
  // unpacked again from the refitted packed mesh.
  std::shared_ptr<const MeasureReference> reference;
  const bool fit = fitsAttributes(options, layout);
  AttributeFitOptions fitOptions;
  fitOptions.threads = 1;  // while the other task makes the next level
  for (size_t g = 0; g < layout.groups.size(); ++g)
    fitOptions.fitGroups.push_back(fitsGroup(layout.groups[g], layout, g));
  auto fitLevel = [&](size_t level) -> Status {
    const auto start = std::chrono::steady_clock::now();
    AttributeFitOptions levelFit = fitOptions;
    if (level + 1 == levelCount) levelFit.threads = threads;  // the last: the making task is done
    AttributeFitResult fitted = fitAttributes(*reference, &packedLevels[level], levelFit);
    if (!fitted.status.ok()) return fitted.status;
    unpackMesh(original, origins, layout, packedLevels[level], &lods->levels[level]);
    LevelReport& report = lods->reports[level];
    report.attributesFitted = true;
    report.fitSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    report.seconds += report.fitSeconds;
    return Status::success();
  };
  std::mutex mutex;
  std::condition_variable levelMade;
  size_t made = 0;
  Status makeStatus, measureStatus;
  parallelFor(2, threads, [&](size_t task) {
    if (task == 0) {
      for (size_t level = 0; level < levelCount && makeStatus.ok(); ++level) {
        Status levelStatus = makeLevel(original, originalPacked, origins, layout, options, threads, relay,
                                       level, &wedges, lods, &packedLevels[level], &toOriginal[level]);
        std::lock_guard<std::mutex> lock(mutex);
        makeStatus = levelStatus.ok() ? levelStatus
                                      : Status::failure(levelStatus.code, name + ": " + levelStatus.message);
        made = makeStatus.ok() ? level + 1 : levelCount;
        levelMade.notify_all();
      }
      return;
    }
    // The original's BVH, built once for the chain, and at once when a level will be simplified: on two
    // threads it is built while the first level is (it was the whole process's last serial second on a
    // 2M-triangle mesh), on one it comes first.
    const bool simplifies = byError || std::any_of(options.ratios.begin(), options.ratios.end(),
                                                   [](double r) { return r < 1.0; });
    if (simplifies) measureStatus = prepareMeasureReference(originalPacked, &reference);
    for (size_t level = 0; level < levelCount; ++level) {
      {
        std::unique_lock<std::mutex> lock(mutex);
        levelMade.wait(lock, [&] { return made > level; });
        if (!makeStatus.ok()) return;
      }
      if (packedLevels[level].indices.empty()) continue;
      if (!reference && measureStatus.ok())
        measureStatus = prepareMeasureReference(originalPacked, &reference);
      if (measureStatus.ok() && fit) measureStatus = fitLevel(level);
      if (measureStatus.ok())
        measureStatus =
            measureLevel(*reference, options, originalFaces, packedLevels[level], &lods->reports[level]);
      if (!measureStatus.ok()) {
        measureStatus =
            Status::failure(measureStatus.code, name + ": measuring level " + std::to_string(level) + ": " +
                                                    measureStatus.message);
        return;
      }
      packedLevels[level] = IndexedMesh{};  // the making task writes only later levels
    }
  });
  if (!makeStatus.ok()) return makeStatus;
  if (!measureStatus.ok()) return measureStatus;

  // Optimization and ACMR. Per level, except for shared vertices, where the levels' index lists are
  // optimized together over the original's vertices.
  for (size_t level = 0; level < levelCount; ++level) {
    Clock::time_point start = Clock::now();
    LevelReport& report = lods->reports[level];
    double missesBefore = 0.0;
    for (Primitive& primitive : lods->levels[level].primitives) {
      if (primitive.kind != PrimitiveKind::Triangles) continue;
      missesBefore += averageCacheMissRatio(primitive.indices, primitive.vertexCount()) *
                      double(primitive.triangleCount());
      if (options.layout != LodLayout::SharedVertices)
        optimizePrimitive(&primitive, options.optimizeOverdraw);
    }
    report.acmrBefore = report.triangles ? missesBefore / double(report.triangles) : 0.0;
    report.seconds += std::chrono::duration<double>(Clock::now() - start).count();
  }
  if (options.layout == LodLayout::SharedVertices) {
    Clock::time_point start = Clock::now();
    for (size_t p = 0; p < original.primitives.size(); ++p) {
      if (original.primitives[p].kind != PrimitiveKind::Triangles) continue;
      std::vector<std::vector<uint32_t>> indexLists(levelCount);
      for (size_t l = 0; l < levelCount; ++l) {
        for (uint32_t index : lods->levels[l].primitives[p].indices)
          indexLists[l].push_back(toOriginal[l][p][index]);
      }
      Primitive shared = original.primitives[p];
      optimizeSharedPrimitive(&shared, &indexLists, options.optimizeOverdraw);
      for (size_t l = 0; l < levelCount; ++l) {
        lods->levels[l].primitives[p] = shared;
        lods->levels[l].primitives[p].indices = indexLists[l];
      }
    }
    lods->reports[0].seconds += std::chrono::duration<double>(Clock::now() - start).count();
  }
  for (size_t level = 0; level < levelCount; ++level) {
    double misses = 0.0;
    for (const Primitive& primitive : lods->levels[level].primitives) {
      if (primitive.kind != PrimitiveKind::Triangles) continue;
      misses += averageCacheMissRatio(primitive.indices, primitive.vertexCount()) *
                double(primitive.triangleCount());
    }
    lods->reports[level].acmrAfter =
        lods->reports[level].triangles ? misses / double(lods->reports[level].triangles) : 0.0;
  }
  double worst = 0.0;
  for (size_t level = 0; level < levelCount; ++level) {
    double next = level + 1 < levelCount ? lods->reports[level + 1].maxError : -1.0;
    worst = std::max(worst, next);
    lods->reports[level].screenCoverage =
        next >= 0.0
            ? screenFractionWithin(worst, bounds.radius, options.pixelTolerance, options.screenHeightPixels)
            : 0.0;
  }
  return Status::success();
}

}  // namespace

double screenFractionWithin(double error, double radius, double pixels, double screenHeight) {
  if (!(error > 0.0)) return 1.0;
  return std::min(1.0, std::max(0.0, 2.0 * radius * pixels / (error * screenHeight)));
}

Status buildLods(const Asset& asset, const LodOptions& options, std::vector<MeshLods>* lods,
                 PipelineProgress progress, void* progressUser) {
  lods->clear();
  if (options.errors.empty() && options.ratios.empty())
    return Status::failure(StatusCode::InvalidArgument, "no levels asked for");
  if (options.ratios.size() > kMaxLevels || options.errors.size() + 1 > kMaxLevels)
    return Status::failure(StatusCode::InvalidArgument,
                           "at most " + std::to_string(kMaxLevels) + " levels (--levels / --errors)");
  for (size_t i = 0; i < options.ratios.size(); ++i) {
    if (!(options.ratios[i] > 0.0 && options.ratios[i] <= 1.0) ||
        (i > 0 && options.ratios[i] > options.ratios[i - 1])) {
      return Status::failure(StatusCode::InvalidArgument, "--levels must be descending ratios in (0, 1]");
    }
  }
  for (size_t i = 0; i < options.errors.size(); ++i) {
    if (!(options.errors[i] >= 0.0) || (i > 0 && options.errors[i] < options.errors[i - 1])) {
      return Status::failure(StatusCode::InvalidArgument, "--errors must be ascending non-negative bounds");
    }
  }
  if (options.layout == LodLayout::SharedVertices && options.simplify.placement != Placement::Endpoints) {
    return Status::failure(StatusCode::InvalidArgument,
                           "the shared-vertices layout needs endpoint placement");
  }
  size_t meshCount = 0;
  for (const Mesh& mesh : asset.meshes) meshCount += mesh.triangleCount() > 0;
  if (meshCount == 0)
    return Status::failure(StatusCode::EmptyMesh, asset.sourceName + ": no triangle meshes to simplify");
  size_t levelCount = options.errors.empty() ? options.ratios.size() : options.errors.size() + 1;
  std::vector<size_t> meshes;
  for (size_t m = 0; m < asset.meshes.size(); ++m)
    if (asset.meshes[m].triangleCount() > 0) meshes.push_back(m);
  // Several meshes: one per thread. One mesh: it has the threads.
  const unsigned outer = meshes.size() > 1 ? options.threads : 1,
                 inner = meshes.size() > 1 ? 1 : options.threads;
  std::vector<MeshLods> chains(meshes.size());
  std::vector<Status> statuses(meshes.size());
  std::mutex serialize;
  bool cancelled = false;
  parallelFor(meshes.size(), outer, [&](size_t i) {
    {
      std::lock_guard<std::mutex> lock(serialize);
      if (cancelled) {
        statuses[i] = Status::failure(StatusCode::Cancelled, "cancelled");
        return;
      }
    }
    ProgressRelay relay{progress, progressUser, i, meshCount, 0, levelCount, &serialize};
    Status status = buildMeshLods(asset.meshes[meshes[i]], int(meshes[i]), options, inner, relay, &chains[i]);
    std::lock_guard<std::mutex> lock(serialize);
    if (!status.ok()) {
      statuses[i] = Status::failure(status.code, asset.sourceName + ": " + status.message);
      if (status.code == StatusCode::Cancelled) cancelled = true;
      return;
    }
    if (progress && !progress(i, meshCount, 1.0, progressUser)) cancelled = true;
  });
  for (const Status& status : statuses)  // the first failure in mesh order
    if (!status.ok()) return status;
  if (cancelled) return Status::failure(StatusCode::Cancelled, "cancelled");
  *lods = std::move(chains);
  return Status::success();
}

}  // namespace lodkit

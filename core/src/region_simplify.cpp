#include "region_simplify.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <numeric>

#include "lodkit/parallel.h"
#include "manifold_split.h"
#include "morton.h"
#include "radix_sort.h"

namespace lodkit::detail {
namespace {

// Faces of every region, each region's in ascending order, regions in Morton order.
struct Partition {
  std::vector<uint32_t> faces;
  std::vector<size_t> start;    // region r is faces[start[r], start[r + 1])
  std::vector<uint8_t> border;  // per vertex: used by faces of more than one region
  size_t regions() const { return start.size() - 1; }
};

// Runs of the Morton order, each about kRegionFaces faces; `shifted` starts them half a run later (the
// run that wraps around holds both ends of the curve), so the next pass's borders fall inside this
// pass's regions.
Partition partitionFaces(const WedgeMesh& mesh, const Setup& setup, size_t pass) {
  const size_t faces = mesh.faceCount();
  std::vector<uint64_t> code(faces);
  for (size_t f = 0; f < faces; ++f) {
    uint64_t key = 0;
    for (int k = 0; k < 3; ++k) {
      double sum = 0.0;
      for (size_t c = 3 * f; c < 3 * f + 3; ++c) sum += mesh.positions[3 * size_t(mesh.cornerVertex(c)) + k];
      const double unit = (sum / 3.0 - setup.center[k]) / setup.scale + 0.5;  // [0, 1] on the box
      const double cell = std::clamp(std::floor(unit * 2097152.0), 0.0, 2097151.0);
      key |= spreadBits(uint64_t(cell)) << k;
    }
    code[f] = key;
  }
  std::vector<uint32_t> order(faces);
  std::iota(order.begin(), order.end(), 0u);
  radixSort(order, 2, [&](uint32_t f, uint32_t k) { return uint32_t(k == 0 ? code[f] >> 32 : code[f]); });
  Partition partition;
  const size_t regions = (faces + kRegionFaces - 1) / kRegionFaces;
  const double shift = std::fmod(double(pass) * 0.6180339887498949, 1.0);
  std::rotate(order.begin(), order.begin() + long(shift * double(faces / regions)), order.end());
  partition.faces = std::move(order);
  for (size_t r = 0; r <= regions; ++r) partition.start.push_back(r * faces / regions);
  std::vector<uint32_t> regionOf(mesh.vertexCount(), kNone);
  partition.border.assign(mesh.vertexCount(), 0);
  for (size_t r = 0; r < regions; ++r) {
    std::sort(partition.faces.begin() + long(partition.start[r]),
              partition.faces.begin() + long(partition.start[r + 1]));
    for (size_t i = partition.start[r]; i < partition.start[r + 1]; ++i)
      for (uint32_t c = 3 * partition.faces[i]; c < 3 * partition.faces[i] + 3; ++c) {
        uint32_t& owner = regionOf[mesh.cornerVertex(c)];
        if (owner == kNone)
          owner = uint32_t(r);
        else if (owner != r)
          partition.border[mesh.cornerVertex(c)] = 1;
      }
  }
  return partition;
}

// What a region leaves, as the stitch needs it. A wedge is named by `key`: its whole-mesh wedge when its
// vertex is on a border (such vertices are locked, so their wedges survive unmerged and unchanged),
// else kNone and it is the region's own.
struct RegionResult {
  std::vector<uint32_t> cornerWedge;  // per surviving corner: index into the wedge lists below
  std::vector<uint32_t> wedgeKey, wedgeVertex,
      wedgeSource;  // per used wedge; wedgeVertex: index into vertex lists
  std::vector<float> wedgeAttributes;
  std::vector<uint32_t> vertexKey;  // per used vertex: its whole-mesh vertex if on a border
  std::vector<double> positions;    // per used vertex, input units
  std::vector<uint8_t> vertexLocked;
  std::vector<uint32_t> faceMaterial;
  std::vector<uint8_t> faceFlipped;  // empty when the mesh has none
  SimplifyResult stats;
};

// The region's wedge mesh: its faces, the wedges and vertices they use (in whole-mesh order). *wedgeOf /
// *vertexOf receive the whole-mesh index of each local one, *frozen which local vertices are on the
// region's border: no collapse touches those — not even one that keeps them in place, which would
// decide a neighbour's position by the border rather than by the quadric (at 1/100 on the grid and the
// bumpy sphere that cost 4–7 % of rms; frozen, the passes end within ±1 % of one whole-mesh run).
void buildRegion(const WedgeMesh& mesh, const Partition& partition, size_t r, WedgeMesh* sub,
                 std::vector<uint32_t>* wedgeOf, std::vector<uint32_t>* vertexOf,
                 std::vector<uint8_t>* frozen) {
  const uint32_t m = mesh.attributeWidth();
  wedgeOf->clear();
  for (size_t i = partition.start[r]; i < partition.start[r + 1]; ++i)
    for (uint32_t c = 3 * partition.faces[i]; c < 3 * partition.faces[i] + 3; ++c)
      wedgeOf->push_back(mesh.cornerWedge[c]);
  std::sort(wedgeOf->begin(), wedgeOf->end());
  wedgeOf->erase(std::unique(wedgeOf->begin(), wedgeOf->end()), wedgeOf->end());
  vertexOf->clear();
  frozen->clear();
  for (uint32_t w : *wedgeOf) vertexOf->push_back(mesh.wedgeVertex[w]);
  std::sort(vertexOf->begin(), vertexOf->end());
  vertexOf->erase(std::unique(vertexOf->begin(), vertexOf->end()), vertexOf->end());
  auto local = [](const std::vector<uint32_t>& sorted, uint32_t global) {
    return uint32_t(std::lower_bound(sorted.begin(), sorted.end(), global) - sorted.begin());
  };
  *sub = WedgeMesh{};
  sub->schema = mesh.schema;
  for (uint32_t v : *vertexOf) {
    sub->positions.insert(sub->positions.end(), &mesh.positions[3 * size_t(v)],
                          &mesh.positions[3 * size_t(v)] + 3);
    sub->vertexLocked.push_back(mesh.vertexLocked[v]);
    frozen->push_back(partition.border[v]);
  }
  for (uint32_t w : *wedgeOf) {
    sub->wedgeVertex.push_back(local(*vertexOf, mesh.wedgeVertex[w]));
    sub->wedgeSource.push_back(mesh.wedgeSource[w]);
    sub->wedgeAttributes.insert(sub->wedgeAttributes.end(), mesh.wedgeAttributes.data() + size_t(w) * m,
                                mesh.wedgeAttributes.data() + size_t(w) * m + m);
  }
  for (size_t i = partition.start[r]; i < partition.start[r + 1]; ++i) {
    const uint32_t f = partition.faces[i];
    for (uint32_t c = 3 * f; c < 3 * f + 3; ++c)
      sub->cornerWedge.push_back(local(*wedgeOf, mesh.cornerWedge[c]));
    sub->faceMaterial.push_back(mesh.faceMaterial[f]);
    if (!mesh.faceFlipped.empty()) sub->faceFlipped.push_back(mesh.faceFlipped[f]);
  }
}

// The live part of a simplified region, numbered by first use (as compact() would), with output
// positions in input units (exact input bits where a vertex has not moved).
void extractRegion(const SimplifyContext& ctx, const Partition& partition,
                   const std::vector<uint32_t>& wedgeOf, const std::vector<uint32_t>& vertexOf,
                   RegionResult* out) {
  const WedgeMesh& sub = *ctx.mesh;
  const uint32_t m = sub.attributeWidth();
  std::vector<uint32_t> wedgeId(sub.wedgeCount(), kNone), vertexId(sub.vertexCount(), kNone);
  for (uint32_t f = 0; f < sub.faceCount(); ++f) {
    if (!ctx.conn.faceAlive[f]) continue;
    out->faceMaterial.push_back(sub.faceMaterial[f]);
    if (!sub.faceFlipped.empty()) out->faceFlipped.push_back(sub.faceFlipped[f]);
    for (uint32_t c = 3 * f; c < 3 * f + 3; ++c) {
      const uint32_t w = sub.cornerWedge[c];
      if (wedgeId[w] == kNone) {
        const uint32_t v = sub.wedgeVertex[w];
        const bool border = partition.border[vertexOf[v]];
        if (vertexId[v] == kNone) {
          vertexId[v] = uint32_t(out->vertexKey.size());
          out->vertexKey.push_back(border ? vertexOf[v] : kNone);
          const uint32_t source = ctx.positionSource[v];
          for (int k = 0; k < 3; ++k)
            out->positions.push_back(source != kNone ? sub.positions[3 * size_t(source) + k]
                                                     : ctx.positions[3 * size_t(v) + k] * ctx.setup.scale +
                                                           ctx.setup.center[k]);
          out->vertexLocked.push_back(sub.vertexLocked[v]);
        }
        wedgeId[w] = uint32_t(out->wedgeKey.size());
        out->wedgeKey.push_back(border ? wedgeOf[w] : kNone);
        out->wedgeVertex.push_back(vertexId[v]);
        out->wedgeSource.push_back(sub.wedgeSource[w]);
        out->wedgeAttributes.insert(out->wedgeAttributes.end(), sub.wedgeAttributes.data() + size_t(w) * m,
                                    sub.wedgeAttributes.data() + size_t(w) * m + m);
      }
      out->cornerWedge.push_back(wedgeId[w]);
    }
  }
}

// One wedge mesh from the regions' results, in region order; border wedges and vertices are shared.
void stitch(const WedgeMesh& mesh, const std::vector<RegionResult>& results, WedgeMesh* out) {
  const uint32_t m = mesh.attributeWidth();
  *out = WedgeMesh{};
  out->schema = mesh.schema;
  std::vector<uint32_t> sharedWedge(mesh.wedgeCount(), kNone), sharedVertex(mesh.vertexCount(), kNone);
  for (const RegionResult& r : results) {
    std::vector<uint32_t> wedgeId(r.wedgeKey.size(), kNone), vertexId(r.vertexKey.size(), kNone);
    for (size_t c = 0; c < r.cornerWedge.size(); ++c) {
      const uint32_t w = r.cornerWedge[c];
      if (wedgeId[w] == kNone && r.wedgeKey[w] != kNone) wedgeId[w] = sharedWedge[r.wedgeKey[w]];
      if (wedgeId[w] == kNone) {
        const uint32_t v = r.wedgeVertex[w];
        if (vertexId[v] == kNone && r.vertexKey[v] != kNone) vertexId[v] = sharedVertex[r.vertexKey[v]];
        if (vertexId[v] == kNone) {
          vertexId[v] = uint32_t(out->vertexLocked.size());
          if (r.vertexKey[v] != kNone) sharedVertex[r.vertexKey[v]] = vertexId[v];
          out->positions.insert(out->positions.end(), &r.positions[3 * size_t(v)],
                                &r.positions[3 * size_t(v)] + 3);
          out->vertexLocked.push_back(r.vertexKey[v] != kNone ? mesh.vertexLocked[r.vertexKey[v]]
                                                              : r.vertexLocked[v]);
        }
        wedgeId[w] = uint32_t(out->wedgeVertex.size());
        if (r.wedgeKey[w] != kNone) sharedWedge[r.wedgeKey[w]] = wedgeId[w];
        out->wedgeVertex.push_back(vertexId[v]);
        out->wedgeSource.push_back(r.wedgeSource[w]);
        out->wedgeAttributes.insert(out->wedgeAttributes.end(), r.wedgeAttributes.data() + size_t(w) * m,
                                    r.wedgeAttributes.data() + size_t(w) * m + m);
      }
      out->cornerWedge.push_back(wedgeId[w]);
    }
    out->faceMaterial.insert(out->faceMaterial.end(), r.faceMaterial.begin(), r.faceMaterial.end());
    out->faceFlipped.insert(out->faceFlipped.end(), r.faceFlipped.begin(), r.faceFlipped.end());
  }
}

// Progress of every pass as one fraction of the collapses planned; the user's callback is called by one
// thread at a time, and once it asks to stop every region stops.
struct SharedProgress {
  const ProgressCallback* user = nullptr;
  std::mutex mutex;
  double finished = 0.0;           // collapses of the passes done
  std::vector<double> regionDone;  // collapses of the current pass, per region
  double planned = 1.0;
  bool cancelled = false;

  bool report(size_t region, double done) {
    std::lock_guard<std::mutex> lock(mutex);
    if (cancelled) return false;
    regionDone[region] = done;
    double sum = finished;
    for (double d : regionDone) sum += d;
    if (*user && !(*user)(std::min(1.0, sum / planned))) cancelled = true;
    return !cancelled;
  }
};

void addCounts(const SimplifyResult& from, SimplifyResult* into) {
  into->collapses += from.collapses;
  into->evaluations += from.evaluations;
  into->lowerBounds += from.lowerBounds;
  into->maxError = std::max(into->maxError, from.maxError);
  into->rejected.add(from.rejected);
}

}  // namespace

bool usesRegions(const WedgeMesh& mesh, const SimplifyOptions& options) {
  return mesh.faceCount() >= kRegionMinFaces && options.memoryless &&
         options.placement == Placement::Optimal &&
         targetFaceCount(options, mesh.faceCount()) < mesh.faceCount();
}

namespace {

// A region while a pass works on it.
struct RegionWork {
  WedgeMesh sub;
  std::vector<uint32_t> wedgeOf, vertexOf;
  std::vector<uint8_t> frozen;
  SimplifyContext ctx;
  size_t floor = 0;  // faces it keeps at least
};

// One pass over the regions of `in`, each simplified to at least passTarget / faces of its faces.
// Unbounded, a region is prepared, collapsed and extracted in one go (only `threads` regions in memory
// at a time). Bounded, all regions are prepared first, and one cost bound for the whole pass is read off
// their initial heap keys: the key below which lie twice as many keys as the pass needs collapses (a
// collapse consumes three edges and makes its neighbours dearer); then every region collapses while its
// cheapest candidate costs at most that bound. The bound keeps the pass in the global greedy order:
// smooth regions go down to the floor, detailed ones stop where the whole mesh's cheapest collapses end.
void regionPass(const WedgeMesh& in, const Setup& setup, const SimplifyOptions& options, size_t passTarget,
                bool bounded, size_t pass, SharedProgress* progress, WedgeMesh* out, SimplifyResult* result) {
  const Partition partition = partitionFaces(in, setup, pass);
  const size_t regions = partition.regions();
  const double keep = double(passTarget) / double(in.faceCount());
  progress->regionDone.assign(regions, 0.0);
  std::vector<std::unique_ptr<RegionWork>> work(regions);
  std::vector<RegionResult> results(regions);
  auto prepare = [&](size_t r) {
    work[r] = std::make_unique<RegionWork>();
    RegionWork& w = *work[r];
    buildRegion(in, partition, r, &w.sub, &w.wedgeOf, &w.vertexOf, &w.frozen);
    SimplifyOptions regional = options;
    regional.targetRatio = 0.0;
    w.floor = regional.targetFaces = std::max<size_t>(1, size_t(std::ceil(keep * double(w.sub.faceCount()))));
    const double planned = double(w.sub.faceCount() - std::min(w.sub.faceCount(), w.floor));
    regional.progress = [progress, r, planned](double fraction) {
      return progress->report(r, fraction * planned);
    };
    results[r].stats.status = prepareSimplification(&w.sub, regional, &w.ctx, &setup, w.frozen.data());
  };
  auto collapse = [&](size_t r, double bound) {
    RegionWork& w = *work[r];
    RegionResult& region = results[r];
    if (region.stats.status.ok()) {
      region.stats.stopReason = collapseUntilTarget(w.ctx, w.floor, bound);
      region.stats.collapses = w.ctx.collapses;
      region.stats.evaluations = w.ctx.evaluations;
      region.stats.lowerBounds = w.ctx.lowerBounds;
      region.stats.maxError = w.ctx.worstError;
      region.stats.finalError = w.ctx.lastError;
      region.stats.rejected = w.ctx.rejected;
      extractRegion(w.ctx, partition, w.wedgeOf, w.vertexOf, &region);
    }
    work[r].reset();
  };
  if (!bounded) {
    parallelFor(regions, options.threads, [&](size_t r) {
      prepare(r);
      collapse(r, INFINITY);
    });
  } else {
    parallelFor(regions, options.threads, prepare);
    std::vector<double> keys;
    for (const auto& w : work) w->ctx.heap.forEachCost([&](double cost) { keys.push_back(cost); });
    const size_t wanted = 2 * ((in.faceCount() - passTarget) / 2);
    double bound = INFINITY;
    if (wanted < keys.size()) {
      std::nth_element(keys.begin(), keys.begin() + long(wanted), keys.end());
      bound = keys[wanted];
    }
    std::vector<double>().swap(keys);
    parallelFor(regions, options.threads, [&](size_t r) { collapse(r, bound); });
  }
  for (const RegionResult& r : results) {
    if (!r.stats.status.ok()) {
      result->status = r.stats.status;
      return;
    }
    addCounts(r.stats, result);
    if (r.stats.collapses > 0) result->finalError = r.stats.finalError;
  }
  progress->finished = double(result->collapses);
  progress->regionDone.clear();
  stitch(in, results, out);
}

}  // namespace

// Region passes, each shifted against the last, until the mesh is below kRegionMinFaces, at the target,
// or no longer shrinking by a tenth; one ordinary pass finishes. While the target is far (a quarter of
// the faces still twice the target) a pass keeps a quarter of every region's faces; near it, a pass
// keeps at least half, in the pass's cost bound. Measured against one whole-mesh run (bench/quality
// --large, rms): one pass to twice the target grew it ×10–30 at 1/100 (the interiors collapsed to make
// up for the borders); count-only passes near the target, +3–7 % at 1/10; these rules, within ±1.1 %.
SimplifyResult simplifyInRegions(WedgeMesh* mesh, const SimplifyOptions& options) {
  SimplifyResult result;
  result.initialFaces = result.finalFaces = mesh->faceCount();
  Setup setup;
  result.status = makeSetup(*mesh, options, &setup);
  if (!result.status.ok()) return result;
  // Regions never split a vertex (prepareSimplification): the whole mesh is split into fans here, once.
  result.splitVertices = splitNonManifoldVertices(mesh, edgePartners(*mesh), nullptr);
  const size_t target = targetFaceCount(options, mesh->faceCount());
  result.targetFaces = target;
  SharedProgress progress;
  progress.user = &options.progress;
  progress.planned = double(std::max<size_t>(1, mesh->faceCount() - target));
  size_t pass = 0;
  while (mesh->faceCount() >= kRegionMinFaces && mesh->faceCount() > target && !progress.cancelled) {
    const size_t before = mesh->faceCount();
    // Far from the target a pass may take three quarters of the faces, evenly; near it, half at most,
    // in cost order (regionPass's bound).
    const bool far = before / 4 >= 2 * target;
    const size_t passTarget = far ? (before + 3) / 4 : std::max(target, (before + 1) / 2);
    WedgeMesh next;
    regionPass(*mesh, setup, options, passTarget, !far, pass++, &progress, &next, &result);
    if (!result.status.ok()) return result;
    *mesh = std::move(next);
    if (mesh->faceCount() * 10 > before * 9) break;
  }
  result.stopReason = progress.cancelled ? StopReason::Cancelled : StopReason::TargetReached;
  if (!progress.cancelled && mesh->faceCount() > target) {
    SimplifyOptions last = options;
    last.targetRatio = 0.0;
    last.targetFaces = target;
    last.progress = [&progress](double fraction) {
      return progress.report(0, fraction * double(progress.planned - progress.finished));
    };
    progress.regionDone.assign(1, 0.0);
    SimplifyContext ctx;
    result.status = prepareSimplification(mesh, last, &ctx, &setup);
    if (!result.status.ok()) return result;
    result.stopReason = collapseUntilTarget(ctx, target);
    SimplifyResult counts;
    counts.collapses = ctx.collapses;
    counts.evaluations = ctx.evaluations;
    counts.lowerBounds = ctx.lowerBounds;
    counts.maxError = ctx.worstError;
    counts.rejected = ctx.rejected;
    addCounts(counts, &result);
    result.blocking = ctx.blocking;
    if (ctx.collapses > 0) result.finalError = ctx.lastError;
    finishSimplification(&ctx);
  }
  result.finalFaces = mesh->faceCount();
  result.scale = setup.scale;
  result.attributeWeightScale = setup.rules.weightScale;
  if (result.stopReason == StopReason::Cancelled)
    result.status = Status::failure(StatusCode::Cancelled, "cancelled by the progress callback");
  return result;
}

}  // namespace lodkit::detail

// lodkit/pipeline.h — from an Asset to simplified meshes and LOD chains (the work behind `lodkit`).
//
// Per mesh, all triangle primitives are simplified together as one wedge mesh: the primitive index is
// the face material, so the border between two primitives is a discontinuity that stays closed. The
// attribute schema is the union of the primitives' streams (one group per semantic):
//   NORMAL → Normal(3), TANGENT → Tangent(4), TEXCOORD_n → Texcoord(2), COLOR_n → Color(3|4),
//   WEIGHTS_n → Weight(4), JOINTS_n → Generic(4) with α = 0, morph target t's POSITION/NORMAL/TANGENT
//   deltas → Generic(3), other "_NAME" streams → Generic.
// Joints: the joint indices are carried as floats (exact below 2^24) so that corners with different
// joint sets never become one wedge; α = 0 keeps index arithmetic out of the quadric. An output vertex
// takes JOINTS_n and WEIGHTS_n from its source vertex (IndexedMesh::sourceVertex), so every output
// weight set is one the input had, with its own joints, summing to 1 — never a blend of two joint sets.
// Morph deltas are simplified like any attribute, so targets stay consistent with the base mesh.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "lodkit/asset.h"
#include "lodkit/measure.h"
#include "lodkit/simplify.h"
#include "lodkit/status.h"

namespace lodkit {

// α per attribute kind; a negative value means defaultAttributeWeight(kind).
struct AttributeWeights {
  float normal = -1.0f;
  float color = -1.0f;
  float texcoord = -1.0f;
  float tangent = -1.0f;
  float weight = -1.0f;
  float morph = -1.0f;  // morph target deltas and custom streams (Generic)
};

enum class LodLayout : uint8_t {
  MsftLod,         // level meshes on extra nodes, linked by MSFT_lod + MSFT_screencoverage (Babylon.js)
  Nodes,           // level meshes on extra nodes outside the scene, listed in the host node's extras
  SharedVertices,  // index-only levels over level 0's vertex buffer (Godot); needs Placement::Endpoints
};

// Levels a chain may have (the C ABI's 32 targets, each a level after the original, fit): 10,000 levels
// of a large asset took minutes and gigabytes.
constexpr size_t kMaxLevels = 33;

struct LodOptions {
  // Face-count ratios of the original, one per level, descending; 1 = the original (optimized only).
  std::vector<double> ratios = {1.0, 0.5, 0.25, 0.125, 0.0625};
  // When not empty, levels are made by error bound instead (relative to the mesh's extent, as
  // SimplifyOptions::maxError); ratios is ignored. Level 0 is then the original.
  std::vector<double> errors;
  SimplifyOptions simplify;  // metric, memoryless, volume, placement, ... (targets are set per level)
  AttributeWeights weights;
  LodLayout layout = LodLayout::MsftLod;
  bool optimizeOverdraw = false;  // meshopt_optimizeOverdraw after the vertex-cache pass
  // After each level's last collapse, its attributes are re-solved by least squares against the original
  // (lodkit/attribute_fit.h): 0–21 % lower attribute rms (bunny normals 5–8 %), for about a third more time
  // on a chain (the fit's closest-point queries; bench/README, "Final attribute fit"), hence off by
  // default. Optimal placement only (endpoint placement keeps input vertices); skin joints and weights are
  // never refitted.
  bool attributeFit = false;
  // Samples of the error measure per level and direction: 0 = defaultMeasureSamples (lodkit/measure.h).
  size_t measureSamples = 0;
  // Screen-coverage thresholds: a level is good enough while its measured error projects to at most
  // `pixelTolerance` pixels on a screen `screenHeightPixels` tall (see LevelReport::screenCoverage).
  double pixelTolerance = 1.0;
  double screenHeightPixels = 1080.0;
  // Threads: 0 = every core, 1 = the calling thread. Meshes of an asset are built in parallel (each on
  // one thread) when there are several; one mesh's levels share the threads (region passes of a large
  // level, the levels' measurements). The output is the same for every value.
  unsigned threads = 0;
};

struct LevelReport {
  size_t triangles = 0;
  size_t vertices = 0;
  double targetRatio = 1.0;       // asked for (ratio mode) or achieved (error mode)
  double errorBound = 0.0;        // asked for (error mode), else 0
  double simplifierError = 0.0;   // the core's largest collapse error (relative)
  double rmsError = 0.0;          // measured against the original, input units (lodkit measure)
  double maxError = 0.0;          // measured Hausdorff distance, input units
  double relativeRmsError = 0.0;  // rmsError / bounding-box diagonal
  double rmsUncertainty = 0.0;    // the rms's estimated relative standard error (MeasureResult)
  double acmrBefore = 0.0;        // meshopt_analyzeVertexCache, cache 16, before optimization
  double acmrAfter = 0.0;
  double seconds = 0.0;  // simplification + optimization + measurement of this level
  double simplifySeconds = 0.0;    // of which the core's simplification (lodkit/simplify.h)
  bool attributesFitted = false;   // LodOptions::attributeFit refitted this level
  double fitSeconds = 0.0;         // of which the attribute fit (lodkit/attribute_fit.h)
  // Why the simplifier stopped (simplify.h; level 0 and levels already at their target: TargetReached),
  // the face target it was given (0 for level 0 and error-bound levels) and its vetoes on the way.
  StopReason stopReason = StopReason::TargetReached;
  size_t targetTriangles = 0;
  RejectionCounts rejected;
  std::string stopNote;  // describeStop: why the level missed its target by more than 5 %, else empty
  bool clustered = false;  // SimplifyOptions::allowSloppy: vertex clustering finished the level
  // MSFT_screencoverage value below which the next level takes over (see lod_chain.cpp).
  double screenCoverage = 0.0;
};

struct MeshLods {
  int mesh = -1;                     // index into Asset::meshes
  std::vector<Mesh> levels;          // level 0 first; primitives aligned with the asset mesh's
  std::vector<LevelReport> reports;  // one per level
  double boundingRadius = 0.0;       // of level 0's bounding sphere (centre = bounding-box centre)
  double diagonal = 0.0;             // of level 0's bounding box
};

// Called with (mesh number, mesh count, fraction of that mesh done); return false to cancel. With
// threads, called from one thread at a time, meshes interleaved.
using PipelineProgress = bool (*)(size_t mesh, size_t meshCount, double fraction, void* user);

// Builds the chain of every mesh with triangles. Each level is simplified from the previous one and
// measured against level 0; every level is optimized (vertex cache, optional overdraw, vertex fetch).
// Fails when the asset has no triangles, on a core error (with the mesh named) or on cancellation.
Status buildLods(const Asset& asset, const LodOptions& options, std::vector<MeshLods>* lods,
                 PipelineProgress progress = nullptr, void* progressUser = nullptr);

// The largest fraction of the screen height an object's bounding sphere of `radius` may cover while an
// error of `error` (input units) stays within `pixels` on a screen `screenHeight` pixels tall: the error
// projects to e·H·s / (2R) pixels at screen fraction s, so s ≤ 2Rp / (eH). Clamped to [0, 1]; 1 for no
// error. The chains' switch points, MSFT_screencoverage here and lodkit_level_info.screen_size in the
// C ABI, both come from it.
double screenFractionWithin(double error, double radius, double pixels, double screenHeight);

// Vertices (distinct positions) and wedges (distinct attribute vectors per position) of a mesh's
// triangle primitives as the simplifier sees them (`lodkit info`: wedges per vertex).
Status countWedges(const Mesh& mesh, size_t* vertices, size_t* wedges);

// What the asset renders, as one mesh in world space: for glTF the meshes of the default scene's nodes
// (or every root node when there is no scene) with their world transforms applied (normals by the
// inverse transpose, renormalized); for OBJ/OFF every mesh. LOD nodes that MSFT_lod adds are not in the
// scene, so a chain is measured by its level 0. Empty primitives are dropped.
Mesh flattenScene(const Asset& asset);

// `lodkit measure`: flattens both assets and measures B against A (lodkit/measure.h) over A's
// attribute schema (streams B lacks are compared against neutral values; streams only B has are not
// compared). *layoutSemantics receives each attribute group's semantic, in result order.
MeasureResult measureAssets(const Asset& original, const Asset& simplified, const MeasureOptions& options,
                            std::vector<std::string>* layoutSemantics);

}  // namespace lodkit

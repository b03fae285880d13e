// The final attribute fit (lodkit/attribute_fit.h).
//
// Stages: validate → choose the quadrature rule → project every face's quadrature points on the
// original, summing each face's normal equations → assemble one sparse system over the vertices → solve
// it once per refitted float → constrain and write back.
//
// The least-squares problem. Let x_v ∈ R^w be the refitted attribute floats of simplified vertex v, and
// a(p) the original's attributes interpolated at p's closest point on the original — the pairing the
// error measure uses from the simplified side (measure.cpp). The fit minimizes, over the simplified
// surface S of area A,
//   E(X) = (1/A) ∫_S |Σ_k b_k(p) x_{v_k} − a(p)|² dp  +  λ Σ_v |x_v − x⁰_v|²,
// b(p) the barycentric weights of p in its face (v0, v1, v2) and x⁰ the values the collapses placed.
// Setting ∂E/∂x_v = 0 gives the normal equations
//   (M + λI) X = R + λX⁰,   M_uv = (1/A) ∫ b_u b_v,   R_v = (1/A) ∫ b_v a,
// M the mass matrix of the simplified mesh: symmetric positive definite on the vertices faces use,
// non-zero only where u and v share a face, and the same for every attribute float, so all the floats'
// columns share it. λ (kRegularization × the mean diagonal of M) keeps a vertex no face uses at x⁰;
// M alone is already definite on the others, which it changes by a relative 1e-8 at most. A mass matrix is
// well conditioned (its condition number is bounded by the elements' shape, not the mesh's size), so
// conjugate gradients started from x⁰ converge in tens of iterations.
//
// Quadrature rather than random samples: with random points a vertex sees a few dozen of them and the
// fit follows their noise (measured on bunny00 at 10 %: 4 random samples per vertex and direction made
// normals 1 % worse than no fit, 16 made them 5 % better). A fixed rule is noise-free: the three points
// (2/3, 1/6, 1/6) integrate b_u b_v exactly (Strang–Fix 1973, degree 2), so M is exact and only R is
// approximated; n² points, the centroids of the face's n-fold subdivision, approximate R better on
// coarse faces. Only the simplified-to-original direction is used: the other pairs the original's
// points with the simplified face nearest to them, which across a UV seam that moved is the wrong
// chart's (measured on pirate at 10 %: UV rms 49 % worse with it alone).
//
// Section 4's constraints come last: normals and tangent xyz renormalized, colours and weights clamped
// (and weights renormalized), as after placement. A normal whose least-squares vector is nearly zero
// (opposite normals averaged) has no direction to renormalize and keeps its placed value.
#include "lodkit/attribute_fit.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "lodkit/parallel.h"
#include "surface_projection.h"

namespace lodkit {

namespace {

using detail::ClosestPoint;
using detail::MeasuredMesh;

// λ relative to the mean diagonal of M: it only has to make the rows of unused vertices definite.
constexpr double kRegularization = 1e-8;
// Conjugate gradients stop at this relative residual |r| / |b|, or after kMaxIterations.
constexpr double kSolverTolerance = 1e-7;
constexpr int kMaxIterations = 400;
// A refitted normal or tangent shorter than this (unit vectors were averaged into it) keeps its old value.
constexpr double kMinDirectionLength = 1e-3;
// Faces projected in one task: fixed by the mesh alone (so the result does not depend on threads), many
// enough for every core, long enough that each query's hint (the previous answer) stays near.
constexpr size_t kFacesPerTask = 2048;
constexpr unsigned kMaxSubdivision = 8;  // the largest rule: 8² = 64 points per face

using Rule = std::vector<std::array<double, 3>>;

// The rule for `requested` points per face (see AttributeFitOptions::pointsPerFace).
Rule quadratureRule(unsigned requested) {
  if (requested <= 3)
    return {{2.0 / 3, 1.0 / 6, 1.0 / 6}, {1.0 / 6, 2.0 / 3, 1.0 / 6}, {1.0 / 6, 1.0 / 6, 2.0 / 3}};
  const unsigned n =
      std::min(kMaxSubdivision, std::max(2u, static_cast<unsigned>(std::lround(std::sqrt(requested)))));
  Rule rule;
  for (unsigned i = 0; i < n; ++i) {
    for (unsigned j = 0; i + j < n; ++j) {
      const double u = (i + 1.0 / 3) / n, v = (j + 1.0 / 3) / n;  // the upward sub-triangle's centroid
      rule.push_back({u, v, 1.0 - u - v});
      if (i + j + 1 < n) {
        const double s = (i + 2.0 / 3) / n, t = (j + 2.0 / 3) / n;  // the downward one's
        rule.push_back({s, t, 1.0 - s - t});
      }
    }
  }
  return rule;
}

// Automatic points per face: 3, or the smallest n² that gives minPoints in all.
unsigned automaticPointsPerFace(size_t faces, size_t minPoints) {
  if (3 * faces >= minPoints) return 3;
  const size_t needed = (minPoints + faces - 1) / faces;
  for (unsigned n = 2; n < kMaxSubdivision; ++n)
    if (n * n >= needed) return n * n;
  return kMaxSubdivision * kMaxSubdivision;
}

struct FitContext {
  const MeasuredMesh& original;
  IndexedMesh* mesh;
  const AttributeFitOptions& options;
  std::vector<uint32_t> fittedFloats;   // positions within the attribute vector of the refitted floats
  std::vector<uint32_t> fittedGroupOf;  // the schema group of each refitted float
  Rule rule;
  // Per face: the symmetric 3 × 3 block of A·M (b0b0, b1b1, b2b2, b0b1, b0b2, b1b2), the 3 × w block of
  // A·R (corner-major) and A·∫a² per float (for the rms), each ∫ over the face by the rule.
  std::vector<double> mass, rhs, targetSquares;
  std::vector<double> before, after;  // X⁰ and X, vertex-major, w per vertex
  std::vector<uint8_t> used;          // per vertex: some face with area uses it
  double area = 0.0;
};

size_t fitWidth(const FitContext& context) {
  return context.fittedFloats.size();
}

// Which floats are refitted: every float of every selected group but tangent w.
Status selectFloats(FitContext* context) {
  const AttributeSchema& schema = context->mesh->schema;
  const std::vector<uint8_t>& chosen = context->options.fitGroups;
  if (!chosen.empty() && chosen.size() != schema.groups.size())
    return Status::failure(StatusCode::SizeMismatch, "AttributeFitOptions::fitGroups has " +
                                                         std::to_string(chosen.size()) +
                                                         " entries but the schema has " +
                                                         std::to_string(schema.groups.size()) + " groups");
  for (size_t group = 0; group < schema.groups.size(); ++group) {
    if (!chosen.empty() && chosen[group] == 0) continue;
    const AttributeGroup& g = schema.groups[group];
    const uint32_t count = g.kind == AttributeKind::Tangent ? std::min<uint32_t>(g.width, 3) : g.width;
    for (uint32_t k = 0; k < count; ++k) {
      context->fittedFloats.push_back(schema.offsetOf(group) + k);
      context->fittedGroupOf.push_back(static_cast<uint32_t>(group));
    }
  }
  return Status::success();
}

const float* cornerPosition(const IndexedMesh& mesh, size_t face, int corner) {
  return &mesh.positions[3 * static_cast<size_t>(mesh.indices[3 * face + corner])];
}

double faceArea(const IndexedMesh& mesh, size_t face) {
  const float* a = cornerPosition(mesh, face, 0);
  const float* b = cornerPosition(mesh, face, 1);
  const float* c = cornerPosition(mesh, face, 2);
  const double u[3] = {double(b[0]) - a[0], double(b[1]) - a[1], double(b[2]) - a[2]};
  const double v[3] = {double(c[0]) - a[0], double(c[1]) - a[1], double(c[2]) - a[2]};
  const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  return 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
}

// Faces with area, in the order of their centroids along the Morton curve: consecutive faces are near,
// so each query's hint (the previous answer) is too.
std::vector<uint32_t> orderFaces(const FitContext& context, const std::vector<double>& areas) {
  const IndexedMesh& mesh = *context.mesh;
  std::vector<std::pair<uint64_t, uint32_t>> keyed;
  for (size_t f = 0; f < areas.size(); ++f) {
    if (!(areas[f] > 0.0)) continue;
    double centroid[3];
    for (int k = 0; k < 3; ++k)
      centroid[k] = (double(cornerPosition(mesh, f, 0)[k]) + cornerPosition(mesh, f, 1)[k] +
                     cornerPosition(mesh, f, 2)[k]) /
                    3.0;
    keyed.push_back({detail::mortonCode(centroid, context.original), static_cast<uint32_t>(f)});
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<uint32_t> order(keyed.size());
  for (size_t i = 0; i < keyed.size(); ++i) order[i] = keyed[i].second;
  return order;
}

// Projects the rule's points of faces order[first, last) and sums their normal equations into the
// faces' slots (each face's own, so tasks never share one).
void projectFaces(FitContext* context, const std::vector<uint32_t>& order, const std::vector<double>& areas,
                  size_t first, size_t last) {
  const IndexedMesh& mesh = *context->mesh;
  const IndexedMesh& original = *context->original.mesh;
  const size_t width = fitWidth(*context);
  const uint32_t totalWidth = original.schema.totalWidth();
  const double pointWeight = 1.0 / static_cast<double>(context->rule.size());
  std::vector<double> values(totalWidth);
  uint32_t hintSlot = 0;
  for (size_t i = first; i < last; ++i) {
    const uint32_t face = order[i];
    const double weight = areas[face] * pointWeight;
    double* mass = &context->mass[6 * static_cast<size_t>(face)];
    double* rhs = &context->rhs[3 * width * face];
    double* squares = &context->targetSquares[width * face];
    for (const std::array<double, 3>& b : context->rule) {
      double point[3];
      for (int k = 0; k < 3; ++k)
        point[k] = b[0] * cornerPosition(mesh, face, 0)[k] + b[1] * cornerPosition(mesh, face, 1)[k] +
                   b[2] * cornerPosition(mesh, face, 2)[k];
      const ClosestPoint closest = detail::findClosestPoint(context->original.bvh, point, hintSlot);
      hintSlot = closest.slot;
      detail::interpolateAttributes(original, closest.face, closest.barycentric, totalWidth, values.data());
      mass[0] += weight * b[0] * b[0];
      mass[1] += weight * b[1] * b[1];
      mass[2] += weight * b[2] * b[2];
      mass[3] += weight * b[0] * b[1];
      mass[4] += weight * b[0] * b[2];
      mass[5] += weight * b[1] * b[2];
      for (size_t j = 0; j < width; ++j) {
        const double target = values[context->fittedFloats[j]];
        for (int corner = 0; corner < 3; ++corner) rhs[corner * width + j] += weight * b[corner] * target;
        squares[j] += weight * target * target;
      }
    }
  }
}

void projectAll(FitContext* context) {
  const IndexedMesh& mesh = *context->mesh;
  const size_t faces = mesh.indices.size() / 3;
  const size_t width = fitWidth(*context);
  std::vector<double> areas(faces);
  for (size_t f = 0; f < faces; ++f) areas[f] = faceArea(mesh, f);
  for (double area : areas) context->area += area;
  const std::vector<uint32_t> order = orderFaces(*context, areas);
  context->mass.assign(6 * faces, 0.0);
  context->rhs.assign(3 * width * faces, 0.0);
  context->targetSquares.assign(width * faces, 0.0);
  const size_t tasks = (order.size() + kFacesPerTask - 1) / kFacesPerTask;
  parallelFor(tasks, context->options.threads, [&](size_t task) {
    projectFaces(context, order, areas, task * kFacesPerTask,
                 std::min(order.size(), (task + 1) * kFacesPerTask));
  });
}

// (1/A) ∫ |Σ_k b_k x_{v_k} − a|² per refitted float for the values x (vertex-major): per face
// xᵀ M_f x − 2 xᵀ R_f + ∫a², from the per-face sums.
std::vector<double> squaredErrors(const FitContext& context, const std::vector<double>& x) {
  const size_t width = fitWidth(context);
  const size_t faces = context.mesh->indices.size() / 3;
  std::vector<double> errors(width, 0.0);
  for (size_t f = 0; f < faces; ++f) {
    const double* m = &context.mass[6 * f];
    const double* r = &context.rhs[3 * width * f];
    const uint32_t* corners = &context.mesh->indices[3 * f];
    for (size_t j = 0; j < width; ++j) {
      const double x0 = x[corners[0] * width + j], x1 = x[corners[1] * width + j],
                   x2 = x[corners[2] * width + j];
      const double quadratic = m[0] * x0 * x0 + m[1] * x1 * x1 + m[2] * x2 * x2 +
                               2.0 * (m[3] * x0 * x1 + m[4] * x0 * x2 + m[5] * x1 * x2);
      const double linear = r[j] * x0 + r[width + j] * x1 + r[2 * width + j] * x2;
      errors[j] += quadratic - 2.0 * linear + context.targetSquares[width * f + j];
    }
  }
  for (double& error : errors) error /= context.area;
  return errors;
}

// (M + λI) X = R + λX⁰, solved float by float from context->before into context->after; returns the
// conjugate-gradient iterations.
size_t solveSystem(FitContext* context) {
  const IndexedMesh& mesh = *context->mesh;
  const size_t width = fitWidth(*context);
  const size_t vertices = mesh.vertexCount();
  const size_t faces = mesh.indices.size() / 3;
  constexpr int kSlot[3][3] = {{0, 3, 4}, {3, 1, 5}, {4, 5, 2}};  // the mass slot of corners (i, k)
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(9 * faces + vertices);
  std::vector<double> rhs(vertices * width, 0.0), diagonal(vertices, 0.0);
  const double scale = 1.0 / context->area;
  for (size_t f = 0; f < faces; ++f) {
    const double* m = &context->mass[6 * f];
    if (m[0] == 0.0) continue;  // no area, no points
    for (int i = 0; i < 3; ++i) {
      const uint32_t u = mesh.indices[3 * f + i];
      diagonal[u] += scale * m[i];
      for (int k = 0; k < 3; ++k)
        entries.emplace_back(static_cast<int>(u), static_cast<int>(mesh.indices[3 * f + k]),
                             scale * m[kSlot[i][k]]);
      for (size_t j = 0; j < width; ++j)
        rhs[u * width + j] += scale * context->rhs[3 * width * f + i * width + j];
    }
  }
  double diagonalSum = 0.0;
  size_t usedCount = 0;
  context->used.assign(vertices, 0);
  for (size_t v = 0; v < vertices; ++v) {
    if (!(diagonal[v] > 0.0)) continue;
    context->used[v] = 1;
    diagonalSum += diagonal[v];
    ++usedCount;
  }
  context->after = context->before;
  if (usedCount == 0) return 0;
  const double lambda = kRegularization * diagonalSum / static_cast<double>(usedCount);
  for (size_t v = 0; v < vertices; ++v)
    entries.emplace_back(static_cast<int>(v), static_cast<int>(v), lambda);
  const auto n = static_cast<Eigen::Index>(vertices);
  Eigen::SparseMatrix<double> matrix(n, n);
  matrix.setFromTriplets(entries.begin(), entries.end());
  std::vector<Eigen::Triplet<double>>().swap(entries);
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> solver;
  solver.setTolerance(kSolverTolerance);
  solver.setMaxIterations(kMaxIterations);
  solver.compute(matrix);
  size_t iterations = 0;
  Eigen::VectorXd guess(n), column(n);
  for (size_t j = 0; j < width; ++j) {
    for (size_t v = 0; v < vertices; ++v) {
      const double start = context->before[v * width + j];
      guess(static_cast<Eigen::Index>(v)) = start;
      column(static_cast<Eigen::Index>(v)) = rhs[v * width + j] + lambda * start;
    }
    const Eigen::VectorXd solution = solver.solveWithGuess(column, guess);
    iterations += static_cast<size_t>(solver.iterations());
    for (size_t v = 0; v < vertices; ++v)
      if (context->used[v]) context->after[v * width + j] = solution(static_cast<Eigen::Index>(v));
  }
  return iterations;
}

// Section 4's constraints on each refitted group of each used vertex, then the floats stored.
void writeBack(FitContext* context) {
  IndexedMesh& mesh = *context->mesh;
  const AttributeSchema& schema = mesh.schema;
  const size_t width = fitWidth(*context);
  const uint32_t totalWidth = schema.totalWidth();
  std::vector<double> values;
  for (size_t v = 0; v < mesh.vertexCount(); ++v) {
    if (!context->used[v]) continue;
    float* stored = &mesh.attributes[v * totalWidth];
    for (size_t first = 0; first < width;) {
      const uint32_t group = context->fittedGroupOf[first];
      size_t end = first;
      while (end < width && context->fittedGroupOf[end] == group) ++end;
      const AttributeGroup& g = schema.groups[group];
      const uint32_t offset = schema.offsetOf(group);
      values.assign(stored + offset, stored + offset + g.width);
      double length2 = 0.0;
      for (size_t j = first; j < end; ++j) {
        values[context->fittedFloats[j] - offset] = context->after[v * width + j];
        length2 += context->after[v * width + j] * context->after[v * width + j];
      }
      first = end;
      const bool direction = g.kind == AttributeKind::Normal || g.kind == AttributeKind::Tangent;
      if (direction && !(length2 >= kMinDirectionLength * kMinDirectionLength)) continue;
      constrainAttributeValues({g}, values.data());
      for (uint32_t k = 0; k < g.width; ++k) stored[offset + k] = static_cast<float>(values[k]);
    }
  }
}

std::vector<double> groupRms(const FitContext& context, const std::vector<double>& floatErrors) {
  std::vector<double> rms(context.mesh->schema.groups.size(), 0.0);
  for (size_t j = 0; j < floatErrors.size(); ++j)
    rms[context.fittedGroupOf[j]] += std::max(0.0, floatErrors[j]);
  for (double& value : rms) value = std::sqrt(value);
  return rms;
}

}  // namespace

AttributeFitResult fitAttributes(const MeasureReference& original, IndexedMesh* simplified,
                                 const AttributeFitOptions& options) {
  AttributeFitResult result;
  result.status = detail::validateMesh(*simplified, "simplified");
  if (result.status.ok())
    result.status = detail::validateSchemas(original.measured.mesh->schema, simplified->schema);
  FitContext context{original.measured, simplified, options, {}, {}, {}, {}, {}, {}, {}, {}, {}, 0.0};
  if (result.status.ok()) result.status = selectFloats(&context);
  if (!result.status.ok()) return result;
  const size_t faces = simplified->indices.size() / 3;
  result.pointsPerFace =
      options.pointsPerFace ? options.pointsPerFace : automaticPointsPerFace(faces, options.minPoints);
  context.rule = quadratureRule(result.pointsPerFace);
  result.pointsPerFace = static_cast<unsigned>(context.rule.size());
  result.rmsBefore.assign(simplified->schema.groups.size(), 0.0);
  result.rmsAfter = result.rmsBefore;
  const size_t width = fitWidth(context);
  if (width == 0) return result;
  projectAll(&context);
  if (!(context.area > 0.0)) return result;  // no surface, nothing to fit: the values stay
  const size_t vertices = simplified->vertexCount();
  const uint32_t totalWidth = simplified->schema.totalWidth();
  context.before.resize(vertices * width);
  for (size_t v = 0; v < vertices; ++v)
    for (size_t j = 0; j < width; ++j)
      context.before[v * width + j] = simplified->attributes[v * totalWidth + context.fittedFloats[j]];
  result.iterations = solveSystem(&context);
  result.rmsBefore = groupRms(context, squaredErrors(context, context.before));
  result.rmsAfter = groupRms(context, squaredErrors(context, context.after));
  writeBack(&context);
  size_t pointFaces = 0;
  for (size_t f = 0; f < faces; ++f) pointFaces += context.mass[6 * f] > 0.0;
  result.points = pointFaces * context.rule.size();
  result.fittedVertices = static_cast<size_t>(std::count(context.used.begin(), context.used.end(), 1));
  return result;
}

AttributeFitResult fitAttributes(const IndexedMesh& original, IndexedMesh* simplified,
                                 const AttributeFitOptions& options) {
  std::shared_ptr<const MeasureReference> reference;
  AttributeFitResult result;
  result.status = prepareMeasureReference(original, &reference);
  if (!result.status.ok()) return result;
  return fitAttributes(*reference, simplified, options);
}

}  // namespace lodkit

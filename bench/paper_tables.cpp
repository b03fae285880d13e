// paper_tables — Hoppe 1999, section 7, reproduced with LODkit (issue 3, part 3). A program, not a test.
//
//   Table 2: a 200×200-vertex planar grid (2·199² = 79,202 faces, the paper's Figure 3) coloured from an
//            image, simplified to 1,000 faces with every combination of {new Q, memoryless, volume},
//            colour weight α = 1; rms and max colour error.
//   Table 3: bunny00 coloured by projecting the image along z, simplified to 1,500 faces, α = 0.1;
//            geometric rms (relative to the bounding-box diagonal) and colour rms.
//   Figures 9/10: error against face count for GH98, the new scheme and meshopt_simplify 0.18
//            (geometry only; the kept vertices keep their colours), as CSV and SVG.
//   Sweeps (part 5): colour weight α and SimplifyOptions::maxNormalRotationDeg on both meshes.
//
// Every error comes from lodkit::measureDeviation (both directions, seeded sampling), so the figures are
// deterministic for a given image and sample count.
//
// usage: paper_tables [IMAGE.png] [--out DIR] [--samples N] [--data DIR] [--skip-curves] [--skip-sweeps]
//                     [--only-sweeps] [--boundary-weight W]
//        paper_tables [IMAGE.png] --write-grid FILE.obj   (the Table 2 grid as an OBJ with vertex colours,
//                                                         for bench/meshopt_comparison.mjs)
//        paper_tables --sweep-obj FILE.obj [--only-obj-sweeps]  (part 5: per-group α and fold-over
//                                                         threshold on an OBJ with normals / UVs)
#define STB_IMAGE_IMPLEMENTATION
#include <meshoptimizer.h>
#include <stb/stb_image.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "lodkit/measure.h"
#include "lodkit/simplify.h"
#include "lodkit/wedge_mesh.h"
#include "mesh_files.h"

namespace {

using namespace lodkit;

// An RGB image with float channels in [0, 1], sampled bilinearly with clamped edges.
struct Image {
  int width = 0, height = 0;
  std::vector<float> rgb;
  std::string description;

  void sample(double u, double v, float* out) const {
    const double x = std::clamp(u, 0.0, 1.0) * (width - 1), y = std::clamp(v, 0.0, 1.0) * (height - 1);
    const int x0 = std::min(int(x), width - 2), y0 = std::min(int(y), height - 2);
    const double fx = x - x0, fy = y - y0;
    for (int c = 0; c < 3; ++c) {
      auto at = [&](int i, int j) { return double(rgb[(size_t(j) * width + i) * 3 + c]); };
      const double top = at(x0, y0) * (1 - fx) + at(x0 + 1, y0) * fx;
      const double bottom = at(x0, y0 + 1) * (1 - fx) + at(x0 + 1, y0 + 1) * fx;
      out[c] = float(top * (1 - fy) + bottom * fy);
    }
  }
};

// Loads a PNG; when that fails, a procedural image with detail at several scales (so a fresh clone
// without ../shared/data still runs; its figures are not comparable with the paper's).
Image loadImage(const std::string& path) {
  Image image;
  int channels = 0;
  unsigned char* pixels = stbi_load(path.c_str(), &image.width, &image.height, &channels, 3);
  if (pixels && image.width >= 2 && image.height >= 2) {
    image.rgb.resize(size_t(image.width) * image.height * 3);
    for (size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = pixels[i] / 255.0f;
    image.description = path + " (" + std::to_string(image.width) + "x" + std::to_string(image.height) + ")";
    stbi_image_free(pixels);
    return image;
  }
  if (pixels) stbi_image_free(pixels);
  image.width = image.height = 512;
  image.rgb.resize(size_t(512) * 512 * 3);
  for (int j = 0; j < 512; ++j)
    for (int i = 0; i < 512; ++i) {
      const double x = i / 511.0, y = j / 511.0;
      const double r = std::hypot(x - 0.4, y - 0.55);
      float* p = &image.rgb[(size_t(j) * 512 + i) * 3];
      p[0] = float(0.5 + 0.5 * std::sin(40 * r) * std::exp(-3 * r));
      p[1] = float(0.5 + 0.25 * std::sin(9 * x + 4 * y) + 0.2 * std::sin(31 * x * y));
      p[2] = float(std::clamp(0.5 + 0.45 * std::cos(17 * y - 6 * x * x), 0.0, 1.0));
    }
  image.description =
      "PROCEDURAL colour image (could not read " + path + "); figures are not comparable with the paper's";
  return image;
}

// The paper's Figure 3 grid: n × n vertices on the unit square, each coloured by the image.
IndexedMesh colouredGrid(const Image& image, int n) {
  IndexedMesh mesh;
  mesh.schema.groups.push_back(makeAttributeGroup(AttributeKind::Color, 3));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const float u = float(i) / float(n - 1), v = float(j) / float(n - 1);
      mesh.positions.insert(mesh.positions.end(), {u, v, 0.0f});
      float colour[3];
      image.sample(u, 1.0 - v, colour);  // image rows run downwards
      mesh.attributes.insert(mesh.attributes.end(), colour, colour + 3);
    }
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const uint32_t a = uint32_t(j * n + i), b = a + 1, c = a + uint32_t(n), d = c + 1;
      mesh.indices.insert(mesh.indices.end(), {a, b, d, a, d, c});
    }
  return mesh;
}

// Colours a mesh by projecting the image along z onto its bounding box in x and y.
void projectImage(const Image& image, IndexedMesh* mesh) {
  float lo[3] = {FLT_MAX, FLT_MAX, FLT_MAX}, hi[3] = {-FLT_MAX, -FLT_MAX, -FLT_MAX};
  for (size_t v = 0; v < mesh->vertexCount(); ++v)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], mesh->positions[3 * v + k]);
      hi[k] = std::max(hi[k], mesh->positions[3 * v + k]);
    }
  mesh->schema.groups = {makeAttributeGroup(AttributeKind::Color, 3)};
  mesh->attributes.resize(mesh->vertexCount() * 3);
  for (size_t v = 0; v < mesh->vertexCount(); ++v) {
    const double u = (mesh->positions[3 * v] - lo[0]) / (hi[0] - lo[0]);
    const double w = (mesh->positions[3 * v + 1] - lo[1]) / (hi[1] - lo[1]);
    image.sample(u, 1.0 - w, &mesh->attributes[3 * v]);
  }
}

// Colours a mesh by a smooth function of position (low frequency, like skin tones on the paper's head).
void smoothColours(IndexedMesh* mesh) {
  float lo[3] = {FLT_MAX, FLT_MAX, FLT_MAX}, hi[3] = {-FLT_MAX, -FLT_MAX, -FLT_MAX};
  for (size_t v = 0; v < mesh->vertexCount(); ++v)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], mesh->positions[3 * v + k]);
      hi[k] = std::max(hi[k], mesh->positions[3 * v + k]);
    }
  mesh->schema.groups = {makeAttributeGroup(AttributeKind::Color, 3)};
  mesh->attributes.resize(mesh->vertexCount() * 3);
  for (size_t v = 0; v < mesh->vertexCount(); ++v) {
    double p[3];
    for (int k = 0; k < 3; ++k) p[k] = (mesh->positions[3 * v + k] - lo[k]) / (hi[k] - lo[k]);
    float* c = &mesh->attributes[3 * v];
    c[0] = float(0.5 + 0.4 * std::sin(6.0 * p[0] + 2.0 * p[1]));
    c[1] = float(0.5 + 0.4 * std::sin(5.0 * p[1] - 3.0 * p[2]));
    c[2] = float(0.5 + 0.4 * std::cos(4.0 * p[2] + 3.0 * p[0]));
  }
}

struct Outcome {
  bool ok = false;
  size_t faces = 0;
  double relativeRms = 0, colourRms = 0, colourMax = 0;
  std::string error;
};

Outcome measure(const IndexedMesh& original, const IndexedMesh& simplified, size_t samples) {
  Outcome outcome;
  MeasureOptions options;
  options.samples = samples;
  MeasureResult result = measureDeviation(original, simplified, options);
  if (!result.status.ok()) {
    outcome.error = result.status.message;
    return outcome;
  }
  outcome.ok = true;
  outcome.faces = simplified.indices.size() / 3;
  outcome.relativeRms = result.relativeRmsDistance;
  if (!result.attributes.empty()) {
    outcome.colourRms = result.attributes[0].rms;
    outcome.colourMax = result.attributes[0].max;
  }
  return outcome;
}

Outcome runLodkit(const IndexedMesh& original, SimplifyOptions options, size_t samples) {
  WedgeMesh mesh;
  Status built = buildWedgeMesh(viewOf(original), WeldOptions{}, &mesh, nullptr);
  Outcome outcome;
  if (!built.ok()) {
    outcome.error = built.message;
    return outcome;
  }
  SimplifyResult result = simplify(&mesh, options);
  if (!result.status.ok()) {
    outcome.error = result.status.message;
    return outcome;
  }
  IndexedMesh simplified;
  toIndexedMesh(mesh, &simplified);
  return measure(original, simplified, samples);
}

// meshopt_simplify 0.18 (geometry only; target error unbounded so the face count decides). The kept
// vertices are input vertices and keep their colours.
Outcome runMeshopt(const IndexedMesh& original, size_t targetFaces, size_t samples) {
  std::vector<unsigned int> indices(original.indices.size());
  indices.resize(meshopt_simplify(indices.data(), original.indices.data(), original.indices.size(),
                                  original.positions.data(), original.vertexCount(), 12, targetFaces * 3,
                                  FLT_MAX, 0, nullptr));
  IndexedMesh simplified = original;
  simplified.indices = indices;
  return measure(original, simplified, samples);
}

// SimplifyOptions::boundaryWeight for every run (--boundary-weight; default the library's).
double gBoundaryWeight = SimplifyOptions{}.boundaryWeight;

SimplifyOptions optionsFor(Metric metric, bool memoryless, bool volume, size_t faces, float alpha) {
  SimplifyOptions options;
  options.boundaryWeight = gBoundaryWeight;
  options.metric = metric;
  options.memoryless = memoryless;
  options.preserveVolume = volume;
  options.targetFaces = faces;
  options.attributeWeights = {alpha};
  return options;
}

const char* mark(bool on) {
  return on ? "  x " : "    ";
}

void printTable2(const IndexedMesh& grid, size_t samples) {
  // The paper's Table 2 rows in the same order (new Q, memoryless, volume): rms, max.
  const double paper[8][2] = {{0.086, 0.57}, {0.087, 0.61}, {0.082, 0.57}, {0.082, 0.54},
                              {0.068, 0.48}, {0.068, 0.76}, {0.071, 0.59}, {0.054, 0.33}};
  std::printf("\nTable 2: planar grid, %zu faces -> 1,000 faces, colour weight 1\n", grid.indices.size() / 3);
  std::printf("| new Q | memoryless | volume | faces | rms colour | max colour | paper rms | paper max |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (int row = 0; row < 8; ++row) {
    const bool newQ = row & 4, memoryless = row & 2, volume = row & 1;
    Outcome o = runLodkit(
        grid, optionsFor(newQ ? Metric::Hoppe99 : Metric::GH98, memoryless, volume, 1000, 1.0f), samples);
    if (!o.ok) {
      std::printf("|%s|%s|%s| failed: %s |\n", mark(newQ), mark(memoryless), mark(volume), o.error.c_str());
      continue;
    }
    std::printf("|%s|%s|%s| %zu | %.4f | %.3f | %.3f | %.2f |\n", mark(newQ), mark(memoryless), mark(volume),
                o.faces, o.colourRms, o.colourMax, paper[row][0], paper[row][1]);
  }
  Outcome m = runMeshopt(grid, 1000, samples);
  if (m.ok)
    std::printf("| meshopt_simplify 0.18 (geometry only) | | | %zu | %.4f | %.3f | | |\n", m.faces,
                m.colourRms, m.colourMax);
}

void printTable3(const IndexedMesh& bunny, const char* colouring, size_t samples) {
  // The paper's Table 3 (head model; its row order is new Q, volume, memoryless): geometry, colour.
  const double paper[8][2] = {{0.00135, 0.035}, {0.00113, 0.035}, {0.00091, 0.029}, {0.00089, 0.029},
                              {0.00167, 0.035}, {0.00127, 0.035}, {0.00109, 0.027}, {0.00099, 0.027}};
  std::printf("\nTable 3: bunny00 coloured by %s, %zu faces -> 1,500 faces, colour weight 0.1\n", colouring,
              bunny.indices.size() / 3);
  std::printf(
      "(geometric rms relative to the bounding-box diagonal; the paper's figures are for its head model)\n");
  std::printf(
      "| new Q | volume | memoryless | faces | rms geometry | rms colour | paper geometry | paper colour "
      "|\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (int row = 0; row < 8; ++row) {
    const bool newQ = row & 4, volume = row & 2, memoryless = row & 1;
    Outcome o = runLodkit(
        bunny, optionsFor(newQ ? Metric::Hoppe99 : Metric::GH98, memoryless, volume, 1500, 0.1f), samples);
    if (!o.ok) {
      std::printf("|%s|%s|%s| failed: %s |\n", mark(newQ), mark(volume), mark(memoryless), o.error.c_str());
      continue;
    }
    std::printf("|%s|%s|%s| %zu | %.6f | %.4f | %.5f | %.3f |\n", mark(newQ), mark(volume), mark(memoryless),
                o.faces, o.relativeRms, o.colourRms, paper[row][0], paper[row][1]);
  }
  Outcome m = runMeshopt(bunny, 1500, samples);
  if (m.ok)
    std::printf("| meshopt_simplify 0.18 (geometry only) | | | %zu | %.6f | %.4f | | |\n", m.faces,
                m.relativeRms, m.colourRms);
}

struct Series {
  std::string name, colour;
  std::vector<double> x, y;
};

// A log–log line plot with axes, decade grid lines and a legend.
void writeSvg(const std::string& path, const std::string& title, const std::string& yLabel,
              const std::vector<Series>& series) {
  const double W = 640, H = 420, left = 80, right = 170, top = 40, bottom = 60;
  double xlo = 1e300, xhi = 0, ylo = 1e300, yhi = 0;
  for (const Series& s : series)
    for (size_t i = 0; i < s.x.size(); ++i)
      if (s.y[i] > 0) {
        xlo = std::min(xlo, s.x[i]), xhi = std::max(xhi, s.x[i]);
        ylo = std::min(ylo, s.y[i]), yhi = std::max(yhi, s.y[i]);
      }
  if (xhi <= 0) return;
  const double lx0 = std::floor(std::log10(xlo)), lx1 = std::ceil(std::log10(xhi));
  const double ly0 = std::floor(std::log10(ylo)), ly1 = std::max(std::ceil(std::log10(yhi)), ly0 + 1);
  auto px = [&](double x) { return left + (std::log10(x) - lx0) / (lx1 - lx0) * (W - left - right); };
  auto py = [&](double y) { return H - bottom - (std::log10(y) - ly0) / (ly1 - ly0) * (H - top - bottom); };
  std::ofstream svg(path);
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" "
         "fill=\"white\"/>\n";
  svg << "<text x=\"" << W / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">" << title
      << "</text>\n";
  for (double d = lx0; d <= lx1; ++d) {
    const double x = px(std::pow(10.0, d));
    svg << "<line x1=\"" << x << "\" y1=\"" << top << "\" x2=\"" << x << "\" y2=\"" << H - bottom
        << "\" stroke=\"#ddd\"/><text x=\"" << x << "\" y=\"" << H - bottom + 16
        << "\" text-anchor=\"middle\">1e" << int(d) << "</text>\n";
  }
  for (double d = ly0; d <= ly1; ++d) {
    const double y = py(std::pow(10.0, d));
    svg << "<line x1=\"" << left << "\" y1=\"" << y << "\" x2=\"" << W - right << "\" y2=\"" << y
        << "\" stroke=\"#ddd\"/><text x=\"" << left - 6 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">1e"
        << int(d) << "</text>\n";
  }
  svg << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << W - left - right << "\" height=\""
      << H - top - bottom << "\" fill=\"none\" stroke=\"black\"/>\n";
  svg << "<text x=\"" << (left + W - right) / 2 << "\" y=\"" << H - 20
      << "\" text-anchor=\"middle\">number of faces</text>\n";
  svg << "<text transform=\"translate(20," << (top + H - bottom) / 2
      << ") rotate(-90)\" text-anchor=\"middle\">" << yLabel << "</text>\n";
  for (size_t k = 0; k < series.size(); ++k) {
    const Series& s = series[k];
    svg << "<polyline fill=\"none\" stroke-width=\"2\" stroke=\"" << s.colour << "\" points=\"";
    for (size_t i = 0; i < s.x.size(); ++i)
      if (s.y[i] > 0) svg << px(s.x[i]) << "," << py(s.y[i]) << " ";
    svg << "\"/>\n";
    for (size_t i = 0; i < s.x.size(); ++i)
      if (s.y[i] > 0)
        svg << "<circle r=\"3\" fill=\"" << s.colour << "\" cx=\"" << px(s.x[i]) << "\" cy=\"" << py(s.y[i])
            << "\"/>\n";
    const double ly = top + 20 + 20 * double(k);
    svg << "<line x1=\"" << W - right + 12 << "\" y1=\"" << ly << "\" x2=\"" << W - right + 36 << "\" y2=\""
        << ly << "\" stroke-width=\"2\" stroke=\"" << s.colour << "\"/><text x=\"" << W - right + 42
        << "\" y=\"" << ly + 4 << "\">" << s.name << "</text>\n";
  }
  svg << "</svg>\n";
}

// Figures 9/10: one CSV row per (method, target) and one SVG per plotted quantity.
void writeCurves(const std::string& name, const IndexedMesh& mesh, float alpha, size_t samples,
                 const std::string& folder, bool plotGeometry) {
  const size_t targets[] = {100, 200, 500, 1000, 2000, 5000, 10000, 20000, 50000};
  const char* methods[] = {"GH98", "new scheme", "meshopt 0.18"};
  const char* colours[] = {"#d62728", "#1f77b4", "#2ca02c"};
  std::ofstream csv(folder + "/" + name + ".csv");
  csv << "method,target_faces,faces,relative_rms_geometry,rms_colour,max_colour\n";
  std::vector<Series> colourRms(3), colourMax(3), geometry(3);
  for (int m = 0; m < 3; ++m) {
    colourRms[m].name = colourMax[m].name = geometry[m].name = methods[m];
    colourRms[m].colour = colourMax[m].colour = geometry[m].colour = colours[m];
    for (size_t target : targets) {
      if (target >= mesh.indices.size() / 3) continue;
      Outcome o = m == 2 ? runMeshopt(mesh, target, samples)
                         : runLodkit(mesh,
                                     m == 0 ? optionsFor(Metric::GH98, false, false, target, alpha)
                                            : optionsFor(Metric::Hoppe99, true, true, target, alpha),
                                     samples);
      if (!o.ok) {
        std::printf("  %s %s %zu: failed: %s\n", name.c_str(), methods[m], target, o.error.c_str());
        continue;
      }
      char line[256];
      std::snprintf(line, sizeof line, "%s,%zu,%zu,%.8g,%.8g,%.8g\n", methods[m], target, o.faces,
                    o.relativeRms, o.colourRms, o.colourMax);
      csv << line;
      colourRms[m].x.push_back(double(o.faces)), colourRms[m].y.push_back(o.colourRms);
      colourMax[m].x.push_back(double(o.faces)), colourMax[m].y.push_back(o.colourMax);
      geometry[m].x.push_back(double(o.faces)), geometry[m].y.push_back(o.relativeRms);
    }
  }
  writeSvg(folder + "/" + name + "_rms_colour.svg", name + ": rms colour error", "rms colour error",
           colourRms);
  writeSvg(folder + "/" + name + "_max_colour.svg", name + ": max colour error", "max colour error",
           colourMax);
  if (plotGeometry)
    writeSvg(folder + "/" + name + "_rms_geometry.svg", name + ": rms geometric error / diagonal",
             "rms distance / diagonal", geometry);
  std::printf("wrote %s/%s.csv and its SVG plots\n", folder.c_str(), name.c_str());
}

// Part 5: the colour weight α and the fold-over threshold, each varied with the rest at defaults.
void printSweeps(const IndexedMesh& grid, const IndexedMesh& bunny, size_t samples) {
  std::printf("\nSweep: colour weight alpha (new scheme; grid at 1,000 faces, bunny at 1,500)\n");
  std::printf(
      "| alpha | grid rms geometry / diagonal | grid rms colour | bunny rms geometry | bunny rms colour |\n");
  std::printf("|---|---|---|---|---|\n");
  for (float alpha : {0.01f, 0.03f, 0.1f, 0.3f, 1.0f, 3.0f}) {
    Outcome g = runLodkit(grid, optionsFor(Metric::Hoppe99, true, true, 1000, alpha), samples);
    Outcome b = runLodkit(bunny, optionsFor(Metric::Hoppe99, true, true, 1500, alpha), samples);
    std::printf("| %.2f | %.6f | %.4f | %.6f | %.4f |\n", alpha, g.relativeRms, g.colourRms, b.relativeRms,
                b.colourRms);
  }
  // The boundary edge quadric (section 5) against the colour term: on the planar grid it is the only
  // thing keeping the square's outline in place.
  std::printf("\nSweep: boundaryWeight (new scheme; grid alpha 1 at 1,000 faces)\n");
  std::printf("| boundaryWeight | grid rms geometry / diagonal | grid rms colour |\n|---|---|---|\n");
  for (double weight : {1.0, 10.0, 100.0, 1000.0}) {
    SimplifyOptions options = optionsFor(Metric::Hoppe99, true, true, 1000, 1.0f);
    options.boundaryWeight = weight;
    Outcome g = runLodkit(grid, options, samples);
    std::printf("| %.0f | %.6f | %.4f |\n", weight, g.relativeRms, g.colourRms);
  }
  std::printf(
      "\nSweep: maxNormalRotationDeg (new scheme; grid alpha 1 at 1,000 faces, bunny alpha 0.1 at 1,500)\n");
  std::printf(
      "| max rotation | grid faces | grid rms colour | bunny faces | bunny rms geometry | bunny rms colour "
      "|\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (double degrees : {15.0, 30.0, 45.0, 60.0, 90.0, 120.0, 180.0}) {
    SimplifyOptions gridOptions = optionsFor(Metric::Hoppe99, true, true, 1000, 1.0f);
    SimplifyOptions bunnyOptions = optionsFor(Metric::Hoppe99, true, true, 1500, 0.1f);
    gridOptions.maxNormalRotationDeg = bunnyOptions.maxNormalRotationDeg = degrees;
    Outcome g = runLodkit(grid, gridOptions, samples);
    Outcome b = runLodkit(bunny, bunnyOptions, samples);
    std::printf("| %.0f | %zu | %.4f | %zu | %.6f | %.4f |\n", degrees, g.faces, g.colourRms, b.faces,
                b.relativeRms, b.colourRms);
  }
}

struct Deviations {
  bool ok = false;
  size_t faces = 0;
  double relativeRms = 0;
  std::vector<double> attributeRms;  // per schema group
};

Deviations simplifyAndMeasure(const IndexedMesh& original, const SimplifyOptions& options, size_t samples) {
  Deviations d;
  WedgeMesh mesh;
  if (!buildWedgeMesh(viewOf(original), WeldOptions{}, &mesh, nullptr).ok()) return d;
  if (!simplify(&mesh, options).status.ok()) return d;
  IndexedMesh simplified;
  toIndexedMesh(mesh, &simplified);
  MeasureOptions measureOptions;
  measureOptions.samples = samples;
  MeasureResult result = measureDeviation(original, simplified, measureOptions);
  if (!result.status.ok()) return d;
  d.ok = true;
  d.faces = simplified.indices.size() / 3;
  d.relativeRms = result.relativeRmsDistance;
  for (const AttributeDeviation& a : result.attributes) d.attributeRms.push_back(a.rms);
  return d;
}

void printDeviationsRow(const std::string& label, const Deviations& d) {
  if (!d.ok) {
    std::printf("| %s | failed | | |\n", label.c_str());
    return;
  }
  std::printf("| %s | %zu | %.3e |", label.c_str(), d.faces, d.relativeRms);
  for (double rms : d.attributeRms) std::printf(" %.4f |", rms);
  std::printf("\n");
}

// Part 5 on meshes with normals (and UVs): each group's α, the boundary weight and the fold-over
// threshold, one at a time, the others at their defaults.
void printObjSweeps(const std::string& path, size_t samples) {
  IndexedMesh mesh;
  if (!test::readObjFile(path, &mesh)) {
    std::printf("\nsweep skipped: cannot read %s\n", path.c_str());
    return;
  }
  std::vector<float> defaults;
  std::string header = "| setting | faces | rms geometry / diagonal |";
  for (const AttributeGroup& group : mesh.schema.groups) {
    defaults.push_back(defaultAttributeWeight(group.kind));
    header += std::string(" rms ") + attributeKindName(group.kind) + " |";
  }
  const size_t faces = mesh.indices.size() / 3;
  for (double ratio : {0.05, 0.25}) {
    std::printf("\nSweep on %s (%zu faces) at %.0f %% of the faces\n%s\n|---|---|---|", path.c_str(), faces,
                ratio * 100, header.c_str());
    for (size_t g = 0; g < defaults.size(); ++g) std::printf("---|");
    std::printf("\n");
    SimplifyOptions base;
    base.targetFaces = size_t(double(faces) * ratio);
    base.attributeWeights = defaults;
    for (size_t g = 0; g < defaults.size(); ++g)
      for (float alpha : {0.005f, 0.01f, 0.02f, 0.05f, 0.1f, 0.3f, 1.0f}) {
        SimplifyOptions options = base;
        options.attributeWeights[g] = alpha;
        char label[96];
        std::snprintf(label, sizeof label, "%s alpha %.3g", attributeKindName(mesh.schema.groups[g].kind),
                      alpha);
        printDeviationsRow(label, simplifyAndMeasure(mesh, options, samples));
      }
    for (double weight : {10.0, 100.0, 1000.0}) {
      SimplifyOptions options = base;
      options.boundaryWeight = weight;
      char label[96];
      std::snprintf(label, sizeof label, "boundaryWeight %.0f", weight);
      printDeviationsRow(label, simplifyAndMeasure(mesh, options, samples));
    }
    for (double degrees : {30.0, 45.0, 60.0, 90.0, 120.0, 180.0}) {
      SimplifyOptions options = base;
      options.maxNormalRotationDeg = degrees;
      char label[96];
      std::snprintf(label, sizeof label, "maxNormalRotationDeg %.0f", degrees);
      printDeviationsRow(label, simplifyAndMeasure(mesh, options, samples));
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress is visible when redirected
  std::string data = "../shared/data", imagePath, folder = "build/paper";
  size_t samples = 1000000;
  bool curves = true, sweeps = true, tables = true;
  std::string gridObj;
  std::vector<std::string> sweepObjs;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--out" && i + 1 < argc)
      folder = argv[++i];
    else if (arg == "--samples" && i + 1 < argc)
      samples = size_t(std::atof(argv[++i]));
    else if (arg == "--data" && i + 1 < argc)
      data = argv[++i];
    else if (arg == "--skip-curves")
      curves = false;
    else if (arg == "--skip-sweeps")
      sweeps = false;
    else if (arg == "--write-grid" && i + 1 < argc)
      gridObj = argv[++i];
    else if (arg == "--sweep-obj" && i + 1 < argc)
      sweepObjs.push_back(argv[++i]);
    else if (arg == "--only-obj-sweeps")
      curves = sweeps = tables = false;
    else if (arg == "--only-sweeps")
      curves = tables = false;
    else if (arg == "--boundary-weight" && i + 1 < argc)
      gBoundaryWeight = std::atof(argv[++i]);
    else if (!arg.empty() && arg[0] != '-')
      imagePath = arg;
    else {
      std::fprintf(stderr,
                   "usage: paper_tables [IMAGE.png] [--out DIR] [--samples N] [--data DIR] [--skip-curves] "
                   "[--skip-sweeps] [--write-grid FILE.obj] [--sweep-obj FILE.obj]... [--only-obj-sweeps] "
                   "[--only-sweeps] [--boundary-weight W]\n");
      return 1;
    }
  }
  if (samples == 0) samples = 1;
  if (imagePath.empty()) imagePath = data + "/images/astronaut.png";
  const Image image = loadImage(imagePath);
  std::printf("image: %s\nmeasure: %zu samples per direction, seed 1; boundaryWeight %g\n",
              image.description.c_str(), samples, gBoundaryWeight);

  const IndexedMesh grid = colouredGrid(image, 200);
  for (const std::string& path : sweepObjs) printObjSweeps(path, samples);
  if (!tables && !sweeps) return 0;
  if (!gridObj.empty()) {
    std::ofstream obj(gridObj);
    for (size_t v = 0; v < grid.vertexCount(); ++v) {
      char line[160];
      std::snprintf(line, sizeof line, "v %.9g %.9g %.9g %.9g %.9g %.9g\n", grid.positions[3 * v],
                    grid.positions[3 * v + 1], grid.positions[3 * v + 2], grid.attributes[3 * v],
                    grid.attributes[3 * v + 1], grid.attributes[3 * v + 2]);
      obj << line;
    }
    for (size_t f = 0; f < grid.indices.size(); f += 3)
      obj << "f " << grid.indices[f] + 1 << ' ' << grid.indices[f + 1] + 1 << ' ' << grid.indices[f + 2] + 1
          << '\n';
    std::printf("wrote %s\n", gridObj.c_str());
    return obj ? 0 : 1;
  }
  if (tables) printTable2(grid, samples);

  IndexedMesh bunny;
  const std::string bunnyPath = data + "/meshes/bunny00.off";
  const bool haveBunny = test::readOffFile(bunnyPath, &bunny);
  if (haveBunny) {
    IndexedMesh smooth = bunny;
    smoothColours(&smooth);
    if (tables) printTable3(smooth, "a smooth function", samples);
    projectImage(image, &bunny);
    if (tables) printTable3(bunny, "the image projected along z", samples);
  } else {
    std::printf("\nTable 3 skipped: %s is absent\n", bunnyPath.c_str());
  }

  if (curves) {
    std::filesystem::create_directories(folder);
    std::printf("\nFigures 9/10:\n");
    writeCurves("figure9_grid", grid, 1.0f, samples, folder, false);
    if (haveBunny) writeCurves("figure10_bunny", bunny, 0.1f, samples, folder, true);
  }
  if (sweeps && haveBunny) printSweeps(grid, bunny, samples);
  return 0;
}

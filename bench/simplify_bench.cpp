// simplify_bench — throughput and peak memory of LODkit's simplifier next to Debian's meshoptimizer 0.18
// meshopt_simplify (geometry only) on the same input in the same run (issue 2). A program, not a test.
//
//   build/native/bench/simplify_bench [--runs N] [--ratio R] [--size S] [--mesh FILE.off|.obj]...
//
// Inputs: generated ones, so it runs on a fresh clone — a 2-million-triangle planar grid with a smooth
// colour field and a closed bumpy sphere of 1.2 million triangles with normals (--size S scales both
// linearly, S = 0 leaves them out) — and any real meshes given with --mesh (their OBJ attributes kept).
// Each measurement runs in a forked child so its peak resident memory is its own (the child returns the
// free heap it inherits to the system and resets the inherited peak first): bytes per input triangle =
// (peak RSS − RSS before the call) / input triangles, covering the wedge mesh, the simplifier's working
// set and the output (the caller's input arrays are excluded; on small meshes page granularity inflates
// it). Times are medians of --runs interleaved rounds (default 3); ratios compare medians measured in
// this same run. "all cores" is SimplifyOptions::threads = 0: the same output as one thread.
#include <malloc.h>
#include <meshoptimizer.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "bench_meshes.h"
#include "lodkit/simplify.h"

using namespace lodkit;
using bench::Mesh;

namespace {

long residentBytes() {
  long pages = 0, resident = 0;
  std::ifstream("/proc/self/statm") >> pages >> resident;
  return resident * sysconf(_SC_PAGESIZE);
}

// Peak resident bytes since the last resetPeakResident() (VmHWM). A forked child inherits its parent's
// peak, so the child resets it first (writing 5 to clear_refs, Linux ≥ 4.0).
void resetPeakResident() { std::ofstream("/proc/self/clear_refs") << "5"; }
long peakResidentBytes() {
  std::ifstream status("/proc/self/status");
  std::string key;
  long kilobytes = 0;
  while (status >> key) {
    if (key == "VmHWM:") {
      status >> kilobytes;
      break;
    }
  }
  return kilobytes * 1024L;
}

struct Sample {
  double seconds = 0;
  double bytesPerTriangle = 0;
  size_t faces = 0;
  double evaluationsPerCollapse = 0;  // LODkit only
};

enum class Contender { Meshopt, LodkitMemory, LodkitMemoryless, LodkitMemorylessOneThread };

// Runs one contender in a forked child, so peak memory is measured per run.
Sample runIsolated(const Mesh& mesh, Contender who, double ratio) {
  int pipeFds[2];
  if (pipe(pipeFds) != 0) std::abort();
  const pid_t child = fork();
  if (child == 0) {
    close(pipeFds[0]);
    malloc_trim(0);  // free heap pages inherited from the parent would otherwise be reused unseen
    resetPeakResident();
    const long before = residentBytes();
    Sample sample;
    const auto start = std::chrono::steady_clock::now();
    const size_t target = size_t(ratio * double(mesh.faces()));
    if (who == Contender::Meshopt) {
      std::vector<uint32_t> out(mesh.indices.size());
      sample.faces = meshopt_simplify(out.data(), mesh.indices.data(), mesh.indices.size(), mesh.positions.data(),
                                      mesh.positions.size() / 3, 12, 3 * target, 1.0f, 0, nullptr) /
                     3;
    } else {
      WedgeMesh wedges;
      if (!buildWedgeMesh(bench::viewOf(mesh), {}, &wedges, nullptr).ok()) std::abort();
      SimplifyOptions options;
      options.targetFaces = target;
      options.memoryless = who != Contender::LodkitMemory;
      options.threads = who == Contender::LodkitMemorylessOneThread ? 1 : 0;
      const SimplifyResult result = simplify(&wedges, options);
      IndexedMesh out;
      toIndexedMesh(wedges, &out);
      sample.faces = result.finalFaces;
      sample.evaluationsPerCollapse = double(result.evaluations) / double(std::max<size_t>(1, result.collapses));
    }
    sample.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    sample.bytesPerTriangle = double(peakResidentBytes() - before) / double(mesh.faces());
    if (write(pipeFds[1], &sample, sizeof sample) != sizeof sample) std::abort();
    _exit(0);
  }
  close(pipeFds[1]);
  Sample sample;
  if (read(pipeFds[0], &sample, sizeof sample) != sizeof sample) std::abort();
  close(pipeFds[0]);
  waitpid(child, nullptr, 0);
  return sample;
}

// The median of each contender over `runs` rounds, the contenders interleaved within every round so
// that a busy spell of the shared machine hits them all alike.
std::vector<Sample> interleavedMedians(const Mesh& mesh, const std::vector<Contender>& contenders, double ratio, int runs) {
  std::vector<std::vector<Sample>> samples(contenders.size());
  for (int r = 0; r < runs; ++r)
    for (size_t c = 0; c < contenders.size(); ++c) samples[c].push_back(runIsolated(mesh, contenders[c], ratio));
  std::vector<Sample> medians;
  for (std::vector<Sample>& runsOf : samples) {
    std::sort(runsOf.begin(), runsOf.end(), [](const Sample& a, const Sample& b) { return a.seconds < b.seconds; });
    medians.push_back(runsOf[runsOf.size() / 2]);
  }
  return medians;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 3;
  double ratio = 0.1, size = 1.0;
  std::vector<Mesh> meshes;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--runs")) runs = std::max(1, std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--ratio")) ratio = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--size")) size = std::max(0.0, std::atof(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--mesh")) {
      Mesh mesh;
      if (!bench::readMeshFile(argv[i + 1], &mesh)) {
        std::fprintf(stderr, "simplify_bench: cannot read %s\n", argv[i + 1]);
        return 1;
      }
      meshes.push_back(std::move(mesh));
    } else {
      std::fprintf(stderr, "simplify_bench: unknown option %s\n", argv[i]);
      return 1;
    }
  }
  if (size > 0.0) {
    meshes.insert(meshes.begin(), bench::bumpySphere(std::max(4, int(700 * size)), std::max(4, int(858 * size))));
    meshes.insert(meshes.begin(), bench::colourGrid(std::max(3, int(1001 * size))));
  }
  std::printf("simplify_bench: median of %d interleaved runs, target %.0f %% of the faces; one thread unless said\n\n",
              runs, 100 * ratio);
  std::printf("| mesh | simplifier | faces in → out | M input tri/s | ratio to meshopt_simplify | peak B/input tri | "
              "evaluations / collapse |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const Mesh& mesh : meshes) {
    const std::vector<Sample> medians =
        interleavedMedians(mesh,
                           {Contender::Meshopt, Contender::LodkitMemory, Contender::LodkitMemorylessOneThread,
                            Contender::LodkitMemoryless},
                           ratio, runs);
    const Sample &meshopt = medians[0], &memory = medians[1], &oneThread = medians[2], &memoryless = medians[3];
    const double input = double(mesh.faces());
    auto row = [&](const char* who, const Sample& s) {
      std::printf("| %s | %s | %zu → %zu | %.3f | %.3f | %.0f | %s |\n", mesh.name.c_str(), who, mesh.faces(), s.faces,
                  input / s.seconds / 1e6, meshopt.seconds / s.seconds, s.bytesPerTriangle,
                  s.evaluationsPerCollapse > 0 ? std::to_string(s.evaluationsPerCollapse).substr(0, 4).c_str() : "—");
    };
    row("meshopt_simplify 0.18 (geometry only)", meshopt);
    row("LODkit hoppe99 + volume (memory-based)", memory);
    row("LODkit hoppe99 + memoryless + volume (default, 1 thread)", oneThread);
    row("LODkit hoppe99 + memoryless + volume (default, all cores)", memoryless);
  }
  return 0;
}

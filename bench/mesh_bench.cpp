// SPDX-License-Identifier: MIT
// The mesh budgets of issue 19, measured: a frame of a 100k-triangle mesh at 200x60 braille,
// reading a 1-million-triangle binary STL, and the memory that takes. The models are made here,
// in a temporary directory, and removed after.
//
// usage: donut_mesh_bench             (prints the figures)
//        donut_mesh_bench --load FILE (reads FILE once: seconds, resident and peak MB)
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "donut/frame/frame_renderer.hpp"
#include "donut/mesh/mesh_file.hpp"
#include "donut/ramps/ramp.hpp"
#include "donut/scene/model.hpp"

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kTwoPi = 6.283185307179586;

// A torus of rings x sides quads, two triangles each, wound outward.
donut::MeshSource torus(int rings, int sides) {
  donut::MeshSource source;
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < sides; ++j) {
      const double theta = kTwoPi * i / rings, phi = kTwoPi * j / sides;
      const double r = 2.0 + std::cos(phi);
      source.positions.push_back({static_cast<float>(r * std::cos(theta)),
                                  static_cast<float>(r * std::sin(theta)),
                                  static_cast<float>(std::sin(phi))});
    }
  }
  const auto at = [&](int i, int j) {
    return static_cast<std::uint32_t>((i % rings) * sides + j % sides);
  };
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < sides; ++j) {
      source.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      source.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  return source;
}

void write_binary_stl(const std::string& path, const donut::MeshSource& source) {
  std::ofstream out(path, std::ios::binary);
  const std::string header(80, ' ');
  out.write(header.data(), 80);
  const auto count = static_cast<std::uint32_t>(source.triangles.size());
  out.write(reinterpret_cast<const char*>(&count), 4);
  for (const donut::TriangleIndices& t : source.triangles) {
    std::array<float, 12> record{};  // the normal left zero, as many exporters do
    for (std::size_t k = 0; k < 3; ++k) {
      const donut::Vec3f p = source.positions[t[k]];
      record[3 + 3 * k] = p.x;
      record[4 + 3 * k] = p.y;
      record[5 + 3 * k] = p.z;
    }
    out.write(reinterpret_cast<const char*>(record.data()), sizeof record);
    out.write("\0\0", 2);
  }
}

// VmRSS or VmHWM of this process, in MB.
double status_mb(const char* field) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind(field, 0) == 0) {
      return std::stod(line.substr(std::strlen(field) + 1)) / 1024.0;
    }
  }
  return 0.0;
}

double cpu_seconds() {
  timespec now{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

struct Timing {
  double wall, cpu;  // the least of the runs, each
};

int load_once(const std::string& path) {
  const double before = status_mb("VmRSS");
  const auto start = Clock::now();
  const double cpu = cpu_seconds();
  const donut::Mesh mesh = donut::load_mesh_file(path);
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  std::printf("%.3f %.3f %.1f %.1f %.1f %zu\n", seconds, cpu_seconds() - cpu, before,
              status_mb("VmRSS"), status_mb("VmHWM"), mesh.triangles.size());
  return 0;
}

// The least time per frame over `runs` runs of `frames` frames: by the clock, and in processor
// time (which a busy machine inflates less).
Timing frame_ms(const donut::Mesh& mesh, donut::RenderMode mode, int frames, int runs) {
  donut::DonutState start;
  start.mode = mode;
  donut::Model model(start, {200, 60, 2.0});
  model.set_mesh(std::make_shared<const donut::Mesh>(mesh));
  const donut::LuminanceRamp ramp(
      "classic", {".", ",", "-", "~", ":", ";", "=", "!", "*", "#", "$", "@"}, "mesh_bench");
  donut::FrameRenderer renderer;
  Timing best{1e300, 1e300};
  for (int run = 0; run < runs; ++run) {
    const auto begin = Clock::now();
    const double cpu = cpu_seconds();
    for (int frame = 0; frame < frames; ++frame) {
      model.step();
      renderer.render(model, ramp);
    }
    best.wall =
        std::min(best.wall,
                 std::chrono::duration<double, std::milli>(Clock::now() - begin).count() / frames);
    best.cpu = std::min(best.cpu, 1e3 * (cpu_seconds() - cpu) / frames);
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--load") == 0) {
    return load_once(argv[2]);
  }
  std::string dir = (std::filesystem::temp_directory_path() / "donut-mesh-bench-XXXXXX").string();
  if (::mkdtemp(dir.data()) == nullptr) {
    std::perror("mkdtemp");
    return 1;
  }
  const donut::Mesh closed = donut::build_mesh(torus(250, 200), "100k torus");
  donut::MeshSource open_source = torus(250, 200);
  open_source.triangles.resize(open_source.triangles.size() -
                               std::size_t{400});  // one ring of 200 quads off
  const donut::Mesh open = donut::build_mesh(std::move(open_source), "open torus");
  const auto frame_row = [](const char* what, const donut::Mesh& mesh, donut::RenderMode mode,
                            const char* budget) {
    const Timing t = frame_ms(mesh, mode, 200, 5);
    std::printf("mesh frame, %zu triangles, %s: %.2f ms (processor time %.2f ms)%s\n",
                mesh.triangles.size(), what, t.wall, t.cpu, budget);
  };
  frame_row("closed, 200x60 braille", closed, donut::RenderMode::Braille, " (budget 3 ms)");
  frame_row("open (both sides), 200x60 braille", open, donut::RenderMode::Braille, "");
  frame_row("closed, 200x60 text", closed, donut::RenderMode::Text, "");

  const std::string stl = dir + "/million.stl";
  write_binary_stl(stl, torus(1000, 500));
  double best = 1e300, best_cpu = 1e300, resident = 0.0, peak = 0.0;
  for (int run = 0; run < 3; ++run) {
    const std::string command = "'" + std::string(argv[0]) + "' --load '" + stl + "'";
    FILE* child = ::popen(command.c_str(), "r");
    double seconds = 0.0, cpu = 0.0, before = 0.0, after = 0.0, high = 0.0;
    std::size_t triangles = 0;
    if (child == nullptr ||
        std::fscanf(child, "%lf %lf %lf %lf %lf %zu", &seconds, &cpu, &before, &after, &high,
                    &triangles) != 6 ||
        ::pclose(child) != 0) {
      std::fprintf(stderr, "mesh_bench: reading %s failed\n", stl.c_str());
      std::filesystem::remove_all(dir);
      return 1;
    }
    best = std::min(best, seconds);
    best_cpu = std::min(best_cpu, cpu);
    resident = after - before;
    peak = high - before;
  }
  std::printf(
      "reading a 1000000-triangle binary STL (%.0f MB): %.3f s (processor time %.3f s) "
      "(budget 1 s)\n",
      static_cast<double>(std::filesystem::file_size(stl)) / (1 << 20), best, best_cpu);
  std::printf("memory for it: %.0f MB kept, %.0f MB at the peak of reading (budget 200 MB)\n",
              resident, peak);
  std::filesystem::remove_all(dir);
  return 0;
}

// SPDX-License-Identifier: MIT
#include "donut/mesh/mesh.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>

#include "donut/text/input_error.hpp"

namespace donut {
namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

Vec3d to_double(Vec3f v) {
  return {static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.z)};
}

bool finite(Vec3f v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// splitmix64's finaliser: every bit of the key moves the whole hash.
std::uint64_t mixed(std::uint64_t key) {
  key = (key ^ (key >> 30U)) * 0xBF58476D1CE4E5B9ULL;
  key = (key ^ (key >> 27U)) * 0x94D049BB133111EBULL;
  return key ^ (key >> 31U);
}

// A power of two at least twice `count`: open addressing with linear probing stays short.
std::size_t table_size(std::size_t count) {
  return std::bit_ceil(2 * count + 2);
}

std::uint64_t place_hash(Vec3f v) {
  // +0.0 for -0.0, which compares equal to it.
  const auto bits = [](float f) { return std::bit_cast<std::uint32_t>(f == 0.0F ? 0.0F : f); };
  return mixed(bits(v.x) | (std::uint64_t{bits(v.y)} << 32U)) ^ mixed(bits(v.z) + 0x9E3779B9ULL);
}

// The slot of `p` in `table` (a power of two long), where it is or would go.
std::size_t slot_of(Vec3f p, const std::vector<std::uint32_t>& table,
                    const std::vector<Vec3f>& positions) {
  const std::size_t mask = table.size() - 1;
  std::size_t slot = place_hash(p) & mask;
  while (table[slot] != kNone && !(positions[table[slot]] == p)) {
    slot = (slot + 1) & mask;
  }
  return slot;
}

// For each position, the first position at the same place: shared corners found however the
// file wrote them (STL and the importer's OBJ repeat a vertex for every triangle it is in).
std::vector<std::uint32_t> first_at_same_place(const std::vector<Vec3f>& positions) {
  std::vector<std::uint32_t> table(table_size(positions.size()), kNone);
  std::vector<std::uint32_t> first(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const std::size_t slot = slot_of(positions[i], table, positions);
    if (table[slot] == kNone) {
      table[slot] = static_cast<std::uint32_t>(i);
    }
    first[i] = table[slot];
  }
  return first;
}

// Whether every edge, corners taken by place, is run once each way: a closed surface whose
// triangles all wind the same way round. The edges are listed under their lower corner (its
// higher corner and which way it runs), and each list must come in pairs of the two ways.
bool closed_and_oriented(const std::vector<TriangleIndices>& triangles,
                         const std::vector<std::uint32_t>& place) {
  std::vector<std::uint32_t> start(place.size() + 1, 0);
  const auto each_edge = [&](auto visit) {
    for (const TriangleIndices& t : triangles) {
      for (std::size_t k = 0; k < 3; ++k) {
        visit(place[t[k]], place[t[(k + 1) % 3]]);
      }
    }
  };
  each_edge([&](std::uint32_t a, std::uint32_t b) { ++start[std::min(a, b) + 1]; });
  for (std::size_t i = 1; i < start.size(); ++i) {
    start[i] += start[i - 1];
  }
  std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
  std::vector<std::uint32_t> edges(start.back());
  each_edge([&](std::uint32_t a, std::uint32_t b) {
    edges[next[std::min(a, b)]++] = (std::max(a, b) << 1U) | (a > b ? 1U : 0U);
  });
  for (std::size_t corner = 0; corner + 1 < start.size(); ++corner) {
    const auto first = edges.begin() + start[corner];
    const auto last = edges.begin() + start[corner + 1];
    std::sort(first, last);
    if ((last - first) % 2 != 0) {
      return false;
    }
    for (auto edge = first; edge != last; edge += 2) {
      // One each way, and no third triangle at the edge.
      if ((*edge & 1U) != 0 || edge[1] != (*edge | 1U) ||
          (edge + 2 != last && (edge[2] >> 1U) == (*edge >> 1U))) {
        return false;
      }
    }
  }
  return true;
}

Vec3d area_vector(const std::vector<Vec3f>& positions, const TriangleIndices& t) {
  const Vec3d a = to_double(positions[t[0]]);
  return cross(to_double(positions[t[1]]) - a, to_double(positions[t[2]]) - a);
}

// Checks the numbers and drops the triangles of zero area.
void keep_proper_triangles(MeshSource& source, std::string_view name) {
  const std::string at = std::string(name) + ": ";
  for (std::size_t i = 0; i < source.positions.size(); ++i) {
    if (!finite(source.positions[i])) {
      throw InputError(at + "vertex " + std::to_string(i + 1) +
                       " has a coordinate that is not a finite number; the file is broken");
    }
  }
  const bool flat = !source.face_normals.empty();
  std::size_t kept = 0;
  for (std::size_t i = 0; i < source.triangles.size(); ++i) {
    const TriangleIndices t = source.triangles[i];
    for (std::uint32_t corner : t) {
      if (corner >= source.positions.size()) {
        throw InputError(at + "a triangle names vertex " + std::to_string(corner + 1ULL) + " of " +
                         std::to_string(source.positions.size()) + "; the file is broken");
      }
    }
    const double area = length(area_vector(source.positions, t));
    if (area > 0.0 && std::isfinite(area)) {
      if (flat) {
        source.face_normals[kept] = source.face_normals[i];
      }
      source.triangles[kept++] = t;
    }
  }
  source.triangles.resize(kept);
  source.face_normals.resize(flat ? kept : 0);
  if (kept == 0) {
    throw InputError(at + "no triangle with any area in it; is it a mesh of lines or points?");
  }
}

// Only the vertices some triangle uses, renumbered in order (with their normals).
void drop_unused_vertices(MeshSource& source) {
  std::vector<std::uint32_t> renumbered(source.positions.size(), kNone);
  for (const TriangleIndices& t : source.triangles) {
    for (std::uint32_t corner : t) {
      renumbered[corner] = 0;
    }
  }
  const bool normals = source.normals.size() == source.positions.size();
  std::uint32_t count = 0;
  for (std::size_t i = 0; i < renumbered.size(); ++i) {
    if (renumbered[i] != kNone) {
      renumbered[i] = count;
      source.positions[count] = source.positions[i];
      if (normals) {
        source.normals[count] = source.normals[i];
      }
      ++count;
    }
  }
  source.positions.resize(count);
  if (normals) {
    source.normals.resize(count);
  }
  for (TriangleIndices& t : source.triangles) {
    for (std::uint32_t& corner : t) {
      corner = renumbered[corner];
    }
  }
}

// One vertex a place, the triangles renumbered: for computing smooth normals.
void merge_shared_corners(MeshSource& source, std::vector<std::uint32_t>& place) {
  std::vector<std::uint32_t> renumbered(source.positions.size(), kNone);
  std::uint32_t count = 0;
  for (std::size_t i = 0; i < source.positions.size(); ++i) {
    if (place[i] == i) {
      renumbered[i] = count;
      source.positions[count++] = source.positions[i];
    }
  }
  source.positions.resize(count);
  for (TriangleIndices& t : source.triangles) {
    for (std::uint32_t& corner : t) {
      corner = renumbered[place[corner]];
    }
  }
  for (std::uint32_t i = 0; i < count; ++i) {
    place[i] = i;
  }
  place.resize(count);
}

// The centroid of the surface (triangles weighted by area).
Vec3d surface_centroid(const MeshSource& source) {
  Vec3d sum{};
  double area = 0.0;
  for (const TriangleIndices& t : source.triangles) {
    const double weight = length(area_vector(source.positions, t));
    sum = sum +
          (weight / 3.0) * (to_double(source.positions[t[0]]) + to_double(source.positions[t[1]]) +
                            to_double(source.positions[t[2]]));
    area += weight;
  }
  return (1.0 / area) * sum;
}

// Moves the centroid to the origin and scales the bounding sphere about it to radius 1.
void fit_unit_sphere(MeshSource& source) {
  const Vec3d centre = surface_centroid(source);
  double radius = 0.0;
  for (const Vec3f p : source.positions) {  // each of them a corner (drop_unused_vertices)
    radius = std::max(radius, length(to_double(p) - centre));
  }
  const double scale = radius > 0.0 ? 1.0 / radius : 1.0;
  for (Vec3f& p : source.positions) {
    p = to_float(scale * (to_double(p) - centre));
  }
}

// Closed and wound clockwise seen from outside (a negative volume): turned the other way round.
void wind_outward(MeshSource& source) {
  double volume = 0.0;
  for (const TriangleIndices& t : source.triangles) {
    volume += dot(to_double(source.positions[t[0]]), area_vector(source.positions, t));
  }
  if (volume < 0.0) {
    for (TriangleIndices& t : source.triangles) {
      std::swap(t[1], t[2]);
    }
  }
}

// Each normal made unit (zero where it has no direction); whether all of them had one.
bool made_unit(std::vector<Vec3f>& normals) {
  bool complete = true;
  for (Vec3f& n : normals) {
    const float size = length(n);
    const bool proper = size > 0.0F && std::isfinite(size);
    n = proper ? (1.0F / size) * n : Vec3f{};
    complete = complete && proper;
  }
  return complete;
}

void turn_round(std::vector<Vec3f>& normals) {
  for (Vec3f& n : normals) {
    n = -1.0F * n;
  }
}

// Unit normals: the file's where it has one, else the area-weighted mean of the triangles'
// around the vertex.
std::vector<Vec3f> unit_normals(MeshSource& source, bool closed) {
  std::vector<Vec3f> normals = std::move(source.normals);
  const bool given = normals.size() == source.positions.size();
  if (made_unit(normals) && given) {
    // A closed mesh is drawn from outside only: normals that point in are turned out.
    double agreement = 0.0;
    for (const TriangleIndices& t : source.triangles) {
      agreement += dot(area_vector(source.positions, t),
                       to_double(normals[t[0]] + normals[t[1]] + normals[t[2]]));
    }
    if (closed && agreement < 0.0) {
      turn_round(normals);
    }
    return normals;
  }
  std::vector<Vec3f> sums(source.positions.size());  // float: half the memory of double
  for (const TriangleIndices& t : source.triangles) {
    const Vec3f area = to_float(area_vector(source.positions, t));
    for (std::uint32_t corner : t) {
      sums[corner] = sums[corner] + area;
    }
  }
  normals.resize(source.positions.size());
  for (std::size_t i = 0; i < normals.size(); ++i) {
    if (given && normals[i] != Vec3f{}) {
      continue;
    }
    const double size = length(to_double(sums[i]));
    // Where the triangles around cancel out (a sheet folded flat), outward from the centre.
    const Vec3d p = to_double(source.positions[i]);
    normals[i] = to_float(size > 0.0        ? (1.0 / size) * to_double(sums[i])
                          : length(p) > 0.0 ? normalized(p)
                                            : Vec3d{0.0, 0.0, -1.0});
  }
  return normals;
}

// The mesh of flat faces: each triangle's corners their own vertices, with the triangle's normal
// made unit, as unit_normals() makes the normals of a source whose corners are not shared.
Mesh unfolded(MeshSource& source, bool closed) {
  std::vector<Vec3f> faces = std::move(source.face_normals);
  if (made_unit(faces)) {
    double agreement = 0.0;
    for (std::size_t i = 0; i < faces.size(); ++i) {
      agreement += dot(area_vector(source.positions, source.triangles[i]),
                       to_double(faces[i] + faces[i] + faces[i]));
    }
    if (closed && agreement < 0.0) {
      turn_round(faces);
    }
  }
  Mesh mesh;
  mesh.vertices.reserve(3 * faces.size());
  mesh.normals.reserve(3 * faces.size());
  for (std::size_t i = 0; i < faces.size(); ++i) {
    TriangleIndices& t = source.triangles[i];
    // Where the file gives none, the triangle's own (see unit_normals).
    const Vec3d area =
        faces[i] != Vec3f{} ? Vec3d{} : to_double(to_float(area_vector(source.positions, t)));
    const double size = length(area);
    for (std::uint32_t& corner : t) {
      const Vec3d p = to_double(source.positions[corner]);
      mesh.vertices.push_back(source.positions[corner]);
      mesh.normals.push_back(faces[i] != Vec3f{} ? faces[i]
                             : size > 0.0        ? to_float((1.0 / size) * area)
                             : length(p) > 0.0   ? to_float(normalized(p))
                                                 : Vec3f{0.0F, 0.0F, -1.0F});
      corner = static_cast<std::uint32_t>(mesh.vertices.size() - 1);
    }
  }
  mesh.triangles = std::move(source.triangles);
  mesh.closed = closed;
  return mesh;
}

}  // namespace

std::uint32_t PlaceJoiner::join(Vec3f p) {
  if (2 * positions_.size() + 2 > table_.size()) {
    grow();
  }
  const std::size_t slot = slot_of(p, table_, positions_);
  if (table_[slot] == kNone) {
    table_[slot] = static_cast<std::uint32_t>(positions_.size());
    positions_.push_back(p);
  }
  return table_[slot];
}

void PlaceJoiner::grow() {
  table_.assign(std::max<std::size_t>(1024, 2 * table_.size()), kNone);
  for (std::size_t i = 0; i < positions_.size(); ++i) {
    table_[slot_of(positions_[i], table_, positions_)] = static_cast<std::uint32_t>(i);
  }
}

Mesh build_mesh(MeshSource&& source, std::string_view name) {
  keep_proper_triangles(source, name);
  drop_unused_vertices(source);
  std::vector<std::uint32_t> place = first_at_same_place(source.positions);
  if (source.normals.size() != source.positions.size()) {
    source.normals.clear();
    merge_shared_corners(source, place);
  }
  const bool closed = closed_and_oriented(source.triangles, place);
  place = {};
  fit_unit_sphere(source);
  if (closed) {
    wind_outward(source);
  }
  if (!source.face_normals.empty()) {
    return unfolded(source, closed);
  }
  Mesh mesh;
  mesh.normals = unit_normals(source, closed);
  mesh.vertices = std::move(source.positions);
  mesh.triangles = std::move(source.triangles);
  mesh.closed = closed;
  return mesh;
}

}  // namespace donut

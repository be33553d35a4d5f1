// SPDX-License-Identifier: MIT
#include "donut/mesh/mesh_file.hpp"

#include <assimp/cfileio.h>
#include <assimp/cimport.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <dlfcn.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "donut/mesh/model_files.hpp"
#include "donut/text/input_error.hpp"
#include "donut/text/printable.hpp"

namespace donut {
namespace {

// Enough of the start of a file for a binary STL's count and a PLY header's face element.
constexpr std::size_t kHeadBytes = 4096;
constexpr std::uintmax_t kStlHeaderBytes = 84;
constexpr std::uintmax_t kStlTriangleBytes = 50;

std::string triangles_over_limit(std::uintmax_t count) {
  return std::to_string(count) + " triangles, more than the limit of " +
         std::to_string(kMaxModelTriangles) + "; simplify the model first";
}

// The triangle count a binary STL or a PLY header declares, refused before reading the rest
// when it is over the limit.
void check_declared_triangles(std::string_view head, std::uintmax_t size, const std::string& at) {
  if (head.size() >= kStlHeaderBytes) {
    std::uint32_t count = 0;
    std::memcpy(&count, head.data() + 80, sizeof count);  // little-endian, as STL is
    if constexpr (std::endian::native == std::endian::big) {
      count = __builtin_bswap32(count);
    }
    if (kStlHeaderBytes + kStlTriangleBytes * count == size && count > kMaxModelTriangles) {
      throw InputError(at + "binary STL of " + triangles_over_limit(count));
    }
  }
  if (!head.starts_with("ply")) {
    return;
  }
  const std::string_view header = head.substr(0, head.find("end_header"));
  constexpr std::string_view kFace = "element face ";
  const std::size_t face = header.find(kFace);
  if (face == std::string_view::npos) {
    return;
  }
  std::uintmax_t count = 0;
  const char* digits = header.data() + face + kFace.size();
  std::from_chars(digits, header.data() + header.size(), count);
  if (count > kMaxModelTriangles) {
    throw InputError(at + "PLY of " + triangles_over_limit(count));
  }
}

// Points and lines are dropped, polygons cut into triangles; no other post-processing, whose
// vertex joining would cost more than the reading (build_mesh joins corners itself). The steps
// run after the faces are checked (checked_faces).
constexpr unsigned kImportSteps = aiProcess_Triangulate | aiProcess_SortByPType;

// The importer's C interface, loaded the first time a model is read rather than linked: the
// library and the C++ runtime it brings would cost every start of the program, model or not.
struct Importer {
  decltype(&aiImportFileExWithProperties) read_file;
  decltype(&aiApplyPostProcessing) process;
  decltype(&aiReleaseImport) release;
  decltype(&aiGetErrorString) error;
  decltype(&aiCreatePropertyStore) create_properties;
  decltype(&aiSetImportPropertyInteger) set_integer;
  decltype(&aiReleasePropertyStore) release_properties;
};

std::optional<Importer> load_importer() {
  void* library = ::dlopen(DONUT_ASSIMP_LIBRARY, RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    return std::nullopt;
  }
  const auto find = [library](auto& function, const char* name) {
    function =
        reinterpret_cast<std::remove_reference_t<decltype(function)>>(::dlsym(library, name));
    return function != nullptr;
  };
  Importer importer{};
  if (find(importer.read_file, "aiImportFileExWithProperties") &&
      find(importer.process, "aiApplyPostProcessing") &&
      find(importer.release, "aiReleaseImport") && find(importer.error, "aiGetErrorString") &&
      find(importer.create_properties, "aiCreatePropertyStore") &&
      find(importer.set_integer, "aiSetImportPropertyInteger") &&
      find(importer.release_properties, "aiReleasePropertyStore")) {
    return importer;
  }
  return std::nullopt;
}

const Importer& importer(const std::string& at) {
  static const std::optional<Importer> loaded = load_importer();
  if (!loaded) {
    throw InputError(at + "reading model files needs " DONUT_ASSIMP_LIBRARY
                          ", which did not load (Debian: apt-get install libassimp5)");
  }
  return *loaded;
}

// What the importer's steps need of the faces, checked before they run (a face of no corners,
// or a mesh marked as holding polygons that holds none, makes its triangulation abort the
// program), and that some face has three corners or more: one line for a file that has none.
void check_faces(const aiScene& scene, const std::string& at) {
  bool some_face = false, some_triangle = false;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    if (scene.mMeshes[m] == nullptr) {
      continue;
    }
    const aiMesh& mesh = *scene.mMeshes[m];
    bool polygon = false, other = false;
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices == 0 || face.mIndices == nullptr) {
        throw InputError(at + "a face with no corners; the file is broken");
      }
      polygon = polygon || face.mNumIndices > 3;
      other = other || face.mNumIndices != 3;
      some_triangle = some_triangle || face.mNumIndices >= 3;
    }
    const bool cut =
        mesh.mPrimitiveTypes == 0 ? other : (mesh.mPrimitiveTypes & aiPrimitiveType_POLYGON) != 0;
    if (cut && !polygon) {
      throw InputError(at + "a mesh's faces are not what it says they are; the file is broken");
    }
    some_face = some_face || mesh.mNumFaces > 0;
  }
  if (!some_triangle) {
    throw InputError(at +
                     (some_face ? "has no triangles (only lines/points)"
                                : "has no triangles (no faces at all)") +
                     "; a model needs faces to be drawn");
  }
}

struct Instance {
  const aiMesh* mesh;
  aiMatrix4x4 transform;
};

// Every mesh the node tree places, with its transform; `triangles` counts their faces.
void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
             std::vector<Instance>& out, std::uintmax_t& triangles, int depth) {
  if (depth > 256) {
    return;  // a tree that deep is no model's
  }
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    if (node.mMeshes[i] < scene.mNumMeshes) {
      const aiMesh* mesh = scene.mMeshes[node.mMeshes[i]];
      out.push_back({mesh, transform});
      triangles += mesh->mNumFaces;
    }
  }
  for (unsigned i = 0; i < node.mNumChildren; ++i) {
    collect(scene, *node.mChildren[i], transform, out, triangles, depth + 1);
  }
}

// Adds one placed mesh's vertices and triangles (into room reserved for them all).
void append(const Instance& instance, MeshSource& source) {
  const aiMesh& mesh = *instance.mesh;
  const std::size_t base = source.positions.size();
  aiMatrix3x3 turn(instance.transform);
  turn.Inverse().Transpose();  // normals turn by the inverse transpose
  const bool moved = !instance.transform.IsIdentity();
  source.positions.resize(base + mesh.mNumVertices);
  source.normals.resize(base + mesh.mNumVertices);  // zero where the mesh has none: computed
  for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
    const aiVector3D p = moved ? instance.transform * mesh.mVertices[i] : mesh.mVertices[i];
    source.positions[base + i] = {p.x, p.y, p.z};
  }
  if (mesh.mNormals != nullptr) {
    for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
      const aiVector3D n = moved ? turn * mesh.mNormals[i] : mesh.mNormals[i];
      source.normals[base + i] = {n.x, n.y, n.z};
    }
  }
  const auto first = static_cast<std::uint32_t>(base);
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    if (face.mNumIndices == 3) {
      source.triangles.push_back(
          {first + face.mIndices[0], first + face.mIndices[1], first + face.mIndices[2]});
    }
  }
}

// Adds one placed mesh's triangles, its corners joined by place (their positions added as new
// places come).
void append_joined(const Instance& instance, MeshSource& source, PlaceJoiner& joiner,
                   const std::string& at) {
  const aiMesh& mesh = *instance.mesh;
  const bool moved = !instance.transform.IsIdentity();
  std::vector<std::uint32_t> number(mesh.mNumVertices);
  for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
    const aiVector3D p = moved ? instance.transform * mesh.mVertices[i] : mesh.mVertices[i];
    number[i] = joiner.join({p.x, p.y, p.z});
  }
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    if (face.mNumIndices != 3) {
      continue;
    }
    TriangleIndices& t = source.triangles.emplace_back();
    for (std::size_t k = 0; k < 3; ++k) {
      if (face.mIndices[k] >= mesh.mNumVertices) {
        throw InputError(at + "a triangle names vertex " + std::to_string(face.mIndices[k] + 1ULL) +
                         " of " + std::to_string(mesh.mNumVertices) + "; the file is broken");
      }
      t[k] = number[face.mIndices[k]];
    }
  }
}

// Whether a mesh is made of flat faces as STL has them: each triangle its own three vertices, and
// they with the same normal.
bool flat_faces(const aiMesh& mesh) {
  if (mesh.mNormals == nullptr || mesh.mNumVertices != 3ULL * mesh.mNumFaces) {
    return false;
  }
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const unsigned* corner = mesh.mFaces[f].mIndices;
    const aiVector3D* normal = mesh.mNormals + 3ULL * f;
    if (mesh.mFaces[f].mNumIndices != 3 || corner[0] != 3 * f || corner[1] != 3 * f + 1 ||
        corner[2] != 3 * f + 2 || !(normal[0] == normal[1]) || !(normal[0] == normal[2])) {
      return false;
    }
  }
  return true;
}

// Adds one placed mesh of flat faces: its corners joined by place, a normal for each triangle.
void append_flat(const Instance& instance, MeshSource& source, PlaceJoiner& joiner) {
  const aiMesh& mesh = *instance.mesh;
  aiMatrix3x3 turn(instance.transform);
  turn.Inverse().Transpose();  // normals turn by the inverse transpose
  const bool moved = !instance.transform.IsIdentity();
  for (std::size_t first = 0; first < 3ULL * mesh.mNumFaces; first += 3) {
    TriangleIndices& t = source.triangles.emplace_back();
    for (std::size_t k = 0; k < 3; ++k) {
      const aiVector3D& v = mesh.mVertices[first + k];
      const aiVector3D p = moved ? instance.transform * v : v;
      t[k] = joiner.join({p.x, p.y, p.z});
    }
    const aiVector3D n = moved ? turn * mesh.mNormals[first] : mesh.mNormals[first];
    source.face_normals.push_back({n.x, n.y, n.z});
  }
}

// Whether a mesh gives normals: some that are not zero (STL writers often leave them zero).
bool gives_normals(const aiMesh& mesh) {
  return mesh.mNormals != nullptr &&
         std::any_of(mesh.mNormals, mesh.mNormals + mesh.mNumVertices,
                     [](const aiVector3D& n) { return n.x != 0.0F || n.y != 0.0F || n.z != 0.0F; });
}

// The placed meshes' geometry, their corners joined by place when none of them gives normals (for
// smooth ones) or all are of flat faces (a normal a triangle): then only one copy of each place
// is ever made.
MeshSource copied(const std::vector<Instance>& instances, std::uintmax_t vertices,
                  std::uintmax_t triangles, const std::string& at) {
  MeshSource source;
  source.triangles.reserve(triangles);
  if (std::none_of(instances.begin(), instances.end(),
                   [](const Instance& instance) { return gives_normals(*instance.mesh); })) {
    PlaceJoiner joiner(source.positions);
    for (const Instance& instance : instances) {
      append_joined(instance, source, joiner, at);
    }
    return source;
  }
  if (std::all_of(instances.begin(), instances.end(),
                  [](const Instance& instance) { return flat_faces(*instance.mesh); })) {
    source.face_normals.reserve(triangles);
    PlaceJoiner joiner(source.positions);
    for (const Instance& instance : instances) {
      append_flat(instance, source, joiner);
    }
    return source;
  }
  source.positions.reserve(vertices);
  source.normals.reserve(vertices);
  for (const Instance& instance : instances) {
    append(instance, source);
  }
  return source;
}

using Scene = std::unique_ptr<const aiScene, void (*)(const aiScene*)>;

Mesh mesh_of(Scene scene, const Importer& importer, const std::string& at, std::string_view name) {
  if (scene == nullptr) {
    const std::string reason = importer.error();
    if (reason.starts_with("No suitable reader found")) {
      throw InputError(at + "not in a format the importer knows; OBJ, STL, PLY and glTF are some");
    }
    if (reason.find("bad_alloc") != std::string::npos) {  // it counted on more than there is
      throw InputError(at +
                       "says it holds more than memory can; simplify the model or fix its "
                       "header's counts");
    }
    throw InputError(at + "not a model the importer can read (" + printable(reason) + ")");
  }
  std::vector<Instance> instances;
  std::uintmax_t triangles = 0;
  if (scene->mRootNode != nullptr) {
    collect(*scene, *scene->mRootNode, aiMatrix4x4(), instances, triangles, 0);
  }
  if (triangles > kMaxModelTriangles) {
    throw InputError(at + triangles_over_limit(triangles));
  }
  std::uintmax_t vertices = 0;
  for (const Instance& instance : instances) {
    vertices += instance.mesh->mNumVertices;
  }
  if (vertices > 3 * kMaxModelTriangles) {
    throw InputError(at + std::to_string(vertices) + " vertices, more than the limit of " +
                     std::to_string(3 * kMaxModelTriangles) + "; simplify the model first");
  }
  MeshSource source = copied(instances, vertices, triangles, at);
  scene.reset();  // before building: not both in memory at once
  if (source.triangles.empty()) {
    throw InputError(at +
                     "has no triangles (none placed in its scene); a model needs faces "
                     "to be drawn");
  }
  return build_mesh(std::move(source), name);
}

// Imports the model through `files`, turning what goes wrong into InputError.
Mesh imported(ModelFiles& files, const std::string& at, std::string_view name) {
  const Importer& library = importer(at);
  const std::unique_ptr<aiPropertyStore, void (*)(aiPropertyStore*)> properties(
      library.create_properties(), library.release_properties);
  library.set_integer(properties.get(), AI_CONFIG_PP_SBP_REMOVE,
                      aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  aiFileIO io = file_system(files);
  try {
    Scene scene(library.read_file(files.model.c_str(), 0, &io, properties.get()), library.release);
    if (!files.refused.empty()) {
      throw InputError(at + refusal(files));
    }
    if (scene != nullptr) {
      check_faces(*scene, at);
      scene.reset(library.process(scene.release(), kImportSteps));  // released if it fails
    }
    return mesh_of(std::move(scene), library, at, name);
  } catch (const std::bad_alloc&) {
    throw InputError(at + "not enough memory to read it");
  }
}

}  // namespace

Mesh load_mesh_bytes(std::span<const std::byte> bytes, std::string_view name) {
  const std::string at = std::string(name) + ": ";
  if (bytes.empty()) {
    throw InputError(at + "is empty");
  }
  if (bytes.size() > kMaxModelFileBytes) {
    throw InputError(at + "larger than the limit of 256 MB");
  }
  check_declared_triangles(std::string_view(reinterpret_cast<const char*>(bytes.data()),
                                            std::min(bytes.size(), kHeadBytes)),
                           bytes.size(), at);
  const std::size_t dot = name.rfind('.');
  ModelFiles files;
  files.model = dot == std::string_view::npos ? "model" : "model" + std::string(name.substr(dot));
  files.bytes = bytes;
  return imported(files, at, name);
}

Mesh load_mesh_file(const std::string& path) {
  const std::string name = "model file " + in_quotes(path);
  const std::string at = name + ": ";
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (!std::filesystem::exists(status)) {
    throw InputError(at + "no such file; check the path");
  }
  if (std::filesystem::is_directory(status)) {
    throw InputError(at + "is a directory, not a model file");
  }
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error || !std::filesystem::is_regular_file(status)) {
    throw InputError(at + "not a regular file that can be read");
  }
  if (size == 0) {
    throw InputError(at + "is empty");
  }
  if (size > kMaxModelFileBytes) {
    throw InputError(at + std::to_string((size + (std::uintmax_t{1} << 20U) - 1) >> 20U) +
                     " MB, larger than the limit of 256 MB; simplify the model first");
  }
  std::ifstream file(path, std::ios::binary);
  std::array<char, kHeadBytes> head{};
  file.read(head.data(), head.size());
  if (file.bad() || (!file && file.gcount() == 0)) {
    throw InputError(at + "cannot be read; check its permissions");
  }
  check_declared_triangles(std::string_view(head.data(), static_cast<std::size_t>(file.gcount())),
                           size, at);
  ModelFiles files;
  files.model = path;
  files.folder = std::filesystem::weakly_canonical(
      std::filesystem::absolute(path, error).parent_path(), error);
  return imported(files, at, name);
}

}  // namespace donut

// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "donut/mesh/mesh.hpp"

namespace donut {

// Larger files, or more triangles, are refused before they are read where the file says how
// many it holds (binary STL, PLY), and after reading otherwise.
inline constexpr std::uintmax_t kMaxModelFileBytes = std::uintmax_t{256} << 20U;
inline constexpr std::size_t kMaxModelTriangles = 5'000'000;

// Reads a mesh file (OBJ, STL ascii and binary, PLY, glTF and whatever else the importer knows)
// through Open Asset Import Library. Throws InputError, one line naming the file and what is
// wrong with it, for a file that is missing, unreadable, too large, not a mesh or a broken one,
// or one that refers to a file (a glTF's buffer, an OBJ's materials) outside its own folder.
Mesh load_mesh_file(const std::string& path);

// The same from bytes in memory (for the fuzz target); `name` is what messages call them, and
// its extension tells the importer the format (it guesses from the bytes without one). Bytes
// that refer to another file are refused.
Mesh load_mesh_bytes(std::span<const std::byte> bytes, std::string_view name);

}  // namespace donut

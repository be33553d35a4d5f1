// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>

struct aiFileIO;

namespace donut {

// The files the importer opens for one model: the model itself (a file, or bytes in memory) and
// the files it refers to (a glTF's buffers, an OBJ's materials), which must lie in the model's
// folder or below it, for a model must not make the program read what it names elsewhere; a
// model in memory may refer to none. The first reference refused is kept for the message.
struct ModelFiles {
  std::string model;                 // the name the importer is given for the model
  std::span<const std::byte> bytes;  // the model's, when it is read from memory
  std::filesystem::path folder;      // where references may lie, resolved; empty for nowhere
  std::string refused;               // the first reference refused, as the importer asked
};

// The importer's file system for `files` (which must outlive its use).
aiFileIO file_system(ModelFiles& files);

// Why the model is refused for what it refers to (files.refused), the reference as the model
// wrote it where it can be told.
std::string refusal(const ModelFiles& files);

}  // namespace donut

// SPDX-License-Identifier: MIT
#include "donut/mesh/model_files.hpp"

#include <assimp/cfileio.h>

#include <algorithm>
#include <cstdio>
#include <string_view>

#include "donut/text/printable.hpp"

namespace donut {
namespace {

std::FILE* stream_of(aiFile* file) {
  return reinterpret_cast<std::FILE*>(file->UserData);
}

std::size_t stream_size(aiFile* file) {
  std::FILE* stream = stream_of(file);
  const long at = std::ftell(stream);
  std::fseek(stream, 0, SEEK_END);
  const long size = std::ftell(stream);
  std::fseek(stream, at, SEEK_SET);
  return size > 0 ? static_cast<std::size_t>(size) : 0;
}

// The importer's handle on an open stream, for reading only; none for no stream.
aiFile* file_of(std::FILE* stream) {
  if (stream == nullptr) {
    return nullptr;
  }
  return new aiFile{[](aiFile* file, char* buffer, std::size_t size, std::size_t count) {
                      return std::fread(buffer, size, count, stream_of(file));
                    },
                    [](aiFile*, const char*, std::size_t, std::size_t) { return std::size_t{0}; },
                    [](aiFile* file) {
                      const long at = std::ftell(stream_of(file));
                      return at > 0 ? static_cast<std::size_t>(at) : 0;
                    },
                    stream_size,
                    [](aiFile* file, std::size_t offset, aiOrigin origin) {
                      const int from = origin == aiOrigin_SET   ? SEEK_SET
                                       : origin == aiOrigin_CUR ? SEEK_CUR
                                                                : SEEK_END;
                      return std::fseek(stream_of(file), static_cast<long>(offset), from) == 0
                                 ? aiReturn_SUCCESS
                                 : aiReturn_FAILURE;
                    },
                    [](aiFile*) {},
                    reinterpret_cast<char*>(stream)};
}

bool lies_in(const std::filesystem::path& folder, const char* name) {
  std::error_code error;
  const std::filesystem::path place =
      std::filesystem::weakly_canonical(std::filesystem::absolute(name, error), error);
  if (folder.empty() || error) {
    return false;
  }
  const auto [in_folder, in_place] =
      std::mismatch(folder.begin(), folder.end(), place.begin(), place.end());
  return in_folder == folder.end() && in_place != place.end();
}

aiFile* open_file(aiFileIO* io, const char* name, const char* mode) {
  ModelFiles& files = *reinterpret_cast<ModelFiles*>(io->UserData);
  if (std::string_view(mode).find_first_of("wa+") != std::string_view::npos) {
    return nullptr;
  }
  if (name == files.model) {
    return file_of(files.bytes.empty() ? std::fopen(name, "rb")
                                       : ::fmemopen(const_cast<std::byte*>(files.bytes.data()),
                                                    files.bytes.size(), "rb"));
  }
  if (!lies_in(files.folder, name)) {
    if (files.refused.empty()) {
      files.refused = name;
    }
    return nullptr;
  }
  return file_of(std::fopen(name, "rb"));
}

void close_file(aiFileIO*, aiFile* file) {
  if (file != nullptr) {
    std::fclose(stream_of(file));
    delete file;
  }
}

}  // namespace

aiFileIO file_system(ModelFiles& files) {
  return {open_file, close_file, reinterpret_cast<char*>(&files)};
}

std::string refusal(const ModelFiles& files) {
  if (files.folder.empty()) {
    return "refers to another file, " + in_quotes(files.refused) +
           ", and a model read from memory can refer to none";
  }
  const std::string beside = std::filesystem::path(files.model).parent_path().string() + "/";
  const std::string reference =
      files.refused.starts_with(beside) ? files.refused.substr(beside.size()) : files.refused;
  return "refers to " + in_quotes(reference) +
         ", which is outside the model's folder; only files in it or below it are read";
}

}  // namespace donut

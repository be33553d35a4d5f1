#include "donut/assets.hpp"

#include <system_error>

#include "donut/install_paths.hpp"

namespace donut {

std::vector<std::filesystem::path> ramp_search_path(const std::filesystem::path& executable) {
  const std::filesystem::path bin = executable.parent_path();
  return {bin / "assets" / "ramps", bin.parent_path() / "share" / "donut-tui" / "ramps",
          std::filesystem::path(kInstalledDataDir) / "ramps"};
}

std::optional<std::filesystem::path> find_ramp_directory(const std::filesystem::path& executable) {
  for (const auto& candidate : ramp_search_path(executable)) {
    std::error_code error;
    if (std::filesystem::is_directory(candidate, error)) {
      return candidate;
    }
  }
  return std::nullopt;
}

std::filesystem::path current_executable(const std::filesystem::path& fallback) {
  std::error_code error;
  auto path = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::absolute(fallback, error) : path;
}

}  // namespace donut

# Sourced by scripts/run and scripts/test: installs the Debian packages named in $@ that are
# missing, using sudo when not root.
install_missing_packages() {
  local missing=() package
  for package in "$@"; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
      missing+=("$package")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || {
      echo "donut-tui: need the Debian packages ${missing[*]}; run this as root or install sudo" >&2
      return 1
    }
    sudo=sudo
  fi
  echo "Installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get install -y --no-install-recommends "${missing[@]}" ||
    { $sudo apt-get update && $sudo apt-get install -y --no-install-recommends "${missing[@]}"; }
}

# ncurses-term has the direct-colour terminfo entries (tmux-direct, xterm-direct) that 24-bit
# colour under COLORTERM=truecolor needs at run time.
# libassimp-dev reads the model files of --model.
BUILD_PACKAGES=(cmake make g++ libncurses-dev ncurses-base ncurses-term libcli11-dev
  nlohmann-json3-dev libtomlplusplus-dev libassimp-dev libpng-dev)
# groff-base renders the man page (groff -man), bash-completion runs the completion's test,
# asciinema replays the recordings.
TEST_PACKAGES=(libgtest-dev libbenchmark-dev tmux python3 python3-pexpect python3-pyte valgrind
  clang-format groff-base bash-completion asciinema)
CI_PACKAGES=(clang-tidy)
# scripts/screenshots and the screenshot tests: xterm with DejaVu Sans Mono on Xvfb, shot with
# ImageMagick's import.
SCREENSHOT_PACKAGES=(xvfb xterm imagemagick fonts-dejavu-core)
CI_PACKAGES+=(clang)  # the clang preset
# scripts/test-arm64: the cross compiler, qemu-user to run what it builds, and the arm64 libraries
# the program and the unit tests link (multiarch; CLI11 and nlohmann-json are headers only, for
# any architecture, toml++ is a library; assimp's CMake package names zlib's libz.so, which
# zlib1g-dev:arm64 brings).
ARM64_PACKAGES=(g++-aarch64-linux-gnu qemu-user libc6:arm64 libstdc++6:arm64 libncurses-dev:arm64
  libgtest-dev:arm64 libtomlplusplus-dev:arm64 libassimp-dev:arm64 zlib1g-dev:arm64
  libpng-dev:arm64)

# Configures and builds the tree at $1 with the CMake preset $2 (CMakePresets.json: release is
# build/). Configuring every time is cheap, picks up packages installed since, and mends a
# configure that failed.
build_preset() {
  local source=$1 preset=$2
  (cd "$source" && cmake --preset "$preset" >/dev/null &&
    cmake --build --preset "$preset" -j "$(nproc)")
}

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

BUILD_PACKAGES=(cmake make g++ libncurses-dev ncurses-base libcli11-dev)
TEST_PACKAGES=(libgtest-dev libbenchmark-dev tmux python3 python3-pexpect python3-pyte valgrind
  clang-format)

# Configures and builds the tree at $1 into $2 with the CMake arguments that follow. Configuring
# every time is cheap, picks up packages installed since, and mends a configure that failed.
build_tree() {
  local source=$1 build=$2
  shift 2
  cmake -S "$source" -B "$build" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
  cmake --build "$build" -j "$(nproc)"
}

# Shared set-up for deploy/demo.sh and deploy/test.sh: Debian packages, then a build.
# Sourced, not executed.

GRINDID_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD_DIR=${BUILD_DIR:-$GRINDID_ROOT/build}
BUILD_TYPE=${BUILD_TYPE:-Release}
JOBS=${JOBS:-$(nproc)}

# Everything the build, the tests and the report need, by Debian package name.
GRINDID_PACKAGES=(
  build-essential cmake pkg-config
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libeigen3-dev libspdlog-dev libyaml-cpp-dev libcli11-dev
  libsqlite3-dev sqlite3
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox
  cyclonedds-dev cyclonedds-tools
)

log() { printf '\033[1m[grindid]\033[0m %s\n' "$*"; }

install_packages() {
  local missing=()
  for package in "${GRINDID_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
      missing+=("$package")
  done
  if ((${#missing[@]} == 0)); then
    log "Debian packages: all ${#GRINDID_PACKAGES[@]} present"
    return
  fi
  log "installing Debian packages: ${missing[*]}"
  local sudo=()
  ((EUID == 0)) || sudo=(sudo)
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends \
    "${missing[@]}"
}

build_project() {
  log "configuring ($BUILD_TYPE) in $BUILD_DIR"
  cmake -S "$GRINDID_ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE="$BUILD_TYPE" "$@"
  log "building with $JOBS jobs"
  cmake --build "$BUILD_DIR" -j "$JOBS"
}

# Killed DDS processes leave shared-memory segments behind; remove them.
clean_shared_memory() {
  command -v fastdds >/dev/null && fastdds shm clean >/dev/null 2>&1 || true
}

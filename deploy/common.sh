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
  libpq-dev postgresql
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox
  cyclonedds-dev cyclonedds-tools
)
# The suites that need no DDS (deploy/test.sh --sanitize --unit): the unit suites, and
# grindid-offline end to end (its blackbox suite builds and starts the executable).
GRINDID_UNIT_TEST_TARGETS=(
  grindid_config_tests grindid_io_tests grindid_netft_tests grindid_preprocess_tests
  grindid_sim_tests grindid_analysis_tests grindid_estimation_tests
  grindid_estimation_allocation_tests grindid_store_tests grindid_checkpoint_tests
  grindid_offline_blackbox_tests
)
# deploy/fuzz.sh builds with clang and links libFuzzer (Debian 12's LLVM 14).
GRINDID_FUZZ_PACKAGES=(clang-14 libfuzzer-14-dev)

log() { printf '\033[1m[grindid]\033[0m %s\n' "$*"; }

# Extra packages (a mode's own, e.g. the fuzzing compiler) come as arguments.
install_packages() {
  local wanted=("${GRINDID_PACKAGES[@]}" "$@")
  local missing=()
  for package in "${wanted[@]}"; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
      missing+=("$package")
  done
  if ((${#missing[@]} == 0)); then
    log "Debian packages: all ${#wanted[@]} present"
    return
  fi
  log "installing Debian packages: ${missing[*]}"
  local sudo=()
  ((EUID == 0)) || sudo=(sudo)
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends \
    "${missing[@]}"
}

configure_project() {
  log "configuring ($BUILD_TYPE) in $BUILD_DIR"
  cmake -S "$GRINDID_ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE="$BUILD_TYPE" "$@"
}

build_project() {
  configure_project "$@"
  log "building with $JOBS jobs"
  cmake --build "$BUILD_DIR" -j "$JOBS"
}

# Killed DDS processes leave shared-memory segments behind; remove them.
clean_shared_memory() {
  command -v fastdds >/dev/null && fastdds shm clean >/dev/null 2>&1 || true
}

# The sanitized build of deploy/test.sh --sanitize: AddressSanitizer + UndefinedBehaviorSanitizer
# with gcc. -O1 keeps the suite fast enough while the stack traces stay readable; NDEBUG is not
# defined, so Eigen's and our asserts run too. Exports the runtime options every test process
# (and every executable a blackbox test starts) inherits: stop at the first report, so a finding
# fails its test instead of scrolling past.
use_sanitizers() {
  local flags="-fsanitize=address,undefined -fno-omit-frame-pointer"
  SANITIZER_CMAKE_OPTIONS=(
    -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags"
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1"
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
    -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined"
  )
  BUILD_TYPE=RelWithDebInfo
  export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:abort_on_error=0:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=0}
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
}

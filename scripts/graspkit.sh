#!/usr/bin/env bash
# graspkit set-up + run. Idempotent: installs missing Debian packages (apt-get as root, sudo
# otherwise), configures and builds, then runs what was asked:
#   bash scripts/graspkit.sh demo [grasp demo options]   set up, build, run `grasp demo`
#   bash scripts/graspkit.sh test                        set up, build, run the whole test suite
#                                                        (normal build + ASan/UBSan build)
#   bash scripts/graspkit.sh build                       set up and build only
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
JOBS=${JOBS:-$(nproc)}

PACKAGES=(build-essential cmake ninja-build pkg-config git ccache
  libeigen3-dev libopencv-dev libceres-dev libsundials-dev libcli11-dev libyaml-cpp-dev
  nlohmann-json3-dev libplplot-dev plplot-driver-cairo libtbb-dev libnlopt-cxx-dev
  libgtest-dev libgmock-dev libbenchmark-dev clang libclang-rt-dev
  libvisp-core-dev libvisp-visual-features-dev libvisp-vs-dev)

install_packages() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "graspkit: installing ${missing[*]}"
  local SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO=sudo
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

configure_build() {  # dir, extra cmake args...
  local dir=$1; shift
  if [ ! -f "$dir/build.ninja" ]; then
    cmake -S "$ROOT" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
  fi
  cmake --build "$dir" -j "$JOBS"
}

cmd=${1:-build}
shift || true
install_packages
case "$cmd" in
  build)
    configure_build build
    ;;
  demo)
    configure_build build
    ./build/grasp demo "$@"
    ;;
  test)
    # Both suites run even if the first fails; the output ends with both ctest summaries.
    rc=0
    configure_build build
    ctest --test-dir build --output-on-failure -j "$JOBS" 2>&1 | tee build/ctest.log || true
    grep -q "100% tests passed" build/ctest.log || rc=1
    # The same suite under AddressSanitizer + UndefinedBehaviorSanitizer (no benchmarks).
    configure_build build-asan -DGRASPKIT_SANITIZE=ON -DGRASPKIT_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      LSAN_OPTIONS=suppressions="$ROOT/tests/lsan.supp" \
      ctest --test-dir build-asan --output-on-failure -j "$JOBS" 2>&1 | tee build-asan/ctest.log || true
    grep -q "100% tests passed" build-asan/ctest.log || rc=1
    echo
    echo "== Release:"
    grep -E "tests passed|tests failed|Total Test time" build/ctest.log || echo "(no ctest summary)"
    echo "== ASan/UBSan:"
    grep -E "tests passed|tests failed|Total Test time" build-asan/ctest.log || echo "(no ctest summary)"
    exit $rc
    ;;
  *)
    echo "usage: bash scripts/graspkit.sh {build|demo|test}" >&2
    exit 2
    ;;
esac

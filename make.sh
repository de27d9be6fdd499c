#!/usr/bin/env bash
# LEAP build front end. Every command first installs missing Debian packages,
# configures into build/ (Release) and builds, then acts:
#   ./make.sh build
#   ./make.sh run [CASE_DIR] [leap run options]   (default: the dolphin jump's demo, validation/dolphin_jump)
#   ./make.sh test                                 (ctest: unit tests + quick validations; then, with
#                                                   warnings as errors, the native build and the unit
#                                                   tests under AddressSanitizer/UBSan)
#   ./make.sh validate [NAME ...]                  (full validations, writes validation/report/)
#   ./make.sh bench [leap bench options]          (built with -march=native in build-native/)
#   ./make.sh fuzz                                 (libFuzzer with clang in build-fuzz/: the case reader
#                                                   and the mesh loader, LEAP_FUZZ_RUNS inputs each,
#                                                   default 1000000, both at once)
# Environment: LEAP_CMAKE_ARGS (extra cmake arguments, e.g. -DLEAP_NATIVE=ON), LEAP_JOBS.
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(cmake g++ make pkg-config libeigen3-dev libassimp-dev libhdf5-dev hdf5-tools
  libsundials-dev libtomlplusplus-dev libcli11-dev libfmt-dev libgtest-dev
  python3-numpy python3-matplotlib python3-h5py paraview python3-paraview xvfb xauth)

ensure_packages() {
  local missing=()
  for p in "${PACKAGES[@]}" "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "make.sh: installing missing Debian packages: ${missing[*]}"
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "make.sh: need root (or sudo) to install ${missing[*]}" >&2; exit 1; }
    sudo=sudo
  fi
  $sudo apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
}

build() {
  ensure_packages
  # shellcheck disable=SC2086
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DLEAP_WERROR=OFF ${LEAP_CMAKE_ARGS:-} >/dev/null
  cmake --build build -j "${LEAP_JOBS:-$(nproc)}"
}

cmd="${1:-build}"
[ $# -gt 0 ] && shift
case "$cmd" in
  build) build ;;
  run)
    build
    if [ $# -gt 0 ] && [ "${1#-}" = "$1" ]; then
      case_dir="$1"
      shift
      exec build/leap run "$case_dir" "$@"
    fi
    # The mission case's demo (dx = 0.1 m): the run, then its plots, the comparison with the paper's
    # numbers and the rendered snapshots (validation/dolphin_jump/report.py).
    out="validation/dolphin_jump/output"
    build/leap run validation/dolphin_jump --preset demo -o "$out" "$@"
    exec /usr/bin/python3 validation/dolphin_jump/report.py "$out" --leap build/leap ;;
  test)
    build
    # One test at a time: each runs OpenMP on every core; two at once on 2 cores took the suite from
    # about 10 to 16 minutes (measured).
    ctest --test-dir build --output-on-failure
    # Development checks: warnings are errors here (never in a user's build), in the native variant
    # (-march=native, with AVX-512 where the CPU has it) and in the sanitizer build.
    echo "make.sh: the native build (-march=native, warnings as errors) in build-native-check/"
    # shellcheck disable=SC2086
    cmake -S . -B build-native-check -DCMAKE_BUILD_TYPE=Release -DLEAP_NATIVE=ON -DLEAP_WERROR=ON ${LEAP_CMAKE_ARGS:-} >/dev/null
    cmake --build build-native-check -j "${LEAP_JOBS:-$(nproc)}" --target leap
    echo "make.sh: unit tests under AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/, warnings as errors)"
    # Only the two model instances the unit tests run (drivers/CMakeLists.txt); with all five this
    # build took 31 of the CI's 50 minutes. Without the four test sources that instantiate the
    # kernels themselves (tests/CMakeLists.txt): ctest has run them above, in Release.
    # shellcheck disable=SC2086
    cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Release -DLEAP_SANITIZE=ON -DLEAP_WERROR=ON \
      "-DLEAP_TWO_PHASE_INSTANCES=D3Q15:D3Q19:double;D3Q15:D3Q27:double" \
      "-DLEAP_SANITIZE_SKIP_TESTS=test_two_phase.cpp;test_determinism.cpp;test_capillary_pressure.cpp;test_les.cpp" \
      ${LEAP_CMAKE_ARGS:-} >/dev/null
    cmake --build build-asan -j "${LEAP_JOBS:-$(nproc)}" --target leap_tests
    # Without the free eel's 1,500 fluid steps: 321 s under the sanitizers (measured), and the same
    # swimmer coupling runs there in SwimmerFluid.BentStillBodyStaysAtRest; the eel's momentum is
    # checked in ctest above.
    exec env ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
      build-asan/tests/leap_tests --gtest_brief=1 --gtest_filter=-SwimmerFluid.FreeEelConservesTheMomentumOfFluidAndBody ;;
  validate)
    build
    exec /usr/bin/python3 validation/run.py --leap build/leap "$@" ;;
  bench)
    # Benchmarks measure this machine: build for its CPU (-march=native) in build-native/.
    ensure_packages
    # shellcheck disable=SC2086
    cmake -S . -B build-native -DCMAKE_BUILD_TYPE=Release -DLEAP_NATIVE=ON -DLEAP_WERROR=OFF ${LEAP_CMAKE_ARGS:-} >/dev/null
    cmake --build build-native -j "${LEAP_JOBS:-$(nproc)}" --target leap
    exec build-native/leap bench "$@" ;;
  fuzz)
    # Debian's clang with its libFuzzer runtime; everything instrumented with ASan and UBSan.
    ensure_packages clang libclang-rt-dev
    cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
      -DLEAP_FUZZ=ON -DLEAP_WERROR=OFF >/dev/null
    cmake --build build-fuzz -j "${LEAP_JOBS:-$(nproc)}" --target fuzz_case fuzz_mesh
    exec /usr/bin/python3 tests/fuzz/run_fuzz.py build-fuzz "${LEAP_FUZZ_RUNS:-1000000}" ;;
  *)
    echo "usage: ./make.sh {build|run [CASE_DIR] [options]|test|validate [NAME ...]|bench [options]|fuzz}" >&2
    exit 2 ;;
esac

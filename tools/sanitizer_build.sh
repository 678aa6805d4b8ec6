#!/usr/bin/env bash
# Sourced by tools/sanitize.sh and fuzz/run.sh: how the sanitizer builds are configured.
#   build-asan/  clang, ASan + UBSan + libFuzzer's coverage (fuzzer-no-link) on every library:
#                the unit tests and the fuzz harnesses (linked with -fsanitize=fuzzer) share it,
#                so CI compiles the libraries once for both.
#   build-tsan/  clang, TSan: the libraries and the threading test executables only, against a
#                oneTBB built with TSan (ogmp_tsan_tbb).
# Both: -O1 -g1 (sanitizers need frame pointers and line numbers, not full debug info or -O2),
# NDEBUG as in Release (the tests assert the Release behaviour), and one unity source per target
# (CMAKE_UNITY_BUILD) so Eigen's and Bullet's headers are parsed once per target, not per file;
# the test files (not joined: they share helper names) use one precompiled header per test
# executable for Catch2, Eigen and the standard library (OGMP_TEST_PCH).
ogmp_sanitizer_jobs="${OGMP_JOBS:-$(nproc)}"
# ccache caches a file compiled with a precompiled header only with these (its manual,
# "Precompiled headers"); without a compiler cache they change nothing.
export CCACHE_SLOPPINESS="${CCACHE_SLOPPINESS:-pch_defines,time_macros,include_file_mtime,include_file_ctime}"

ogmp_configure_sanitizer() {  # ogmp_configure_sanitizer DIR SANITIZE_FLAGS LINK_FLAGS CMAKE_ARGS...
  local dir="$1" flags="$2" link="$3"
  shift 3
  local launcher=()
  command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  command -v clang++ > /dev/null ||
    { echo "sanitizers: clang++ is missing (tools/bootstrap.sh installs clang)" >&2; return 1; }
  # -DOGMP_ARCH=: the baseline instruction set, as CI's Release build and Debian's Bullet. With
  # FMA available, clang contracts a*b+c in Bullet's inline helpers (btPlaneSpace1, btVector3's
  # operators) wherever it emits them out of line, and the linker keeps one such copy for the
  # whole program, so the tests that compare with Debian's Bullet bit for bit would differ
  # (tests/engine/contact_solver_sweep_test.cpp).
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    "${launcher[@]}" -DCMAKE_UNITY_BUILD=ON -DOGMP_TEST_PCH=ON -DOGMP_ARCH= \
    -DCMAKE_CXX_FLAGS="$flags -fno-omit-frame-pointer" \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
    -DCMAKE_EXE_LINKER_FLAGS="$link" -DCMAKE_SHARED_LINKER_FLAGS="$link" "$@" > /dev/null
}

ogmp_configure_asan() {
  ogmp_configure_sanitizer build-asan \
    "-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined" \
    "-fsanitize=address,undefined" -DOGMP_FUZZ=ON -DOGMP_TEST_CLI=OFF
}

# oneTBB built with TSan, into build-tsan/onetbb/ (once; about 100 CPU s). Debian's libtbb is
# not instrumented: TSan sees neither its synchronisation nor its accesses, so every task
# would race with the thread that spawned it, and a suppression broad enough to hide that
# (race:libtbb.so, matching any frame) hid our own races too (a planted one went unreported).
# The source is Debian's own package (apt-get source, with a private deb-src list, so the
# machine's apt configuration is left alone).
ogmp_tsan_tbb() {
  local root="$PWD/build-tsan/onetbb"
  [[ -f "$root/install/lib/cmake/TBB/TBBConfig.cmake" ]] && return 0
  local version
  version="$(dpkg-query -W -f='${source:Version}' libtbb-dev)"
  mkdir -p "$root/apt/lists/partial" "$root/apt/parts"
  printf 'Types: deb-src\nURIs: http://deb.debian.org/debian\nSuites: bookworm bookworm-updates\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' \
    > "$root/apt/parts/debian-src.sources"
  local apt=(-o Dir::Etc::SourceList=/dev/null -o "Dir::Etc::SourceParts=$root/apt/parts"
    -o "Dir::State::Lists=$root/apt/lists" -o APT::Sandbox::User=root)
  apt-get "${apt[@]}" update -qq
  (cd "$root" && apt-get "${apt[@]}" source -qq --download-only "onetbb=$version" &&
    rm -rf src && dpkg-source -x onetbb_*.dsc src > /dev/null 2>&1) ||
    { echo "sanitizers: could not fetch Debian's onetbb source (apt-get source)" >&2; return 1; }
  cmake -S "$root/src" -B "$root/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DTBB_SANITIZE=thread \
    -DTBB_TEST=OFF -DTBBMALLOC_BUILD=OFF -DTBB_EXAMPLES=OFF -DTBB_STRICT=OFF \
    -DCMAKE_INSTALL_PREFIX="$root/install" > /dev/null
  cmake --build "$root/build" -j "$ogmp_sanitizer_jobs"
  cmake --install "$root/build" > /dev/null
}

ogmp_configure_tsan() {
  ogmp_tsan_tbb
  ogmp_configure_sanitizer build-tsan "-fsanitize=thread" "-fsanitize=thread" -DOGMP_TEST_CLI=OFF \
    -DTBB_DIR="$PWD/build-tsan/onetbb/install/lib/cmake/TBB"
}

# Shared by scripts/demo, scripts/test and scripts/rebaseline: configure + build one build directory.
# Usage: p9_build DIR [cmake args...] [--target TARGET...]
#   Targets after --target are built with what they need and nothing else (default: all).
#   The defaults, which later cmake args override: -O2 without debug information (a third less
#   compile time than RelWithDebInfo's -O2 -g; configure a build folder of your own for a debugger)
#   and GCC's warnings as errors. scripts/demo and scripts/test configure build/ the same way, so
#   running one after the other rebuilds nothing the first built.
P9_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
P9_JOBS=${P9_JOBS:-$(nproc)}
# Debian 12's clang 14 with its compiler-rt (ASan, UBSan and libFuzzer runtimes) and symbolizer:
# the sanitizer build of scripts/test and the fuzzers of scripts/fuzz.
P9_CLANG_PACKAGES=(clang libclang-rt-14-dev llvm-14)

p9_build() {
  local dir=$1; shift
  local cmake_args=() targets=()
  while [ $# -gt 0 ]; do
    if [ "$1" = --target ]; then shift; targets=("$@"); break; fi
    cmake_args+=("$1"); shift
  done
  cmake -S "$P9_ROOT" -B "$P9_ROOT/$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG" \
    -DP9_WERROR=ON ${cmake_args[@]+"${cmake_args[@]}"} >/dev/null
  local started=$SECONDS
  cmake --build "$P9_ROOT/$dir" --parallel "$P9_JOBS" ${targets[@]+--target "${targets[@]}"}
  echo "== built $dir${targets[*]:+ (${targets[*]})} in $((SECONDS - started)) s"
}

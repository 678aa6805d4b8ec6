# Sourced by the benchmark scripts (bench/mpi/compare_ranks.sh, bench/scaling/run_scaling.sh),
# what each of them needs first:
#   source "$(dirname "${BASH_SOURCE[0]}")/../bench_script.sh" NAME "${1:-}" [TOOL ...]
# sets ROOT (the repository), BUILD (the given build directory, default ROOT/build) and OGMP
# (BUILD/bin/ogmp); fails, naming NAME and the cmake command, unless ogmp and each TOOL
# (BUILD/bin/TOOL) are built; makes a scratch directory $tmp, removed on exit; and defines
# load_average [FIELDS] (/proc/loadavg's 1-, 5-, 15-minute figures; default the first).
bench_name="$1"
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${2:-$ROOT/build}"
OGMP="$BUILD/bin/ogmp"
shift 2
for bench_tool in ogmp "$@"; do
  [[ -x "$BUILD/bin/$bench_tool" ]] || {
    echo "$bench_name: '$BUILD/bin/$bench_tool' not built (cmake --build $BUILD --target ogmp $*)" >&2
    exit 1
  }
done
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
load_average() { cut -d' ' -f"${1:-1}" /proc/loadavg; }

#!/usr/bin/env bash
# Installs the dependencies (when missing), configures (when not yet configured) and builds
# derivcheck with the given CMake preset (default: "default", into build/). Fast when nothing
# changed: the dependency check and a no-op Ninja build take well under a second.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
preset=${1:-default}
case "$preset" in
  default) dir="$root/build" ;;
  *) dir="$root/build-$preset" ;;
esac
bash "$root/scripts/install-deps.sh"
# under the sanitizers, test discovery runs the test binaries at build time: CLN's and GiNaC's
# start-up allocations are suppressed there as in the test runs (tests/lsan.supp)
if [ "$preset" = asan ]; then export LSAN_OPTIONS="suppressions=$root/tests/lsan.supp:print_suppressions=0"; fi
if [ ! -f "$dir/build.ninja" ]; then
  cmake --preset "$preset" -S "$root" >/dev/null
fi
cmake --build "$dir" -- -j"$(nproc)" | { grep -vE '^\[[0-9]+/[0-9]+\]|^ninja: no work to do' || true; } >&2

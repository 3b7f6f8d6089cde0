#!/usr/bin/env bash
# Installs the dependencies (when missing), configures (when not yet configured) and builds the
# given targets (default: all) with the given CMake preset (default: "default", into build/):
#   scripts/build.sh [PRESET] [TARGET...]
#   scripts/build.sh default derivcheck      # the binary alone: what scripts/derivcheck builds
# Says what it is doing, on stderr, one line per phase ("configuring", "building derivcheck:
# 37/62"): on a terminal ninja shows its own progress; otherwise (a CI log) a line every 10 %
# of the build, and a line at least every 10 s, so a long compile or link is never silent.
# Fast when nothing changed: the dependency check and a no-op ninja take a small fraction of
# a second, and print nothing.
#   DERIVCHECK_CMAKE_ARGS="-DX=Y ..."  extra arguments for the first configure (scripts/bench)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
preset=${1:-default}
shift || true
targets=("$@")
case "$preset" in
  default) dir="$root/build" ;;
  *) dir="$root/build-$preset" ;;
esac
what=${targets[*]:-everything}

say() { echo "derivcheck: $*" >&2; }

# Runs a quiet command (its output goes to a log, shown if it fails) and says every 10 s that
# it is still at it, so that a slow phase is never silent for long.
#   with_heartbeat "configuring" LOG cmd args...
with_heartbeat() {
  local phase=$1 log=$2 begin=$SECONDS next=10
  shift 2
  "$@" >"$log" 2>&1 &
  local pid=$!
  while kill -0 "$pid" 2>/dev/null; do
    sleep 1
    if [ $(( SECONDS - begin )) -ge "$next" ]; then
      say "still $phase ($(( SECONDS - begin )) s)"
      next=$(( next + 10 ))
    fi
  done
  if ! wait "$pid"; then
    cat "$log" >&2
    say "$phase failed"
    return 1
  fi
}

bash "$root/scripts/install-deps.sh"
# under the sanitizers, test discovery runs the test binaries at build time: CLN's and GiNaC's
# start-up allocations are suppressed there as in the test runs (tests/lsan.supp)
if [ "$preset" = asan ]; then export LSAN_OPTIONS="suppressions=$root/tests/lsan.supp:print_suppressions=0"; fi
if [ ! -f "$dir/build.ninja" ]; then
  say "configuring ${dir#"$root"/}/ (cmake --preset $preset)"
  mkdir -p "$dir"
  # shellcheck disable=SC2086  # DERIVCHECK_CMAKE_ARGS is a list of words
  with_heartbeat configuring "$dir/configure.log" cmake --preset "$preset" -S "$root" ${DERIVCHECK_CMAKE_ARGS:-}
fi

jobs=$(nproc)
start=$SECONDS
if [ -t 2 ]; then
  # a terminal: ninja's own status line, updated as it goes
  say "building $what (ninja -j$jobs in ${dir#"$root"/}/)"
  ninja -C "$dir" -j"$jobs" "${targets[@]}" >&2
else
  # a log: ninja's "[37/62] Building ..." lines, reduced to one per 10 % and a heartbeat
  status=0
  last_step=0 last_decile=0 last_said=$SECONDS total=0
  while true; do
    # A short read timeout, and the heartbeat checked after every line too: lines that arrive
    # more often than the timeout but cross no 10 % mark must not keep the log silent.
    if IFS= read -r -t 2 line; then
      if [[ $line =~ ^\[([0-9]+)/([0-9]+)\]\ (Re-checking globbed|Re-running CMake) ]]; then
        continue  # ninja's own bookkeeping, on every run
      elif [[ $line =~ ^\[([0-9]+)/([0-9]+)\] ]]; then
        [ "$total" -eq 0 ] && say "building $what: ${BASH_REMATCH[2]} steps, -j$jobs (${dir#"$root"/}/)"
        last_step=${BASH_REMATCH[1]} total=${BASH_REMATCH[2]}
        decile=$(( last_step * 10 / total ))
        if [ "$decile" -gt "$last_decile" ]; then
          last_decile=$decile last_said=$SECONDS
          say "building $what: $last_step/$total ($(( SECONDS - start )) s)"
        fi
      elif [[ $line =~ ^ninja-exit:\ ([0-9]+)$ ]]; then
        status=${BASH_REMATCH[1]}
      elif [[ $line != "ninja: "* ]]; then
        echo "$line" >&2  # compiler errors and warnings
      fi
    elif [ $? -le 128 ]; then
      break  # end of ninja's output
    fi
    # nothing said for 10 s (a long compile, the link, or steps within one 10 % band)
    if [ "$total" -gt 0 ] && [ $(( SECONDS - last_said )) -ge 10 ]; then
      last_said=$SECONDS
      say "building $what: $last_step/$total ($(( SECONDS - start )) s)"
    fi
  done < <(ninja -C "$dir" -j"$jobs" "${targets[@]}" 2>&1; echo "ninja-exit: $?")
  if [ "$status" -ne 0 ]; then say "building $what failed (ninja exit $status)"; exit "$status"; fi
fi
[ -t 2 ] || [ "$total" -gt 0 ] && say "built $what in $(( SECONDS - start )) s"
exit 0

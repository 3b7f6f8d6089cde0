#!/usr/bin/env bash
# Installs every Debian package derivcheck needs to build, test and typeset.
# Idempotent and fast when nothing is missing: a stamp file records the package list of the
# last successful check; while it matches and is newer than dpkg's database, nothing else runs
# (no process is started: ~5 ms). Otherwise one dpkg-query call checks every package at once.
# Must run as root (or with sudo available); it uses apt-get and nothing else from the network.
#   DERIVCHECK_DEPS_STAMP=FILE  the stamp (default .install-deps.stamp in the source tree)
#   --bench  also the peers of `scripts/bench --peers` (optional, not needed to build or test):
#            SymPy and numpy for /usr/bin/python3, and Maxima
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

packages=(
  build-essential cmake ninja-build ccache pkg-config git
  libginac-dev libcln-dev          # exact symbolic algebra over CLN rationals (the trusted core)
  libflint-dev                     # fast multivariate polynomials (Groebner search, big expansions)
  libeigen3-dev                    # independent numeric twin for cross-checking every verdict
  catch2                           # unit tests (Catch2 2.13)
  libcli11-dev                     # command-line parsing
  nlohmann-json3-dev libpugixml-dev  # JSON and JUnit XML reports
  texlive-latex-base texlive-latex-recommended texlive-fonts-recommended  # compile generated LaTeX in tests
  texlive-pictures                 # pgf (pgfmath.sty), which Beamer needs: slides with \input fragments
  poppler-utils                    # pdftoppm: PNG previews of generated PDFs
  python3 universal-ctags clang-format clang-tidy  # house rules: tests/structure/ (layering, function length), scripts/format, scripts/tidy
)
if [ "${1:-}" = --bench ]; then
  packages+=(python3-sympy python3-numpy maxima)  # the peers of the table in docs/performance.md
fi

stamp=${DERIVCHECK_DEPS_STAMP:-$root/.install-deps.stamp}
dpkg_db=/var/lib/dpkg/status
wanted="${packages[*]}"

# The fast path, in bash builtins only: the same list was found installed after dpkg's database
# last changed (installing or removing any package touches it).
if [ -f "$stamp" ] && [ "$stamp" -nt "$dpkg_db" ]; then
  recorded=""
  IFS= read -r recorded < "$stamp" || true
  [ "$recorded" = "$wanted" ] && exit 0
fi

# One dpkg-query for all packages; a package dpkg has never heard of prints nothing, so what is
# missing is what does not come back as installed.
installed=$(dpkg-query -W -f='${Package} ${db:Status-Status}\n' "${packages[@]}" 2>/dev/null || true)
missing=()
for p in "${packages[@]}"; do
  [[ $'\n'"$installed"$'\n' == *$'\n'"$p installed"$'\n'* ]] || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "derivcheck: installing ${#missing[@]} packages: ${missing[*]} (apt-get; a few minutes)" >&2
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "install-deps: need root (or sudo) for apt-get" >&2; exit 1; }
    SUDO=sudo
  fi
  export DEBIAN_FRONTEND=noninteractive
  # apt-get in the background, and a line every 10 s: a first install is never silent for long
  log=$(mktemp)
  { $SUDO apt-get update -qq && $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"; } >"$log" 2>&1 &
  pid=$! begin=$SECONDS next=10
  while kill -0 "$pid" 2>/dev/null; do
    sleep 1
    if [ $(( SECONDS - begin )) -ge "$next" ]; then
      echo "derivcheck: still installing packages ($(( SECONDS - begin )) s)" >&2
      next=$(( next + 10 ))
    fi
  done
  if ! wait "$pid"; then cat "$log" >&2; rm -f "$log"; echo "install-deps: apt-get failed" >&2; exit 1; fi
  rm -f "$log"
  echo "derivcheck: installed ${#missing[@]} packages" >&2
fi
# written after dpkg's last change, so that the fast path holds until the next one
printf '%s\n' "$wanted" > "$stamp" 2>/dev/null || true

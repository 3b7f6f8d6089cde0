#!/usr/bin/env bash
# Installs every Debian package derivcheck needs to build, test and typeset.
# Idempotent: when all packages are present it only checks and returns (a fraction of a second).
# Must run as root (or with sudo available); it uses apt-get and nothing else from the network.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config git
  libginac-dev libcln-dev          # exact symbolic algebra over CLN rationals (the trusted core)
  libflint-dev                     # fast multivariate polynomials (Groebner search, big expansions)
  libeigen3-dev                    # independent numeric twin for cross-checking every verdict
  catch2                           # unit tests (Catch2 2.13)
  libfmt-dev libcli11-dev          # formatting; command-line parsing
  nlohmann-json3-dev libpugixml-dev  # JSON and JUnit XML reports
  texlive-latex-base texlive-latex-recommended texlive-fonts-recommended  # compile generated LaTeX in tests
  texlive-pictures                 # pgf (pgfmath.sty), which Beamer needs: slides with \input fragments
  poppler-utils                    # pdftoppm: PNG previews of generated PDFs
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root (or sudo) for apt-get" >&2; exit 1; }
  SUDO=sudo
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null

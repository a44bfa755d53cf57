#!/usr/bin/env bash
# Installs everything penscript needs to build, run and test on a fresh Debian 12 machine.
# Idempotent: packages already present are skipped by apt; npm packages are pinned in package-lock.json.
set -euo pipefail
cd "$(dirname "$0")/.."

APT_PACKAGES=(
  build-essential cmake ninja-build pkg-config clang clang-format libclang-rt-14-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  nlohmann-json3-dev libcpp-httplib-dev libcli11-dev libsqlite3-dev
  libtorch-dev libopenblas0-openmp libeigen3-dev
  hershey-fonts-data wamerican
  libexpat1-dev
  libpqxx-dev postgresql
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib

)
# Optional tools used by benchmarks, CAD and browser tests; set PENSCRIPT_MINIMAL=1 to skip them.
APT_EXTRA=(tesseract-ocr librsvg2-bin openscad chromium xvfb)

missing=()
# Node.js: the machine's own (it ships npm) if present, else Debian's.
command -v npm >/dev/null 2>&1 || APT_PACKAGES+=(nodejs npm)
for p in "${APT_PACKAGES[@]}" ${PENSCRIPT_MINIMAL:+} $( [ -z "${PENSCRIPT_MINIMAL:-}" ] && echo "${APT_EXTRA[@]}" ); do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get -o DPkg::Lock::Timeout=600 update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get -o DPkg::Lock::Timeout=600 install -y -qq --no-install-recommends "${missing[@]}"
fi

if [ -f package.json ] && [ ! -d node_modules ] || [ package-lock.json -nt node_modules ]; then
  echo "setup: npm ci"
  npm ci --no-audit --no-fund --loglevel=error
fi

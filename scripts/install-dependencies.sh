#!/usr/bin/env bash
# Installs the Debian 12 packages iglic needs to build, test and draw, if any is missing.
# Needs root (apt-get) only when something is missing.
set -euo pipefail

packages=(
  cmake g++ make pkg-config
  libeigen3-dev libcairo2-dev libpng-dev libfontconfig-dev libfreetype-dev libcli11-dev
  nlohmann-json3-dev
  libfmt-dev                                # Dragonbox, for the shortest digits of numbers
  googletest libgtest-dev libbenchmark-dev
  fonts-dejavu-core
  librsvg2-bin poppler-utils libxml2-utils   # the tests check SVG and PDF output with these
  clang libclang-rt-14-dev                  # the fuzz targets (libFuzzer)
  pybind11-dev python3-dev python3-numpy    # the Python module and its tests
  help2man man-db                           # the man page, made from the --help text; its test
  bash-completion parallel dpkg-dev         # completion, sharding and .deb tests
  zsh                                       # the zsh completion's test
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "installing: ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "error: these packages are missing and installing them needs root: ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"

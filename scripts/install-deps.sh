#!/usr/bin/env bash
# Installs the Debian 12 packages the project builds, tests and plots with, and the extra
# packages named as arguments (scripts/check-format.sh: clang-format). Idempotent: skips
# apt-get entirely when every package is already there.
#   scripts/install-deps.sh [PACKAGE...]
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libopencv-dev libpng-dev libgtest-dev libbenchmark-dev
  libmrpt-containers-dev libmrpt-config-dev
  liblcm-dev liblcm-bin libglib2.0-dev libsodium-dev
  gnuplot-nox nlohmann-json3-dev
  iproute2 nftables
  dpkg-dev file systemd
  "$@"
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"

#!/usr/bin/env bash
# Installs what demcal needs to build and test on Debian 12 (run as root). Used by the README's
# first command and by CI, so a fresh machine and CI install the same things.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends \
  build-essential cmake ninja-build pkg-config ca-certificates \
  libtinyxml2-dev libeigen3-dev libceres-dev libfmt-dev catch2 libcli11-dev \
  nlohmann-json3-dev libboost-math-dev \
  clang libclang-rt-14-dev python3 >/dev/null
echo "demcal: Debian packages installed"

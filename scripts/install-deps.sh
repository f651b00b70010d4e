#!/usr/bin/env bash
# Installs every Debian 12 package taskgrasp needs to build, test and benchmark.
# The one install step of the project: README, .ci/run and `scripts/quickstart.sh` call it.
# Idempotent: when everything is present it returns without touching apt.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config ninja-build git
  libeigen3-dev libyaml-cpp-dev libcgal-dev libgmp-dev libmpfr-dev
  libnlopt-cxx-dev coinor-libipopt-dev coinor-libclp-dev
  libfcl-dev libccd-dev libompl-dev libboost-filesystem-dev libboost-serialization-dev
  liburdfdom-dev libtinyxml2-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev libspdlog-dev libfmt-dev libqhull-dev
  libssl-dev python3 python3-jsonschema python3-yaml
  clang libclang-rt-14-dev
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "taskgrasp: installing ${#missing[@]} Debian packages: ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${PACKAGES[@]}" >/dev/null

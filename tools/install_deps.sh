#!/usr/bin/env bash
# Installs the Debian 12 packages aar needs to build, test, package and plot, and only those that
# are missing.
# Idempotent and non-interactive; run as root (or with sudo). Exit code 0 when everything is present.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config git clang-format clang-tidy
  # physics and numerics
  libeigen3-dev libsundials-dev
  # DDS (Fast DDS 2.9, the IDL compiler and its Java runtime, the fastdds CLI)
  libfastrtps-dev libfastcdr-dev fastddsgen default-jre-headless fastdds-tools
  # a second DDS vendor for the interoperability tests (Cyclone DDS 0.10 and its idlc)
  cyclonedds-dev cyclonedds-tools
  # the reference image generator (OpenSceneGraph) and its headless runs (Xvfb, Mesa llvmpipe)
  libopenscenegraph-dev xvfb xauth libgl1-mesa-dri
  # configuration, command lines, JSON
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev rt-tests
  # the sanitizer and fuzzing build (preset asan-ubsan: Clang, its ASan/UBSan/libFuzzer runtimes)
  clang libclang-rt-14-dev
  # DDS-Security files of the tests and tools/make_security.sh
  openssl
  # plots
  gnuplot-nox python3-matplotlib
)

missing=()
for p in "${packages[@]}"; do
  if [ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null)" != "install ok installed" ]; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages present" >&2
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    exec sudo "$0" "$@"
  fi
  echo "install_deps: missing ${missing[*]}; run as root" >&2
  exit 1
fi

echo "install_deps: installing ${#missing[@]} missing package(s): ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "install_deps: done" >&2

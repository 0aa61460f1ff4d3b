#!/usr/bin/env bash
# Installs every Debian 12 package fitgrasp's build, tools and tests need.
# The one package list of the project: the README commands, .ci/run and the Dockerfile call this.
# Idempotent: when everything is present it only runs dpkg-query (well under a second).
set -euo pipefail

PACKAGES=(
  # toolchain (clang-format: scripts/test.sh checks formatting; Debian 12's is version 14)
  build-essential cmake ninja-build ccache pkg-config git clang-format
  # RPC
  libgrpc++-dev protobuf-compiler-grpc libprotobuf-dev protobuf-compiler grpc-proto libssl-dev
  # geometry, collision, vision, logging, config
  # (mpi-default-dev: CMakeLists.txt calls find_package(MPI) for PCL's VTK; libqhull-dev:
  # core/evaluation calls find_package(Qhull); do not rely on libpcl-dev pulling them in)
  libeigen3-dev libnanoflann-dev libpcl-dev mpi-default-dev libqhull-dev libfcl-dev liboctomap-dev
  libopencv-dev libpng-dev
  libspdlog-dev libfmt-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libabsl-dev
  prometheus-cpp-dev
  # tests and benchmarks (python3: bench/single_object_eval.sh, bench/drop_grid.sh,
  # bench/clutter_eval.sh and bench/candidate_pool.sh read the tools' JSON lines with it, and
  # bench/rank_pool.py and bench/learned_rank.py are Python, standard library only)
  libgtest-dev libgmock-dev googletest libbenchmark-dev python3
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${#missing[@]} Debian package(s): ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done" >&2

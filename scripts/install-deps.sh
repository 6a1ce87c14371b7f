#!/usr/bin/env bash
# Installs the Debian 12 packages bucketdem needs, only those missing (idempotent).
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libgtest-dev libgmock-dev libbenchmark-dev
  libyaml-cpp-dev libassimp-dev nlohmann-json3-dev
  libosmesa6-dev libegl-dev libgl-dev libgl1-mesa-dri python3-glad
  libpng-dev libfreetype-dev fonts-dejavu-core zlib1g-dev
  libavcodec-dev libavformat-dev libswscale-dev libavutil-dev
  libnlopt-cxx-dev libboost-math-dev
  libcli11-dev                         # the subcommands' command lines (src/app/cli.h)
  slurmctld slurmd slurm-client munge
  python3                              # tests/bad_inputs/run_cases.py
  clang libclang-rt-dev libomp-dev     # scripts/fuzz.sh: libFuzzer, ASan, UBSan, OpenMP for clang
  libxml2-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
"${sudo_cmd[@]}" apt-get update -q
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"

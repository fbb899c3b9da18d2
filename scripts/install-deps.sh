#!/usr/bin/env bash
# Installs every Debian package zumotwin needs to build, test and run. Idempotent: packages already
# present are skipped, and apt-get runs only when something is missing.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libbullet-dev libbullet-extras-dev   # physics (float libraries; see src/physics/README.md)
  liburdfdom-dev                       # URDF parsing
  libassimp-dev                        # meshes
  libosmesa6-dev                       # off-screen GL (render/)
  ffmpeg                               # `zumotwin render --video` (MP4 of a trial)
  libeigen3-dev                        # math
  libyaml-cpp-dev                      # world files
  libcli11-dev                         # command line
  nlohmann-json3-dev                   # summary.json
  libpng-dev                           # images
  libgtest-dev libgmock-dev            # tests
  libbenchmark-dev                     # micro-benchmarks
  clang-format
  python3-matplotlib                   # experiment plots (scripts/plot_experiment.py, /usr/bin/python3)
  python3-numpy python3-scipy python3-sklearn python3-optuna python3-yaml  # python/ studies
  python3-pandas                       # zumotwin equivalence (python/zumotwin/equivalence.py)
  python3-pytest                       # tests of python/ and scripts/ (/usr/bin/python3)
  slurm-wlm munge                      # the Slurm test: a one-node cluster (scripts/slurm/local-cluster.sh)
  clang libclang-rt-14-dev             # libFuzzer + ASan/UBSan runtimes (scripts/fuzz.sh, fuzz/)
  llvm time                            # llvm-symbolizer (sanitizer reports with file:line), /usr/bin/time (fuzz.sh's CPU seconds)
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}" >&2
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "install-deps: all packages present" >&2
fi

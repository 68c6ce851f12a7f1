#!/usr/bin/env bash
# Installs the Debian 12 packages gfxlabs needs. Idempotent: silent when every
# package is already there. Usage: tools/setup.sh [--test] [--slurm]  (--test adds
# the packages only the test suite needs: Xvfb, Chromium, scikit-image...;
# --slurm those of tools/slurm-grade's one-node cluster, which no test needs)
set -euo pipefail

BUILD_PACKAGES=(
    build-essential cmake ninja-build pkg-config git xz-utils python3
    libglm-dev libstb-dev libtinyobjloader-dev libtomlplusplus-dev
    nlohmann-json3-dev libcli11-dev libfmt-dev catch2
    libglfw3-dev libgl-dev libegl-dev libosmesa6-dev
    libgl1-mesa-dri libegl-mesa0
    bubblewrap ccache mold unzip libssl-dev libopenexr-dev
)
TEST_PACKAGES=(
    xvfb xauth python3-numpy python3-skimage python3-pil chromium
    imagemagick openimageio-tools x11-apps x11-utils libxml2-utils
    clang  # the clang CI leg (CMakePresets.json, tools/test.sh); gfx-grade tolerance's clang++ variants
    yamllint python3-yaml  # the students' workflow (tests/workflow.cmake)
)

SLURM_PACKAGES=(slurm-wlm munge)

wanted=("${BUILD_PACKAGES[@]}")
for option in "$@"; do
    case "$option" in
        --test) wanted+=("${TEST_PACKAGES[@]}") ;;
        --slurm) wanted+=("${SLURM_PACKAGES[@]}") ;;
        *) echo "setup: unknown option $option (tools/setup.sh [--test] [--slurm])" >&2; exit 2 ;;
    esac
done

missing=()
for pkg in "${wanted[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
        missing+=("$pkg")
    fi
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "setup: installing ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null

#!/bin/bash
# A small second pack laid over pack.sh's (run_on_gpu.sh's JULIA_OVERLAY): the
# rebuilt binaries, stripped, with the libraries that pack lacks, lab.toml and
# the manifest path compiled into these binaries. A call carries 64 MiB with
# the checkout and the big pack, so this one must stay around 1 MB: one tar,
# one xz stream (the binaries share most of their code).
#   bench/julia/overlay.sh OUT.tar.xz BUILD/bin/bench-julia [other binaries...]
# A binary named NAME=PATH is packed as bin/NAME (bench-julia-fast=build/fast/bin/bench-julia).
# JULIA_OVERLAY_TOOLS: a folder with eglinfo and glxinfo (Debian's mesa-utils-bin) for glprobe.
set -euo pipefail
out=${1:?output}; shift
root=$(cd "$(dirname "$0")/../.." && pwd)
stage=$(mktemp -d)
mkdir -p "$stage/bin" "$stage/glvnd"
paths=()
for spec in "$@"; do
    name=${spec%%=*}; path=${spec#*=}
    [ "$name" = "$spec" ] && name=$(basename "$path")
    strip -o "$stage/bin/$name" "$path"
    paths+=("$path")
done
# EGL's vendor-neutral loader (GLVND): the machine has NVIDIA's libEGL_nvidia only.
cp -L /lib/x86_64-linux-gnu/libEGL.so.1 "$stage/glvnd/"
if [ -n "${JULIA_OVERLAY_TOOLS:-}" ]; then
    cp "$JULIA_OVERLAY_TOOLS"/eglinfo "$JULIA_OVERLAY_TOOLS"/glxinfo "$stage/bin/"
fi
cp "$root/labs/julia/lab.toml" "$stage/"
[ -f "$root/labs/julia/hidden.toml" ] && cp "$root/labs/julia/hidden.toml" "$stage/"
# The path the binaries read lab.toml from (GFX_LAB_MANIFEST, compiled into those that load it).
manifest=$(cat "${paths[@]}" | grep -a -o -m1 "/[[:alnum:]_./-]*/labs/julia/lab.toml" || true)
manifest=${manifest%%$'\n'*}
# test-julia names it from GFX_SOURCE_DIR, this checkout's root.
echo "${manifest:-$root/labs/julia/lab.toml}" > "$stage/manifest_path.txt"
tar -cf - -C "$stage" . | xz --x86 --lzma2=preset=9e -T1 > "$out"  # BCJ: 7 % smaller on x86 code
rm -rf "$stage"
ls -la "$out"

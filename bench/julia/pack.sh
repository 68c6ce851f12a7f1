#!/bin/bash
# Packs what bench/julia/run_on_gpu.sh needs on a GPU machine that has none of
# this project's dependencies: the binaries (built here with nvcc), the Debian
# libraries they and Xvfb load (libstdc++ too), Debian's glibc apart (glibc/,
# used through its own loader only where the machine's glibc is older than the
# binaries need), Xvfb, xkbcomp and the keyboard data, lab.toml and the path
# the binaries read it from (GFX_LAB_MANIFEST, compiled in).
#   bench/julia/pack.sh BUILD_DIR OUT.tar.xz
set -euo pipefail
build=${1:?build dir}; out=${2:?output}
root=$(cd "$(dirname "$0")/../.." && pwd)
stage=$(mktemp -d)
mkdir -p "$stage/bin" "$stage/lib" "$stage/glibc" "$stage/glvnd" "$stage/share" "$stage/dri"
# JULIA_PACK_BINS: fewer binaries for a call that needs fewer (a call carries
# 64 MiB, the checkout included).
for b in ${JULIA_PACK_BINS:-bin/solution-julia bin/lab-julia bin/bench-julia tests/test-julia}; do
    cp "$build/$b" "$stage/bin/"
done
cp /usr/bin/Xvfb /usr/bin/xkbcomp "$stage/bin/"
cp -r /usr/share/X11/xkb "$stage/share/"
# Xvfb's GLX serves its visuals through Mesa's software DRI driver: without it
# no GLX window opens there, not even for NVIDIA's client-side GLX.
cp -L /usr/lib/x86_64-linux-gnu/dri/swrast_dri.so "$stage/dri/"
for b in "$stage"/bin/* "$stage"/dri/*; do
    ldd "$b" | awk '/=> \// {print $3} /^\t\/lib64/ {print $1}'
done | sort -u | while read -r lib; do
    case "$(basename "$lib")" in
        libc.so*|libm.so*|libpthread*|libdl.so*|librt.so*|ld-linux*) cp -L "$lib" "$stage/glibc/" ;;
        libGL.so*|libGLX.so*|libGLdispatch*|libOpenGL*) cp -L "$lib" "$stage/glvnd/" ;;
        *) cp -L "$lib" "$stage/lib/" ;;
    esac
done
cp -L /lib/x86_64-linux-gnu/libGL.so.1 /lib/x86_64-linux-gnu/libGLX.so.0 "$stage/glvnd/"
cp "$root/labs/julia/lab.toml" "$stage/"
# The hidden cases, read from beside lab.toml.
[ -f "$root/labs/julia/hidden.toml" ] && cp "$root/labs/julia/hidden.toml" "$stage/"
# The path compiled into the binaries (cmake/gfx_lab.cmake's GFX_LAB_MANIFEST).
strings "$build/bin/solution-julia" | grep -m1 "/labs/julia/lab.toml$" > "$stage/manifest_path.txt" || true
[ -s "$stage/manifest_path.txt" ] || echo "$root/labs/julia/lab.toml" > "$stage/manifest_path.txt"
tar -cf - -C "$stage" . | xz -9 -T2 > "$out"
rm -rf "$stage"
ls -la "$out"

#!/bin/bash
# Packs what bench/julia/run_on_gpu.sh needs on a GPU machine that has none of
# this project's dependencies: the binaries (built here with nvcc), the Debian
# libraries they and Xvfb load, Xvfb, xkbcomp and the keyboard data, lab.toml.
#   bench/julia/pack.sh BUILD_DIR OUT.tar.xz
set -euo pipefail
build=${1:?build dir}; out=${2:?output}
stage=$(mktemp -d)
mkdir -p "$stage/bin" "$stage/lib" "$stage/glvnd" "$stage/share"
cp "$build/bin/solution-julia" "$build/bin/lab-julia" "$build/bin/bench-julia" "$build/tests/test-julia" "$stage/bin/"
cp /usr/bin/Xvfb /usr/bin/xkbcomp "$stage/bin/"
cp -r /usr/share/X11/xkb "$stage/share/"
for b in "$stage"/bin/*; do
    ldd "$b" | awk '/=> \// {print $3}'
done | sort -u | while read -r lib; do
    case "$(basename "$lib")" in
        libc.so*|libm.so*|libpthread*|libdl.so*|librt.so*|ld-linux*|libgcc_s*|libstdc++*) ;;
        libGL.so*|libGLX.so*|libGLdispatch*|libOpenGL*) cp -L "$lib" "$stage/glvnd/" ;;
        *) cp -L "$lib" "$stage/lib/" ;;
    esac
done
cp -L /lib/x86_64-linux-gnu/libGL.so.1 /lib/x86_64-linux-gnu/libGLX.so.0 "$stage/glvnd/"
cp "$(dirname "$0")/../../labs/julia/lab.toml" "$stage/"
tar -cJf "$out" -C "$stage" .
rm -rf "$stage"
ls -la "$out"

#!/bin/bash
# The julia lab's GPU measurements and checks, in one call of the device tool:
#   here:  bench/julia/pack.sh build/default .julia-device/pack.tar.xz
#   there: bash bench/julia/run_on_gpu.sh .julia-device/pack.tar.xz   ($OUT collects the results)
# 1. nvidia-smi; 2. bench-julia (ceilings, volume kernels, 1920x1080 frames,
# every case CPU vs GPU); 3. test-julia (its GPU agreement test runs there);
# 4. the sweep with GPU rows; 5. the CUDA-OpenGL window under Xvfb with
# NVIDIA's GLX (__GLX_VENDOR_LIBRARY_NAME=nvidia).
set -u
pack=${1:?pack}
OUT=${OUT:-/tmp/julia-out}
mkdir -p "$OUT" /tmp/jp
tar -xJf "$pack" -C /tmp/jp
export LD_LIBRARY_PATH=/tmp/jp/lib
ldconfig -p | grep -q 'libGLX.so.0 ' || export LD_LIBRARY_PATH=$LD_LIBRARY_PATH:/tmp/jp/glvnd
# The binaries read lab.toml where they were built.
mkdir -p /work/wt/julia/labs/julia && cp /tmp/jp/lab.toml /work/wt/julia/labs/julia/
{
    nvidia-smi --query-gpu=name,clocks.sm,clocks.max.sm,clocks.mem,memory.total,driver_version,utilization.gpu --format=csv
    nproc; uptime
} 2>&1 | tee "$OUT/machine.txt"
/tmp/jp/bin/bench-julia --manifest /tmp/jp/lab.toml 2>&1 | tee "$OUT/bench.txt"
/tmp/jp/bin/test-julia 2>&1 | tail -25 | tee "$OUT/test.txt"
(cd "$OUT" && /tmp/jp/bin/solution-julia --sweep sweep --size 320x240 > sweep_stdout.txt 2>&1; tail -5 sweep_stdout.txt)
cp "$OUT"/sweep/sweep.* "$OUT"/ 2>/dev/null; rm -rf "$OUT/sweep"
{
    export __GLX_VENDOR_LIBRARY_NAME=nvidia XKB_CONFIG_ROOT=/tmp/jp/share/xkb
    # Xvfb runs xkbcomp from its built-in /usr/bin; fonts from its built-ins.
    [ -x /usr/bin/xkbcomp ] || cp /tmp/jp/bin/xkbcomp /usr/bin/xkbcomp
    mkdir -p /tmp/.X11-unix
    /tmp/jp/bin/Xvfb :57 -screen 0 640x480x24 -fp built-ins -xkbdir /tmp/jp/share/xkb +extension GLX > /tmp/xvfb.log 2>&1 &
    xpid=$!
    sleep 2
    echo "--- Xvfb log"; cat /tmp/xvfb.log
    DISPLAY=:57 timeout 120 /tmp/jp/bin/bench-julia --interop; echo "interop rc $?"
    kill $xpid
} 2>&1 | tee "$OUT/interop.txt"

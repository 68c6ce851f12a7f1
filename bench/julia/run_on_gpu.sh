#!/bin/bash
# The julia lab's GPU measurements and checks, in one call of the device tool:
#   here:  bench/julia/pack.sh build/default .julia-device/pack.tar.xz
#          cp bench/julia/run_on_gpu.sh .julia-device/   (the call sends the main checkout)
#   there: bash .julia-device/run_on_gpu.sh .julia-device/pack.tar.xz [STEPS]
# STEPS (default all): probe bench test rlimit sanitize student sweep interop.
# Results under $OUT: log.txt (everything), bench.json (bench-julia's last line),
# sweep.csv/.md/.svg. Each step has its own time limit, so one that hangs
# leaves the rest to run.
set -u
pack=${1:?pack}
steps=${2:-probe bench test rlimit sanitize student sweep interop}
OUT=${OUT:-/tmp/julia-out}
mkdir -p "$OUT" /tmp/jp
exec > >(tee -a "$OUT/log.txt") 2>&1
tar -xJf "$pack" -C /tmp/jp
# An optional second pack (rebuilt binaries only) laid over the first: a call
# carries 64 MiB at most, and the libraries rarely change.
[ -n "${JULIA_OVERLAY:-}" ] && tar -xJf "$JULIA_OVERLAY" -C /tmp/jp
want() { [[ " $steps " == *" $1 "* ]]; }
step() { echo; echo "=== $* ($(date -u +%H:%M:%S))"; }

step probe
head -2 /etc/os-release; ldd --version | head -1; uname -r; nproc
nvidia-smi --query-gpu=name,clocks.sm,clocks.max.sm,clocks.mem,memory.total,driver_version,utilization.gpu,temperature.gpu,power.draw --format=csv
ls /dev/nvidia* | tr '\n' ' '; echo
echo "LD_LIBRARY_PATH=${LD_LIBRARY_PATH:-}"
ldconfig -p | grep -E 'libcuda\.so|libGLX\.so|libGLX_nvidia|libEGL_nvidia|libGL\.so' | head
for t in nvcc cmake Xvfb compute-sanitizer ncu; do printf '%s: %s\n' "$t" "$(command -v $t || echo none)"; done

export LD_LIBRARY_PATH=/tmp/jp/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
ldconfig -p | grep -q 'libGLX.so.0 ' || export LD_LIBRARY_PATH=$LD_LIBRARY_PATH:/tmp/jp/glvnd
# The binaries need glibc 2.34; where the machine's is older, Debian's own
# runs them through its loader.
run=()
if ! /tmp/jp/bin/solution-julia --list > /dev/null 2> /tmp/probe.err; then
    cat /tmp/probe.err
    if grep -q GLIBC /tmp/probe.err; then
        run=(/tmp/jp/glibc/ld-linux-x86-64.so.2 --library-path "/tmp/jp/glibc:$LD_LIBRARY_PATH")
        echo "using Debian's glibc through its loader"
    fi
fi
# The binaries read lab.toml where they were built.
manifest=$(cat /tmp/jp/manifest_path.txt)
mkdir -p "$(dirname "$manifest")" && cp /tmp/jp/lab.toml "$manifest"
[ -f /tmp/jp/hidden.toml ] && cp /tmp/jp/hidden.toml "$(dirname "$manifest")/"
bin=/tmp/jp/bin

if want bench; then
    step bench-julia
    timeout 300 "${run[@]}" $bin/bench-julia --manifest /tmp/jp/lab.toml | tee /tmp/bench.txt
    echo "bench rc ${PIPESTATUS[0]}"
    tail -1 /tmp/bench.txt > "$OUT/bench.json"
fi
if want test; then
    step test-julia
    timeout 150 "${run[@]}" $bin/test-julia 2>&1 | tail -40; echo "test rc ${PIPESTATUS[0]}"
fi
if want rlimit; then
    # The grader's sandbox bounds a run's address space (RLIMIT_AS) unless the
    # case asks for the GPU: does CUDA start under the 2 GiB a case gets?
    for limit in unlimited 2097152 16777216; do
        step "device=gpu under ulimit -v $limit"
        (ulimit -v $limit; timeout 60 "${run[@]}" $bin/solution-julia --scene julia --size 32x24 --param device=gpu \
            --out /tmp/rlimit.png 2>&1 | tail -3; echo "rc ${PIPESTATUS[0]}")
    done
fi
if want student; then
    step "student variant on the GPU (expects exit 3 naming the stubs)"
    for mode in direct volume; do
        timeout 60 "${run[@]}" $bin/lab-julia --scene julia --size 64x48 --param device=gpu --param mode=$mode \
            --param volume=24 --out /tmp/student.png 2>&1 | tail -12
        echo "student $mode rc ${PIPESTATUS[0]}"
    done
fi
if want ncu && command -v ncu > /dev/null; then
    # Where the volume and direct-march kernels' time goes (not in the default
    # steps: profiling replays each kernel many times).
    step "ncu: the volume kernel at 256^3 and 512^3, the direct march"
    timeout 300 ncu --kernel-name-base function --kernel-name regex:"${JULIA_NCU_KERNELS:-^(volume_kernel|volume_strided_kernel|direct_kernel)$}" \
        --launch-count 5 --section SpeedOfLight --section ComputeWorkloadAnalysis --section Occupancy \
        --section WarpStateStats --section InstructionStats "${run[@]}" $bin/bench-julia --quick > "$OUT/ncu.txt" 2>&1
    echo "ncu rc $?"; grep -E "^  [a-z_]+\(|Duration|Compute \(SM\)|Active Threads|highest-utilized" "$OUT/ncu.txt"
fi
if want sanitize && command -v compute-sanitizer > /dev/null; then
    for tool in memcheck initcheck; do
        for mode in direct volume; do
            step "compute-sanitizer $tool, $mode"
            timeout 30 compute-sanitizer --tool $tool --error-exitcode 9 "${run[@]}" $bin/solution-julia --scene julia \
                --size 64x48 --param device=gpu --param mode=$mode --param volume=24 --out /tmp/san.png 2>&1 | tail -6
            echo "sanitizer rc ${PIPESTATUS[0]}"
        done
    done
fi
if want sweep; then
    step "sweep 320x240, CPU and GPU rows"
    (cd /tmp && timeout 120 "${run[@]}" $bin/solution-julia --sweep /tmp/sweep --size 320x240 2>&1 | tail -5)
    cp /tmp/sweep/sweep.* "$OUT"/ 2>/dev/null
fi
if want interop; then
    # JULIA_GLX_VENDORS: the client-side GLX libraries to try (nvidia: the GPU's;
    # mesa: Xvfb's own, a control that the server side works). JULIA_XVFB_ARGS:
    # extra Xvfb flags (+iglx allows indirect GLX, off by default since 1.17).
    export XKB_CONFIG_ROOT=/tmp/jp/share/xkb
    [ -x /usr/bin/xkbcomp ] || cp $bin/xkbcomp /usr/bin/xkbcomp
    mkdir -p /usr/lib/x86_64-linux-gnu/dri /tmp/.X11-unix
    [ -e /usr/lib/x86_64-linux-gnu/dri/swrast_dri.so ] || cp /tmp/jp/dri/swrast_dri.so /usr/lib/x86_64-linux-gnu/dri/
    export LIBGL_DRIVERS_PATH=/tmp/jp/dri
    for xargs in "" ${JULIA_XVFB_ARGS:-}; do
        for vendor in ${JULIA_GLX_VENDORS:-nvidia}; do
            step "CUDA-OpenGL window under Xvfb ${xargs:-(default)}, GLX vendor $vendor"
            "${run[@]}" $bin/Xvfb :57 -screen 0 640x480x24 -fp built-ins -xkbdir /tmp/jp/share/xkb +extension GLX \
                $xargs > /tmp/xvfb.log 2>&1 &
            xpid=$!
            sleep 3
            DISPLAY=:57 __GLX_VENDOR_LIBRARY_NAME=$vendor timeout 60 "${run[@]}" $bin/bench-julia --interop 2>&1 | tail -15
            echo "interop rc ${PIPESTATUS[0]}"
            echo "--- Xvfb log"; grep -v drirc /tmp/xvfb.log | tail -5
            kill $xpid; wait $xpid 2>/dev/null
        done
    done
fi
step done

#!/bin/bash
# The julia lab's GPU measurements and checks, in one call of the device tool:
#   here:  bench/julia/pack.sh build/default .julia-device/pack.tar.xz
#          cp bench/julia/run_on_gpu.sh .julia-device/   (the call sends the main checkout)
#   there: bash .julia-device/run_on_gpu.sh .julia-device/pack.tar.xz [STEPS]
# STEPS (default all): probe bench test rlimit sanitize student sweep interop;
# also glprobe, ncu, ncucount, sass, sanitize_interop and window (named only; with
# interop, window runs the lab's --window instead of bench-julia --interop).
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

if want glprobe; then
    # What the machine has for OpenGL on the GPU (issue 14's interop point):
    # an NVIDIA X driver for a real X server, the modeset device it needs, the
    # GLVND vendor files, what EGL's device platform offers (eglinfo) and what
    # GLX offers under Xvfb with NVIDIA's client library and with Mesa's (glxinfo).
    step "glprobe: the NVIDIA driver's OpenGL pieces"
    cat /proc/driver/nvidia/version 2>&1
    ls -la /dev/nvidia* /dev/dri 2>&1
    grep -i -E 'nvidia|drm' /proc/devices /proc/misc 2>&1
    grep nvidia /proc/modules 2>&1 || echo "no nvidia entry in /proc/modules"
    echo "--- driver libraries (GL, EGL, GLX, X server pieces)"
    ls /usr/local/nvidia/lib64 2>&1 | grep -i -E 'gl|egl|drv|xorg|glxserver|modeset|gbm' | tr '\n' ' '; echo
    echo "--- X server and NVIDIA X driver files anywhere"
    find /usr /lib /opt /etc /usr/local/nvidia -maxdepth 7 \( -name 'nvidia_drv.so' -o -name 'libglxserver_nvidia*' \
        -o -name 'Xorg' -o -name 'Xorg.wrap' -o -name 'nvidia-modeset*' -o -name 'nvidia-drm*' -o -name 'xorg.conf*' \) 2>/dev/null | head
    command -v Xorg X nvidia-xconfig 2>&1 || echo "no Xorg, X or nvidia-xconfig on PATH"
    echo "--- GLVND vendor files"
    for d in /usr/local/nvidia/share/glvnd/egl_vendor.d /usr/share/glvnd/egl_vendor.d /etc/glvnd/egl_vendor.d; do
        ls $d 2>/dev/null | while read -r f; do echo "$d/$f: $(tr -d '\n ' < $d/$f)"; done
    done
    nvidia-smi -q 2>&1 | grep -i -E 'Product Name|Display (Mode|Active|Attached)|Virtualization Mode|Persistence|Addressing|MIG Mode' -A0 | head -12
    echo "--- what NVIDIA's client GLX asks of the X server"
    strings "$(ldconfig -p | awk '/libGLX_nvidia.so.0 /{print $NF; exit}')" 2>/dev/null | grep -E '^NV-GLX|^NV-CONTROL|^NVIDIA-|GLX_EXT_import' | sort -u | head
    export __EGL_VENDOR_LIBRARY_FILENAMES=${__EGL_VENDOR_LIBRARY_FILENAMES:-/usr/local/nvidia/share/glvnd/egl_vendor.d/10_nvidia.json}
    echo "--- eglinfo (EGL vendor file $__EGL_VENDOR_LIBRARY_FILENAMES)"
    timeout 30 /tmp/jp/bin/eglinfo > "$OUT/eglinfo.txt" 2>&1
    grep -v -E '^ *0x|^ +EGL_' "$OUT/eglinfo.txt" | head -40
    echo "--- GLX under Xvfb"
    export XKB_CONFIG_ROOT=/tmp/jp/share/xkb LIBGL_DRIVERS_PATH=/tmp/jp/dri
    [ -x /usr/bin/xkbcomp ] || cp $bin/xkbcomp /usr/bin/xkbcomp
    mkdir -p /usr/lib/x86_64-linux-gnu/dri /tmp/.X11-unix
    [ -e /usr/lib/x86_64-linux-gnu/dri/swrast_dri.so ] || cp /tmp/jp/dri/swrast_dri.so /usr/lib/x86_64-linux-gnu/dri/
    $bin/Xvfb :58 -screen 0 640x480x24 -fp built-ins -xkbdir /tmp/jp/share/xkb +extension GLX > /tmp/xvfb58.log 2>&1 &
    xpid=$!
    sleep 3
    for vendor in nvidia mesa; do
        echo "--- glxinfo -B, __GLX_VENDOR_LIBRARY_NAME=$vendor"
        DISPLAY=:58 __GLX_VENDOR_LIBRARY_NAME=$vendor timeout 20 /tmp/jp/bin/glxinfo -B 2>&1 | head -25
        echo "--- glxinfo: server side and visuals, $vendor"
        DISPLAY=:58 __GLX_VENDOR_LIBRARY_NAME=$vendor timeout 20 /tmp/jp/bin/glxinfo 2>&1 | grep -E -i 'server glx|client glx vendor|direct rendering|visual|fbconfig|error' | head -12
    done
    kill $xpid; wait $xpid 2>/dev/null
fi
if want bench; then
    step bench-julia
    timeout 300 "${run[@]}" $bin/bench-julia --manifest /tmp/jp/lab.toml | tee /tmp/bench.txt
    echo "bench rc ${PIPESTATUS[0]}"
    tail -1 /tmp/bench.txt > "$OUT/bench.json"
    # The same built with GFX_JULIA_CUDA_MATH=fast or approx, where the overlay has them.
    for math in fast approx; do
        [ -x $bin/bench-julia-$math ] || continue
        step "bench-julia-$math (GFX_JULIA_CUDA_MATH=$math)"
        timeout 300 "${run[@]}" $bin/bench-julia-$math --manifest /tmp/jp/lab.toml | tee /tmp/bench-$math.txt
        echo "bench-$math rc ${PIPESTATUS[0]}"
        tail -1 /tmp/bench-$math.txt > "$OUT/bench-$math.json"
    done
fi
if want test; then
    step test-julia
    timeout 150 "${run[@]}" $bin/test-julia 2>&1 | tail -40; echo "test rc ${PIPESTATUS[0]}"
    # The GPU's own cases by name, with their times (the interop one through EGL among them).
    timeout 60 "${run[@]}" $bin/test-julia "[gpu]" -d yes 2>&1 | tail -12; echo "test [gpu] rc ${PIPESTATUS[0]}"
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
if want ncucount && command -v ncu > /dev/null; then
    # Instructions issued per voxel and per pixel, IEEE against --use_fast_math:
    # the volume kernel's 4th launch under --quick (512^3, coalesced) and the
    # first direct march (1920x1080, 16x16 blocks). Clocks left as they are.
    metrics=gpu__time_duration.sum,smsp__inst_executed.sum,smsp__thread_inst_executed.sum,sm__inst_executed_pipe_xu.sum
    metrics=$metrics,smsp__issue_active.avg.pct_of_peak_sustained_active,sm__warps_active.avg.pct_of_peak_sustained_active
    metrics=$metrics,sm__throughput.avg.pct_of_peak_sustained_elapsed,launch__registers_per_thread,launch__grid_size
    for b in bench-julia bench-julia-fast bench-julia-approx; do
        [ -x $bin/$b ] || continue
        step "ncu counts: $b"
        timeout 120 ncu --clock-control none --kernel-name-base function --kernel-name volume_kernel --launch-skip 3 \
            --launch-count 1 --metrics $metrics "${run[@]}" $bin/$b --quick > "$OUT/ncu-$b.txt" 2>&1
        timeout 120 ncu --clock-control none --kernel-name-base function --kernel-name direct_kernel --launch-count 1 \
            --metrics $metrics "${run[@]}" $bin/$b --quick >> "$OUT/ncu-$b.txt" 2>&1
        grep -E "^  [a-z_]+|^    [a-z_]+__" "$OUT/ncu-$b.txt"
    done
fi
if want sass && command -v cuobjdump > /dev/null; then
    # The sm_90 machine code of the kernels timed above: instructions in each
    # (straight-line count, loops counted once) and how many are MUFU (the
    # special-function unit: reciprocal, square root, logarithm).
    for b in bench-julia bench-julia-fast bench-julia-approx; do
        [ -x $bin/$b ] || continue
        step "sass: $b"
        cuobjdump -sass -arch sm_90 $bin/$b > /tmp/sass-$b.txt 2>&1
        awk '/Function :/ {f=$3} /\/\*[0-9a-f]{4}\*\// {n[f]++; if ($0 ~ /MUFU/) m[f]++; if ($0 ~ /FFMA|FMUL|FADD/) a[f]++}
             END {for (f in n) if (f ~ /volume_kernel|direct_kernel|render_direct|field_volume/) printf "%-60s %6d instructions, %4d MUFU, %5d FFMA/FMUL/FADD\n", f, n[f], m[f], a[f]}' \
            /tmp/sass-$b.txt | sort
    done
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
    # bench-julia --interop: the CUDA-OpenGL path in a GLFW window under Xvfb
    # (NVIDIA's GLX cannot open one there: it needs the NV-GLX extension of
    # NVIDIA's own X driver, which the machine lacks; see glprobe) and in an
    # EGL pbuffer on the GPU, each frame compared with the CPU's and the GPU's
    # own image. Then the lab's --window on the GPU, which must fall back to the
    # framework's viewer with one line saying why. JULIA_GLX_VENDORS: the
    # client-side GLX libraries to try; JULIA_XVFB_ARGS: extra Xvfb flags.
    export XKB_CONFIG_ROOT=/tmp/jp/share/xkb LIBGL_DRIVERS_PATH=/tmp/jp/dri
    export __EGL_VENDOR_LIBRARY_FILENAMES=${__EGL_VENDOR_LIBRARY_FILENAMES:-/usr/local/nvidia/share/glvnd/egl_vendor.d/10_nvidia.json}
    [ -x /usr/bin/xkbcomp ] || cp $bin/xkbcomp /usr/bin/xkbcomp
    mkdir -p /usr/lib/x86_64-linux-gnu/dri /tmp/.X11-unix
    [ -e /usr/lib/x86_64-linux-gnu/dri/swrast_dri.so ] || cp /tmp/jp/dri/swrast_dri.so /usr/lib/x86_64-linux-gnu/dri/
    for xargs in "" ${JULIA_XVFB_ARGS:-}; do
        for vendor in ${JULIA_GLX_VENDORS:-nvidia}; do
            step "CUDA-OpenGL interop: window under Xvfb ${xargs:-(default)} with GLX vendor $vendor, then EGL"
            "${run[@]}" $bin/Xvfb :57 -screen 0 640x480x24 -fp built-ins -xkbdir /tmp/jp/share/xkb +extension GLX \
                $xargs > /tmp/xvfb.log 2>&1 &
            xpid=$!
            sleep 3
            if ! want window; then
                DISPLAY=:57 __GLX_VENDOR_LIBRARY_NAME=$vendor timeout 60 "${run[@]}" $bin/bench-julia --interop 2>&1 | tee /tmp/interop.txt | tail -24
                echo "interop rc ${PIPESTATUS[0]}"
                tail -1 /tmp/interop.txt > "$OUT/interop.json"
            fi
            if want sanitize_interop && command -v compute-sanitizer > /dev/null; then
                step "compute-sanitizer memcheck, the interop path"
                DISPLAY=:57 __GLX_VENDOR_LIBRARY_NAME=$vendor timeout 120 compute-sanitizer --tool memcheck --error-exitcode 9 \
                    "${run[@]}" $bin/bench-julia --interop 2>&1 | grep -v '^interop .* frame' | tail -6
                echo "sanitizer rc ${PIPESTATUS[0]}"
            fi
            if want window && [ -x $bin/solution-julia ]; then
                step "the lab's --window on the GPU under Xvfb, GLX vendor $vendor (expects the fallback line)"
                DISPLAY=:57 __GLX_VENDOR_LIBRARY_NAME=$vendor timeout 20 "${run[@]}" $bin/solution-julia --scene julia \
                    --param device=gpu --window --size 64x48 2>&1 | tail -4
                echo "window rc ${PIPESTATUS[0]}"
            fi
            echo "--- Xvfb log"; grep -v drirc /tmp/xvfb.log | tail -5
            kill $xpid; wait $xpid 2>/dev/null
        done
    done
fi
step done

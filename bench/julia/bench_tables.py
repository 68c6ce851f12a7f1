#!/usr/bin/env python3
# bench.json (the last line of bench-julia, saved by run_on_gpu.sh) as the markdown tables of
# bench/julia/README.md:  python3 bench/julia/bench_tables.py OUT/bench.json
import json,sys
j=json.loads(open(sys.argv[1]).read())
# The SIMT floor (each warp at its slowest lane) is in runs from 2026-12-21 on.
simt = lambda v: v.get('simt_floor_ms', float('nan'))
print(f"Device: {j['device']}, {j['sms']} SMs; measured FP32 FMA {j['fp32_tflops']:.1f} TFLOP/s, device-to-device copy {j['bandwidth_gbs']:.0f} GB/s (read + write).\n")
print("| volume | coalesced ms | strided ms | speed-up | floor ms | coalesced / floor | SIMT floor ms | coalesced / SIMT floor | iterations per voxel | achieved TFLOP/s | write GB/s |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
for n,v in sorted(j['volume'].items(), key=lambda kv:int(kv[0])):
    vox=int(n)**3
    print(f"| {n}³ | {v['coalesced_ms']:.3f} | {v['strided_ms']:.3f} | {v['coalesced_speedup']:.2f}x | {v['floor_ms']:.3f} | {v['coalesced_ms']/v['floor_ms']:.2f} | {simt(v):.3f} | {v['coalesced_ms']/simt(v):.2f} | {v['iterations']/vox:.2f} | {v['flops']/v['coalesced_ms']/1e9:.1f} | {4*vox/v['coalesced_ms']/1e6:.0f} |")
print()
print("| frame | march | ms | FLOP floor ms | ms / floor | ns per pixel | field calls per pixel | iterations per call |")
print("|---|---|---:|---:|---:|---:|---:|---:|")
for size,d in j.get('frames',{}).items():
    w,h=map(int,size.split('x'))
    for march,f in d.items():
        it = f['iterations']/f['calls'] if f['iterations'] else 0
        print(f"| {size} | {march} | {f['ms']:.3f} | {f['floor_ms']:.3f} | {f['ms']/f['floor_ms']:.2f} | {f['ms']*1e6/(w*h):.2f} | {f['calls']/(w*h):.1f} | {it:.2f} |")
print()
for k in ('frame_direct','frame_volume'):
    if k in j:
        print(k, ', '.join(f"{t['block']}: {t['ms']:.3f} ms" for t in j[k]['times']), f"(floor {j[k]['floor_ms']:.3f} ms" + (f", SIMT floor {j[k]['simt_floor_ms']:.3f} ms)" if 'simt_floor_ms' in j[k] else ")"))
print()
print("| case | scene | max | mean | share differing | share over tol | ok |")
print("|---|---|---:|---:|---:|---:|---|")
for name,c in j.get('cases',{}).items():
    print(f"| {name} | {c['scene']} | {c['max']} | {c['mean']:.4f} | {c['differ']*100:.3f} % | {c['share']*100:.3f} % | {'yes' if c['ok'] else 'NO'} |")

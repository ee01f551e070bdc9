#!/usr/bin/python3
"""The limit (issue 9 item 7): bytes moved and floating-point operations per sphere-step of the
main kernel (200 steps of the shared bed, Hooke, one thread: the whole step, of which the pair
kernel is most), against this machine's measured memory bandwidth and floating-point peak.

Counted from the code: callgrind (--dump-instr=yes --cache-sim=yes, only the region between
perf_counts' toggles) gives the execution count of every machine instruction; objdump gives each
instruction's mnemonic and memory operand. Then
  flops  = sum over executed FP arithmetic instructions of their flops (scalar sd 1, packed pd 2,
           sqrt and divide counted as 1 per lane; moves, compares, logic and min/max are not flops),
  bytes  = sum of the memory operand sizes of executed loads and stores (L1 traffic; push/pop/
           call/ret 8 bytes),
and callgrind's cache simulator (the same simulator as cachegrind; its LL is this machine's last
level) gives the misses: D1 misses x 64 B (traffic from L2 and beyond), LL misses x 64 B
(traffic from DRAM). Compulsory traffic from the data layout: what any implementation must read
and write per sphere-step (position, velocity, spin, force, torque, mass; per listed pair two
indices; per touching pair its history), for comparison.
The machine: build/bench/bench_stream (triad bandwidth, FP peak of the portable SSE2 build).

usage: limit.py --build BUILD --out DIR [--sps SPHERE_STEPS_PER_S]   (default: measured by
       `demkit bench bed` on the shared bed, 2000 steps, 1 thread)
writes DIR/limit.json."""
import json
import os
import re
import shutil
import subprocess
import tempfile

from common import run_main, section_parser, write_json  # bench/common.py

FLOPS = {}
for op in ("add", "sub", "mul", "div", "sqrt"):
    FLOPS[op + "sd"] = 1
    FLOPS[op + "pd"] = 2
    FLOPS["v" + op + "sd"] = 1
    FLOPS["v" + op + "pd"] = 2   # xmm; a ymm form would be 4 (not in the portable build)
for f in ("vfmadd", "vfmsub", "vfnmadd", "vfnmsub"):
    for o in ("132", "213", "231"):
        FLOPS[f + o + "sd"] = 2
        FLOPS[f + o + "pd"] = 4
SIZES = {"BYTE": 1, "WORD": 2, "DWORD": 4, "QWORD": 8, "XMMWORD": 16, "YMMWORD": 32, "ZMMWORD": 64, "TBYTE": 10}
# The VM exposes no cache sizes (lscpu shows none; cpuid's L3 reads 508 MB), so the simulator is
# given AMD Zen 5's nominal L1d (48 KiB, 12-way) and one CCD's L3 (32 MiB, 16-way), 64-B lines.
CACHES = ["--D1=49152,12,64", "--LL=33554432,16,64"]


def disassemble(binary):
    """addr -> (mnemonic, operands) of every instruction."""
    out = subprocess.run(["objdump", "-d", "-M", "intel", "--no-show-raw-insn", binary], check=True,
                         capture_output=True, text=True).stdout
    ins = {}
    for line in out.splitlines():
        m = re.match(r"\s+([0-9a-f]+):\s+(\S+)\s*(.*)", line)
        if m:
            ins[int(m.group(1), 16)] = (m.group(2), m.group(3))
    return ins


def mem_bytes(mn, ops):
    """(bytes loaded, bytes stored) by one execution of the instruction."""
    if mn in ("push", "call"):
        return 0, 8
    if mn in ("pop", "ret"):
        return 8, 0
    if mn.startswith("lea") or mn.startswith("nop") or "PTR" not in ops:
        return 0, 0
    m = re.search(r"(BYTE|WORD|DWORD|QWORD|XMMWORD|YMMWORD|ZMMWORD|TBYTE) PTR", ops)
    size = SIZES[m.group(1)] if m else 8
    first = ops.split(",")[0]
    is_dst = "PTR" in first
    if not is_dst:
        return size, 0
    if mn.startswith("mov") or mn.startswith("vmov") or mn.startswith("stos") or mn.startswith("set"):
        return 0, size
    if mn.startswith("cmp") or mn.startswith("test") or mn.startswith("ucomi") or mn.startswith("comi"):
        return size, 0
    return size, size  # read-modify-write


def parse_callgrind(path):
    """Self cost per (object, instruction address) of a callgrind file written with
    --dump-instr=yes ("positions: instr line"), and its events."""
    events, costs = None, {}
    ob, skip = None, False
    npos = 1
    pos = [0, 0]
    obnames = {}

    def upd(tok, old):
        if tok == "*":
            return old
        if tok[0] in "+-":
            d = int(tok[1:], 16) if tok[1:].startswith("0x") else int(tok[1:])
            return old + d if tok[0] == "+" else old - d
        return int(tok, 16) if tok.startswith("0x") else int(tok)

    with open(path) as f:
        for line in f:
            if line.startswith("positions:"):
                npos = len(line.split()) - 1
                pos = [0] * npos
                continue
            if line.startswith("events:"):
                events = line.split()[1:]
                continue
            if line.startswith("cob="):
                m = re.match(r"cob=\((\d+)\) (.*)", line.strip())
                if m:
                    obnames[m.group(1)] = m.group(2)
                continue
            if line.startswith("ob="):
                m = re.match(r"ob=\((\d+)\)(?: (.*))?", line.strip())
                if m:
                    if m.group(2):
                        obnames[m.group(1)] = m.group(2)
                    ob = obnames[m.group(1)]
                else:
                    ob = line[3:].strip()
                continue
            if line.startswith("calls="):
                skip = True   # the next cost line is the call's inclusive cost
                continue
            if line[0] in "0123456789+-*":
                parts = line.split()
                pos = [upd(parts[i], pos[i]) for i in range(npos)]
                if skip:
                    skip = False
                    continue
                key = (ob, pos[0])
                acc = costs.setdefault(key, [0] * len(events))
                for i, v in enumerate(parts[npos:]):
                    acc[i] += int(v)
    return events, costs


def main():
    ap = section_parser()
    ap.add_argument("--workload", default="bed-hooke-200")
    ap.add_argument("--sps", type=float, default=None)
    a = ap.parse_args()
    binary = os.path.realpath(os.path.join(a.build, "bench", "perf_counts"))
    res = {"workload": a.workload}
    stream = json.loads(subprocess.run([os.path.join(a.build, "bench", "bench_stream")], check=True,
                                       capture_output=True, text=True).stdout)
    res["machine"] = stream
    print("  machine: triad %.1f GB/s (1 thread) %.1f GB/s (2); FP peak of this build %.1f GFlop/s (1) %.1f (2); "
          "cache-line round trip between two threads %.0f ns"
          % (stream["triad_GBps"]["1"], stream["triad_GBps"]["2"], stream["peak_GFlops"]["1"], stream["peak_GFlops"]["2"],
             stream.get("round_trip_ns", float("nan"))), flush=True)
    if not shutil.which("valgrind"):
        res["error"] = "valgrind not installed"
    else:
        with tempfile.TemporaryDirectory() as work:
            out = os.path.join(work, "cg.out")
            r = subprocess.run(["valgrind", "--tool=callgrind", "--collect-atstart=no", "--dump-instr=yes",
                                "--cache-sim=yes"] + CACHES + ["--callgrind-out-file=" + out, binary, a.workload],
                               capture_output=True, text=True, env=dict(os.environ, OMP_NUM_THREADS="1"))
            if r.returncode:
                raise RuntimeError(r.stderr[-500:])
            cache_cfg = " ".join(CACHES)
            events, costs = parse_callgrind(out)
        ins = disassemble(binary)
        idx = {e: i for i, e in enumerate(events)}
        # valgrind maps the PIE at a fixed base: pick the one under which the counted addresses are
        # instruction starts of the binary
        own = [(p, c) for (ob, p), c in costs.items() if ob and os.path.realpath(ob) == binary]
        best = max((0x0, 0x100000, 0x108000, 0x400000), key=lambda b: sum(1 for p, _ in own if p - b in ins))
        tot = [0] * len(events)
        flops = loads = stores = unknown_ir = fp_ir = 0
        for (ob, p), c in costs.items():
            for i, v in enumerate(c):
                tot[i] += v
        for p, c in own:
            it = ins.get(p - best)
            ir = c[idx["Ir"]]
            if it is None:
                unknown_ir += ir
                continue
            mn, ops = it
            f = FLOPS.get(mn, 0)
            flops += f * ir
            fp_ir += ir if f else 0
            lb, sb = mem_bytes(mn, ops)
            loads += lb * ir
            stores += sb * ir
        steps = int(re.search(r"(\d+)$", a.workload).group(1)) if re.search(r"(\d+)$", a.workload) else 200
        n = 4407
        per = lambda x: x / (steps * n)
        own_ir = sum(c[idx["Ir"]] for _, c in own)
        res["counted"] = {
            "events": dict(zip(events, tot)), "steps": steps, "spheres": n,
            "instructions_per_sphere_step": per(tot[idx["Ir"]]),
            "fraction_of_instructions_in_binary": own_ir / tot[idx["Ir"]],
            "unmapped_instruction_fraction": unknown_ir / max(own_ir, 1),
            "flops_per_sphere_step": per(flops), "fp_arith_instructions_per_sphere_step": per(fp_ir),
            "bytes_loaded_per_sphere_step": per(loads), "bytes_stored_per_sphere_step": per(stores),
            "data_accesses_per_sphere_step": per(tot[idx["Dr"]] + tot[idx["Dw"]]),
            "d1_miss_bytes_per_sphere_step": per(64 * (tot[idx["D1mr"]] + tot[idx["D1mw"]])),
            "ll_miss_bytes_per_sphere_step": per(64 * (tot[idx["DLmr"]] + tot[idx["DLmw"]])),
            "cache_config": cache_cfg}
        res["cachegrind"] = cachegrind_check(binary)
        cg = res["cachegrind"]
        print("  cachegrind cross-check (difference of 60 and 20 steps): %.0f instructions, %.0f data accesses, "
              "%.0f B beyond L1 per sphere-step" % (cg["instructions_per_sphere_step"], cg["data_accesses_per_sphere_step"],
                                                    cg["d1_miss_bytes_per_sphere_step"]), flush=True)
    # compulsory traffic per sphere-step from the data layout (doubles, 8 B): per sphere read
    # position, velocity, spin, force, torque (5 x 24), 1/m and radius (16), write position,
    # velocity, spin (3 x 24), force and torque accumulated (2 x 24 written); per listed pair the
    # two 4-byte indices; per touching pair the normal history (8) and tangential spring (24),
    # read and written.
    sps = a.sps
    pr = subprocess.run([os.path.join(a.build, "demkit"), "bench", "bed", "--scene", bed_csv(a.build),
                         "--steps", "2000", "--threads", "1"], check=True, capture_output=True, text=True).stdout
    pj = json.loads(pr)
    if sps is None:
        sps = pj["sphere_steps_per_second"]
    listed, z = pj["listed_pairs"] / pj["spheres"], pj["contacts_per_sphere"] / 2
    compulsory = 5 * 24 + 16 + 3 * 24 + 2 * 24 + 8 * listed + 2 * 32 * z
    res["compulsory_bytes_per_sphere_step"] = compulsory
    res["layout"] = {"listed_pairs_per_sphere": listed, "touching_pairs_per_sphere": z}
    res["sphere_steps_per_s"] = sps
    if "counted" in res:
        c = res["counted"]
        moved = c["bytes_loaded_per_sphere_step"] + c["bytes_stored_per_sphere_step"]
        res["achieved"] = {
            "l1_traffic_GBps": moved * sps * 1e-9,
            "beyond_l1_GBps": c["d1_miss_bytes_per_sphere_step"] * sps * 1e-9,
            "dram_GBps": c["ll_miss_bytes_per_sphere_step"] * sps * 1e-9,
            "compulsory_GBps": compulsory * sps * 1e-9,
            "GFlops": c["flops_per_sphere_step"] * sps * 1e-9,
        }
        bw, pk = res["machine"]["triad_GBps"]["1"], res["machine"]["peak_GFlops"]["1"]
        ach = res["achieved"]
        ach["fraction_of_triad_l1_traffic"] = ach["l1_traffic_GBps"] / bw
        ach["fraction_of_triad_beyond_l1"] = ach["beyond_l1_GBps"] / bw
        ach["fraction_of_triad_dram"] = ach["dram_GBps"] / bw
        ach["fraction_of_peak_flops"] = ach["GFlops"] / pk
        print("  per sphere-step: %.0f instructions, %.0f flops, %.0f B loaded + %.0f B stored (L1), "
              "%.1f B beyond L1, %.2f B from DRAM; compulsory %.0f B"
              % (c["instructions_per_sphere_step"], c["flops_per_sphere_step"], c["bytes_loaded_per_sphere_step"],
                 c["bytes_stored_per_sphere_step"], c["d1_miss_bytes_per_sphere_step"],
                 c["ll_miss_bytes_per_sphere_step"], compulsory))
        print("  at %.3g sphere-steps/s: %.2f GFlop/s = %.1f %% of the FP peak; L1 traffic %.1f GB/s (%.0f %% of the "
              "DRAM triad), beyond L1 %.2f GB/s (%.1f %%), DRAM %.3f GB/s (%.2f %%)"
              % (sps, ach["GFlops"], 100 * ach["fraction_of_peak_flops"], ach["l1_traffic_GBps"],
                 100 * ach["fraction_of_triad_l1_traffic"], ach["beyond_l1_GBps"], 100 * ach["fraction_of_triad_beyond_l1"],
                 ach["dram_GBps"], 100 * ach["fraction_of_triad_dram"]))
    write_json(a.out, "limit.json", res)
    return 0


def cachegrind_check(binary, n=4407, short=20, long=60):
    """cachegrind counts the whole process (no toggles in valgrind 3.19): the per-step numbers are
    the difference of a 60-step and a 20-step run of the same bed divided by 40 x N."""
    tot = {}
    with tempfile.TemporaryDirectory() as work:
        for steps in (short, long):
            out = os.path.join(work, "cg.%d" % steps)
            r = subprocess.run(["valgrind", "--tool=cachegrind", "--cache-sim=yes"] + CACHES +
                               ["--cachegrind-out-file=" + out, binary, "bed:hooke:%d" % steps],
                               capture_output=True, text=True, env=dict(os.environ, OMP_NUM_THREADS="1"))
            if r.returncode:
                raise RuntimeError(r.stderr[-500:])
            text = open(out).read()
            ev = re.search(r"^events:\s+(.*)$", text, re.M).group(1).split()
            sm = [int(x) for x in re.search(r"^summary:\s+(.*)$", text, re.M).group(1).split()]
            tot[steps] = dict(zip(ev, sm))
    d = {k: (tot[long][k] - tot[short][k]) / ((long - short) * n) for k in tot[long]}
    return {"per_sphere_step": d, "instructions_per_sphere_step": d["Ir"],
            "data_accesses_per_sphere_step": d["Dr"] + d["Dw"],
            "d1_miss_bytes_per_sphere_step": 64 * (d["D1mr"] + d["D1mw"]),
            "ll_miss_bytes_per_sphere_step": 64 * (d["DLmr"] + d["DLmw"])}


def bed_csv(build):
    cache = os.path.join(build, "CMakeCache.txt")
    for line in open(cache):
        if line.startswith("DEMKIT_BED_CSV_PATH"):
            return line.split("=", 1)[1].strip()
    raise RuntimeError("DEMKIT_BED_CSV_PATH not in " + cache)


if __name__ == "__main__":
    run_main(main, "limit", 1)

#!/usr/bin/env python3
"""The instruction mix of a CUDA kernel's SASS (cuobjdump -sass), whole and per loop.

usage: sass-mix.py KERNEL.sass [LABEL]

A GPU issues one warp instruction per clock on each of an SM's four schedulers, and its FP32
peak (the floor's, docs/design.md "Floors") is every one of those slots an FFMA, counted as two
operations. So a stream whose slots hold N instructions and F floor operations (FFMA 2; FADD,
FMUL, FMNMX 1; comparisons, selects, integer, control, moves and memory 0) reaches at most
F / 2N of the FP32 peak however well its latency is hidden: the issue ceiling. It is static: a
loop's share of the run time is not known here (`scripts/gpu.sh profile` measures it on a GPU).
Loops are the ranges closed by a backward branch; nested loops are listed apiece.
"""
import collections
import re
import sys

FLOOR_OPS = {"FFMA": 2, "FADD": 1, "FMUL": 1, "FMNMX": 1}
CLASSES = [
    ("fp32", {"FFMA", "FADD", "FMUL", "FMNMX", "FSETP", "FSET", "FSEL", "FRND", "FCHK", "FSWZADD"}),
    ("mufu", {"MUFU"}),
    ("fp64", {"DFMA", "DADD", "DMUL", "DSETP"}),
    ("local", {"LDL", "STL"}),
    ("mem", {"LDG", "STG", "LDC", "LDS", "STS", "LD", "ST", "ATOM", "RED", "ULDC"}),
    ("ctrl", {"BRA", "BSSY", "BSYNC", "EXIT", "CALL", "RET", "BREAK", "WARPSYNC", "NOP", "YIELD",
              "JMP", "BMOV", "KILL"}),
]


def op_class(op):
    base = op.split(".")[0]
    for name, ops in CLASSES:
        if base in ops:
            return name
    return "int/move"  # IMAD, IADD3, ISETP, LOP3, MOV, SEL, PLOP3, conversions, uniform ops


def read(path):
    out = []
    pattern = re.compile(r"\s*/\*([0-9a-f]{4,})\*/\s+(?:@!?U?P\w+\s+)?([A-Z][A-Z0-9_.]*)\s*([^;]*);")
    with open(path) as listing:
        for line in listing:
            m = pattern.match(line)
            if m:
                out.append((int(m.group(1), 16), m.group(2), m.group(3)))
    return out


def mix(instructions):
    c = collections.Counter(op_class(op) for _, op, _ in instructions)
    ops = sum(FLOOR_OPS.get(op.split(".")[0], 0) for _, op, _ in instructions)
    n = len(instructions)
    ceiling = 100.0 * ops / (2 * n) if n else float("nan")
    return n, c, ops, ceiling


def row(label, instructions):
    n, c, ops, ceiling = mix(instructions)
    parts = "  ".join("%s %d" % kv for kv in sorted(c.items(), key=lambda kv: -kv[1]))
    return "%-26s %6d inst %6d fp32 ops  ceiling %5.1f %%   %s" % (label, n, ops, ceiling, parts)


def main():
    ins = read(sys.argv[1])
    label = sys.argv[2] if len(sys.argv) > 2 else sys.argv[1]
    at = {a: i for i, (a, _, _) in enumerate(ins)}
    print(row(label + " kernel", ins))
    loops = []
    for i, (a, op, args) in enumerate(ins):
        if not op.startswith("BRA"):
            continue
        m = re.search(r"0x([0-9a-f]+)", args)
        if m and int(m.group(1), 16) <= a and int(m.group(1), 16) in at:
            s = at[int(m.group(1), 16)]
            if i - s + 1 >= 8:  # a spin of a few instructions (the trap at the end) is no loop
                loops.append((s, i))
    for s, e in loops:
        print(row("  loop %05x-%05x" % (ins[s][0], ins[e][0]), ins[s:e + 1]))
        # A loop holding others: its own body, the instructions outside them (some on
        # branches an iteration may skip).
        inner = set()
        for s2, e2 in loops:
            if (s2, e2) != (s, e) and s <= s2 and e2 <= e:
                inner.update(range(s2, e2 + 1))
        if inner:
            own = [ins[k] for k in range(s, e + 1) if k not in inner]
            print(row("    its own body", own))


if __name__ == "__main__":
    main()

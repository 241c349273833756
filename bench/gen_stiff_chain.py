#!/usr/bin/env python3
"""Write a stiff chain deck for METHOD STIFF's Jacobian benchmark (docs/performance.md,
"Exact Jacobians").

usage: python3 bench/gen_stiff_chain.py N [W] > stiff_chain_N.csmp      (N >= 3)

Model: N cells in a row, C(I)' = D*(C(I-1) - 2*C(I) + C(I+1)) - R*C(I)**3, the first cell
fed from a reservoir at 1 (C(0) = 1), the last closed (C(N+1) = C(N)); all C(I) start at 0.
With D = 1.0E4 the fastest mode decays at about -4*D = -4.0E4 per unit time and the
slowest at about -D*(pi/(2N))**2: a stiff system with a tridiagonal Jacobian, N states.
With W > 1 each cell is also coupled weakly (E = 1.0) to the cells up to W away, a band
of 2W + 1 nonzeros per row (the density measurement of docs/performance.md).
Names stay within six characters up to N = 99999 (C99999).
Tolerances: relative 1.0E-6, absolute 1.0E-9 on every integrator (RELERR/ABSERR cards).
"""
import sys


def wrap(head, items, width=66):
    """CSMP statement 'HEAD a, b, c' continued with '...' below column 72."""
    lines, cur = [], head + " "
    for i, it in enumerate(items):
        piece = it + (", " if i < len(items) - 1 else "")
        if len(cur) + len(piece) > width:
            lines.append(cur.rstrip() + " ...")
            cur = "      "
        cur += piece
    lines.append(cur.rstrip())
    return "\n".join(lines)


def main():
    n = int(sys.argv[1])
    if n < 3:
        sys.exit("N must be at least 3")
    out = []
    w = out.append
    w(f"TITLE STIFF CHAIN-{n} - DIFFUSION THROUGH {n} CELLS WITH A CUBIC SINK")
    w("*  WRITTEN BY BENCH/GEN_STIFF_CHAIN.PY (SEE DOCS/PERFORMANCE.MD).")
    w("CONSTANT D=1.0E4, R=1.0, E=1.0")
    w("DYNAMIC")
    band = int(sys.argv[2]) if len(sys.argv) > 2 else 1
    for i in range(1, n + 1):
        left = "1.0" if i == 1 else f"C{i-1}"
        if i == n:
            head = f"   R{i} = D*(C{n-1} - C{n}) - R*C{n}**3"
        else:
            head = f"   R{i} = D*({left} - 2.0*C{i} + C{i+1}) - R*C{i}**3"
        far = [f"C{k}" for k in range(i - band, i + band + 1)
               if 1 <= k <= n and abs(k - i) >= 2]
        if not far:
            w(head)
            continue
        items = [head + " + E*(" + far[0]] + [f" + {c}" for c in far[1:]]
        items[-1] += f" - {len(far)}.0*C{i})"
        line, lines = "", []
        for it in items:
            if len(line) + len(it) > 62:
                lines.append(line + " ...")
                line = "      "
            line += it
        lines.append(line)
        w("\n".join(lines))
    for i in range(1, n + 1):
        w(f"   C{i} = INTGRL(0.0, R{i})")
    w("TIMER FINTIM=10.0, PRDEL=1.0")
    w("METHOD STIFF")
    names = [f"C{i}" for i in range(1, n + 1)]
    w(wrap("RELERR", [f"{s}=1.0E-6" for s in names]))
    w(wrap("ABSERR", [f"{s}=1.0E-9" for s in names]))
    w(f"PRINT C1, C{n // 2}, C{n}")
    w("END")
    w("STOP")
    print("\n".join(out))


if __name__ == "__main__":
    main()

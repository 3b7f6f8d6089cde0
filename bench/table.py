"""Lays out the rows scripts/bench collected ("tool<TAB>id<TAB>wall<TAB>cpu<TAB>runs<TAB>note")
as the table of docs/performance.md: CPU seconds, medians; "killed" past the time limit; an
empty cell where the tool is not installed or was not asked (--peers)."""
import sys

ROWS = [("slide20", "slide-20 derivation (6 steps)"),
        ("compose2_explicit", "`R(q₁q₂) = R(q₁)R(q₂)`, explicit R"),
        ("compose6_polynomial", "`R(q₁⋯q₆) = R(q₁)⋯R(q₆)`, polynomial R"),
        ("compose6_rational", "the same, rational R as `matrix_of(q p q⁻¹)`"),
        ("compose6_chain", "the same by 5 instances of `R(gh) = R(g)R(h)` (`by compose[g := …]`)"),
        ("compose12_chain", "`R(q₁⋯q₁₂)`, rational R, by 11 instances"),
        ("spot", "10⁶ numeric spot checks of a rotation identity"),
        ("spot_tree_walk", "the same by the tree walk (the twin before the tape)")]
TOOLS = [("derivcheck", "derivcheck"), ("sympy", "SymPy"), ("maxima", "Maxima")]


def main():
    cells, notes = {}, []
    for line in open(sys.argv[1], encoding="utf-8"):
        parts = line.rstrip("\n").split("\t")
        if len(parts) < 6:
            continue
        tool, ident, wall, cpu, runs, note = parts[:6]
        if tool == "numpy":
            tool = "sympy"  # the spot row's peer is numpy, shown in the SymPy column as in issue 15
        if not cpu:
            text = "killed" if "killed" in note else "—"
        else:
            text = f"{float(cpu):.3g}" if float(cpu) < 100 else f"{float(cpu):.0f}"
            if parts[0] == "numpy":
                text += " (numpy)"
        cells[(tool, ident)] = text
        notes.append(f"{parts[0]} {ident}: wall {wall or '-'} s, CPU {cpu or '-'} s, {runs} run(s){'; ' + note if note else ''}")
    present = [r for r in ROWS if any((t, r[0]) in cells for t, _ in TOOLS)]
    print("| workload | " + " | ".join(name for _, name in TOOLS) + " |")
    print("|---|" + "---|" * len(TOOLS))
    for ident, label in present:
        print(f"| {label} | " + " | ".join(cells.get((t, ident), "") for t, _ in TOOLS) + " |")
    print()
    print("CPU seconds, medians; in-process (derivcheck: no child process per step).")
    for n in notes:
        print("  " + n)


if __name__ == "__main__":
    main()

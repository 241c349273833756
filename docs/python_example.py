"""The worked example of docs/python.md: the thesis's turning circles from Python.

Run from the repository root: PYTHONPATH=build/python /usr/bin/python3 docs/python_example.py
It draws docs/figures/python_turning_circles.png (tests/python/test_docs_example.py runs it).
"""
import math
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt

import csmp

# The deck: Ship D's turning circles for rudder angles 15, 25 and 35 degrees, three runs
# (END cards with PARAM DR=..., in radians; DR < 0 turns to starboard).
deck = csmp.load("models/thesis/program1.csmp")
print(deck, "- rudder angle DR of run 1:", deck.params["DR"], "- TIMER:", deck.timer)

# Rows every 5 s instead of the deck's 20 s, for smooth curves.
result = deck.run(set={"PRDEL": 5.0})
fig, ax = plt.subplots(figsize=(6, 6))
for run in result.runs:
    rudder = abs(run.varied["DR"]) * 180 / math.pi
    ax.plot(run["YH"], run["XH"], label=f"rudder {rudder:.0f} deg")
ax.set_xlabel("transfer YH (ship lengths)")
ax.set_ylabel("advance XH (ship lengths)")
ax.set_title("Ship D turning circles (thesis program 1)")
ax.set_aspect("equal")
ax.grid(True)
ax.legend()
out = sys.argv[1] if len(sys.argv) > 1 else "docs/figures/python_turning_circles.png"
fig.savefig(out, dpi=100)
print("figure:", out)

# A sweep as a DataFrame: three approach speeds (the INCON ADOT0) for each rudder
# angle, nine runs on two threads; the farthest advance and transfer of each.
sweep = deck.run(sweep={"ADOT0": [0.04, 0.05, 0.06]}, jobs=2)
df = sweep.to_pandas()
table = df.groupby(["ADOT0", "DR"]).agg(XH_max=("XH", "max"), YH_max=("YH", "max"))
print(table.round(3))

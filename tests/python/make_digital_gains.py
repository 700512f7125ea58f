"""Writes ``data/digital_gains_scipy.csv``: scipy's digital LQR gains for the Rust
suite (``tests/digital_gain_reference.rs``), so that the Rust tests, and so
cargo-mutants, check the digital design against scipy too.

Each gain is made here exactly as ``test_digital_design.py`` makes its
reference: A and B built from ``data/table3.csv`` by this test suite's own
reading of the paper, the sampled plant and weights by Van Loan's block
exponential, the one-sample-delay augmentation, and
``scipy.linalg.solve_discrete_are(Φ, Γ, Qd, Rd, s=Nd)`` with
``K = (Rd + ΓᵀPΓ)⁻¹ (ΓᵀPΦ + Ndᵀ)``. Only the weights' inputs (the diagonals of Q
and R the CLI designed with) come from ``heli-fmu analyze``.

Run from the repository root, after ``scripts/test.sh`` has made ``.venv``:

    .venv/bin/python tests/python/make_digital_gains.py
"""
from __future__ import annotations

import pathlib
import sys

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from test_digital_design import CASES, analyze, digital_args, reference_design  # noqa: E402

OUT = HERE.parent.parent / "data" / "digital_gains_scipy.csv"
DATA = HERE.parent.parent / "data"
COLUMNS = 17  # 13 states, then the 4 commands in flight (0 without delay)


def main() -> None:
    lines = ["flight,variant,sample_period,weights,delay,row," + ",".join(f"k{c}" for c in range(1, COLUMNS + 1))]
    for case in CASES:
        flight, variant, ts, weights, delay = case
        out = analyze(*digital_args(*case))
        k = reference_design(DATA, out, flight, variant, ts, delay)["K"]
        padded = np.zeros((4, COLUMNS))
        padded[:, : k.shape[1]] = k
        for row in range(4):
            values = ",".join(repr(float(v)) for v in padded[row])
            lines.append(f"{flight},{variant},{ts!r},{weights},{delay},{row + 1},{values}")
    OUT.write_text("\n".join(lines) + "\n")
    print(f"wrote {OUT} ({len(CASES)} designs)")


if __name__ == "__main__":
    main()

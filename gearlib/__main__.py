"""Command line: ``python -m gearlib scorecard [--json] [--set NAME=VALUE ...]``."""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any, Sequence

from .parameters import GearParameters, PARAMETER_NAMES, parse_assignment


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="python -m gearlib", description=__doc__)
    sub = ap.add_subparsers(dest="command", required=True)
    sc = sub.add_parser("scorecard", help="the paper's numbers next to the model's")
    sc.add_argument("--json", action="store_true", help="print one JSON object")
    sc.add_argument(
        "--set", action="append", default=[], metavar="NAME=VALUE",
        help="change a parameter (SI units); names: " + ", ".join(PARAMETER_NAMES),
    )
    return ap


def _params(assignments: Sequence[str]) -> GearParameters:
    changes = dict(parse_assignment(a) for a in assignments)
    return GearParameters(**changes)


def _table(data: dict[str, Any]) -> str:
    g, paper = data["geometry"], data["paper"]
    lines = ["Geometry", f"  contact ratio          {g['contact_ratio']:.4f}   (paper {paper['contact_ratio']})",
             f"  GMF                    {g['gmf_hz']:.1f} Hz", f"  gear speed             {g['gear_speed_rpm']:.1f} rpm"
             f"   (paper {paper['gear_speed_rpm']})", "Modes of the mean system"]
    for i, m in enumerate(data["modes"], 1):
        lines.append(f"  mode {i}: {m['frequency_hz']:8.1f} Hz  zeta {m['damping_ratio']:.3f}  {m['dominant_dof']}")
    lines.append(f"  (paper: mode 1 {paper['mode_1_hz']} Hz, mode 5 {paper['mode_5_hz']} Hz)")
    lines.append("Pinion acceleration in steady state, m/s^2   peak | 1xGMF 2xGMF 3xGMF   (paper)")
    for case in ("without_friction", "with_friction"):
        for dof in ("y_p", "x_p"):
            r, q = data["response"][case][dof], paper[case][dof]
            h = " ".join(f"{x:7.1f}" for x in r["harmonics"])
            hp = " ".join(f"{x:g}" for x in q["harmonics"])
            lines.append(f"  {case:17s} {dof}: {r['peak']:8.1f} | {h}   ({q['peak']:g} | {hp})")
    lines.append("Scorecard: quantity | paper | ours | ratio | verdict")
    for row in data["scorecard"]:
        ratio = "-" if row["ratio"] is None else f"{row['ratio']:.3g}"
        lines.append(f"  {row['quantity'][:48]:48s} {row['paper']:9.4g} {row['ours']:9.4g} {ratio:>6s}  "
                     f"{row['verdict']}")
    lines.append("Figures: paper figure -> chapter (shape)")
    for f in data["figures"]:
        lines.append(f"  Fig. {f['figure']:3s} {f['shows'][:46]:46s} -> {f['chapter']} ({f['shape']})")
    return "\n".join(lines)


def main(argv: Sequence[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        params = _params(args.set)
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    from .scorecard import scorecard

    data = scorecard(params)
    print(json.dumps(data, indent=2) if args.json else _table(data))
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())

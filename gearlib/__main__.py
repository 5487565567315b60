"""Command line of gearlib.

``python -m gearlib scorecard [--json] [--set NAME=VALUE ...]``: the paper's numbers next to the model's.
``python -m gearlib figures --out DIR [--format svg|pdf|png] [--layout book|slides] [--chapter NAME|all]``:
every figure of the paper as the book regenerates it, one file per figure, and with ``--chapter`` the
chapters' own figures too (those of ``gearlib.course_kit.CHAPTER_FIGURE_SET``; needs the ``figures`` extra).
``python -m gearlib crack --depth Q [--mu0 MU] [--angle DEG] [--dof y_p] [--tooth-model book] [--json] [--set ...]``: the
condition indicators of the steady vibration over one pinion revolution with a root crack of depth
Q (m) on one pinion tooth, next to the healthy gear's (:mod:`gearlib.studies.cracked_tooth`).
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any, Sequence

from .model.parameters import GearParameters, PARAMETER_NAMES, parse_assignment

#: The formats of the figures command (gearlib.course_kit.FORMATS; repeated here so that
#: the parser, and the scorecard command, work without Matplotlib).
FIGURE_FORMATS = ("svg", "pdf", "png")


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="python -m gearlib", description=__doc__)
    sub = ap.add_subparsers(dest="command", required=True)
    sc = sub.add_parser("scorecard", help="the paper's numbers next to the model's")
    sc.add_argument("--json", action="store_true", help="print one JSON object")
    sc.add_argument(
        "--set", action="append", default=[], metavar="NAME=VALUE",
        help="change a parameter (SI units); names: " + ", ".join(PARAMETER_NAMES),
    )
    fg = sub.add_parser("figures", help="write every figure of the paper, as the book regenerates it")
    fg.add_argument("--out", required=True, metavar="DIR", help="output directory (created if missing)")
    fg.add_argument("--format", choices=FIGURE_FORMATS, default="svg", help="file format (default: svg)")
    fg.add_argument("--layout", choices=("book", "slides"), default="book",
                    help="book: the chapters' figures, a column wide; slides: 16:9, panels side by side")
    fg.add_argument("--chapter", action="append", default=[], metavar="NAME",
                    help="also write this chapter's own figures (repeatable; 'all': every chapter's), e.g. "
                         "forensics, crack_detection")
    ck = sub.add_parser("crack", help="condition indicators of a pinion with a cracked tooth")
    ck.add_argument("--depth", type=float, required=True, metavar="Q", help="crack depth at the tooth root, m")
    ck.add_argument("--angle", type=float, default=45.0, metavar="DEG", help="crack angle, degrees (default 45)")
    ck.add_argument("--mu0", type=float, default=None, help="friction coefficient (default: the parameters')")
    ck.add_argument("--dof", default="y_p", choices=("y_p", "x_p", "y_g", "x_g"), help="watched acceleration")
    ck.add_argument("--tooth-model", default="book", metavar="NAME",
                    help="tooth-stiffness preset, a key of gearlib.STIFFNESS_MODELS (default: book)")
    ck.add_argument("--json", action="store_true", help="print one JSON object")
    ck.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="change a parameter (SI units)")
    return ap


def _crack(args: argparse.Namespace, params: GearParameters) -> int:
    from .model.tooth_stiffness import ToothProperties
    from .studies.cracked_tooth import INDICATOR_NAMES, crack_depth_sweep

    mu0 = params.mu0 if args.mu0 is None else args.mu0
    try:
        tooth = ToothProperties.from_model(args.tooth_model)
        sweep = crack_depth_sweep(params.replace(mu0=mu0), [0.0, args.depth], [mu0], dof=args.dof,
                                  angle_deg=args.angle, tooth=tooth)
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    healthy, cracked = sweep.indicators[0]
    data = {"depth_m": args.depth, "angle_deg": args.angle, "mu0": mu0, "dof": args.dof,
            "tooth_model": args.tooth_model,
            "healthy": {n: float(getattr(healthy, n)) for n in INDICATOR_NAMES},
            "cracked": {n: float(getattr(cracked, n)) for n in INDICATOR_NAMES}}
    if args.json:
        print(json.dumps(data, indent=2))
        return 0
    print(f"crack {args.depth * 1e3:.3g} mm at {args.angle:g} deg, mu0 = {mu0:g}, acceleration {args.dof}, "
          f"tooth model {args.tooth_model}")
    print(f"  {'indicator':15s} {'healthy':>12s} {'cracked':>12s}")
    for n in INDICATOR_NAMES:
        print(f"  {n:15s} {data['healthy'][n]:12.4g} {data['cracked'][n]:12.4g}")
    return 0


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
    recon = data["reconstruction"]
    lines.append("Scorecard: quantity | paper | ours | ratio | verdict | best reconstruction | its verdict")
    lines.append("  (by basis: only independent rows are predictions; the reconstruction is")
    lines.append(f"  '{recon['name']}', see the chapter 'What the paper computed')")
    from .studies.scorecard import BASES

    width = max(len(r["quantity"]) for r in data["scorecard"])
    for basis in BASES:
        lines.append(f" {basis}")
        for row in (r for r in data["scorecard"] if r["basis"] == basis):
            ratio = "-" if row["ratio"] is None else f"{row['ratio']:.3g}"
            line = f"  {row['quantity']:{width}s} {row['paper']:9.4g} {row['ours']:9.4g} {ratio:>6s}  {row['verdict']:14s}"
            if "reconstruction" in row:
                line += f" {row['reconstruction']:9.4g}  {row['reconstruction_verdict']}"
            lines.append(line.rstrip())
    lines.append("Figures: paper figure -> chapter (computed verdict)")
    for f in data["figures"]:
        lines.append(f"  Fig. {f['figure']:3s} {f['shows']} -> {f['chapter']} ({f['shape']})")
    return "\n".join(lines)


def _figures(out: str, fmt: str, layout: str = "book", chapters: Sequence[str] = ()) -> int:
    try:
        import matplotlib
    except ImportError:
        print("error: the figures command needs Matplotlib, which is not installed: pip install 'gearlib[figures]'",
              file=sys.stderr)
        return 2
    matplotlib.use("Agg")  # files only, never a window
    from .course_kit import write_chapter_figures, write_paper_figures

    try:
        paths = write_paper_figures(out, fmt, layout=layout)
        if chapters:
            paths += write_chapter_figures(out, fmt, layout=layout,
                                           chapters=None if "all" in chapters else list(chapters))
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:
        print(f"error: cannot write the figures into {out}: {exc}", file=sys.stderr)
        return 2
    for path in paths:
        print(path)
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    if args.command == "figures":
        return _figures(args.out, args.format, args.layout, args.chapter)
    try:
        params = _params(args.set)
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    if args.command == "crack":
        return _crack(args, params)
    from .studies.scorecard import scorecard

    data = scorecard(params)
    print(json.dumps(data, indent=2) if args.json else _table(data))
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())

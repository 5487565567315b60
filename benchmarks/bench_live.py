"""How fast the live (JupyterLite) book is for a reader: a plain script, its output recorded in README.md.

For each chapter given (default: mesh stiffness, time response, gaps), in a fresh headless-Chromium
context (cold cache; only 127.0.0.1 reachable), from opening the chapter's live page:

* time until the in-browser kernel is ready, until the widget's first figure (Run All), until all
  cells have run;
* time from releasing a slider to the widget's new figure;
* bytes the reader downloads, and the site's size on disk.

Targets (issue "Derive once, start in a second"): kernel usable <= 10 s, first widget figure
<= 15 s, "Run all" done <= 30 s, slider <= 0.5 s, site <= 60 MB. ``--warm``: each chapter is opened
twice in one browser context and the second visit is timed (the browser's HTTP cache holds what
the first downloaded; the context is not routed, so that the cache works, and the host resolver
reaches 127.0.0.1 only). ``--all``: every chapter of the book. Each chapter's cells are timed
(the notebook's recorded timing, switched on in the served copy only): its first cell (the
imports, package loading included) and its slowest cells. ``--imports``: first the import probe,
a notebook of one step a cell (NumPy, SciPy, Matplotlib, ipywidgets, gearlib, the model, the first
draw, SymPy) run cell by cell in a fresh context, with the download of each step
(``--imports-only``: the probe alone). ``--retina``: what a 2x figure costs the browser to encode
against a 1x one (``live.RETINA_PROBE``). Usage::

    .venv/bin/python benchmarks/bench_live.py [--warm] [--imports | --imports-only | --retina] [--all | CHAPTER.ipynb ...]   # needs `make lite`
"""

from __future__ import annotations

import platform
import sys
import time
from pathlib import Path
from urllib.parse import urlparse

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tests.book import live_driver as live  # noqa: E402


def imports_table(browser, base, steps=live.IMPORT_PROBE, title="where the first seconds go") -> None:
    """The import probe (``live.import_probe``) in a fresh context: where the first seconds go."""
    context = browser.new_context(viewport={"width": 1400, "height": 1000})
    context.route("**/*", lambda r: r.abort() if urlparse(r.request.url).hostname != "127.0.0.1"
                  else r.continue_())
    r = live.import_probe(context.new_page(), base, steps=steps)
    context.close()
    print(f"# {title} (cold cache): kernel ready {r['t_kernel_idle_s']:.1f} s, "
          f"{r['bytes_to_kernel'] / 1e6:.1f} MB downloaded until then")
    print("| step | wall (s) | in the kernel (s) | downloaded (MB) |")
    print("|---|---|---|---|")
    for s in r["steps"]:
        print(f"| {s['step']} | {s['wall_s']:.2f} | {s['kernel_s']:.2f} | {s['downloaded_mb']:.1f} |")


def cells_table(rows) -> None:
    """Each chapter's cells: its imports (the cell that starts with ``%matplotlib``, package loading
    included), all cells together and the slowest three others."""
    print("| chapter | imports cell (s) | all cells (s) | slowest other cells (s) |")
    print("|---|---|---|---|")
    for chapter, r, _ in rows:
        times = r.get("cell_times") or []
        imports = [t for t in times if t[1].startswith("%matplotlib")][:1]
        if not times or not imports:
            print(f"| {chapter} | - | - | - |")
            continue
        slow = sorted((t for t in times if t is not imports[0]), key=lambda t: -t[2])[:3]
        slowest = "; ".join(f"[{i}] `{first[:40]}` {dt:.1f}" for i, first, dt in slow)
        print(f"| {chapter} | {imports[0][2]:.1f} | {sum(t[2] for t in times):.1f} | {slowest} |")


def main(chapters: list[str], warm: bool = False, imports: bool = False, retina: bool = False) -> None:
    from playwright.sync_api import sync_playwright

    html = ROOT / "_build" / "html"
    site_mb = sum(f.stat().st_size for f in (html / "lite").rglob("*") if f.is_file()) / 1e6
    httpd = live.serve(html)
    base = f"http://127.0.0.1:{httpd.server_address[1]}"
    rows = []
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=live.CHROMIUM, args=live.CHROMIUM_ARGS)
        if imports:
            imports_table(browser, base)
        if retina:
            imports_table(browser, base, live.RETINA_PROBE, "a 2x figure against a 1x one")
        for chapter in chapters:
            context = browser.new_context(viewport={"width": 1400, "height": 1000})  # cold cache
            off_site: list[str] = []
            if warm:  # the first visit fills the cache; the host resolver keeps it on 127.0.0.1
                page = context.new_page()
                page.on("request", lambda r: urlparse(r.url).hostname not in ("127.0.0.1", None)
                        and off_site.append(r.url))
                live.run_notebook(page, base, chapter, timeout_s=900)
                page.close()
            else:
                context.route("**/*", lambda r: (off_site.append(r.request.url), r.abort())
                              if urlparse(r.request.url).hostname != "127.0.0.1" else r.continue_())
            page = context.new_page()
            r = live.run_notebook(page, base, chapter, timeout_s=900, slider=live.SLIDERS.get(chapter))
            rows.append((chapter, r, len(off_site)))
            context.close()
        browser.close()
    httpd.shutdown()
    print(f"# live book, {time.strftime('%Y-%m-%d')}, {'warm' if warm else 'cold'} cache, {platform.machine()}, "
          f"{platform.python_version()} (benchmark process); site on disk {site_mb:.0f} MB")
    print("| chapter | kernel ready (s) | first widget figure (s) | all cells run (s) | slider -> new figure (s) "
          "| downloaded (MB) | off-site requests |")
    print("|---|---|---|---|---|---|---|")
    for chapter, r, n_off in rows:
        slider = r.get("slider", {}).get("t_new_figure_s", float("nan"))
        print(f"| {chapter} | {r['t_kernel_idle_s']:.1f} | {r.get('t_first_widget_figure_s', float('nan')):.1f} | "
              f"{r['t_run_all_done_s']:.1f} | {slider:.2f} | {r['bytes_served'] / 1e6:.1f} | {n_off} |")
    print()
    cells_table(rows)


if __name__ == "__main__":
    args = sys.argv[1:]
    warm = "--warm" in args
    names = [a for a in args if not a.startswith("--")]
    if "--all" in args:
        names = sorted(p.name for p in (ROOT / "book").glob("*.ipynb"))
    if "--imports-only" in args or "--retina" in args:
        names = []
    elif not names:
        names = ["mesh_stiffness.ipynb", "time_response.ipynb", "gaps.ipynb"]
    main(names, warm=warm, imports="--imports" in args or "--imports-only" in args, retina="--retina" in args)

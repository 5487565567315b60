"""Drive the live (JupyterLite) chapters in headless Chromium: shared by the test and the benchmark.

Serves the built book (``_build/html``) on 127.0.0.1 with a counting static server, opens a chapter
in the live site, runs all its cells, waits for the in-browser kernel, and drags a widget slider,
reading the widget's PNG before and after. No browser download: Debian's Chromium through the PyPI
``playwright`` package. ``exposeAppInBrowser`` is switched on in the served ``jupyter-lite.json``
only (the file on disk is unchanged), so that the state of the notebook can be read.
"""

from __future__ import annotations

import base64
import hashlib
import http.server
import json
import shutil
import threading
import time
from collections import defaultdict
from pathlib import Path
from urllib.parse import unquote, urlparse

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1"]
#: The slider each live chapter's test drags, by its label (chapters without a widget have none).
SLIDERS = {"mesh_stiffness.ipynb": "k_pair (N/m)", "friction.ipynb": "friction coefficient μ0",
           "linear_modes.ipynb": "k_by (N/m)", "time_response.ipynb": "μ0", "spectra.ipynb": "μ0",
           "beyond.ipynb": "μ0", "gaps.ipynb": "μ0", "cracked_tooth.ipynb": "friction coefficient μ0",
           "crack_detection.ipynb": "crack depth q (mm)"}


# ---- a counting static server ------------------------------------------------------------------
class Counter:
    def __init__(self):
        self.lock = threading.Lock()
        self.reset()

    def reset(self):
        with self.lock:
            self.requests = []  # (path, status, body bytes)

    def add(self, path, status, n):
        with self.lock:
            self.requests.append((path, status, n))

    def total(self):
        with self.lock:
            return sum(n for _, _, n in self.requests)

    def by_file(self):
        out = defaultdict(int)
        with self.lock:
            for p, _, n in self.requests:
                out[p] += n
        return dict(out)


COUNTER = Counter()
CURRENT = {"run": "-"}



class Handler(http.server.SimpleHTTPRequestHandler):
    extensions_map = {**http.server.SimpleHTTPRequestHandler.extensions_map,
                      ".wasm": "application/wasm", ".whl": "application/octet-stream",
                      ".mjs": "text/javascript", ".json": "application/json"}

    def send_head(self):
        # Test-only: serve jupyter-lite.json with exposeAppInBrowser so the test can read the
        # notebook model through window.jupyterapp. The file on disk is unchanged.
        if urlparse(self.path).path.endswith("/jupyter-lite.json"):
            path = Path(self.translate_path(self.path))
            if path.is_file():
                body = json.loads(path.read_text())
                config = body.setdefault("jupyter-config-data", {})
                config["exposeAppInBrowser"] = "true"
                # and each cell's run is timed (its metadata "execution": kernel message times)
                if "settingsOverrides" in config:
                    config["settingsOverrides"].setdefault(
                        "@jupyterlab/notebook-extension:tracker", {})["recordTiming"] = True
                data = json.dumps(body).encode()
                self.send_response(200)
                self.send_header("Content-Type", "application/json")
                self.send_header("Content-Length", str(len(data)))
                self.end_headers()
                import io
                return io.BytesIO(data)
        return super().send_head()

    def copyfile(self, source, outputfile):
        n = 0
        while chunk := source.read(1 << 16):
            outputfile.write(chunk)
            n += len(chunk)
        COUNTER.add(unquote(urlparse(self.path).path), 200, n)

    def log_message(self, *args):
        pass


def serve(site: Path):
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), lambda *a, **k: Handler(*a, directory=str(site), **k))
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    return httpd


# ---- page helpers ------------------------------------------------------------------------------
JS_STATE = """() => {
  const app = window.jupyterapp;
  if (!app) return {ready: false};
  const w = app.shell.currentWidget;
  if (!w || !w.content || !w.content.model || !w.sessionContext) return {ready: false};
  const sc = w.sessionContext;
  const kernel = sc.session && sc.session.kernel;
  const cells = [];
  const m = w.content.model;
  for (let i = 0; i < m.cells.length; i++) {
    const c = m.cells.get(i);
    if (c.type !== 'code') continue;
    const outs = c.outputs.toJSON();
    cells.push({index: i, count: c.executionCount, state: c.executionState,
                errors: outs.filter(o => o.output_type === 'error').map(o => o.ename + ': ' + o.evalue),
                stderr: outs.filter(o => o.output_type === 'stream' && o.name === 'stderr').map(o => [].concat(o.text).join('')),
                stdout: outs.filter(o => o.output_type === 'stream' && o.name === 'stdout').map(o => [].concat(o.text).join('')).join(''),
                first: c.sharedModel.getSource().split('\\n')[0].slice(0, 70),
                timing: c.getMetadata ? (c.getMetadata('execution') || null) : null});
  }
  return {ready: true, loaded: Boolean(w.context && w.context.isReady),
          kernel: kernel ? kernel.status : null, kernelName: kernel ? kernel.name : null,
          kernelDisplay: sc.kernelDisplayName, cells};
}"""


def wait_state(page, pred, timeout_s, what):
    t0 = time.perf_counter()
    while True:
        st = page.evaluate(JS_STATE)
        if pred(st):
            return st
        if time.perf_counter() - t0 > timeout_s:
            raise TimeoutError(f"{what}: timed out after {timeout_s} s; last state {json.dumps(st)[:2000]}")
        time.sleep(0.25)


def widget_img_src(page):
    return page.evaluate("""() => {
      const img = document.querySelector('.jp-Notebook .widget-output img');
      return img ? img.src : null; }""")


def click_run_all(page):
    """Run ▸ Run All Cells, clicked in the menu bar as a reader does."""
    page.locator(".lm-MenuBar-itemLabel", has_text="Run").first.click(timeout=10_000)
    page.locator(".lm-Menu-itemLabel", has_text="Run All Cells").first.click(timeout=10_000)


def run_notebook(page, base, name, timeout_s, slider=None, shots=None, app="notebooks", early=True):
    """Open chapter `name` live (the notebooks app the book links to), run all cells, wait for the
    kernel; with `slider` (a slider's label) also drag it. Returns what was measured.

    ``early``: Run All is clicked in the menu the moment the notebook shows its cells, as a reader who
    follows the chapter's advice does, usually while the kernel is still starting (the state it was
    clicked in is ``kernel_when_clicked``; ``queued`` counts the runs the page held back for the
    kernel and ``notice`` is what it said). Otherwise it is run once the kernel is idle."""
    res = {"notebook": name}
    CURRENT["run"] = name
    t0 = time.perf_counter()
    COUNTER.reset()
    page.goto(f"{base}/lite/{app}/index.html?path={name}")
    if early:
        # shown: the chapter's file is loaded into the notebook (all its cells)
        st = wait_state(page, lambda s: s.get("ready") and s.get("loaded"), 180, "notebook shown")
        page.wait_for_function("() => window.gearlibRunWhenReady === true", timeout=30_000)
        res["kernel_when_clicked"] = st["kernel"]
        # what the reader sees before anything ran: the figures the view carries as attachments
        res["figures_at_open"] = page.evaluate("""() => {
          const m = window.jupyterapp.shell.currentWidget.content.model;
          let n = 0;
          for (let i = 0; i < m.cells.length; i++) {
            const c = m.cells.get(i);
            const att = c.type === 'markdown' && c.attachments ? c.attachments.toJSON() : {};
            n += Object.values(att).filter(a => a && (a['image/png'] || a['image/svg+xml'])).length;
          }
          return n; }""")
        res["t_clicked_s"] = round(time.perf_counter() - t0, 2)
        click_run_all(page)
        notice = None
        for _ in range(40):  # the notice, if any, within 2 s
            notice = page.evaluate("() => [...document.querySelectorAll('.Toastify__toast')]"
                                   ".map(e => e.textContent).join(' | ') || null")
            if notice:
                break
            time.sleep(0.05)
        res["notice"] = notice
        res["queued"] = page.evaluate("() => window.gearlibQueuedRuns || 0")
    st = wait_state(page, lambda s: s.get("ready") and s.get("kernel") in ("idle", "busy"), 180, "kernel ready")
    res["t_kernel_idle_s"] = round(time.perf_counter() - t0, 2)
    res["kernel"] = [st["kernelName"], st["kernelDisplay"]]
    # a "Select Kernel" dialog would block: report it
    dialogs = page.evaluate("() => [...document.querySelectorAll('.jp-Dialog-header')].map(e => e.textContent)")
    if dialogs:
        res["dialogs"] = dialogs
    if not early:
        page.evaluate("() => window.jupyterapp.commands.execute('notebook:run-all-cells')")
    if slider:
        # first figure drawn by the widget (Python ran behind it)
        n = 0
        while widget_img_src(page) is None:
            if time.perf_counter() - t0 > timeout_s:
                raise TimeoutError("no widget figure")
            n += 1
            if n % 20 == 0:  # finished without a figure (an error stopped Run All)?
                s = page.evaluate(JS_STATE)
                if any(c["errors"] for c in s["cells"]) and s["kernel"] == "idle":
                    slider = None
                    break
            time.sleep(0.05)
        if slider:
            res["t_first_widget_figure_s"] = round(time.perf_counter() - t0, 2)
    done = lambda s: s["kernel"] == "idle" and all(c["state"] != "running" for c in s["cells"]) \
        and any(c["count"] is not None for c in s["cells"])
    while True:  # done, and still done a second later (Run All stops at the first error)
        st = wait_state(page, done, timeout_s, f"{name}: run all")
        time.sleep(1.0)
        if done(page.evaluate(JS_STATE)):
            break
    res["t_run_all_done_s"] = round(time.perf_counter() - t0, 2)
    res["code_cells"] = len(st["cells"])
    res["errors"] = [(c["index"], c["first"], c["errors"]) for c in st["cells"] if c["errors"]]
    res["stderr"] = [(c["index"], s[:300]) for c in st["cells"] for s in c["stderr"]]
    res["never_ran"] = [c["index"] for c in st["cells"] if c["count"] is None]
    res["cell_times"] = cell_times(st)
    res["bytes_served"] = COUNTER.total()
    res["requests"] = len(COUNTER.requests)
    if shots:
        page.screenshot(path=str(shots / f"{Path(name).stem}.png"), full_page=False)
    if slider:
        res["slider"] = move_slider(page, slider, shots)
    by_file = sorted(COUNTER.by_file().items(), key=lambda kv: -kv[1])
    res["largest_transfers"] = [(p, round(n / 1e6, 2)) for p, n in by_file[:15]]
    res["files"] = sorted(p for p, _ in by_file)
    return res


def cell_times(state):
    """Each code cell's run, from the kernel's "busy" to its "idle" message (s): ``(index, first
    line, seconds)``, the cells without a recorded run left out. In the browser the time includes
    loading the packages the cell imports (Pyodide loads them before it runs the cell)."""
    from datetime import datetime

    out = []
    for c in state["cells"]:
        t = c.get("timing") or {}
        busy, idle = t.get("iopub.status.busy"), t.get("iopub.status.idle")
        if busy and idle:
            dt = (datetime.fromisoformat(idle.replace("Z", "+00:00"))
                  - datetime.fromisoformat(busy.replace("Z", "+00:00"))).total_seconds()
            out.append((c["index"], c["first"], round(dt, 3)))
    return out


def move_slider(page, label, shots):
    before = widget_img_src(page)
    # the widget: find the slider whose description is `label`
    # the notebook is windowed (off-screen cells are not laid out): scroll the widget's cell in
    page.evaluate("""async () => {
      const nb = window.jupyterapp.shell.currentWidget.content;
      for (let i = 0; i < nb.model.cells.length; i++) {
        const c = nb.model.cells.get(i);
        if (c.type === 'code' && c.outputs.toJSON().some(o => o.data && o.data['application/vnd.jupyter.widget-view+json'])) {
          nb.activeCellIndex = i; await nb.scrollToItem(i, 'start'); return i;
        }
      }
    }""")
    page.wait_for_timeout(500)
    box = _slider_box(page, label)
    box.scroll_into_view_if_needed()
    handle = box.locator(".noUi-handle").first
    readout_before = box.locator(".widget-readout").first.inner_text()
    hb = handle.bounding_box()
    x, y = hb["x"] + hb["width"] / 2, hb["y"] + hb["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + 30, y, steps=5)
    t0 = time.perf_counter()
    page.mouse.up()  # continuous_update=False: the value is sent on release
    while True:
        after = widget_img_src(page)
        if after and after != before:
            break
        if time.perf_counter() - t0 > 60:
            raise TimeoutError("slider move: figure did not change")
        time.sleep(0.01)
    dt = time.perf_counter() - t0
    readout_after = box.locator(".widget-readout").first.inner_text()
    digest = lambda s: hashlib.sha256(base64.b64decode(s.split(",", 1)[1])).hexdigest()[:16]
    if shots:
        page.screenshot(path=str(shots / "after_slider.png"))
    return {"label": label, "readout": [readout_before, readout_after], "t_new_figure_s": round(dt, 3),
            "png_sha256": [digest(before), digest(after)], "changed": digest(before) != digest(after)}




def _slider_box(page, label):
    return page.locator(".jp-Notebook .widget-slider", has=page.locator(".widget-label", has_text=label)).first


def press_arrow(page, label, key="ArrowRight"):
    """Focus the handle of the slider labelled ``label`` (as a keyboard user would, with a click) and
    press ``key``: the readouts before and after, and whether the widget's figure changed."""
    box = _slider_box(page, label)
    box.scroll_into_view_if_needed()
    handle = box.locator(".noUi-handle").first
    before, img = box.locator(".widget-readout").first.inner_text(), widget_img_src(page)
    handle.click()
    page.keyboard.press(key)
    t0 = time.perf_counter()
    while widget_img_src(page) == img and time.perf_counter() - t0 < 60:
        time.sleep(0.05)
    return {"readout": [before, box.locator(".widget-readout").first.inner_text()],
            "figure_changed": widget_img_src(page) != img,
            "aria_valuetext": handle.get_attribute("aria-valuetext")}


def slider_readout(page, label):
    return _slider_box(page, label).locator(".widget-readout").first.inner_text()


JS_SET_SOURCE = """([prefix, source]) => {
  const m = window.jupyterapp.shell.currentWidget.content.model;
  for (let i = 0; i < m.cells.length; i++) {
    const c = m.cells.get(i);
    const s = c.sharedModel.getSource();
    if (c.type === 'code' && s.includes(prefix)) { c.sharedModel.setSource(s.replace(prefix, source)); return i; }
  }
  return -1;
}"""

JS_DISPLAYED_FIGURES = """() => {
  const m = window.jupyterapp.shell.currentWidget.content.model;
  const out = [];
  for (let i = 0; i < m.cells.length; i++) {
    const c = m.cells.get(i);
    if (c.type !== 'code') continue;
    for (const o of c.outputs.toJSON()) if (o.data && o.data['image/png']) out.push(o.data['image/png'].slice(0, 4000));
  }
  return out;
}"""


def edit_and_run_all(page, old, new, timeout_s=600):
    """Replace ``old`` by ``new`` in the first code cell holding it (as a student edits a cell), then
    run all cells again and wait until the kernel is done. Returns the edited cell's index."""
    index = page.evaluate(JS_SET_SOURCE, [old, new])
    if index < 0:
        raise ValueError(f"no code cell holds {old!r}")
    page.evaluate("() => window.jupyterapp.commands.execute('notebook:run-all-cells')")
    time.sleep(1.0)
    done = lambda s: s["kernel"] == "idle" and all(c["state"] != "running" for c in s["cells"])  # noqa: E731
    wait_state(page, done, timeout_s, "run all after the edit")
    return index


def displayed_figures(page):
    """The PNG figures the cells displayed (their first 4000 base64 characters), in cell order."""
    return page.evaluate(JS_DISPLAYED_FIGURES)


#: The import probe's cells, one step each, in the order a chapter's first cell takes them.
IMPORT_PROBE = (
    ("import numpy", "import numpy"),
    ("import scipy.linalg", "import scipy.linalg"),
    ("import scipy.integrate", "import scipy.integrate"),
    ("import matplotlib.pyplot (inline backend)", "%matplotlib inline\nimport matplotlib.pyplot as plt"),
    ("import ipywidgets", "import ipywidgets"),
    ("import gearlib", "import gearlib"),
    ("import gearlib.figures", "import gearlib.figures"),
    ("import gearlib.widgets", "import gearlib.widgets"),
    ("build the model (gear_system)", "p = gearlib.GearParameters()\nsystem = gearlib.gear_system(p)"),
    ("first draw (mesh stiffness figure)",
     "fig = gearlib.figures.mesh_stiffness_figure(p)\nfig.canvas.draw()\nplt.close(fig)"),
    ("import sympy", "import sympy"),
)


#: What a 2x ("retina") figure costs the browser against a 1x one: one figure encoded three times each
#: way, twice (``bench_live.py --retina``).
RETINA_PROBE = (
    ("imports", "%matplotlib inline\nimport matplotlib.pyplot as plt\nimport gearlib, gearlib.figures\n"
                "from IPython.core.pylabtools import print_figure\np = gearlib.GearParameters()"),
    ("draw the friction figure", "fig = gearlib.figures.friction_force_torque_figure(p)"),
    *[(f"{name} x 3 ({k})", f"for _ in range(3): data = print_figure(fig, {fmt!r}, bbox_inches='tight')")
      for k in ("first", "again") for name, fmt in (("PNG 1x", "png"), ("PNG 2x", "retina"))],
)


def import_probe(page, base, steps=IMPORT_PROBE, timeout_s=300):
    """Where a chapter's first seconds go in the browser: a notebook of one step a cell (``steps``:
    ``(label, code)``) is written into the live site's browser storage, opened (the kernel starts cold
    unless the context's cache is warm) and run cell by cell. Returns the kernel's start and, for each
    step, its wall time (from the run command to the kernel idle again, package loading included),
    the kernel's own busy-to-idle time and the bytes downloaded meanwhile."""
    nb = {"nbformat": 4, "nbformat_minor": 5,
          "metadata": {"kernelspec": {"name": "python", "display_name": "Python (Pyodide)", "language": "python"}},
          "cells": [{"cell_type": "code", "id": f"probe-{i}", "metadata": {}, "execution_count": None,
                     "outputs": [], "source": code} for i, (_, code) in enumerate(steps)]}
    page.goto(f"{base}/lite/tree/index.html")
    page.wait_for_function("() => window.jupyterapp && window.jupyterapp.serviceManager", timeout=120_000)
    page.evaluate("""async (nb) => {
      await window.jupyterapp.serviceManager.contents.save('import_probe.ipynb',
        {type: 'notebook', format: 'json', content: nb}); }""", nb)
    t0 = time.perf_counter()
    COUNTER.reset()
    page.goto(f"{base}/lite/notebooks/index.html?path=import_probe.ipynb")
    wait_state(page, lambda s: s.get("ready") and s.get("loaded") and s.get("kernel") == "idle",
               180, "probe: kernel ready")
    res = {"t_kernel_idle_s": round(time.perf_counter() - t0, 2), "bytes_to_kernel": COUNTER.total(), "steps": []}
    for i, (label, _) in enumerate(steps):
        n0, t1 = COUNTER.total(), time.perf_counter()
        page.evaluate("""(i) => { const nb = window.jupyterapp.shell.currentWidget.content;
          nb.activeCellIndex = i; return window.jupyterapp.commands.execute('notebook:run-cell'); }""", i)
        st = wait_state(page, lambda s: s["kernel"] == "idle" and s["cells"][i]["count"] is not None,
                        timeout_s, f"probe: {label}")
        wall = time.perf_counter() - t1
        if st["cells"][i]["errors"]:
            raise RuntimeError(f"probe step {label!r} failed: {st['cells'][i]['errors']}")
        kernel = {t[0]: t[2] for t in cell_times(st)}.get(i)
        res["steps"].append({"step": label, "wall_s": round(wall, 2), "kernel_s": kernel,
                             "downloaded_mb": round((COUNTER.total() - n0) / 1e6, 2)})
    return res

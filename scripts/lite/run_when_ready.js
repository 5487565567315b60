/* The live book (scripts/build_lite.py puts this file into every app page of the JupyterLite site).
 *
 * A reader who follows the chapter's advice and clicks Run All (or runs a cell) as soon as the
 * notebook appears asks for it while the in-browser kernel is still starting; JupyterLite then
 * drops the request and every cell stays [ ]. Here a run command asked for before the kernel is
 * ready says so on the page and waits for the kernel, then runs as asked. Everything else passes
 * through unchanged. Needs the app object (exposeAppInBrowser in jupyter-lite.json). */
(function () {
  "use strict";
  const RUN_COMMANDS = new Set([
    "notebook:run-all-cells", "notebook:run-cell", "notebook:run-cell-and-select-next",
    "notebook:run-cell-and-insert-below", "notebook:run-all-above", "notebook:run-all-below",
    "notebook:restart-run-all", "runmenu:run-all", "runmenu:run",
  ]);
  const MESSAGE = "The Python kernel is still starting in your browser. " +
    "Your cells will run as soon as it is ready (about half a minute the first time).";

  function kernelOf(panel) {
    const ctx = panel && panel.sessionContext;
    return ctx && ctx.session ? ctx.session.kernel : null;
  }

  async function kernelReady(panel) {
    // ready: the chapter is loaded, the session exists and its kernel has answered kernel_info
    if (panel.context) await panel.context.ready;
    const ctx = panel.sessionContext;
    await ctx.ready;
    for (;;) {
      const kernel = kernelOf(panel);
      if (kernel) {
        await kernel.info;
        if (kernel.status === "idle" || kernel.status === "busy") return;
      }
      await new Promise((resolve) => setTimeout(resolve, 200));
    }
  }

  function isReady(panel) {
    const kernel = kernelOf(panel);
    return Boolean(kernel) && (kernel.status === "idle" || kernel.status === "busy") &&
      panel.sessionContext.isReady !== false && (!panel.context || panel.context.isReady);
  }

  function install(app) {
    const commands = app.commands;
    const execute = commands.execute.bind(commands);
    commands.execute = function (id, args) {
      const panel = app.shell.currentWidget;
      if (!RUN_COMMANDS.has(id) || !panel || !panel.sessionContext || isReady(panel)) {
        return execute(id, args);
      }
      window.gearlibQueuedRuns = (window.gearlibQueuedRuns || 0) + 1;
      execute("apputils:notify", {
        message: MESSAGE, type: "info", options: { autoClose: 8000 },
      }).catch(() => undefined);
      return kernelReady(panel).then(() => execute(id, args));
    };
    window.gearlibRunWhenReady = true;
  }

  const started = Date.now();
  const timer = setInterval(() => {
    const app = window.jupyterapp;
    if (app && app.commands && app.shell) {
      clearInterval(timer);
      install(app);
    } else if (Date.now() - started > 120000) {
      clearInterval(timer);  // no app object: the page is not a JupyterLite app
    }
  }, 20);
})();

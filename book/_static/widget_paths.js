/* Loaded between require.js and the ipywidgets embedder (_config.yml, nb_ipywidgets_js). The
 * embedder finds its icon fonts next to the URL RequireJS gives its module; without a path for it
 * that URL is relative to the page (book/@jupyter-widgets/html-manager/dist/...), where no font is,
 * and every page logged three 404s. The fonts are served with the embedder from _static/offline. */
(function () {
  var script = document.querySelector('script[src*="offline/requirejs/require.js"]');
  if (!script || !window.require || !window.require.config) { return; }
  var dir = script.src.replace(/requirejs\/require\.js.*$/, "html-manager");
  window.require.config({ paths: { "@jupyter-widgets/html-manager/dist": dir } });
})();

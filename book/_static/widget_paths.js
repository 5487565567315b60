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

/* The embedder typesets widget labels through MathJax 2's MathJax.Hub.Queue; the book loads
 * MathJax 3, which has no Hub, so every widget threw "Cannot read properties of undefined (reading
 * 'Queue')". A Hub whose Queue typesets with MathJax 3 (deferred, so loaded before this runs). */
document.addEventListener("DOMContentLoaded", function () {
  var mj = window.MathJax;
  if (!mj || mj.Hub || typeof mj.typesetPromise !== "function") { return; }
  mj.Hub = {
    Queue: function () {
      var elements = [];
      for (var i = 0; i < arguments.length; i++) {
        var job = arguments[i];
        if (Array.isArray(job) && job[0] === "Typeset" && job[2]) { elements.push(job[2]); }
      }
      return elements.length ? mj.typesetPromise(elements) : undefined;
    },
  };
});

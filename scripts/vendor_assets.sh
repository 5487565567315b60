#!/usr/bin/env bash
# Fetch the JavaScript the built book needs to render formulas and widgets without internet:
# MathJax 3, RequireJS and @jupyter-widgets/html-manager (the ipywidgets 8 embedder), with
# `npm pack` from the npm registry, into book/_static_vendor/offline/ (git-ignored; never commit it).
# _config.yml serves that folder as html_static_path, so the files end up in _build/html/_static/offline/.
# Idempotent: does nothing when the pinned versions are already in place.
set -euo pipefail
cd "$(dirname "$0")/.."

MATHJAX=3.2.2
REQUIREJS=2.3.8
# html-manager 1.0.15 is the release built with the same @jupyter-widgets/controls 5.0.13 and
# base 6.0.12 as the JupyterLab manager shipped with ipywidgets 8.1.9 (widget model versions 2.0.0).
HTML_MANAGER=1.0.15

DEST=book/_static_vendor/offline
STAMP="$DEST/.versions"
WANT="mathjax@$MATHJAX requirejs@$REQUIREJS html-manager@$HTML_MANAGER"

if [[ -f "$STAMP" && "$(cat "$STAMP")" == "$WANT" \
      && -f "$DEST/mathjax/tex-mml-chtml.js" && -f "$DEST/requirejs/require.js" \
      && -f "$DEST/html-manager/embed-amd.js" ]]; then
    exit 0
fi
command -v npm >/dev/null || { echo "vendor_assets: npm is required (apt-get install -y npm)" >&2; exit 1; }

TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
(cd "$TMP" && npm pack --silent "mathjax@$MATHJAX" "requirejs@$REQUIREJS" \
    "@jupyter-widgets/html-manager@$HTML_MANAGER" >/dev/null)
for pkg in mathjax requirejs html-manager; do
    mkdir -p "$TMP/$pkg"
    tar -xzf "$TMP"/*"$pkg"-*.tgz -C "$TMP/$pkg"
done

rm -rf "$DEST"
mkdir -p "$DEST/mathjax/output" "$DEST/requirejs" "$DEST/html-manager"
# MathJax: the combined TeX+MathML -> CommonHTML component, plus what it loads on demand
# (TeX extensions for autoload, CHTML fonts, menu/a11y pieces). SVG output and speech (sre) are left out.
MJ="$TMP/mathjax/package/es5"
cp "$MJ/tex-mml-chtml.js" "$DEST/mathjax/"
cp -r "$MJ/input" "$MJ/ui" "$MJ/a11y" "$MJ/adaptors" "$DEST/mathjax/"
cp -r "$MJ/output/chtml" "$MJ/output/chtml.js" "$DEST/mathjax/output/"
cp "$TMP/mathjax/package/LICENSE" "$DEST/mathjax/"
cp "$TMP/requirejs/package/require.js" "$DEST/requirejs/"
# html-manager: the AMD embedder and the icon fonts it references; no source maps.
find "$TMP/html-manager/package/dist" -maxdepth 1 -type f ! -name '*.map' ! -name 'embed.js' ! -name 'libembed-amd.js' \
    -exec cp {} "$DEST/html-manager/" \;
cp "$TMP/html-manager/package/LICENSE" "$DEST/html-manager/" 2>/dev/null || true
echo "$WANT" > "$STAMP"
echo "vendor_assets: $WANT -> $DEST ($(du -sh "$DEST" | cut -f1))"

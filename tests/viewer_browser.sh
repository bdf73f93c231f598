#!/usr/bin/env bash
# The viewer page (`hairgan view`) in a real browser: Debian's Chromium, headless, with SwiftShader
# WebGL, driven over the DevTools protocol by hairgan_viewer_check (src/hairgan/viewer).
#   silhouette  a 10,000-strand hairstyle: the page loads with no console error or warning, no
#               exception and no log warning, reports the file's strand and point counts, draws
#               the hair, and its default front view's hair silhouette has IoU >= 0.9 with
#               hairgan's own front render of the strands (RenderStrands, camera of DESIGN.md §2)
#   load        pages of a 1-strand file (100 points, no bust) and of a 30,000-strand file (40
#               points each, to keep the test short: 1.2 M points, 7.7 MB) load the same way; a
#               page with a planted console error must fail the same check
# Usage: viewer_browser.sh silhouette|load HAIRGAN_BINARY HAIRGAN_VIEWER_CHECK
set -euo pipefail
mode="$1"
hg="$2"
check="$3"
# The browser itself, not Debian's /usr/bin/chromium wrapper (which adds flags and API keys for
# Google's services; these machines have no internet).
chromium=/usr/lib/chromium/chromium
if [ ! -x "$chromium" ]; then
  chromium="$(command -v chromium || true)"
fi
if [ -z "$chromium" ] || [ ! -x "$chromium" ]; then
  echo "FAIL: chromium is not installed (bash scripts/setup.sh installs it)"
  exit 1
fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

case "$mode" in
  silhouette)
    # 50 points per strand: steps of up to 1.2 cm, so the page decodes both 8- and 16-bit steps.
    "$check" hair "$tmp/hair.data" --strands 10000 --points 50 --seed 3
    "$hg" view "$tmp/hair.data" -o "$tmp/page.html"
    "$check" check "$tmp/page.html" "$tmp/hair.data" --chromium "$chromium" --out "$tmp/shots" \
      --size 384 --min-iou 0.9
    ;;
  load)
    "$check" hair "$tmp/one.data" --strands 1 --points 100 --seed 4
    "$check" hair "$tmp/many.hair" --strands 30000 --points 40 --seed 4
    "$hg" view "$tmp/one.data" -o "$tmp/one.html" --no-bust
    "$hg" view "$tmp/many.hair" -o "$tmp/many.html"
    "$check" load --chromium "$chromium" "$tmp/one.html" "$tmp/one.data" \
      "$tmp/many.html" "$tmp/many.hair"
    # The check must see a page's problems: a page with a planted console error fails it.
    sed 's|<script type="application/json" id="hairgan-meta">|<script>console.error("planted")</script>&|' \
      "$tmp/one.html" >"$tmp/planted.html"
    if "$check" load --chromium "$chromium" "$tmp/planted.html" "$tmp/one.data" >"$tmp/planted.out"; then
      echo "FAIL: a page with a console error passed the check"
      exit 1
    fi
    if ! grep -qF 'console.error: "planted"' "$tmp/planted.out"; then
      echo "FAIL: the planted console error was not reported:"
      cat "$tmp/planted.out"
      exit 1
    fi
    echo "ok: the planted console error was caught"
    ;;
  *)
    echo "usage: viewer_browser.sh silhouette|load HAIRGAN_BINARY HAIRGAN_VIEWER_CHECK" >&2
    exit 2
    ;;
esac
echo "viewer browser test ($mode) passes"

#!/usr/bin/env bash
# A headless-browser screenshot of a built report, to check what a reader sees: the page top
# (verdicts), and the whole page at a reading width.
# Usage: validation/screenshot_report.sh [REPORT_DIR] [OUT_DIR]
#   REPORT_DIR: default validation/report; OUT_DIR: default REPORT_DIR/../report_screenshots.
# Needs Debian's chromium (apt-get install -y --no-install-recommends chromium); not run by ctest.
set -euo pipefail
report=$(cd "${1:-validation/report}" && pwd)
out=${2:-$report/../report_screenshots}
mkdir -p "$out"
browser=$(command -v chromium || command -v chromium-browser || command -v google-chrome || true)
[ -n "$browser" ] || { echo "screenshot_report: no chromium (apt-get install -y chromium)" >&2; exit 77; }
shot() {  # NAME WIDTH HEIGHT
  "$browser" --headless --no-sandbox --disable-gpu --hide-scrollbars --force-device-scale-factor=1 \
    --window-size="$2,$3" --screenshot="$out/$1.png" "file://$report/index.html" >/dev/null 2>&1
  echo "$out/$1.png"
}
shot top 1280 1400        # the verdicts, as the page opens
shot page 1280 16000      # the whole report, for the layout (figures, tables, appendix)

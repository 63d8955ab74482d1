#!/usr/bin/env bash
# The plan viewer in a real browser: renders a plan of INSTANCE to an HTML page,
# loads it in headless Chromium with #selftest (the page presses "next" through
# every state and "prev" back, and writes the outcome into #status), reads the
# DOM, and checks the status names the plan's number of steps with no script
# error. Also takes a screenshot (SCREENSHOT, optional, of state #step=K).
# Exit 77 (ctest: skipped) when no Chromium is installed.
#   browser.sh MAKE_PAGE INSTANCE WORK_DIR [SCREENSHOT.png [STEP]]
set -euo pipefail
make_page=$1 instance=$2 work=$3 screenshot=${4:-} step=${5:-0}

browser=$(command -v chromium || command -v chromium-browser || true)
if [[ -z "$browser" ]]; then
  echo "SKIPPED: no chromium on PATH (install the Debian package chromium, see scripts/deps.sh)"
  exit 77
fi

mkdir -p "$work"
page="$work/$(basename "$instance" .json).html"
steps=$("$make_page" "$instance" "$page")
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT

run_browser() {
  timeout 120 "$browser" --headless --no-sandbox --disable-gpu --disable-background-networking \
    --disable-component-update --disable-sync --no-first-run --disable-extensions \
    --user-data-dir="$profile" --virtual-time-budget=5000 "$@" 2>"$work/chromium.log"
}

dom=$(run_browser --dump-dom "file://$page#selftest")
status=$(sed -n 's:.*<p id="status">\([^<]*\)</p>.*:\1:p' <<<"$dom")
frames=$(grep -o '<g class="frame"' <<<"$dom" | wc -l)
echo "plan: $steps steps; page: $frames frames; status: '$status'"
if [[ "$status" != "selftest ok: $steps steps" ]]; then
  echo "FAIL: expected status 'selftest ok: $steps steps'" >&2
  exit 1
fi
if ((frames != steps + 1)); then
  echo "FAIL: expected $((steps + 1)) frames (states S0..S$steps)" >&2
  exit 1
fi

if [[ -n "$screenshot" ]]; then
  rm -f "$screenshot"
  run_browser --hide-scrollbars --window-size=800,760 --screenshot="$screenshot" "file://$page#step=$step" >/dev/null
  [[ -s "$screenshot" ]] || { echo "FAIL: no screenshot written to $screenshot" >&2; exit 1; }
  echo "screenshot: $screenshot"
fi
echo "PASS"

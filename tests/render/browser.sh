#!/usr/bin/env bash
# The plan viewer in a real browser: renders the first plan of INSTANCE (every check
# interleaved) to an HTML page with hybrid-plan --render, loads it in headless Chromium
# with #selftest (the page presses "next" through every state and "prev" back, and
# writes the outcome into #status), reads the DOM, and checks the status names the
# plan's number of steps with no script error. Also takes a screenshot (SCREENSHOT,
# optional, of state #step=K).
# Exit 77 (ctest: skipped) when no Chromium is installed.
#   browser.sh HYBRID_PLAN INSTANCE WORK_DIR [SCREENSHOT.png [STEP]]
set -euo pipefail
hybrid_plan=$1 instance=$2 work=$3 screenshot=${4:-} step=${5:-0}

browser=$(command -v chromium || command -v chromium-browser || true)
if [[ -z "$browser" ]]; then
  echo "SKIPPED: no chromium on PATH (install the Debian package chromium, see scripts/deps.sh)"
  exit 77
fi

mkdir -p "$work"
page="$work/$(basename "$instance" .json).html"
# A FIRST plan has the instance's horizon as its number of steps.
steps=$("$hybrid_plan" --instance "$instance" --strategy all=int --mode first --render "$page" |
  sed -n 's/^ *"horizon": *\([0-9]*\),*$/\1/p')
[[ -n "$steps" ]] || { echo "FAIL: hybrid-plan --render gave no horizon" >&2; exit 1; }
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

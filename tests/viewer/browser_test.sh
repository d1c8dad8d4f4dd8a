#!/usr/bin/env bash
# Opens a real replay in headless Chromium: every phase must render its frames with no error
# (the page writes its status into the DOM), and a screenshot must differ from a blank page.
# The screenshot is kept in ARTEFACTS. Exit 77 (skipped) when Chromium is not installed.
# usage: browser_test.sh ANIMAT SOURCE_DIR ARTEFACTS
set -euo pipefail
animat=$1 source_dir=$2 artefacts=$3 n=0
chromium=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$chromium" ]; then
  echo "skipped: chromium is not installed (.ci/install-deps installs it)"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$artefacts"

"$animat" replay "$source_dir/experiments/genomes/embryo_1015.yaml" \
  --experiment "$source_dir/experiments/quick.yaml" --html "$work/replay.html"

browse() {  # browse PROFILE ARGS...: a fresh profile each time, nothing reached over a network
  local profile=$1
  shift
  timeout 120 "$chromium" --headless --no-sandbox --disable-gpu --disable-background-networking \
    --user-data-dir="$work/$profile" "$@" 2>"$work/$profile.log"
}

# The page renders the first and last frame of every phase on load before it reports; these
# loads also start it on the first and on the last phase.
phases=$(grep -o '"name":"\(development\|test [1-5]\)"' "$work/replay.html" | wc -l)
for query in "phase=0&frame=0" "phase=$((phases - 1))&frame=-1&play=1"; do
  status=$(browse "dom$((++n))" --dump-dom "file://$work/replay.html?$query" |
    grep -o 'data-status="[^"]*"' || true)
  echo "$query: $status"
  if [[ $status != "data-status=\"ok phases=$phases "* ]]; then
    echo "FAIL: the page did not report ok for all $phases phases"
    cat "$work/dom$n.log"
    exit 1
  fi
done

browse shot --window-size=1200,800 --screenshot="$artefacts/replay.png" \
  "file://$work/replay.html?phase=1&frame=-1&cell=0"
printf '<!doctype html><html><body style="background:#fff"></body></html>' >"$work/blank.html"
browse blank --window-size=1200,800 --screenshot="$work/blank.png" "file://$work/blank.html"
shot=$(stat -c %s "$artefacts/replay.png")
blank=$(stat -c %s "$work/blank.png")
echo "screenshot $artefacts/replay.png: $shot bytes (blank page: $blank bytes)"
if ! head -c 8 "$artefacts/replay.png" | cmp -s - <(printf '\x89PNG\r\n\x1a\n'); then
  echo "FAIL: the screenshot is not a PNG"
  exit 1
fi
if ((shot < 5 * blank)); then
  echo "FAIL: the screenshot looks blank"
  exit 1
fi
echo "ok"

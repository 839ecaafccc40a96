# shellcheck shell=bash
# Shared by the window's end-to-end tests (sourced, bash): a private Xvfb
# display, a private HOME (no remembered panel layout), helpers to wait for
# mmsim's window and for its lines, and cleanup of everything started here.
# Each function prints what went wrong and returns non-zero.

WORK=$(mktemp -d "${TMPDIR:-/tmp}/mmsim-app-test.XXXXXX")
XVFB_PID=""
APP_PID=""

cleanup() {
  [ -n "$APP_PID" ] && kill "$APP_PID" 2>/dev/null
  [ -n "$XVFB_PID" ] && kill "$XVFB_PID" 2>/dev/null
  wait 2>/dev/null
  if [ "${KEEP_WORK:-0}" = 1 ]; then echo "work dir kept: $WORK"; else rm -rf "$WORK"; fi
}
trap cleanup EXIT

fail() {
  echo "$TEST_NAME: FAIL: $*"
  [ -f "$WORK/err.txt" ] && sed 's/^/  mmsim stderr: /' "$WORK/err.txt" | head -20
  exit 1
}

# Starts Xvfb on the first free display (Xvfb picks it: -displayfd) with a
# screen of WxH; exports DISPLAY and a private HOME / XDG dirs.
start_xvfb() {
  local size=$1
  command -v Xvfb >/dev/null || fail "Xvfb is not installed (apt-get install xvfb)"
  command -v xdotool >/dev/null || fail "xdotool is not installed"
  exec 9>"$WORK/display"
  Xvfb -displayfd 9 -screen 0 "${size}x24" -nolisten tcp -noreset >"$WORK/xvfb.log" 2>&1 &
  XVFB_PID=$!
  exec 9>&-
  local _
  for _ in $(seq 100); do
    [ -s "$WORK/display" ] && break
    sleep 0.1
  done
  [ -s "$WORK/display" ] || fail "Xvfb did not start: $(cat "$WORK/xvfb.log")"
  DISPLAY=":$(head -1 "$WORK/display")"
  export DISPLAY
  export HOME="$WORK/home" XDG_CONFIG_HOME="$WORK/home/.config" XDG_RUNTIME_DIR="$WORK/run"
  mkdir -p "$HOME" "$XDG_RUNTIME_DIR"
  chmod 700 "$XDG_RUNTIME_DIR"
}

# Waits until file $1 has a line matching the regex $2 (up to $3 s); prints it.
wait_for_line() {
  local file=$1 regex=$2 timeout=$3 _ line
  for _ in $(seq $((timeout * 10))); do
    line=$(grep -E -m1 "$regex" "$file" 2>/dev/null) && { echo "$line"; return 0; }
    kill -0 "$APP_PID" 2>/dev/null || return 1
    sleep 0.1
  done
  return 1
}

# How long one input may take to be acknowledged [s]: generous, for a slow
# machine under the sanitizers, or MMSIM_TEST_FRAME_DELAY_MS (Makefile).
INPUT_TIMEOUT=${INPUT_TIMEOUT:-60}

# act REGEX COMMAND...: sends one input with COMMAND (xdotool ...) and waits
# until mmsim, started with --echo-input and its stdout in $WORK/out.txt,
# prints a line matching "^mmsim: REGEX$" after those it had printed before.
# The window prints it once the frame that took the input is drawn
# (src/app/input_echo.hpp), so the next input reaches a later frame.
act() { act_all 1 "$@"; }

# act_all N REGEX COMMAND...: as act, for a COMMAND that sends a burst of
# inputs at once (they may land in one frame): waits for N such lines.
act_all() {
  local count=$1 regex=$2 before _ seen=0
  shift 2
  before=$(wc -l <"$WORK/out.txt")
  "$@" || fail "'$*' failed"
  for _ in $(seq $((INPUT_TIMEOUT * 20))); do
    seen=$(tail -n +"$((before + 1))" "$WORK/out.txt" | grep -c -E "^mmsim: ($regex)\$")
    [ "$seen" -ge "$count" ] && return 0
    kill -0 "$APP_PID" 2>/dev/null || fail "mmsim exited while waiting for '$regex' after '$*'"
    sleep 0.05
  done
  fail "mmsim acknowledged $seen of $count inputs of '$*' within $INPUT_TIMEOUT s (lines '$regex')"
}

# item_centre LINE: "X Y", the centre of the rectangle in a line
# "mmsim: item KEY at X0 Y0 X1 Y1" (--print-item).
item_centre() { echo "$1" | awk '{printf "%d %d\n", ($5 + $7) / 2, ($6 + $8) / 2}'; }

# enter_text TEXT ACK: with the pointer on a panel field, clicks into it,
# selects its text (Ctrl+A), types TEXT a character at a time and presses
# Return, which must bring a line matching ACK (act).
enter_text() {
  local text=$1 ack=$2 i
  act 'input button 1 up' xdotool click 1
  act 'input key ctrl\+A' xdotool key ctrl+a
  for ((i = 0; i < ${#text}; i++)); do
    act "input text [${text:i:1}]" xdotool type "${text:i:1}"
  done
  act "$ack" xdotool key Return
}

# point_at_item KEY WHAT: waits for the probe's first line for item KEY
# (--print-item), finds and focuses mmsim's window (sets wid) and moves the
# pointer onto the item's centre (sets fx, fy). WHAT names the item in the
# failure message.
point_at_item() {
  local item
  item=$(wait_for_line "$WORK/out.txt" "^mmsim: item $1 " 20) || fail "mmsim did not report $2"
  case "$item" in *"not found"*) fail "$item" ;; esac
  wid=$(find_window) || true
  [ -n "$wid" ] || fail "no mmsim window appeared"
  read -r fx fy < <(item_centre "$item")
  xdotool windowfocus --sync "$wid" 2>/dev/null || true
  act "input motion $fx $fy" xdotool mousemove --window "$wid" "$fx" "$fy"
}

# The X window id of mmsim's window (waits up to 20 s).
find_window() {
  timeout 20 xdotool search --sync --onlyvisible --name '^mmsim' 2>/dev/null | head -1
}

# Waits for mmsim to exit (up to $1 s); sets APP_RC for the caller.
wait_app() {
  local timeout=$1 _
  for _ in $(seq $((timeout * 10))); do
    if ! kill -0 "$APP_PID" 2>/dev/null; then
      wait "$APP_PID"
      # shellcheck disable=SC2034  # read by the test that sourced this file
      APP_RC=$?
      APP_PID=""
      return 0
    fi
    sleep 0.1
  done
  # What the screen showed, for the failure message's reader.
  import -window root "$WORK/timeout-screen.png" 2>/dev/null && KEEP_WORK=1
  fail "mmsim did not exit within ${timeout} s"
}

# Checks that a screenshot is not blank and that the panel shows: the
# panel's band (the right $2 points) differs from the scene's background,
# sampled in a band at the left edge under the overlay.
check_screenshot() {
  local shot=$1 panel_w=$2
  [ -s "$shot" ] || fail "no screenshot at $shot"
  command -v convert >/dev/null || fail "ImageMagick convert is not installed"
  local w h sd
  read -r w h < <(convert "$shot" -format '%w %h' info:)
  sd=$(convert "$shot" -colorspace Gray -format '%[fx:standard_deviation]' info:)
  awk -v s="$sd" 'BEGIN { exit !(s > 0.03) }' || fail "screenshot looks blank (std dev $sd)"
  local px=$((w - panel_w))
  local panel_sd panel_mean bg_mean
  panel_sd=$(convert "$shot" -crop "${panel_w}x$((h - 40))+${px}+20" -colorspace Gray -format '%[fx:standard_deviation]' info:)
  panel_mean=$(convert "$shot" -crop "${panel_w}x$((h - 40))+${px}+20" -format '%[fx:mean.r] %[fx:mean.g] %[fx:mean.b]' info:)
  bg_mean=$(convert "$shot" -crop "60x120+0+$((h / 2))" -format '%[fx:mean.r] %[fx:mean.g] %[fx:mean.b]' info:)
  echo "$TEST_NAME: screenshot ${w}x${h}, std dev $sd; panel mean rgb $panel_mean (std dev $panel_sd), scene background $bg_mean"
  awk -v a="$panel_mean" -v b="$bg_mean" -v s="$panel_sd" 'BEGIN {
    split(a, p, " "); split(b, q, " "); d = 0
    for (i = 1; i <= 3; i++) d += (p[i] - q[i]) ^ 2
    exit !(sqrt(d) > 0.04 && s > 0.1) }' || fail "the panel does not show in the screenshot"
}

#!/usr/bin/env bash
# --dump-params-on-exit and a repeated --print-item under Xvfb: mmsim runs
# paper_3r with rho' = 4.5 and eps^e' = 0.2 set by --set for 3 simulated
# seconds (at 2 frames per second, make test-app-slow, still the few frames
# the two probes need) and, on exit, writes the parameters in force as a scenario. The
# dump must load in mmsim-headless run, hold both overrides (read back
# through the loader: a --set rho = rho' is refused with rho' in the
# message), and both --print-item keys must be reported, in order. The
# status line first names the file the name paper_3r resolved to.
#   dump_params_test.sh MMSIM MMSIM_HEADLESS
set -u
TEST_NAME=app.dump_params
MMSIM=$1
HEADLESS=$2
# shellcheck source=xvfb_lib.sh
. "$(dirname "$0")/xvfb_lib.sh"

start_xvfb 1280x720
dump="$WORK/params.toml"
"$MMSIM" paper_3r --size 1280x720 --set controller.rho_switch=4.5 --set controller.eps_e_switch=0.2 \
  --exit-after 3 --dump-params-on-exit "$dump" --print-item controller.rho_switch \
  --print-item controller.eps_e_switch --echo-input >"$WORK/out.txt" 2>"$WORK/err.txt" &
APP_PID=$!
wait_app 120
[ "$APP_RC" -eq 0 ] || fail "mmsim exited with $APP_RC"
[ -s "$dump" ] || fail "no $dump written"
ls "$WORK" | grep -q 'params.toml.tmp' && fail "a temporary of the dump was left behind"

# The name resolved to the shipped file, and the status line says which.
grep -Eq '^mmsim: status opened /.*/assets/scenarios/paper_3r\.toml$' "$WORK/out.txt" ||
  fail "the status line does not name the file loaded: $(grep -m1 '^mmsim: status' "$WORK/out.txt")"

items=$(grep '^mmsim: item ' "$WORK/out.txt")
echo "$items" | sed "s/^/$TEST_NAME: /"
[ "$(echo "$items" | awk '{print $3}' | tr '\n' ' ')" = "controller.rho_switch controller.eps_e_switch " ] ||
  fail "expected one item line for each --print-item, in order"
echo "$items" | grep -q 'not found' && fail "a --print-item key was not found"

grep -Eq '^rho_switch = 4\.5$' "$dump" || fail "the dump has no rho_switch = 4.5: $(grep rho_switch "$dump")"
grep -Eq '^eps_e_switch = 0\.2$' "$dump" || fail "the dump has no eps_e_switch = 0.2: $(grep eps_e_switch "$dump")"

"$HEADLESS" run "$dump" --duration 0.1 >"$WORK/run.txt" 2>"$WORK/run_err.txt" ||
  fail "mmsim-headless run does not take the dump: $(cat "$WORK/run_err.txt")"
grep -q "^scenario .*($dump)" "$WORK/run.txt" || fail "the run's summary does not name the dump: $(head -1 "$WORK/run.txt")"
# rho = 4.5 equals rho' only if the dump's rho' is 4.5: the loader says so.
"$HEADLESS" run "$dump" --duration 0.1 --set controller.rho=4.5 >/dev/null 2>"$WORK/refused.txt"
grep -q "rho' = 4.5" "$WORK/refused.txt" || fail "the loader did not read rho' = 4.5 from the dump: $(cat "$WORK/refused.txt")"
echo "$TEST_NAME: $(cat "$WORK/refused.txt")"
echo "$TEST_NAME: PASS"

#!/usr/bin/env bash
# gimbal_demo gui tests: one scenario per ctest test, each under its own Xvfb server.
#   run_gui_test.sh SCENARIO DEMO PNG_CHECK WORKDIR
# Xvfb picks a free display itself (-displayfd), so tests can run in parallel without collisions.
# Exit 77 (ctest SKIP_RETURN_CODE) only when no X server can be started at all.
set -uo pipefail

scenario=$1 demo=$2 png_check=$3 work=$4
mkdir -p "$work"
cd "$work" || exit 2
rm -f ./*.png ./*.out ./*.err
# Mesa and X libraries allocate once and never free: leak reports from a sanitizer build are noise.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0}
export LSAN_OPTIONS=${LSAN_OPTIONS:-detect_leaks=0}
unset WAYLAND_DISPLAY

fail() { echo "FAIL [$scenario]: $*"; exit 1; }
skip() { echo "SKIP [$scenario]: $*"; exit 77; }

xvfb_pid=
cleanup() { [[ -n $xvfb_pid ]] && kill "$xvfb_pid" 2>/dev/null; [[ -n ${demo_pid:-} ]] && kill "$demo_pid" 2>/dev/null; wait 2>/dev/null; }
trap cleanup EXIT

start_x() {
  if ! command -v Xvfb >/dev/null 2>&1; then
    if [[ -n ${DISPLAY:-} ]] && command -v xdpyinfo >/dev/null 2>&1 && xdpyinfo >/dev/null 2>&1; then
      echo "note: Xvfb not installed, using the existing display $DISPLAY"
      return
    fi
    skip "no X server: Xvfb is not installed (apt-get install xvfb xauth) and no usable DISPLAY"
  fi
  rm -f displayfd xvfb.log
  Xvfb -displayfd 3 -screen 0 1920x1080x24 -nolisten tcp -noreset 3>displayfd 2>xvfb.log &
  xvfb_pid=$!
  for _ in $(seq 1 100); do
    [[ -s displayfd ]] && break
    kill -0 "$xvfb_pid" 2>/dev/null || break
    sleep 0.1
  done
  local n
  n=$(tr -dc '0-9' <displayfd 2>/dev/null)
  [[ -n $n ]] || skip "Xvfb could not start: $(tail -n 1 xvfb.log 2>/dev/null)"
  export DISPLAY=:$n
  echo "Xvfb on $DISPLAY"
}

# run NAME ARGS...: runs the demo with a timeout, stdout in NAME.out, stderr in NAME.err; sets rc.
run() {
  local name=$1
  shift
  timeout 60 "$demo" "$@" >"$name.out" 2>"$name.err"
  rc=$?
  echo "\$ gimbal_demo $* -> rc=$rc"
  sed 's/^/  stdout: /' "$name.out"
  sed 's/^/  stderr: /' "$name.err"
}

expect_state() {
  local name=$1 want=$2
  [[ $rc -eq 0 ]] || fail "$name: exit code $rc"
  [[ $(wc -l <"$name.out") -eq 1 ]] || fail "$name: expected exactly one stdout line"
  [[ $(cat "$name.out") == "$want" ]] || fail "$name: state line '$(cat "$name.out")', expected '$want'"
}

# quit_demo: Escape to the demo window $wid. The demo quits on the key press and destroys its
# window, so the release that `xdotool key` sends after it can arrive at a window that no longer
# exists (BadWindow, seen when the machine is loaded): only the press is sent (the key stays down
# in this test's own Xvfb, which ends with the test).
quit_demo() {
  xdotool keydown --window "$wid" Escape || fail "xdotool: Escape was not delivered"
}

scene_x=440  # the panel's width at 1280 px (min(430, 0.36 W)) plus a margin

case $scenario in
  no_display)
    timeout 20 env -u DISPLAY -u WAYLAND_DISPLAY "$demo" --frames 1 >nodisplay.out 2>nodisplay.err
    rc=$?
    echo "\$ env -u DISPLAY gimbal_demo --frames 1 -> rc=$rc"
    sed 's/^/  stderr: /' nodisplay.err
    [[ $rc -ne 0 && $rc -ne 124 ]] || fail "no display: exit code $rc, expected a non-zero error exit (124 = hang)"
    [[ $rc -lt 128 ]] || fail "no display: crashed with signal $((rc - 128))"
    [[ ! -s nodisplay.out ]] || fail "no display: unexpected stdout"
    [[ $(wc -l <nodisplay.err) -eq 1 ]] || fail "no display: expected a one-line message, got: $(cat nodisplay.err)"
    grep -q "cannot open a window" nodisplay.err || fail "no display: message does not say what is wrong"
    # DISPLAY set, but no server behind it (a display number nobody uses)
    DISPLAY=:9876 timeout 20 "$demo" --frames 1 >deadx.out 2>deadx.err
    rc=$?
    echo "\$ DISPLAY=:9876 gimbal_demo --frames 1 -> rc=$rc"
    sed 's/^/  stderr: /' deadx.err
    [[ $rc -ne 0 && $rc -lt 124 ]] || fail "dead display: exit code $rc"
    [[ ! -s deadx.out && $(wc -l <deadx.err) -eq 1 ]] || fail "dead display: expected one stderr line and no stdout"
    ;;
  bad_arguments)
    run badorder --order XYY --frames 1
    [[ $rc -eq 2 ]] || fail "bad order: exit code $rc, expected 2"
    grep -q "order 'XYY'" badorder.err || fail "bad order: message"
    run badmix --order XyZ --frames 1
    [[ $rc -eq 2 ]] || fail "mixed case order: exit code $rc"
    run badangles --angles 1,2 --frames 1
    [[ $rc -eq 2 ]] || fail "two angles: exit code $rc"
    run badopt --frobnicate
    [[ $rc -eq 2 ]] || fail "unknown option: exit code $rc"
    printf 'angles 1,2,3\nfly away\n' >bad.script
    run badscript --script bad.script
    [[ $rc -eq 2 ]] || fail "bad script: exit code $rc"
    grep -q "bad.script:2: unknown command 'fly'" badscript.err || fail "bad script: message"
    ;;
  gimbal_colours)
    start_x
    run colours --order ZYX --angles 30,20,10 --frames 3 --screenshot gimbal.png
    expect_state colours "state order=ZYX angles=30,20,10 gimbal_lock=0 mode=gimbal"
    "$png_check" colours gimbal.png $scene_x 1280 720 || fail "ring colours not found in the screenshot"
    ;;
  lock_at_90)
    start_x
    run lock --order ZYX --angles 30,90,10 --frames 3 --screenshot lock.png
    expect_state lock "state order=ZYX angles=30,90,10 gimbal_lock=1 mode=gimbal"
    "$png_check" colours lock.png $scene_x || fail "ring colours not found at lock"
    "$png_check" highlight lock.png $scene_x || fail "the coplanar rings are not highlighted"
    run lockneg --order xyz --angles 10,-90,40 --frames 2
    expect_state lockneg "state order=xyz angles=10,-90,40 gimbal_lock=1 mode=gimbal"
    run proper0 --order ZXZ --angles 40,0,30 --frames 2
    expect_state proper0 "state order=ZXZ angles=40,0,30 gimbal_lock=1 mode=gimbal"
    run proper180 --order yzy --angles 40,180,30 --frames 2
    expect_state proper180 "state order=yzy angles=40,180,30 gimbal_lock=1 mode=gimbal"
    ;;
  no_lock_at_20)
    start_x
    run free --order ZYX --angles 30,20,10 --frames 3 --screenshot free.png
    expect_state free "state order=ZYX angles=30,20,10 gimbal_lock=0 mode=gimbal"
    if "$png_check" highlight free.png $scene_x >/dev/null; then fail "lock highlight shown away from lock"; fi
    run near --order ZYX --angles 30,89,10 --frames 2
    expect_state near "state order=ZYX angles=30,89,10 gimbal_lock=0 mode=gimbal"
    run proper --order zxz --angles 40,20,30 --frames 2
    expect_state proper "state order=zxz angles=40,20,30 gimbal_lock=0 mode=gimbal"
    ;;
  interpolate_differs)
    start_x
    run g --order ZYX --angles 30,20,10 --mode gimbal --frames 30 --screenshot gimbal.png
    expect_state g "state order=ZYX angles=30,20,10 gimbal_lock=0 mode=gimbal"
    run i --order ZYX --angles 30,20,10 --mode interpolate --frames 30 --screenshot interp.png
    expect_state i "state order=ZYX angles=30,20,10 gimbal_lock=0 mode=interpolate"
    "$png_check" differ gimbal.png interp.png || fail "interpolation screenshot equals the gimbal one"
    # the animation moves: two times give two different pictures
    run i2 --order ZYX --angles 30,20,10 --mode interpolate --frames 90 --screenshot interp2.png
    "$png_check" differ interp.png interp2.png 0.5 || fail "interpolation does not animate"
    ;;
  script)
    start_x
    cat >demo.script <<'EOF'
# set up, step the middle angle to lock with the W shortcut, screenshot, switch mode, screenshot
order XYZ
angles 0,0,0
frames 2
key w
key w
key w
key w
key w
key w
key w
key w
key w
key w
key w
key w
key w
key w
key w
key w
key w
key w
shot s_lock.png
mode interpolate
time 0.75
frames 2
shot s_interp.png
quit
EOF
    run script --script demo.script
    expect_state script "state order=XYZ angles=0,90,0 gimbal_lock=1 mode=interpolate"
    "$png_check" highlight s_lock.png $scene_x || fail "script: lock not highlighted"
    "$png_check" differ s_lock.png s_interp.png || fail "script: the two shots are the same"
    ;;
  xdotool_keys)
    start_x
    command -v xdotool >/dev/null 2>&1 || skip "xdotool is not installed (apt-get install xdotool)"
    timeout 60 "$demo" --order XYZ --angles 0,0,0 >xdo.out 2>xdo.err &
    demo_pid=$!
    # The demo drops " (starting)" from its title once its first frame is on screen.
    wid=$(timeout 30 xdotool search --sync --name '^orient gimbal demo$' | head -n 1)
    [[ -n $wid ]] || fail "xdotool: demo window not found"
    echo "window $wid"
    # a2 += 10 (e e), a0 += 30 (q x6), a1 up to 90 (w x18), extrinsic (f), interpolation mode (m), quit (Escape)
    keys=(e e q q q q q q)
    for _ in $(seq 1 18); do keys+=(w); done
    keys+=(f m)
    xdotool key --window "$wid" --delay 30 "${keys[@]}" || fail "xdotool key failed"
    quit_demo
    wait "$demo_pid"
    rc=$?
    demo_pid=
    sed 's/^/  stdout: /' xdo.out
    sed 's/^/  stderr: /' xdo.err
    expect_state xdo "state order=xyz angles=30,90,10 gimbal_lock=1 mode=interpolate"
    ;;
  xdotool_mouse)
    # Mouse input: click the panel's "lock (a1=90)" button, then drag in the scene to orbit the camera.
    # The button's position is that of the panel's layout at 1280x720 (ImGui 1.86 default font and
    # style): the row under the three angle sliders.
    start_x
    command -v xdotool >/dev/null 2>&1 || skip "xdotool is not installed (apt-get install xdotool)"
    run still --order ZYX --angles 0,90,0 --frames 3 --screenshot still.png
    timeout 60 "$demo" --order ZYX --angles 0,0,0 --screenshot orbit.png >mouse.out 2>mouse.err &
    demo_pid=$!
    wid=$(timeout 30 xdotool search --sync --name '^orient gimbal demo$' | head -n 1)
    [[ -n $wid ]] || fail "xdotool: demo window not found"
    xdotool mousemove --window "$wid" 52 196 sleep 0.3 click 1 sleep 0.3 \
      mousemove --window "$wid" 850 400 sleep 0.3 mousedown 1 sleep 0.2 \
      mousemove --window "$wid" 900 420 sleep 0.2 mousemove --window "$wid" 960 440 sleep 0.2 \
      mousemove --window "$wid" 1000 450 sleep 0.2 mouseup 1 sleep 0.3 || fail "xdotool mouse failed"
    quit_demo
    wait "$demo_pid"
    rc=$?
    demo_pid=
    sed 's/^/  stdout: /' mouse.out
    sed 's/^/  stderr: /' mouse.err
    expect_state mouse "state order=ZYX angles=0,90,0 gimbal_lock=1 mode=gimbal"
    "$png_check" differ still.png orbit.png 1 || fail "the drag did not move the camera"
    ;;
  frame_time)
    start_x
    run timing --size 1280x720 --frames 90 --timing
    [[ $rc -eq 0 ]] || fail "timing run: exit code $rc"
    line=$(grep "timing" timing.err) || fail "no timing line"
    echo "$line"
    mean=$(sed -n 's/.*mean_ms=\([0-9.]*\).*/\1/p' <<<"$line")
    # Loose bound (shared CI machines): the target is well under 50 ms on an idle llvmpipe.
    max=${GIMBAL_DEMO_MAX_FRAME_MS:-250}
    awk -v m="$mean" -v x="$max" 'BEGIN { exit !(m < x) }' || fail "mean frame time $mean ms (bound $max ms)"
    echo "mean frame time $mean ms at 1280x720 (bound $max ms)"
    ;;
  *)
    echo "unknown scenario $scenario"
    exit 2
    ;;
esac
echo "PASS [$scenario]"
exit 0

#!/bin/bash
# Drives the workbench with real X input events (xdotool), run inside xvfb-run by
# tests/e2e/gui/gui_xdotool_test.cpp. The workbench writes where its named widgets are to
# $TESSERA_GUI_ITEMS; this script clicks them.
#   fe  EXE DECK OUT W H: open DECK, orbit, pick, Ctrl+drag a box, type an offset, Move, Ctrl+Z, Save, quit
#   repair EXE DECK OUT W H: open DECK, switch to the Repair panel, relax the whole model, Ctrl+Z, Save, quit
#   holes EXE DECK OUT W H: open DECK, select nodes (not elements), Repair panel, fold the other sections,
#       click the first hole of the list, reject it, restore it, box-select two neighbouring nodes of it and
#       find the loop through them, two opposite ones and split the hole between them, Fill the holes,
#       Ctrl+Z, Weld coincident nodes, Ctrl+Z, quit
#   remesh EXE DECK OUT W H: open DECK, box-select elements at the centre of the view, Repair panel, fold the
#       other sections, Remesh the part of the selection, open the layer tree, tick the remesh_before layer
#       (the old part's wireframe over the new quads) and untick it, a screenshot each time, Ctrl+Z, tick
#       and untick the layer again (a screenshot before and after the tick), Show volume (the
#       remesh_volume layer), pan, zoom and tilt onto the rim, quit
#   mol EXE SESSION OUT W H: open a session with a trajectory, type an RMSD selection, compute RMSD,
#       click the plot, quit
#   ses EXE SESSION OUT W H: open a session with an SES layer on a trajectory, open its entry in the
#       layer tree (what it measured), a screenshot, three frames on with the timeline's ">", a
#       screenshot, quit
#   haptics EXE SESSION OUT W H: open a session with a haptics layer near TEM-1's Ser70, open its entry,
#       Start (the virtual device), a screenshot, hold G (the device's button: grab the nearest atom), Play, a
#       screenshot while the trajectory drags the stylus, release G, a screenshot, Stop, quit
#   pathlines EXE SESSION OUT W H: open a session of TEM-1 with its trajectory, "+ pathlines", open the layer's
#       entry, type a bad ROI (refused in red), then a sphere around Ser70 OG, Enter (the extraction job), a
#       screenshot of direct mode, Clustered, a screenshot, slow speed, min run and helper merge typed into their
#       sliders (re-clustered at once), a screenshot, quit
# Every step is logged to OUT/steps.txt; the workbench's log goes to OUT/stderr.txt.
set -u
mode=$1 exe=$2 input=$3 out=$4 width=$5 height=$6
items=$out/items.txt
steps=$out/steps.txt
export TESSERA_GUI_ITEMS=$items XDG_CONFIG_HOME=$out/config
rm -rf "$items" "$out/config" "$out/tessera-screenshot.png"
: > "$steps"
step() { echo "$*" >> "$steps"; }
fail() { echo "FAIL: $*" >> "$steps"; kill "$pid" 2>/dev/null; exit 1; }

cd "$out" || exit 1
"$exe" --frames 200000 "$input" 2> "$out/stderr.txt" &
pid=$!

win=""
for _ in $(seq 300); do
  win=$(xdotool search --onlyvisible --name '^tessera$' 2>/dev/null | head -1)
  [ -n "$win" ] && break
  sleep 0.1
done
[ -n "$win" ] || fail "no tessera window"
xdotool windowmove "$win" 0 0 windowsize "$win" "$width" "$height"
step "window $win ${width}x${height}"

# A named widget's rectangle: x0 y0 x1 y1 (window pixels).
rect() { awk -v n="$1" '$1 == n { print $2, $3, $4, $5 }' "$items" 2>/dev/null; }
# The centre of a named widget (window pixels), or of its left sixth with "left".
item() { awk -v n="$1" -v part="${2:-}" '$1 == n { x = part == "left" ? $2 + ($4 - $2) / 6 : ($2 + $4) / 2; printf "%d %d\n", x, ($3 + $5) / 2 }' "$items" 2>/dev/null; }
wait_item() {
  for _ in $(seq 400); do [ -n "$(item "$1")" ] && return 0; sleep 0.1; done
  fail "no item $1"
}
wait_log() {  # a line of the workbench's log (stderr) matching $1
  for _ in $(seq 300); do grep -q -- "$1" "$out/stderr.txt" && return 0; sleep 0.1; done
  fail "no log line matching '$1'"
}
press() {  # keys held for a few frames: ImGui 1.86 reads key state once per frame
  for k in "$@"; do xdotool keydown "$k"; done
  sleep 0.3
  for ((i = $#; i > 0; i--)); do xdotool keyup "${!i}"; done
  sleep 0.3
}
click() { xdotool mousemove --window "$win" "$1" "$2"; sleep 0.2; xdotool mousedown 1; sleep 0.2; xdotool mouseup 1; sleep 0.3; }
drag() {  # x0 y0 x1 y1, in 10 steps
  xdotool mousemove --window "$win" "$1" "$2"; sleep 0.2
  xdotool mousedown 1; sleep 0.2
  for i in $(seq 10); do
    xdotool mousemove --window "$win" $(($1 + ($3 - $1) * i / 10)) $(($2 + ($4 - $2) * i / 10)); sleep 0.06
  done
  sleep 0.2; xdotool mouseup 1; sleep 0.4
}
# Under load (a build beside the tests) the window may take seconds to write its picture.
screenshot() {
  rm -f tessera-screenshot.png; press F12
  for _ in $(seq 200); do [ -s tessera-screenshot.png ] && break; sleep 0.1; done
  [ -s tessera-screenshot.png ] || fail "no screenshot for $1 after 20 s"
  sleep 0.2; mv tessera-screenshot.png "$1"; step "screenshot $1"
}
click_item() { wait_item "$1"; read -r ix iy < <(item "$1"); click "$ix" "$iy"; }
# Clicks a widget until the log has a line matching $2 (3 tries): under load the items file may
# still hold the place the widget had before the panel's layout changed.
click_until() {
  local before; before=$(grep -c -- "$2" "$out/stderr.txt")
  for _ in 1 2 3; do
    click_item "$1"
    for _ in $(seq 60); do [ "$(grep -c -- "$2" "$out/stderr.txt")" -gt "$before" ] && return 0; sleep 0.1; done
    sleep 0.5
  done
  fail "no log line matching '$2' after clicking $1"
}
undo_and_save() {  # Ctrl+Z, then the document's Save button; the log must say it saved
  press ctrl z
  step "undo"
  click_item mesh.save
  wait_log "saved "
  step "saved"
}
# Ctrl+click turns an ImGui slider into a text field, where a value is typed.
type_slider() {
  wait_item "$1"
  read -r sx sy < <(item "$1" left)  # the rectangle holds the label too: the frame is on its left
  xdotool mousemove --window "$win" "$sx" "$sy"; sleep 0.2
  xdotool keydown ctrl; sleep 0.1; xdotool mousedown 1; sleep 0.15; xdotool mouseup 1; sleep 0.1; xdotool keyup ctrl; sleep 0.3
  press ctrl a
  xdotool type --delay 60 "$2"
  press Return
  step "typed $2 into $1"
}
quit() {
  press ctrl q
  for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  kill -0 "$pid" 2>/dev/null && fail "did not quit on Ctrl+Q"
  wait "$pid"
  step "quit rc $?"
}

sleep 1.5  # the resize reaches the layout, the items file follows
wait_item viewport
read -r cx cy < <(item viewport)
step "viewport centre $cx $cy"

if [ "$mode" = fe ]; then
  wait_log "opened "
  drag "$cx" "$cy" $((cx + 40)) $((cy + 15))
  step "orbit drag"
  click $((cx - 30)) $((cy + 10))
  step "pick click"
  xdotool keydown ctrl; sleep 0.2
  drag $((cx - 90)) $((cy - 70)) $((cx + 90)) $((cy + 70))
  xdotool keyup ctrl; sleep 0.3
  wait_log "selected [1-9][0-9]* element"
  step "$(grep -o 'selected [0-9]* elements*' "$out/stderr.txt" | tail -1)"
  wait_item quality.offset
  screenshot "$out/fe_selected.png"
  read -r ox oy < <(item quality.offset left)
  click "$ox" "$oy"
  press ctrl a
  xdotool type --delay 120 "25"
  press Return
  wait_item quality.move
  read -r mx my < <(item quality.move)
  click "$mx" "$my"
  wait_log "moved [1-9][0-9]* node"
  step "$(grep -o 'moved [0-9]* nodes*' "$out/stderr.txt" | tail -1)"
  screenshot "$out/fe_moved.png"
  undo_and_save
elif [ "$mode" = repair ]; then
  wait_log "opened "
  click_item quality.to_repair
  wait_item repair.relax.run
  step "repair panel"
  click_item repair.relax.run
  wait_log "Relax: [1-9][0-9]* nodes moved"
  step "$(grep -o 'Relax: [0-9]* nodes moved, failing [0-9]* -> [0-9]*' "$out/stderr.txt" | tail -1)"
  sleep 0.5
  screenshot "$out/fe_relaxed.png"
  undo_and_save
elif [ "$mode" = holes ]; then
  wait_log "opened "
  click_item quality.select_elements
  step "box selects nodes"
  click_item quality.to_repair
  for s in Feature_lines Warping_removal Relaxation Deviation_map; do
    click_item "repair.section.$s"
    sleep 0.3
  done
  step "folded the other sections"
  wait_item repair.holes.counts
  first=$(awk '$1 ~ /^repair\.holes\.loop\./ && (best == "" || $3 < y) { best = $1; y = $3 } END { print best }' "$items")  # the top row
  [ -n "$first" ] || fail "no loop in the holes list"
  click_item "$first"
  wait_log "loop [0-9]*: hole"
  step "$(grep -o 'loop [0-9]*: hole, [0-9]* nodes' "$out/stderr.txt" | tail -1)"
  sleep 0.5
  screenshot "$out/fe_holes.png"
  toggle=repair.holes.toggle.${first##*.}
  click_item "$toggle"
  wait_log "rejected loop from node"
  step "$(grep -o 'rejected loop from node [0-9]*: [0-9]* holes left' "$out/stderr.txt" | tail -1)"
  sleep 0.5
  screenshot "$out/fe_hole_rejected.png"
  click_item "$toggle"
  wait_log "restored loop from node"
  step "$(grep -o 'restored loop from node [0-9]*: [0-9]* holes left' "$out/stderr.txt" | tail -1)"
  # Nodes of the framed hole, each by a small Ctrl+drag box (Shift at the release of the second
  # adds it): two neighbours give the loop through that edge (a seed edge), two opposite ones a
  # split between them.
  select_two() {
    read -r ax ay < <(item "viewport.loop_node.$1")
    read -r bx by < <(item "viewport.loop_node.$2")
    local before; before=$(grep -c 'selected 1 node$' "$out/stderr.txt")
    xdotool keydown ctrl; sleep 0.3
    drag $((ax - 6)) $((ay - 6)) $((ax + 6)) $((ay + 6))
    xdotool keydown shift; sleep 0.3
    drag $((bx - 6)) $((by - 6)) $((bx + 6)) $((by + 6))
    xdotool keyup shift; xdotool keyup ctrl
    for _ in $(seq 100); do [ "$(grep -c 'selected 1 node$' "$out/stderr.txt")" -ge $((before + 2)) ] && break; sleep 0.1; done
    [ "$(grep -c 'selected 1 node$' "$out/stderr.txt")" -ge $((before + 2)) ] || fail "the two boxes did not select a node each"
    sleep 0.3
    step "selected nodes $1 and $2 of the hole"
  }
  wait_item viewport.loop_node.4
  select_two 0 1
  click_until repair.holes.seed_edge "runs through the selected edge"
  step "$(grep -o 'loop [0-9]* runs through the selected edge: [a-z_]*' "$out/stderr.txt" | tail -1)"
  select_two 0 4
  click_until repair.holes.split "split into 2 sub-holes"
  step "$(grep -o 'loop [0-9]* split into [0-9]* sub-holes' "$out/stderr.txt" | tail -1)"
  sleep 0.5
  screenshot "$out/fe_hole_split.png"
  click_until repair.holes.fill.run "Fill holes: [0-9]* filled"
  step "$(grep -o 'Fill holes: [0-9]* filled, [0-9]* not; [0-9]* triangles, [0-9]* quads' "$out/stderr.txt" | tail -1)"
  sleep 0.5
  screenshot "$out/fe_filled.png"
  press ctrl z
  step "undo"
  # The Weld button sits below the fold of the panel: scroll the panel (wheel over the Fill button).
  read -r rx ry < <(item repair.holes.fill.run)
  xdotool mousemove --window "$win" "$rx" "$ry"; sleep 0.2
  for _ in 1 2 3 4 5 6 7 8 9 10; do xdotool click 5; sleep 0.1; done
  sleep 0.5
  click_until repair.holes.weld "welded [0-9]* coincident nodes"
  step "$(grep -o 'welded [0-9]* coincident nodes: [0-9]* shells changed' "$out/stderr.txt" | tail -1)"
  press ctrl z
  step "undo"
elif [ "$mode" = remesh ]; then
  wait_log "opened "
  screenshot "$out/fe_opened.png"
  xdotool keydown ctrl; sleep 0.2
  # SELECT_BOX=DX,DY: the box's half size in pixels (default 20,20; larger for a part with a gap at the centre).
  IFS=, read -r bx by <<< "${SELECT_BOX:-20,20}"
  drag $((cx - bx)) $((cy - by)) $((cx + bx)) $((cy + by))
  xdotool keyup ctrl; sleep 0.3
  wait_log "selected [1-9][0-9]* element"
  step "$(grep -o 'selected [0-9]* elements*' "$out/stderr.txt" | tail -1)"
  click_item quality.to_repair
  for s in Feature_lines Warping_removal Relaxation Deviation_map Holes; do
    click_item "repair.section.$s"
    sleep 0.3
  done
  step "folded the other sections"
  click_item repair.remesh.run
  wait_log "Remesh part [0-9]*: [0-9]* quads"
  step "$(grep -o 'Remesh part [0-9]*: [0-9]* quads, [0-9]* triangles' "$out/stderr.txt" | tail -1)"
  sleep 0.5
  screenshot "$out/fe_remeshed.png"
  # SHOW_MISS=boundary or crease: the button that frames where that bar is missed.
  if [ -n "${SHOW_MISS:-}" ]; then
    click_item "repair.remesh.show_$SHOW_MISS"
    wait_log "framed the $SHOW_MISS miss at"
    step "$(grep -o "framed the $SHOW_MISS miss at .*" "$out/stderr.txt" | tail -1)"
    sleep 0.5
    screenshot "$out/fe_remesh_miss.png"
  fi
  # Before and after in one view: the remesh_before layer ticked in the tree, then unticked. The
  # test compares the view in the three pictures (the one above has the button's tooltip over it).
  step "viewport rect $(rect viewport)"
  click_item layers
  wait_item layers.remesh_before.visible
  sleep 0.5
  screenshot "$out/fe_remesh_layer_hidden.png"
  click_item layers.remesh_before.visible
  step "ticked remesh_before"
  sleep 0.5
  screenshot "$out/fe_remesh_layer_shown.png"
  click_item layers.remesh_before.visible
  step "unticked remesh_before"
  sleep 0.5
  screenshot "$out/fe_remesh_layer_hidden_again.png"
  press ctrl z
  step "undo"
  # Undone, the layer has nothing to draw: ticked again, the view stays as it is.
  sleep 0.5
  screenshot "$out/fe_remesh_undone_hidden.png"
  click_item layers.remesh_before.visible
  step "ticked remesh_before after the undo"
  sleep 0.5
  screenshot "$out/fe_remesh_undone_shown.png"
  click_item layers.remesh_before.visible
  # Show volume sits at the fold of the panel: scroll the panel (wheel over the Remesh button).
  read -r rx ry < <(item repair.remesh.run)
  xdotool mousemove --window "$win" "$rx" "$ry"; sleep 0.2
  for _ in 1 2 3 4 5 6 7 8 9 10; do xdotool click 5; sleep 0.1; done
  sleep 0.5
  click_until repair.remesh.volume "Volume of part [0-9]*: [0-9]* valid voxels"
  step "$(grep -o 'Volume of part [0-9]*: [0-9]* valid voxels, [0-9]* beyond the rim, [0-9]* invalid at the edge' "$out/stderr.txt" | tail -1)"
  # The plate's rim (left of the can's wall in this view) panned to the centre, closer and
  # tilted: the picture of docs/remesh_volume_layer.md. Each gesture is one xdotool call (a few
  # frames per move), not drag's ten: the test stays well under 30 s.
  xdotool mousemove --window "$win" $((cx - 138)) "$cy" keydown shift sleep 0.15 mousedown 1 sleep 0.15 \
    mousemove --window "$win" $((cx - 70)) "$cy" sleep 0.1 mousemove --window "$win" "$cx" "$cy" sleep 0.15 mouseup 1 keyup shift
  xdotool click --repeat 7 --delay 40 4
  xdotool mousedown 1 sleep 0.15 mousemove --window "$win" $((cx + 25)) $((cy - 35)) sleep 0.1 \
    mousemove --window "$win" $((cx + 50)) $((cy - 70)) sleep 0.15 mouseup 1
  sleep 0.3
  screenshot "$out/fe_volume.png"
elif [ "$mode" = ses ]; then
  step "viewport rect $(rect viewport)"
  click_item ses0
  wait_item ses0.counts
  step "SES entry open"
  sleep 0.5
  screenshot "$out/ses_a.png"
  for _ in 1 2 3; do click_item timeline.next; done
  step "three frames on"
  sleep 1
  screenshot "$out/ses_b.png"
elif [ "$mode" = haptics ]; then
  step "viewport rect $(rect viewport)"
  click_item haptics0
  wait_item haptics0.start
  click_until haptics0.start "haptics: started on virtual"
  step "servo started"
  sleep 0.5
  screenshot "$out/haptics_start.png"
  # The mouse stays off the view (over it, it would move the virtual hand); G is the button.
  xdotool keydown g
  wait_log "haptics: grabbed "
  step "$(grep -o 'haptics: grabbed .*' "$out/stderr.txt" | tail -1)"
  click_item timeline.play
  step "playing"
  sleep 2.5
  wait_item haptics0.force_plot.data
  screenshot "$out/haptics_a.png"
  xdotool keyup g
  wait_log "haptics: released"
  step "released"
  click_item timeline.play
  sleep 0.5
  screenshot "$out/haptics_b.png"
  click_until haptics0.start "haptics: stopped after"
  step "$(grep -o 'haptics: stopped after .*' "$out/stderr.txt" | tail -1)"
elif [ "$mode" = pathlines ]; then
  step "viewport rect $(rect viewport)"
  wait_item add_pathlines
  sleep 0.5
  screenshot "$out/pathlines_before.png"
  click_item add_pathlines
  wait_item pathlines0
  click_item pathlines0
  wait_item pathlines0.roi
  type_roi() {
    read -r fx fy < <(item pathlines0.roi left)
    click "$fx" "$fy"
    press ctrl a
    xdotool type --delay 60 "$1"
    press Return
  }
  type_roi "sphere 61.06 61.14 32.25"
  wait_item pathlines0.roi.error
  step "bad ROI refused"
  type_roi "sphere 61.06 61.14 32.25 8"
  wait_log "pathlines: [0-9]* paths of"
  step "$(grep -o 'pathlines: [0-9]* paths of [0-9]* molecules over [0-9]* frames' "$out/stderr.txt" | tail -1)"
  sleep 1
  screenshot "$out/pathlines_direct.png"
  click_item pathlines0.clustered
  step "clustered"
  sleep 1
  screenshot "$out/pathlines_clustered_defaults.png"
  type_slider pathlines0.slow_speed 1.2
  type_slider pathlines0.min_run 15
  type_slider pathlines0.helper_merge 1.5
  sleep 1
  screenshot "$out/pathlines_clustered.png"
  wait_item pathlines0.timing
  step "timing shown"
elif [ "$mode" = filter ]; then
  step "viewport rect $(rect viewport)"
  wait_item add_solvent_filter
  click_item add_solvent_filter
  wait_item filter0
  click_item filter0
  wait_item filter0.counts
  step "filter entry open"
  sleep 1
  screenshot "$out/filter_a.png"
  for _ in 1 2 3; do click_item timeline.next; done
  step "three frames on"
  sleep 1
  screenshot "$out/filter_b.png"
  type_slider filter0.distance 1.5
  sleep 1
  screenshot "$out/filter_c.png"
elif [ "$mode" = dti ]; then
  step "viewport rect $(rect viewport)"
  wait_log "opened "
  wait_item dti.track
  sleep 1
  screenshot "$out/dti_before.png"
  type_slider dti.max_angle 40
  click_until dti.track "tracking: [0-9]* tracks"
  step "$(grep -o 'tracking: [0-9]* tracks' "$out/stderr.txt" | tail -1)"
  wait_item dti.stats
  sleep 1
  screenshot "$out/dti_tracks.png"
  click_item layers.fibres.visible
  step "fibres hidden"
  sleep 1
  screenshot "$out/dti_hidden.png"
else
  # Typing a selection reaches the field only: o and f are shortcuts outside it.
  wait_item analysis.rmsd_selection
  read -r fx fy < <(item analysis.rmsd_selection left)
  click "$fx" "$fy"
  press ctrl a
  xdotool type --delay 150 "protein and name CA"
  press Return
  step "typed a selection"
  wait_item analysis.rmsd
  read -r rx ry < <(item analysis.rmsd)
  click "$rx" "$ry"
  wait_log "RMSD (.*) over [0-9]* frame"
  step "$(grep -o 'RMSD (.*) over [0-9]* frames*' "$out/stderr.txt" | tail -1)"
  wait_item analysis.rmsd_plot.data
  read -r px py < <(item analysis.rmsd_plot.data)
  click "$px" "$py"
  step "clicked the plot"
  xdotool mousemove --window "$win" "$px" "$py"; sleep 0.5
  screenshot "$out/mol_rmsd.png"
fi
quit
exit 0

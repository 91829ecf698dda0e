# xdotool steps for docs/images/control-schedule.png (scripts/screenshots.sh): the side docks
# closed, the limit -2047:0 with clamping, the staircase profile, the gain schedule on, tuned
# by ITAE in the dock, then Start (F5). Coordinates are for 1366x768.
xdotool mousemove 435 48 click 1; sleep 0.5; xdotool mousemove 267 48 click 1; sleep 0.5
for i in 1 2 3 4; do xdotool mousemove 1358 48 click 1; sleep 0.5; done
xdotool mousemove 717 722 click 1; sleep 0.5; xdotool key Down Return; sleep 0.3
xdotool mousemove 325 723 click --repeat 3 1; sleep 0.2; xdotool type --delay 20 -- "-2047:0"; sleep 0.2
xdotool key Tab Tab Tab; sleep 0.2; xdotool key space; sleep 0.2
xdotool key Tab; sleep 0.2; xdotool type --delay 20 "staircase:190,450,610/8"; xdotool key Tab; sleep 0.5
for i in 1 2; do xdotool mousemove 60 660 click 5; sleep 0.3; done
xdotool mousemove 18 697 click 1; sleep 0.4
for i in 1 2 3 4; do xdotool mousemove 60 660 click 5; sleep 0.3; done
xdotool mousemove 558 716 click 1; sleep 0.5; xdotool key Down Return; sleep 0.3
xdotool mousemove 648 716 click 1; sleep 3
for i in 1 2 3; do xdotool mousemove 60 740 click 4; sleep 0.3; done
xdotool mousemove 1359 650 click 1; sleep 0.2; xdotool key F5; sleep 3; xdotool mousemove 1366 400; sleep 0.5

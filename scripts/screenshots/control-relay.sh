# xdotool steps for docs/images/control-relay.png (scripts/screenshots.sh): the side docks
# closed, the setpoint 300 rev/min, the limit -2047:0, then Run relay test. For 1366x768.
xdotool mousemove 435 48 click 1; sleep 0.5; xdotool mousemove 267 48 click 1; sleep 0.5
for i in 1 2 3 4; do xdotool mousemove 1358 48 click 1; sleep 0.5; done
xdotool mousemove 140 723 click 1; sleep 0.2; xdotool key ctrl+a; xdotool type --delay 20 "300"; xdotool key Tab; sleep 0.2
xdotool mousemove 325 723 click 1; sleep 0.2; xdotool key ctrl+a; xdotool type --delay 20 -- "-2047:0"; xdotool key Tab; sleep 0.3
for i in 1 2 3; do xdotool mousemove 60 660 click 5; sleep 0.3; done
xdotool mousemove 1199 669 click 1; sleep 3; xdotool mousemove 1366 400; sleep 0.5

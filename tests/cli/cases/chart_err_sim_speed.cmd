$FAIRWAY chart sim-waiting $FIX/campha/results/optimize.json --speed 8 -o $OUT/c.svg

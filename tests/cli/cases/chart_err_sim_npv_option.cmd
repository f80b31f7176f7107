$FAIRWAY chart sim-waiting $FIX/campha/results/optimize.json --npv -o $OUT/c.svg

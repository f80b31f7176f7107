$FAIRWAY chart sim-cost $FIX/campha/results/optimize.json -o $OUT/c.svg && cat $OUT/c.svg

$FAIRWAY chart sim-cost $FIX/campha/results/optimize.json --npv -o $OUT/c.svg && cat $OUT/c.svg

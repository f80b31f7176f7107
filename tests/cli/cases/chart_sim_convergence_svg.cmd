$FAIRWAY chart sim-convergence $FIX/campha/results/simulate.json -o $OUT/c.svg && cat $OUT/c.svg

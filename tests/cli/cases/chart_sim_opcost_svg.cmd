$FAIRWAY chart sim-opcost $FIX/campha/results/optimize.json --speed 7.5 -o $OUT/c.svg && cat $OUT/c.svg

$FAIRWAY chart sim-cost $FIX/campha/results/optimize.json --ships 30 -o $OUT/c.svg && cat $OUT/c.svg

$FAIRWAY chart sim-waiting $FIX/campha/results/optimize.json --ships 30 -o $OUT/c.svg

$FAIRWAY chart sim-cost $FIX/campha/case.json -o $OUT/c.svg

$FAIRWAY guideline $FIX/guidelines/mombasa_outer.json -o $OUT/g.json && $FAIRWAY chart guideline-depth $OUT/g.json -o $OUT/c.svg && cat $OUT/c.svg

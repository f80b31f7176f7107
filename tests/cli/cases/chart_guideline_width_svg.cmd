$FAIRWAY chart guideline-width $FIX/guidelines/barbers_point.json -o $OUT/c.svg && cat $OUT/c.svg

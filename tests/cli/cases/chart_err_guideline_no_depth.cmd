$FAIRWAY chart guideline-depth $FIX/guidelines/barbers_point.json -o $OUT/c.svg

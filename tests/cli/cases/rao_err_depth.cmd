"$FAIRWAY" rao "$FIX/cases/strip_small.json" -o t.csv --depth-m 9

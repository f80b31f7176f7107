"$FAIRWAY" rao "$FIX/cases/strip_small.json" -o t.csv --speeds-kn 10,5

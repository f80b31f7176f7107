"$FAIRWAY" rao "$FIX/cases/strip_small.json" -o t.csv --chart t.gif

"$FAIRWAY" rao "$FIX/cases/strip_small.json" -o t.csv --format xml

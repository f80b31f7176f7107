"$FAIRWAY" rao "$FIX/cases/strip_small.json" -o t.csv --headings-deg 190

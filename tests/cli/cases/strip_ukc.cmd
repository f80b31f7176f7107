"$FAIRWAY" ukc "$FIX/cases/strip_small.json"

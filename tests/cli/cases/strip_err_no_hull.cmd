"$FAIRWAY" ukc "$FIX/cases/bad_strip/no_hull.json"

"$FAIRWAY" ukc "$FIX/cases/bad_strip/self_crossing.json"

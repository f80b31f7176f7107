"$FAIRWAY" ukc "$FIX/cases/bad_strip/unknown_key.json"

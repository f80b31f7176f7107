"$FAIRWAY" ukc "$FIX/cases/bad_strip/draft_above_offsets.json"

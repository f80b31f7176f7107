"$FAIRWAY" ukc "$FIX/cases/bad_strip/depth_at_draft.json"

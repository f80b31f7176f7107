"$FAIRWAY" ukc "$FIX/cases/campha_strip_small.json"

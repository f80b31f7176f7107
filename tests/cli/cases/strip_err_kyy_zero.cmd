"$FAIRWAY" ukc "$FIX/cases/bad_strip/kyy_zero.json"

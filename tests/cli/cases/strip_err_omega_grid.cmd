"$FAIRWAY" ukc "$FIX/cases/bad_strip/omega_grid.json"

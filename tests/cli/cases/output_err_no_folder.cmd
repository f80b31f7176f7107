$FAIRWAY spectrum $FIX/cases/pm_hs2_tz8.json -o nodir/x.json

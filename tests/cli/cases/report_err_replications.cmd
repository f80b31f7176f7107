$FAIRWAY report $FIX/report/bad/bad_replications.json -o r --no-whatif

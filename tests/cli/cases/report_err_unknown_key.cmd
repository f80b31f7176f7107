$FAIRWAY report $FIX/report/bad/unknown_key.json -o r --no-whatif

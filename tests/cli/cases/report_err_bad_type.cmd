$FAIRWAY report $FIX/report/bad/bad_type.json -o r --no-whatif

$FAIRWAY report $FIX/report/bad/not_object.json -o r --no-whatif

$FAIRWAY report $FIX/report/bad/no_transit.json -o r --no-whatif

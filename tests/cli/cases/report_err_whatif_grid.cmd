$FAIRWAY report $FIX/report/bad/bad_whatif_grid.json -o r --no-whatif

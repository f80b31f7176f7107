$FAIRWAY report $FIX/report/bad/missing_file.json -o r --no-whatif

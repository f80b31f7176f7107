$FAIRWAY report $FIX/report/bad/embedded_bad_hs.json -o r --no-whatif --quiet

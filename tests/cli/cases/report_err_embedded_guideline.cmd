$FAIRWAY report $FIX/report/bad/embedded_bad_guideline.json -o r --no-whatif --quiet

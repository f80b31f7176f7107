$FAIRWAY optimize $FIX/campha/case_series.json --quiet

$FAIRWAY simulate $FIX/campha/bad/series_empty.json --quiet -o $OUT/x.json

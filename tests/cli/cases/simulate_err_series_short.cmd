$FAIRWAY simulate $FIX/campha/bad/series_short.json --quiet -o $OUT/x.json

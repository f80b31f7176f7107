$FAIRWAY simulate $FIX/campha/bad/series_nonmonotonic.json --quiet -o $OUT/x.json

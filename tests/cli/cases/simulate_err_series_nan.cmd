$FAIRWAY simulate $FIX/campha/bad/series_nan.json --quiet -o $OUT/x.json

"$FAIRWAY" rao "$FIX/cases/strip_small.json" -o - --format json
